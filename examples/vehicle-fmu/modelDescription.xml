<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Vehicle" guid="{6b1f0c52-3e7a-4d0b-9a51-2f8d5e4c7a11}" description="Single-track vehicle with saturating tyres, load transfer, body roll and pitch, and a scripted driver (MotionCueing examples)" generationTool="MotionCueing examples/vehicle-fmu" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Vehicle" canHandleVariableCommunicationStepSize="true" canNotUseMemoryManagementFunctions="true"/>
  <UnitDefinitions>
    <Unit name="1"/>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="rad/s"><BaseUnit rad="1" s="-1"/></Unit>
    <Unit name="rad/s2"><BaseUnit rad="1" s="-2"/></Unit>
  </UnitDefinitions>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="speed0" valueReference="0" causality="parameter" variability="fixed" initial="exact" description="Initial and held speed (the launch and the composite drive start from rest)"><Real unit="m/s" start="25"/></ScalarVariable>
    <ScalarVariable name="mu" valueReference="1" causality="parameter" variability="fixed" initial="exact" description="Tyre-road friction coefficient"><Real unit="1" start="1"/></ScalarVariable>
    <ScalarVariable name="acceleration.x" valueReference="2" causality="output" variability="continuous" description="Kinematic acceleration of the CG along body x (gravity excluded)"><Real unit="m/s2"/></ScalarVariable>
    <ScalarVariable name="acceleration.y" valueReference="3" causality="output" variability="continuous" description="Kinematic acceleration of the CG along body y"><Real unit="m/s2"/></ScalarVariable>
    <ScalarVariable name="acceleration.z" valueReference="4" causality="output" variability="continuous" description="Kinematic acceleration of the CG along body z (the body heave on a rough road)"><Real unit="m/s2"/></ScalarVariable>
    <ScalarVariable name="angularVelocity.x" valueReference="5" causality="output" variability="continuous" description="Body angular velocity about x"><Real unit="rad/s"/></ScalarVariable>
    <ScalarVariable name="angularVelocity.y" valueReference="6" causality="output" variability="continuous" description="Body angular velocity about y"><Real unit="rad/s"/></ScalarVariable>
    <ScalarVariable name="angularVelocity.z" valueReference="7" causality="output" variability="continuous" description="Body angular velocity about z"><Real unit="rad/s"/></ScalarVariable>
    <ScalarVariable name="angularAcceleration.x" valueReference="8" causality="output" variability="continuous" description="Body angular acceleration about x"><Real unit="rad/s2"/></ScalarVariable>
    <ScalarVariable name="angularAcceleration.y" valueReference="9" causality="output" variability="continuous" description="Body angular acceleration about y"><Real unit="rad/s2"/></ScalarVariable>
    <ScalarVariable name="angularAcceleration.z" valueReference="10" causality="output" variability="continuous" description="Body angular acceleration about z"><Real unit="rad/s2"/></ScalarVariable>
    <ScalarVariable name="eulerRate.roll" valueReference="11" causality="output" variability="continuous" description="Roll Euler-angle rate"><Real unit="rad/s"/></ScalarVariable>
    <ScalarVariable name="eulerRate.pitch" valueReference="12" causality="output" variability="continuous" description="Pitch Euler-angle rate"><Real unit="rad/s"/></ScalarVariable>
    <ScalarVariable name="eulerRate.yaw" valueReference="13" causality="output" variability="continuous" description="Yaw Euler-angle rate"><Real unit="rad/s"/></ScalarVariable>
    <ScalarVariable name="velocity.x" valueReference="14" causality="output" variability="continuous" description="Velocity of the CG along body x"><Real unit="m/s"/></ScalarVariable>
    <ScalarVariable name="velocity.y" valueReference="15" causality="output" variability="continuous" description="Velocity of the CG along body y"><Real unit="m/s"/></ScalarVariable>
    <ScalarVariable name="velocity.z" valueReference="16" causality="output" variability="continuous" description="Velocity of the CG along body z"><Real unit="m/s"/></ScalarVariable>
    <ScalarVariable name="velocityInertial.x" valueReference="17" causality="output" variability="continuous" description="Velocity of the CG along inertial x"><Real unit="m/s"/></ScalarVariable>
    <ScalarVariable name="velocityInertial.y" valueReference="18" causality="output" variability="continuous" description="Velocity of the CG along inertial y"><Real unit="m/s"/></ScalarVariable>
    <ScalarVariable name="velocityInertial.z" valueReference="19" causality="output" variability="continuous" description="Velocity of the CG along inertial z"><Real unit="m/s"/></ScalarVariable>
    <ScalarVariable name="attitude.roll" valueReference="20" causality="output" variability="continuous" description="Roll angle (right side down > 0)"><Real unit="rad"/></ScalarVariable>
    <ScalarVariable name="attitude.pitch" valueReference="21" causality="output" variability="continuous" description="Pitch angle (nose down > 0)"><Real unit="rad"/></ScalarVariable>
    <ScalarVariable name="attitude.yaw" valueReference="22" causality="output" variability="continuous" description="Heading (left > 0)"><Real unit="rad"/></ScalarVariable>
    <ScalarVariable name="attitude.quaternion.w" valueReference="23" causality="output" variability="continuous" description="Attitude quaternion (body to inertial), scalar part"><Real unit="1"/></ScalarVariable>
    <ScalarVariable name="attitude.quaternion.x" valueReference="24" causality="output" variability="continuous" description="Attitude quaternion, x"><Real unit="1"/></ScalarVariable>
    <ScalarVariable name="attitude.quaternion.y" valueReference="25" causality="output" variability="continuous" description="Attitude quaternion, y"><Real unit="1"/></ScalarVariable>
    <ScalarVariable name="attitude.quaternion.z" valueReference="26" causality="output" variability="continuous" description="Attitude quaternion, z"><Real unit="1"/></ScalarVariable>
    <ScalarVariable name="position.x" valueReference="27" causality="output" variability="continuous" description="CG position along inertial x"><Real unit="m"/></ScalarVariable>
    <ScalarVariable name="position.y" valueReference="28" causality="output" variability="continuous" description="CG position along inertial y"><Real unit="m"/></ScalarVariable>
    <ScalarVariable name="speed" valueReference="29" causality="output" variability="continuous" description="Forward speed u"><Real unit="m/s"/></ScalarVariable>
    <ScalarVariable name="steer" valueReference="30" causality="output" variability="continuous" description="Road-wheel steering angle of the driver (left > 0)"><Real unit="rad"/></ScalarVariable>
    <ScalarVariable name="driver.acceleration" valueReference="31" causality="output" variability="continuous" description="Longitudinal acceleration the driver demands"><Real unit="m/s2"/></ScalarVariable>
    <ScalarVariable name="manoeuvre" valueReference="0" causality="parameter" variability="fixed" initial="exact" description="1 hard brake, 2 launch, 3 double lane change (ISO 3888-1 style), 4 slalom, 5 step steer (ISO 7401 style), 6 city stop, 7 steady-state corner, 8 rough road (ISO 8608 B/C), 9 composite drive (examples/README.md)"><Integer start="1" min="1" max="9"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="3" dependencies=""/>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="3"/>
      <Unknown index="4"/>
      <Unknown index="5"/>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
