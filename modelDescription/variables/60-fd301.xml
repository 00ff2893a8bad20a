<?xml version="1.0" encoding="UTF-8"?>
<!-- The Force Dynamics 301 port (src/platform/fd301.rs): its envelope, which replaces the 6-DOF one
     when fd301.enabled = true. fd301.enabled and the fd301.* outputs are in 00-interface.xml. -->
<Variables>
  <Real name="fd301.limit.heave" causality="parameter" variability="tunable" unit="m" start="0.24384" min="0" max="1000"
        description="Symmetric heave excursion limit of the Force Dynamics 301"
        source="[P] Table 1: +-0.8 ft"/>
  <Real name="fd301.limit.roll" causality="parameter" variability="tunable" unit="rad" start="0.5235987755982988" min="0" max="1000"
        description="Symmetric roll limit of the Force Dynamics 301"
        source="[P] Table 1: +-30 deg"/>
  <Real name="fd301.limit.pitch" causality="parameter" variability="tunable" unit="rad" start="0.5235987755982988" min="0" max="1000"
        description="Symmetric pitch limit of the Force Dynamics 301"
        source="[P] Table 1: +-30 deg"/>
  <Real name="fd301.limit.velocity.heave" causality="parameter" variability="tunable" unit="m/s" start="0.5" min="0" max="1000"
        description="Symmetric heave velocity limit of the Force Dynamics 301"
        source="docs/algorithms.md 7: our proposal (inference), no published figure"/>
  <Real name="fd301.limit.velocity.roll" causality="parameter" variability="tunable" unit="rad/s" start="1.0471975511965976" min="0" max="1000"
        description="Symmetric roll rate limit of the Force Dynamics 301"
        source="docs/algorithms.md 7: 60 deg/s, our proposal (inference), no published figure"/>
  <Real name="fd301.limit.velocity.pitch" causality="parameter" variability="tunable" unit="rad/s" start="1.0471975511965976" min="0" max="1000"
        description="Symmetric pitch rate limit of the Force Dynamics 301"
        source="docs/algorithms.md 7: 60 deg/s, our proposal (inference), no published figure"/>
  <Real name="fd301.limit.acceleration.heave" causality="parameter" variability="tunable" unit="m/s2" start="5.0" min="0" max="10000"
        description="Symmetric heave acceleration limit of the Force Dynamics 301"
        source="docs/algorithms.md 7: our proposal (inference), no published figure"/>
  <Real name="fd301.limit.acceleration.roll" causality="parameter" variability="tunable" unit="rad/s2" start="5.235987755982989" min="0" max="10000"
        description="Symmetric roll angular acceleration limit of the Force Dynamics 301"
        source="docs/algorithms.md 7: 300 deg/s2, our proposal (inference), no published figure"/>
  <Real name="fd301.limit.acceleration.pitch" causality="parameter" variability="tunable" unit="rad/s2" start="5.235987755982989" min="0" max="10000"
        description="Symmetric pitch angular acceleration limit of the Force Dynamics 301"
        source="docs/algorithms.md 7: 300 deg/s2, our proposal (inference), no published figure"/>
</Variables>
