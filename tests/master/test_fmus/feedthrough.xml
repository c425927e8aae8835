<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="Feedthrough"
  guid="{5f0c8a4e-2b1d-4c7e-9a01-d4a1c0151003}"
  description="Input to output for every FMI type (a test FMU of the dualcap master, not shipped)"
  generationTool="hand-written"
  variableNamingConvention="structured">
  <CoSimulation modelIdentifier="feedthrough" canHandleVariableCommunicationStepSize="false"/>
  <UnitDefinitions>
    <Unit name="V"><BaseUnit kg="1" m="2" s="-3" A="-1"/><DisplayUnit name="mV" factor="1000"/></Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Color">
      <Enumeration>
        <Item name="red" value="1"/>
        <Item name="green" value="2"/>
        <Item name="blue" value="3"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents"/>
    <Category name="logStatusError"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.1"/>
  <ModelVariables>
    <ScalarVariable name="real_in" valueReference="0" causality="input" variability="continuous">
      <Real start="0" unit="V"/>
    </ScalarVariable>
    <ScalarVariable name="real_out" valueReference="1" causality="output" variability="continuous" initial="calculated">
      <Real unit="V" displayUnit="mV"/>
    </ScalarVariable>
    <ScalarVariable name="real_offset" valueReference="2" causality="parameter" variability="fixed">
      <Real start="0" unit="V"/>
    </ScalarVariable>
    <ScalarVariable name="int_in" valueReference="0" causality="input" variability="discrete">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="int_out" valueReference="1" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="bool_in" valueReference="0" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="bool_out" valueReference="1" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="string_in" valueReference="0" causality="input" variability="discrete">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="string_out" valueReference="1" causality="output" variability="discrete" initial="calculated">
      <String/>
    </ScalarVariable>
    <ScalarVariable name="enum_in" valueReference="2" causality="input" variability="discrete">
      <Enumeration declaredType="Color" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="enum_out" valueReference="3" causality="output" variability="discrete" initial="calculated">
      <Enumeration declaredType="Color"/>
    </ScalarVariable>
    <ScalarVariable name="resource_text" valueReference="2" causality="local" variability="fixed" initial="calculated"
                    description="first line of resources/greeting.txt">
      <String/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="2" dependencies="1"/>
      <Unknown index="5" dependencies="4"/>
      <Unknown index="7" dependencies="6"/>
      <Unknown index="9" dependencies="8"/>
      <Unknown index="11" dependencies="10"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="2" dependencies="1 3"/>
      <Unknown index="5" dependencies="4"/>
      <Unknown index="7" dependencies="6"/>
      <Unknown index="9" dependencies="8"/>
      <Unknown index="11" dependencies="10"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
