<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="road_profile" guid="{1b8a6a15-a058-e6f5-ce06-e6c09821ad98}" description="Road profile: the height and slope of a measured or generated distance,height CSV resource at the input distance (natural cubic spline, flat beyond the ends)" version="0.1.0" generationTool="road_profile 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="road_profile" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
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
    <ScalarVariable name="profile.file" valueReference="1" description="CSV resource distance,height (m, m), interpolated by a natural cubic spline" causality="parameter" variability="fixed" initial="exact">
      <String start="commute.csv"/>
    </ScalarVariable>
    <ScalarVariable name="profile.scale" valueReference="2" description="Factor on every height of the profile" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="distance" valueReference="50" description="Distance along the profile" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="road_height" valueReference="100" description="Road height at distance (the end&apos;s height beyond the ends)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="road_slope" valueReference="101" description="Road slope d(road_height)/d(distance) (0 beyond the ends)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="4" dependencies="3"/>
      <Unknown index="5" dependencies="3"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="4"/>
      <Unknown index="5"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
