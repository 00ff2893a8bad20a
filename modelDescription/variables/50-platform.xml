<?xml version="1.0" encoding="UTF-8"?>
<!-- The 6-DOF output stage: the platform envelope (src/limits.rs). -->
<Variables>
  <Real name="platform.limit.surge" causality="parameter" variability="tunable" unit="m" start="1.0" min="0" max="1000"
        description="Symmetric surge excursion limit of the 6-DOF platform"
        source="docs/interface.md"/>
  <Real name="platform.limit.sway" causality="parameter" variability="tunable" unit="m" start="1.0" min="0" max="1000"
        description="Symmetric sway excursion limit of the 6-DOF platform"
        source="docs/interface.md"/>
  <Real name="platform.limit.heave" causality="parameter" variability="tunable" unit="m" start="0.5" min="0" max="1000"
        description="Symmetric heave excursion limit of the 6-DOF platform"
        source="docs/interface.md"/>
  <Real name="platform.limit.roll" causality="parameter" variability="tunable" unit="rad" start="0.5235987755982988" min="0" max="1000"
        description="Symmetric roll excursion limit of the 6-DOF platform"
        source="docs/interface.md (30 deg)"/>
  <Real name="platform.limit.pitch" causality="parameter" variability="tunable" unit="rad" start="0.5235987755982988" min="0" max="1000"
        description="Symmetric pitch excursion limit of the 6-DOF platform"
        source="docs/interface.md (30 deg)"/>
  <Real name="platform.limit.yaw" causality="parameter" variability="tunable" unit="rad" start="0.5235987755982988" min="0" max="1000"
        description="Symmetric yaw excursion limit of the 6-DOF platform"
        source="docs/interface.md (30 deg)"/>
  <Real name="platform.limit.velocity.surge" causality="parameter" variability="tunable" unit="m/s" start="1.0" min="0" max="1000"
        description="Symmetric surge velocity limit of the 6-DOF platform"
        source="our default for a mid-size hexapod (inference); 40 deg/s for rotations"/>
  <Real name="platform.limit.velocity.sway" causality="parameter" variability="tunable" unit="m/s" start="1.0" min="0" max="1000"
        description="Symmetric sway velocity limit of the 6-DOF platform"
        source="our default for a mid-size hexapod (inference); 40 deg/s for rotations"/>
  <Real name="platform.limit.velocity.heave" causality="parameter" variability="tunable" unit="m/s" start="0.5" min="0" max="1000"
        description="Symmetric heave velocity limit of the 6-DOF platform"
        source="our default for a mid-size hexapod (inference); 40 deg/s for rotations"/>
  <Real name="platform.limit.velocity.roll" causality="parameter" variability="tunable" unit="rad/s" start="0.6981317007977318" min="0" max="1000"
        description="Symmetric roll velocity limit of the 6-DOF platform"
        source="our default for a mid-size hexapod (inference); 40 deg/s for rotations"/>
  <Real name="platform.limit.velocity.pitch" causality="parameter" variability="tunable" unit="rad/s" start="0.6981317007977318" min="0" max="1000"
        description="Symmetric pitch velocity limit of the 6-DOF platform"
        source="our default for a mid-size hexapod (inference); 40 deg/s for rotations"/>
  <Real name="platform.limit.velocity.yaw" causality="parameter" variability="tunable" unit="rad/s" start="0.6981317007977318" min="0" max="1000"
        description="Symmetric yaw velocity limit of the 6-DOF platform"
        source="our default for a mid-size hexapod (inference); 40 deg/s for rotations"/>
  <Real name="platform.limit.acceleration.surge" causality="parameter" variability="tunable" unit="m/s2" start="6.0" min="0" max="10000"
        description="Symmetric surge acceleration limit of the 6-DOF platform"
        source="our default for a mid-size hexapod (inference); 300 deg/s2 for rotations"/>
  <Real name="platform.limit.acceleration.sway" causality="parameter" variability="tunable" unit="m/s2" start="6.0" min="0" max="10000"
        description="Symmetric sway acceleration limit of the 6-DOF platform"
        source="our default for a mid-size hexapod (inference); 300 deg/s2 for rotations"/>
  <Real name="platform.limit.acceleration.heave" causality="parameter" variability="tunable" unit="m/s2" start="6.0" min="0" max="10000"
        description="Symmetric heave acceleration limit of the 6-DOF platform"
        source="our default for a mid-size hexapod (inference); 300 deg/s2 for rotations"/>
  <Real name="platform.limit.acceleration.roll" causality="parameter" variability="tunable" unit="rad/s2" start="5.235987755982989" min="0" max="10000"
        description="Symmetric roll acceleration limit of the 6-DOF platform"
        source="our default for a mid-size hexapod (inference); 300 deg/s2 for rotations"/>
  <Real name="platform.limit.acceleration.pitch" causality="parameter" variability="tunable" unit="rad/s2" start="5.235987755982989" min="0" max="10000"
        description="Symmetric pitch acceleration limit of the 6-DOF platform"
        source="our default for a mid-size hexapod (inference); 300 deg/s2 for rotations"/>
  <Real name="platform.limit.acceleration.yaw" causality="parameter" variability="tunable" unit="rad/s2" start="5.235987755982989" min="0" max="10000"
        description="Symmetric yaw acceleration limit of the 6-DOF platform"
        source="our default for a mid-size hexapod (inference); 300 deg/s2 for rotations"/>
  <Real name="platform.softZone" causality="parameter" variability="tunable" unit="1" start="0.2" min="0.01" max="0.99"
        description="Width of the soft zone below each position limit, as a fraction of the limit: inside it the command bends smoothly towards the limit"
        source="our choice (inference)"/>
  <Real name="platform.trackingBandwidth" causality="parameter" variability="tunable" unit="Hz" start="5" min="0.1" max="100"
        description="Bandwidth of the critically damped tracking of the demand by the output stage"
        source="our choice (inference); must stay well below 1/(2 pi solver.maxStep)"/>
  <Boolean name="platform.antiWindup" causality="parameter" variability="fixed" start="true"
        description="Re-base the algorithm's state on the motion the output stage commanded wherever the stage shaped the demand, so no algorithm winds up against a limit; false: the algorithm runs open loop, as in [P]"
        source="our design (issue 12); false reproduces [P]"/>
  <Real name="platform.planning.acceleration.translation" causality="parameter" variability="tunable" unit="m/s2" start="0.4" min="0.001" max="10000"
        description="Planned stop of the output stage, surge, sway and heave: the deceleration beyond the demand's own with which it plans every stop at a position limit, and the largest correction with which it rejoins the demand after a limit acted (capped at the acceleration limit)"
        source="our choice: below a wrong-way cue of 0.5 m/s2 (inference)"/>
  <Real name="platform.planning.acceleration.rotation" causality="parameter" variability="tunable" unit="rad/s2" start="0.08726646259971647" min="0.001" max="10000"
        description="Planned stop of the output stage, roll, pitch and yaw: as platform.planning.acceleration.translation, angular (5 deg/s2)"
        source="our choice (inference)"/>
  <Real name="platform.planning.speed.translation" causality="parameter" variability="tunable" unit="m/s" start="0.2" min="0.001" max="1000"
        description="Largest speed, relative to the demand, with which the output stage rejoins the demand after a limit acted, surge, sway and heave"
        source="our choice (inference)"/>
  <Real name="platform.planning.speed.rotation" causality="parameter" variability="tunable" unit="rad/s" start="0.03490658503988659" min="0.001" max="1000"
        description="Largest angular rate, relative to the demand, with which the output stage rejoins the demand after a limit acted, roll, pitch and yaw (2 deg/s, below the 3 deg/s angular false-cue bound)"
        source="our choice (inference)"/>
</Variables>
