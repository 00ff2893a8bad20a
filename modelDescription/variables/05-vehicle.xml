<?xml version="1.0" encoding="UTF-8"?>
<!-- The vehicle's reference point and what the vehicle model gives (src/vehicle.rs,
     docs/vehicle.md). Every default reproduces the plain interface of 00-interface.xml:
     accelerations and body rates already at the driver's head, roll and pitch. -->
<Variables>
  <!-- Parameters: where the head is, and which inputs carry the motion. -->
  <Real name="vehicle.headPosition.x" causality="parameter" variability="fixed" unit="m" start="0" min="-50" max="50"
        description="Driver's head relative to the vehicle reference point (the point the motion inputs describe, e.g. the CG), along body x of `frame`"/>
  <Real name="vehicle.headPosition.y" causality="parameter" variability="fixed" unit="m" start="0" min="-50" max="50"
        description="Driver's head relative to the vehicle reference point, along body y of `frame`"/>
  <Real name="vehicle.headPosition.z" causality="parameter" variability="fixed" unit="m" start="0" min="-50" max="50"
        description="Driver's head relative to the vehicle reference point, along body z of `frame`"/>
  <Enumeration name="vehicle.motionKind" declaredType="VehicleMotionKind" causality="parameter" variability="fixed" start="1"
        description="Linear motion input: acceleration (1, vehicle.acceleration.*), bodyVelocity (2) or inertialVelocity (3, vehicle.velocity.*; the acceleration is derived)"/>
  <Enumeration name="vehicle.angularRateKind" declaredType="AngularRateKind" causality="parameter" variability="fixed" start="1"
        description="Angular rate input: bodyRates (1, vehicle.angularVelocity.*) or eulerRates (2, vehicle.eulerRate.*, 3-2-1)"/>
  <Enumeration name="vehicle.attitudeKind" declaredType="AttitudeKind" causality="parameter" variability="fixed" start="1"
        description="Attitude input: eulerAngles (1, vehicle.attitude.roll/pitch/yaw) or quaternion (2, vehicle.attitude.quaternion.*)"/>
  <Enumeration name="vehicle.angularAccelerationKind" declaredType="AngularAccelerationKind" causality="parameter" variability="fixed" start="1"
        description="Angular acceleration for the head offset: derived (1) from the body rates by the derivative filter, or input (2, vehicle.angularAcceleration.*)"/>
  <Real name="vehicle.derivative.cutoff" causality="parameter" variability="fixed" unit="Hz" start="10" min="0.1" max="1000"
        description="Natural frequency of the critically damped derivative filter that derives accelerations from velocities and the angular acceleration from the body rates"
        source="our choice: 10 Hz, above the motion-cueing band (docs/vehicle.md)"/>
  <Real name="vehicle.velocity.maxAcceleration" causality="parameter" variability="fixed" unit="m/s2" start="20" min="0.001" max="1000"
        description="A velocity change faster than this within one communication step is a discontinuity of the vehicle model (mode switch, reset), not motion: the excess is not differentiated"
        source="our choice: 2 g, above what a road vehicle or eVTOL manoeuvre reaches (docs/vehicle.md)"/>
  <Real name="vehicle.angularVelocity.maxAcceleration" causality="parameter" variability="fixed" unit="rad/s2" start="20" min="0.001" max="10000"
        description="A body-rate change faster than this within one communication step is a discontinuity, not motion: the excess is not differentiated"
        source="our choice (docs/vehicle.md)"/>
  <!-- Inputs that vehicle models commonly give instead of the head's acceleration and body rates. -->
  <Real name="vehicle.velocity.x" causality="input" unit="m/s" start="0" min="-1000" max="1000"
        description="Velocity of the vehicle reference point along x: body axes (vehicle.motionKind = bodyVelocity) or inertial axes (inertialVelocity) of `frame`"/>
  <Real name="vehicle.velocity.y" causality="input" unit="m/s" start="0" min="-1000" max="1000"
        description="Velocity of the vehicle reference point along y, body or inertial axes (see vehicle.motionKind)"/>
  <Real name="vehicle.velocity.z" causality="input" unit="m/s" start="0" min="-1000" max="1000"
        description="Velocity of the vehicle reference point along z, body or inertial axes (see vehicle.motionKind)"/>
  <Real name="vehicle.attitude.yaw" causality="input" unit="rad" start="0" min="-10000" max="10000"
        description="Vehicle heading (3-2-1 yaw); used only with vehicle.motionKind = inertialVelocity and vehicle.attitudeKind = eulerAngles"/>
  <Real name="vehicle.attitude.quaternion.w" causality="input" unit="1" start="1" min="-2" max="2"
        description="Attitude quaternion, scalar part: the rotation from body to inertial axes of `frame` (normalised; a norm below 0.5 keeps the last good attitude)"/>
  <Real name="vehicle.attitude.quaternion.x" causality="input" unit="1" start="0" min="-2" max="2"
        description="Attitude quaternion, x component (body to inertial)"/>
  <Real name="vehicle.attitude.quaternion.y" causality="input" unit="1" start="0" min="-2" max="2"
        description="Attitude quaternion, y component (body to inertial)"/>
  <Real name="vehicle.attitude.quaternion.z" causality="input" unit="1" start="0" min="-2" max="2"
        description="Attitude quaternion, z component (body to inertial)"/>
  <Real name="vehicle.eulerRate.roll" causality="input" unit="rad/s" start="0" min="-50" max="50"
        description="Roll Euler-angle rate (3-2-1), used when vehicle.angularRateKind = eulerRates"/>
  <Real name="vehicle.eulerRate.pitch" causality="input" unit="rad/s" start="0" min="-50" max="50"
        description="Pitch Euler-angle rate (3-2-1), used when vehicle.angularRateKind = eulerRates"/>
  <Real name="vehicle.eulerRate.yaw" causality="input" unit="rad/s" start="0" min="-50" max="50"
        description="Yaw Euler-angle rate (3-2-1), used when vehicle.angularRateKind = eulerRates"/>
  <Real name="vehicle.angularAcceleration.x" causality="input" unit="rad/s2" start="0" min="-1000" max="1000"
        description="Vehicle body angular acceleration about x, used when vehicle.angularAccelerationKind = input"/>
  <Real name="vehicle.angularAcceleration.y" causality="input" unit="rad/s2" start="0" min="-1000" max="1000"
        description="Vehicle body angular acceleration about y, used when vehicle.angularAccelerationKind = input"/>
  <Real name="vehicle.angularAcceleration.z" causality="input" unit="rad/s2" start="0" min="-1000" max="1000"
        description="Vehicle body angular acceleration about z, used when vehicle.angularAccelerationKind = input"/>
</Variables>
