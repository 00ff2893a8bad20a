<?xml version="1.0" encoding="UTF-8"?>
<!-- Model-predictive motion cueing, algorithm = mpc (src/washout/mpc/; the equations, frames, units and sources are in docs/algorithms.md §12).
     The constraints come from the envelope in force (platform.limit.* or fd301.limit.*) and
     tilt.rateLimit; every mpc.* parameter is fixed (the condensed problem is built once, at
     initialisation). The cost is the mean over the horizon of the weighted squares below. -->
<Variables>
  <Real name="mpc.samplePeriod" causality="parameter" variability="fixed" unit="s" start="0.01" min="0.001" max="0.1"
        description="Time between two solves of the MPC; also the length of the first move-blocking interval, the one played out until the next solve"
        source="issue 13: 10 ms or faster (our choice 10 ms)"/>
  <Real name="mpc.horizon" causality="parameter" variability="fixed" unit="s" start="2.5" min="0.01" max="60"
        description="Prediction horizon of the MPC"
        source="issue 13: at least 2 s; 2.5 s as the reference MPC"/>
  <Integer name="mpc.blocks" causality="parameter" variability="fixed" start="34" min="1" max="200"
        description="Number of move-blocking intervals over the horizon, whole multiples of mpc.samplePeriod growing geometrically from one sample period"
        source="issue 13: 34 intervals as the reference MPC"/>
  <Real name="mpc.limitFraction" causality="parameter" variability="fixed" unit="1" start="0.75" min="0.01" max="1"
        description="Fraction of each position, velocity and acceleration limit the MPC plans within (hard constraints); below 1 - platform.softZone the output stage stays idle"
        source="our choice: inside the soft zone (0.8 of each limit by default)"/>
  <Real name="mpc.reference.timeConstant" causality="parameter" variability="fixed" unit="s" start="1.0" min="0.001" max="1000000"
        description="Without preview, the vehicle's specific force and angular velocity are assumed to decay as exp(-t/timeConstant) over the horizon; a large value holds them"
        source="our choice, measured on the scenario library (docs/metrics.md): 1 s cues sustained accelerations (step4, default envelope: 1.46 of 4 m/s2 felt while held) with spurious cues of 1.21 (6-DOF) and 1.74 m/s2 (FD301); 0.5 s lowers them to 0.80 and 1.04 but cues step4 at 0.51 m/s2; a held reference (1000 s) at 3.63 (tests/python/test_mpc.py settings)"/>
  <Real name="mpc.tilt.maxSpecificForce" causality="parameter" variability="fixed" unit="m/s2" start="0.55" min="0" max="9.81"
        description="Largest specific force the MPC cues by tilt (roll and pitch planned within asin(maxSpecificForce/g)): a tilt cue the vehicle stops giving returns at tilt.rateLimit and is felt at most this much spuriously or the wrong way; g (9.81) or more: no bound but the envelope"
        source="our choice, measured on the scenario library, docs/algorithms.md §12: a hard brake's tilt must be back within 0.5 m/s2 when the vehicle's force reverses (the FD301 has no surge to help)"/>
  <Real name="mpc.weight.perceivedSpecificForce" causality="parameter" variability="fixed" unit="1" start="1.0" min="0"
        description="Weight of the squared perceived specific-force error (otolith output, multiples of the perception threshold)"
        source="our choice (inference)"/>
  <Real name="mpc.weight.perceivedAngularVelocity" causality="parameter" variability="fixed" unit="1" start="1.0" min="0"
        description="Weight of the squared perceived angular-velocity error (canal output, multiples of the perception threshold)"
        source="our choice (inference)"/>
  <Real name="mpc.weight.specificForce" causality="parameter" variability="fixed" unit="s4/m2" start="40" min="0"
        description="Weight of the squared physical specific-force error at the head (simulator minus vehicle): keeps the cue in the right direction"
        source="issue 13: needed against wrong-way cues; value our choice, measured on the scenario library, docs/algorithms.md §12"/>
  <Real name="mpc.weight.angularVelocity" causality="parameter" variability="fixed" unit="s2/rad2" start="10000" min="0"
        description="Weight of the squared physical angular-velocity error (simulator minus vehicle)"
        source="our choice, measured on the scenario library, docs/algorithms.md §12: the platform follows the vehicle's own roll, pitch and yaw rates (angular false cues at most 3 deg/s)"/>
  <Real name="mpc.weight.position" causality="parameter" variability="fixed" unit="1/m2" start="6" min="0"
        description="Weight of the squared platform translation (surge, sway, heave): return to neutral"
        source="our choice, measured: back within 2 % of the limits 60 s after the input stops (tests/envelope.rs) with the library's targets met (docs/algorithms.md §12)"/>
  <Real name="mpc.weight.velocity" causality="parameter" variability="fixed" unit="s2/m2" start="6" min="0"
        description="Weight of the squared platform translational velocity"
        source="our choice, measured: back within 2 % of the limits 60 s after the input stops (tests/envelope.rs) with the library's targets met (docs/algorithms.md §12)"/>
  <Real name="mpc.weight.angle" causality="parameter" variability="fixed" unit="1/rad2" start="0.1" min="0"
        description="Weight of the squared platform roll and pitch angles: return to neutral"
        source="our choice (inference)"/>
  <Real name="mpc.weight.yaw" causality="parameter" variability="fixed" unit="1/rad2" start="100" min="0"
        description="Weight of the squared platform yaw angle: return to neutral"
        source="our choice, measured on the scenario library, docs/algorithms.md §12: against mpc.weight.angularVelocity, a yaw return near the canal threshold, within 2 % of the limit 60 s after the input stops (tests/envelope.rs)"/>
  <Real name="mpc.weight.angleRate" causality="parameter" variability="fixed" unit="s2/rad2" start="0.1" min="0"
        description="Weight of the squared platform angular rates (roll, pitch, yaw)"
        source="our choice (inference)"/>
  <Real name="mpc.weight.acceleration" causality="parameter" variability="fixed" unit="s4/m2" start="0.01" min="0"
        description="Weight of the squared planned translational acceleration (effort)"
        source="our choice (inference)"/>
  <Real name="mpc.weight.angularAcceleration" causality="parameter" variability="fixed" unit="s4/rad2" start="0.01" min="0"
        description="Weight of the squared planned angular acceleration (effort)"
        source="our choice (inference)"/>
  <Real name="mpc.weight.jerk" causality="parameter" variability="fixed" unit="s6/m2" start="0.0001" min="0"
        description="Weight of the squared translational jerk, the change of the planned acceleration between intervals (smoothness)"
        source="our choice (inference)"/>
  <Real name="mpc.weight.angularJerk" causality="parameter" variability="fixed" unit="s6/rad2" start="0.0001" min="0"
        description="Weight of the squared change of the planned angular acceleration between intervals (smoothness)"
        source="our choice (inference)"/>
  <Integer name="mpc.solver.maxIterations" causality="parameter" variability="fixed" start="40" min="1" max="100000"
        description="Most ADMM iterations of one solve of one group; the solve is warm-started by the previous plan"
        source="our choice (measured, docs/performance.md)"/>
  <Real name="mpc.solver.rho" causality="parameter" variability="fixed" unit="1" start="0.1" min="1e-06" max="1000000"
        description="ADMM step of the QP solver, for the normalised problem (unit mean cost curvature, constraints in units of their limits)"
        source="our choice (measured, docs/performance.md)"/>
  <Real name="mpc.solver.tolerance" causality="parameter" variability="fixed" unit="1" start="0.001" min="1e-14" max="1"
        description="Relative-and-absolute tolerance of the solver's primal and dual residuals (OSQP criterion)"
        source="our choice"/>
  <Real name="mpc.preview.samplePeriod" causality="parameter" variability="fixed" unit="s" start="0.05" min="0.001" max="10"
        description="FMI 3.0 array preview mpc.preview.vehicle: time between two of its rows (row i is the vehicle's motion at the step's start + i times this); 51 rows at 0.05 s cover 2.5 s, the default horizon"
        source="our choice: 51 rows x 0.05 s = the default mpc.horizon (2.5 s); 50 ms resolves the library's fastest onsets (hard brake, 0.2 s)"/>
  <Real name="mpc.preview.forceMargin" causality="parameter" variability="fixed" unit="m/s2" start="0.3" min="0" max="100"
        description="With a preview: the felt specific force of surge + pitch and of sway + roll stays between 0 and the vehicle's, within this margin, at every block end of the plan (hard rows; dropped for a solve they make infeasible); no effect without a preview or with the translation locked (FD301)"
        source="our choice, measured on the scenario library (docs/algorithms.md §12): 0.3 keeps every wrong-way cue at or below 0.34 m/s2 with preview (1.05 without the rows) at an unchanged perceived error"/>
  <Real name="mpc.preview.rateMargin" causality="parameter" variability="fixed" unit="rad/s" start="0.004363323129985824" min="0" max="10"
        description="With a preview: the platform's yaw rate stays between 0 and the vehicle's, within this margin, at every block end of the plan (widened to what the platform can reach); no effect without a preview"
        source="our choice, measured on the scenario library (docs/algorithms.md §12): 0.25 deg/s; 2 deg/s let the plan pre-position in yaw (composite: 4.6 deg/s angular false cue), 0.5 deg/s 3.1"/>
  <String name="mpc.preview.file" causality="parameter" variability="fixed" start=""
          description="Preview of the vehicle's future motion for algorithm = mpc: a CSV file with a time column (s, simulation time, strictly increasing) and columns named like the vehicle.* inputs (missing ones take their start values); a relative path is relative to the FMU's resources folder; empty: no preview (docs/interface.md#preview)"
          source="issue 13; our choice: empty, no preview"/>
  <Boolean name="mpc.preview.useArray" causality="parameter" variability="fixed" start="false"
           description="FMI 3.0 only: take the preview from the array input mpc.preview.vehicle at every step instead of a file (true with a non-empty mpc.preview.file, or in FMI 2.0, is refused)"
           source="our choice: off"/>
  <Real name="mpc.preview.vehicle" causality="input" fmi3Only="true" start="0"
        description="FMI 3.0 only, with mpc.preview.useArray: the vehicle's future motion over the horizon, 51 rows (row k at the communication point + k mpc.preview.samplePeriod) of 8 columns vehicle.acceleration.x, .y, .z (m/s2), vehicle.angularVelocity.x, .y, .z (rad/s), vehicle.attitude.roll, .pitch (rad), row-major, in the user's frame (docs/interface.md#preview)">
    <Dimension start="51"/>
    <Dimension start="8"/>
  </Real>
</Variables>
