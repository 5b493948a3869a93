<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="drive_cycle" guid="{a9d12f88-d16a-b088-39bf-caca39c166b3}" description="Drive cycle: a speed profile (stand, accelerate, cruise, brake, stand, repeat) from parameters or a recorded time,speed CSV resource, in closed form" version="0.1.0" generationTool="drive_cycle 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="drive_cycle" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="km/h" factor="3.6"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Lifecycle calls: instantiation, initialisation, reset, termination"/>
    <Category name="logStatusWarning" description="Calls that returned fmi2Warning"/>
    <Category name="logStatusDiscard" description="Calls whose values were rejected (fmi2Discard)"/>
    <Category name="logStatusError" description="Calls that failed (fmi2Error): illegal call sequences, bad arguments"/>
    <Category name="logStatusFatal" description="Internal faults (fmi2Fatal)"/>
    <Category name="logAll" description="Everything"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="300" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="cycle.v_cruise" valueReference="1" description="Cruise speed (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0" start="5.555555555555555"/>
    </ScalarVariable>
    <ScalarVariable name="cycle.accel" valueReference="2" description="Acceleration from standstill to the cruise speed (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="cycle.decel" valueReference="3" description="Deceleration when braking to a stop (&gt; 0; 3 m/s2 is a hard brake)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0" start="3.0"/>
    </ScalarVariable>
    <ScalarVariable name="cycle.t_start" valueReference="4" description="Standing time before the start" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="cycle.cruise_distance" valueReference="5" description="Distance covered at the cruise speed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="2000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cycle.t_stop" valueReference="6" description="Standing time after the stop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="cycle.repeat" valueReference="7" description="Start again after the standing time" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="cycle.file" valueReference="8" description="CSV resource time,speed (s, m/s), linearly interpolated; empty = the parameters above" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="speed" valueReference="100" description="Forward speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="acceleration" valueReference="101" description="Longitudinal acceleration, the derivative of speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="distance" valueReference="102" description="Distance travelled since t = 0" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
