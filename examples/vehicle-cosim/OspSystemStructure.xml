<?xml version="1.0" encoding="UTF-8"?>
<!-- The system of SystemStructure.ssd for OSP libcosim (examples/README.md): the same FMUs,
     connections and parameter values. `cargo xtask examples` puts it beside both FMUs in
     target/examples/vehicle-cosim/osp/. -->
<OspSystemStructure xmlns="http://opensimulationplatform.com/MSMI/OSPSystemStructure" version="0.1">
  <StartTime>0.0</StartTime>
  <BaseStepSize>0.01</BaseStepSize>
  <Algorithm>fixedStep</Algorithm>
  <Simulators>
    <Simulator name="car" source="Vehicle.fmu" stepSize="0.01">
      <InitialValues>
        <InitialValue variable="manoeuvre"><Integer value="1"/></InitialValue>
        <InitialValue variable="speed0"><Real value="25"/></InitialValue>
      </InitialValues>
    </Simulator>
    <Simulator name="cueing" source="MotionCueing.fmu" stepSize="0.01">
      <InitialValues>
        <InitialValue variable="vehicle.headPosition.x"><Real value="-0.2"/></InitialValue>
        <InitialValue variable="vehicle.headPosition.y"><Real value="0.37"/></InitialValue>
        <InitialValue variable="vehicle.headPosition.z"><Real value="0.65"/></InitialValue>
      </InitialValues>
    </Simulator>
  </Simulators>
  <Connections>
    <VariableConnection>
      <Variable simulator="car" name="acceleration.x"/>
      <Variable simulator="cueing" name="vehicle.acceleration.x"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="car" name="acceleration.y"/>
      <Variable simulator="cueing" name="vehicle.acceleration.y"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="car" name="acceleration.z"/>
      <Variable simulator="cueing" name="vehicle.acceleration.z"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="car" name="angularVelocity.x"/>
      <Variable simulator="cueing" name="vehicle.angularVelocity.x"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="car" name="angularVelocity.y"/>
      <Variable simulator="cueing" name="vehicle.angularVelocity.y"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="car" name="angularVelocity.z"/>
      <Variable simulator="cueing" name="vehicle.angularVelocity.z"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="car" name="attitude.roll"/>
      <Variable simulator="cueing" name="vehicle.attitude.roll"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="car" name="attitude.pitch"/>
      <Variable simulator="cueing" name="vehicle.attitude.pitch"/>
    </VariableConnection>
  </Connections>
</OspSystemStructure>
