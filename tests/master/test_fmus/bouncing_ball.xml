<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="BouncingBall"
  guid="{5f0c8a4e-2b1d-4c7e-9a01-d4a1c0151002}"
  description="A bouncing ball; state events located inside fmi2DoStep (a test FMU of the dualcap master, not shipped)"
  generationTool="hand-written"
  variableNamingConvention="structured">
  <CoSimulation modelIdentifier="bouncing_ball" canHandleVariableCommunicationStepSize="true"/>
  <UnitDefinitions>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents"/>
    <Category name="logStatusError"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="3" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="h" valueReference="0" causality="output" variability="continuous" initial="calculated" description="height">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="v" valueReference="1" causality="output" variability="continuous" initial="calculated" description="velocity">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="h0" valueReference="2" causality="parameter" variability="fixed" description="initial height">
      <Real start="1" unit="m" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="v0" valueReference="3" causality="parameter" variability="fixed" description="initial velocity">
      <Real start="0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="g" valueReference="4" causality="parameter" variability="fixed" description="gravity">
      <Real start="9.81" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="e" valueReference="5" causality="parameter" variability="fixed" description="coefficient of restitution">
      <Real start="0.7" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="bounces" valueReference="0" causality="output" variability="discrete" initial="calculated" description="number of bounces so far">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="last_bounce" valueReference="6" causality="output" variability="discrete" initial="calculated" description="time of the last bounce (0 before the first)">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="v_min" valueReference="7" causality="parameter" variability="fixed" description="below this rebound speed the ball rests">
      <Real start="0.1" unit="m/s"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1" dependencies=""/>
      <Unknown index="2" dependencies=""/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="1" dependencies="3"/>
      <Unknown index="2" dependencies="4"/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
