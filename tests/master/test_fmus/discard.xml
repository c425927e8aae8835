<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="Discard"
  guid="{5f0c8a4e-2b1d-4c7e-9a01-d4a1c0151004}"
  description="Returns fmi2Discard for the step that would cross t_discard (a test FMU of the dualcap master, not shipped)"
  generationTool="hand-written">
  <CoSimulation modelIdentifier="discard" canHandleVariableCommunicationStepSize="true"/>
  <UnitDefinitions>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.1"/>
  <ModelVariables>
    <ScalarVariable name="time_reached" valueReference="0" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="t_discard" valueReference="1" causality="parameter" variability="fixed">
      <Real start="0.5" unit="s"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="1" dependencies=""/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
