<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="CoupledDahlquist"
  guid="{5f0c8a4e-2b1d-4c7e-9a01-d4a1c0151005}"
  description="der(x) = -k * x + c * u, exact over each step with u held (a test FMU of the dualcap master, not shipped)"
  generationTool="hand-written"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="coupled_dahlquist" canHandleVariableCommunicationStepSize="true"/>
  <UnitDefinitions>
    <Unit name="1/s"><BaseUnit s="-1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents"/>
    <Category name="logStatusError"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="2" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="x" valueReference="0" causality="output" variability="continuous" initial="calculated"
                    description="the state">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="u" valueReference="1" causality="input" variability="continuous" description="coupling input">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x0" valueReference="2" causality="parameter" variability="fixed" description="x at the start">
      <Real start="1"/>
    </ScalarVariable>
    <ScalarVariable name="k" valueReference="3" causality="parameter" variability="fixed" description="decay rate">
      <Real start="1" unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="c" valueReference="4" causality="parameter" variability="fixed" description="coupling gain">
      <Real start="0" unit="1/s"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="1" dependencies="3"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
