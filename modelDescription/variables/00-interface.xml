<?xml version="1.0" encoding="UTF-8"?>
<!-- The public interface of docs/interface.md: inputs, the parameters every user may set, outputs. -->
<Variables>
  <!-- Inputs: vehicle motion at the driver's head (or at the reference point of vehicle.headPosition,
       05-vehicle.xml), in the axes chosen by `frame`. -->
  <Real name="vehicle.acceleration.x" causality="input" unit="m/s2" start="0" min="-200" max="200"
        description="Linear acceleration along vehicle body x of the driver head point, or of the vehicle reference point when vehicle.headPosition is set (see vehicle.accelerationKind, vehicle.motionKind)"/>
  <Real name="vehicle.acceleration.y" causality="input" unit="m/s2" start="0" min="-200" max="200"
        description="Linear acceleration along vehicle body y of the driver head point, or of the vehicle reference point when vehicle.headPosition is set (see vehicle.accelerationKind, vehicle.motionKind)"/>
  <Real name="vehicle.acceleration.z" causality="input" unit="m/s2" start="0" min="-200" max="200"
        description="Linear acceleration along vehicle body z of the driver head point, or of the vehicle reference point when vehicle.headPosition is set (see vehicle.accelerationKind, vehicle.motionKind)"/>
  <Real name="vehicle.angularVelocity.x" causality="input" unit="rad/s" start="0" min="-50" max="50"
        description="Vehicle body angular velocity about x"/>
  <Real name="vehicle.angularVelocity.y" causality="input" unit="rad/s" start="0" min="-50" max="50"
        description="Vehicle body angular velocity about y"/>
  <Real name="vehicle.angularVelocity.z" causality="input" unit="rad/s" start="0" min="-50" max="50"
        description="Vehicle body angular velocity about z"/>
  <Real name="vehicle.attitude.roll" causality="input" unit="rad" start="0" min="-3.2" max="3.2"
        description="Vehicle roll to the horizontal (road bank); adds gravity when vehicle.accelerationKind = kinematic"/>
  <Real name="vehicle.attitude.pitch" causality="input" unit="rad" start="0" min="-1.5" max="1.5"
        description="Vehicle pitch to the horizontal (road grade); adds gravity when vehicle.accelerationKind = kinematic"/>
  <!-- Parameters every user may set. -->
  <Enumeration name="algorithm" declaredType="Algorithm" causality="parameter" variability="fixed" start="1"
        description="Motion-cueing algorithm: an item of the Algorithm type"/>
  <Enumeration name="frame" declaredType="Frame" causality="parameter" variability="fixed" start="1"
        description="Axes of every vector input and output: iso8855 (1, x forward, y left, z up) or aerospace (2, x forward, y right, z down)"/>
  <Enumeration name="vehicle.accelerationKind" declaredType="AccelerationKind" causality="parameter" variability="fixed" start="1"
        description="kinematic (1): the acceleration input excludes gravity, which is added from vehicle.attitude; specificForce (2): the input is what an accelerometer reads"/>
  <Real name="tilt.rateLimit" causality="parameter" variability="tunable" unit="rad/s" start="0.05235987755982988" min="0"
        description="Maximum tilt-coordination rate, kept below the canal threshold"
        source="3 deg/s, Groen and Bles 2004 (docs/algorithms.md 2.1)"/>
  <Boolean name="fd301.enabled" causality="parameter" variability="fixed" start="false"
        description="Drive the Force Dynamics 301 port (3 DOF: heave, roll, pitch)"/>
  <Real name="cns.targetDistance" causality="parameter" variability="tunable" unit="m" start="1.0" min="0.05"
        description="Distance of the fixation target straight ahead, for the translational VOR"
        source="[P] 6, d = 1 m"/>
  <Real name="solver.maxStep" causality="parameter" variability="fixed" unit="s" start="0.001" min="1e-05" max="0.005"
        description="Longest internal step: a communication step is split into equal sub-steps no longer than this"
        source="docs/algorithms.md 10: at most 5 ms (our choice of 1 ms)"/>
  <!-- Outputs: the commanded platform motion, inertial axes of `frame`. -->
  <Real name="platform.surge" causality="output" unit="m"
        description="Commanded platform translation along x"/>
  <Real name="platform.sway" causality="output" unit="m"
        description="Commanded platform translation along y"/>
  <Real name="platform.heave" causality="output" unit="m"
        description="Commanded platform translation along z"/>
  <Real name="platform.roll" causality="output" unit="rad"
        description="Commanded platform roll angle (3-2-1 Euler)"/>
  <Real name="platform.pitch" causality="output" unit="rad"
        description="Commanded platform pitch angle (3-2-1 Euler)"/>
  <Real name="platform.yaw" causality="output" unit="rad"
        description="Commanded platform yaw angle (3-2-1 Euler)"/>
  <Real name="platform.velocity.surge" causality="output" unit="m/s"
        description="Commanded platform translational velocity along x"/>
  <Real name="platform.velocity.sway" causality="output" unit="m/s"
        description="Commanded platform translational velocity along y"/>
  <Real name="platform.velocity.heave" causality="output" unit="m/s"
        description="Commanded platform translational velocity along z"/>
  <Real name="platform.velocity.roll" causality="output" unit="rad/s"
        description="Commanded platform roll Euler-angle rate"/>
  <Real name="platform.velocity.pitch" causality="output" unit="rad/s"
        description="Commanded platform pitch Euler-angle rate"/>
  <Real name="platform.velocity.yaw" causality="output" unit="rad/s"
        description="Commanded platform yaw Euler-angle rate"/>
  <Real name="platform.acceleration.surge" causality="output" unit="m/s2"
        description="Commanded platform translational acceleration along x, the rate of platform.velocity.surge over the last internal step"/>
  <Real name="platform.acceleration.sway" causality="output" unit="m/s2"
        description="Commanded platform translational acceleration along y, the rate of platform.velocity.sway over the last internal step"/>
  <Real name="platform.acceleration.heave" causality="output" unit="m/s2"
        description="Commanded platform translational acceleration along z, the rate of platform.velocity.heave over the last internal step"/>
  <Real name="platform.acceleration.roll" causality="output" unit="rad/s2"
        description="Commanded platform roll Euler-angle acceleration, the rate of platform.velocity.roll over the last internal step"/>
  <Real name="platform.acceleration.pitch" causality="output" unit="rad/s2"
        description="Commanded platform pitch Euler-angle acceleration, the rate of platform.velocity.pitch over the last internal step"/>
  <Real name="platform.acceleration.yaw" causality="output" unit="rad/s2"
        description="Commanded platform yaw Euler-angle acceleration, the rate of platform.velocity.yaw over the last internal step"/>
  <!-- Perception of the vehicle motion: CNS observer estimates, head axes of `frame`. -->
  <Real name="perception.vehicle.angularVelocity.x" causality="output" unit="rad/s"
        description="CNS estimate of the angular velocity of the vehicle motion, about head x"/>
  <Real name="perception.vehicle.angularVelocity.y" causality="output" unit="rad/s"
        description="CNS estimate of the angular velocity of the vehicle motion, about head y"/>
  <Real name="perception.vehicle.angularVelocity.z" causality="output" unit="rad/s"
        description="CNS estimate of the angular velocity of the vehicle motion, about head z"/>
  <Real name="perception.vehicle.specificForce.x" causality="output" unit="m/s2"
        description="CNS estimate of the specific force (a_hat - g_hat) of the vehicle motion, along head x"/>
  <Real name="perception.vehicle.specificForce.y" causality="output" unit="m/s2"
        description="CNS estimate of the specific force (a_hat - g_hat) of the vehicle motion, along head y"/>
  <Real name="perception.vehicle.specificForce.z" causality="output" unit="m/s2"
        description="CNS estimate of the specific force (a_hat - g_hat) of the vehicle motion, along head z"/>
  <Real name="perception.vehicle.tilt.roll" causality="output" unit="rad"
        description="Perceived roll tilt from the estimated gravity, the vehicle motion"/>
  <Real name="perception.vehicle.tilt.pitch" causality="output" unit="rad"
        description="Perceived pitch tilt from the estimated gravity, the vehicle motion"/>
  <Real name="perception.vehicle.vor.x" causality="output" unit="rad/s"
        description="Predicted eye angular velocity (VOR) about head x, the vehicle motion"/>
  <Real name="perception.vehicle.vor.y" causality="output" unit="rad/s"
        description="Predicted eye angular velocity (VOR) about head y, the vehicle motion"/>
  <Real name="perception.vehicle.vor.z" causality="output" unit="rad/s"
        description="Predicted eye angular velocity (VOR) about head z, the vehicle motion"/>
  <!-- Perception of the motion the platform produces: CNS observer estimates, head axes of `frame`. -->
  <Real name="perception.simulator.angularVelocity.x" causality="output" unit="rad/s"
        description="CNS estimate of the angular velocity of the motion the platform produces, about head x"/>
  <Real name="perception.simulator.angularVelocity.y" causality="output" unit="rad/s"
        description="CNS estimate of the angular velocity of the motion the platform produces, about head y"/>
  <Real name="perception.simulator.angularVelocity.z" causality="output" unit="rad/s"
        description="CNS estimate of the angular velocity of the motion the platform produces, about head z"/>
  <Real name="perception.simulator.specificForce.x" causality="output" unit="m/s2"
        description="CNS estimate of the specific force (a_hat - g_hat) of the motion the platform produces, along head x"/>
  <Real name="perception.simulator.specificForce.y" causality="output" unit="m/s2"
        description="CNS estimate of the specific force (a_hat - g_hat) of the motion the platform produces, along head y"/>
  <Real name="perception.simulator.specificForce.z" causality="output" unit="m/s2"
        description="CNS estimate of the specific force (a_hat - g_hat) of the motion the platform produces, along head z"/>
  <Real name="perception.simulator.tilt.roll" causality="output" unit="rad"
        description="Perceived roll tilt from the estimated gravity, the motion the platform produces"/>
  <Real name="perception.simulator.tilt.pitch" causality="output" unit="rad"
        description="Perceived pitch tilt from the estimated gravity, the motion the platform produces"/>
  <Real name="perception.simulator.vor.x" causality="output" unit="rad/s"
        description="Predicted eye angular velocity (VOR) about head x, the motion the platform produces"/>
  <Real name="perception.simulator.vor.y" causality="output" unit="rad/s"
        description="Predicted eye angular velocity (VOR) about head y, the motion the platform produces"/>
  <Real name="perception.simulator.vor.z" causality="output" unit="rad/s"
        description="Predicted eye angular velocity (VOR) about head z, the motion the platform produces"/>
  <!-- Perception error: simulator minus vehicle. -->
  <Real name="perception.error.specificForce" causality="output" unit="m/s2"
        description="Norm of the simulator minus the vehicle perceived specific force"/>
  <Real name="perception.error.angularVelocity" causality="output" unit="rad/s"
        description="Norm of the simulator minus the vehicle perceived angular velocity"/>
  <Real name="perception.error.vor" causality="output" unit="rad/s"
        description="Norm of the simulator minus the vehicle predicted VOR"/>
  <!-- Force Dynamics 301 port. -->
  <Real name="fd301.heave" causality="output" unit="m"
        description="Force Dynamics 301 heave command (0 when fd301.enabled = false)"/>
  <Real name="fd301.roll" causality="output" unit="rad"
        description="Force Dynamics 301 roll command (0 when fd301.enabled = false)"/>
  <Real name="fd301.pitch" causality="output" unit="rad"
        description="Force Dynamics 301 pitch command (0 when fd301.enabled = false)"/>
  <Boolean name="fd301.saturated" causality="output" variability="discrete"
        description="A Force Dynamics 301 limit shaped the command in the last step"/>
  <Boolean name="status.limited" causality="output" variability="discrete"
        description="The 6-DOF output stage limited some axis in the last step"/>
</Variables>
