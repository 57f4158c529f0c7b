<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="QuinticTrajectory6" guid="{2adadf7a-e614-5dc4-808d-adf46c9f1279}" description="quintic point-to-point reference for 6 channels (the ZORO-1 paper, section 2.4)" author="robofmu" version="0.1.0" license="MIT OR Apache-2.0" generationTool="robofmu 0.1.0" generationDateAndTime="2026-12-24T17:40:43Z" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="QuinticTrajectory6" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="QuinticTrajectory6" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
      <DisplayUnit name="deg/s2" factor="57.29577951308232"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="warnings: something was adjusted or may be inaccurate"/>
    <Category name="logStatusDiscard" description="a step that could not be completed and why"/>
    <Category name="logStatusError" description="errors: bad arguments, illegal call order, invalid parameters"/>
    <Category name="logStatusFatal" description="fatal errors: the instance cannot be used any more"/>
    <Category name="logCalls" description="every FMI function call with its arguments (verbose)"/>
    <Category name="logAll" description="every message of every category"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="2" tolerance="1e-6" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="time" valueReference="0" description="simulation time" causality="independent" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="q_start[1]" valueReference="1" description="position of channel 1 at the start of the move (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_start[2]" valueReference="2" description="position of channel 2 at the start of the move (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_start[3]" valueReference="3" description="position of channel 3 at the start of the move (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_start[4]" valueReference="4" description="position of channel 4 at the start of the move (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_start[5]" valueReference="5" description="position of channel 5 at the start of the move (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_start[6]" valueReference="6" description="position of channel 6 at the start of the move (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_end[1]" valueReference="7" description="position of channel 1 at the end of the move (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_end[2]" valueReference="8" description="position of channel 2 at the end of the move (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_end[3]" valueReference="9" description="position of channel 3 at the end of the move (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_end[4]" valueReference="10" description="position of channel 4 at the end of the move (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_end[5]" valueReference="11" description="position of channel 5 at the end of the move (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_end[6]" valueReference="12" description="position of channel 6 at the end of the move (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd_start[1]" valueReference="13" description="rate of channel 1 at the start of the move (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd_start[2]" valueReference="14" description="rate of channel 2 at the start of the move (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd_start[3]" valueReference="15" description="rate of channel 3 at the start of the move (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd_start[4]" valueReference="16" description="rate of channel 4 at the start of the move (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd_start[5]" valueReference="17" description="rate of channel 5 at the start of the move (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd_start[6]" valueReference="18" description="rate of channel 6 at the start of the move (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd_end[1]" valueReference="19" description="rate of channel 1 at the end of the move (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd_end[2]" valueReference="20" description="rate of channel 2 at the end of the move (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd_end[3]" valueReference="21" description="rate of channel 3 at the end of the move (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd_end[4]" valueReference="22" description="rate of channel 4 at the end of the move (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd_end[5]" valueReference="23" description="rate of channel 5 at the end of the move (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd_end[6]" valueReference="24" description="rate of channel 6 at the end of the move (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qdd_start[1]" valueReference="25" description="acceleration of channel 1 at the start of the move (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qdd_start[2]" valueReference="26" description="acceleration of channel 2 at the start of the move (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qdd_start[3]" valueReference="27" description="acceleration of channel 3 at the start of the move (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qdd_start[4]" valueReference="28" description="acceleration of channel 4 at the start of the move (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qdd_start[5]" valueReference="29" description="acceleration of channel 5 at the start of the move (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qdd_start[6]" valueReference="30" description="acceleration of channel 6 at the start of the move (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qdd_end[1]" valueReference="31" description="acceleration of channel 1 at the end of the move (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qdd_end[2]" valueReference="32" description="acceleration of channel 2 at the end of the move (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qdd_end[3]" valueReference="33" description="acceleration of channel 3 at the end of the move (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qdd_end[4]" valueReference="34" description="acceleration of channel 4 at the end of the move (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qdd_end[5]" valueReference="35" description="acceleration of channel 5 at the end of the move (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qdd_end[6]" valueReference="36" description="acceleration of channel 6 at the end of the move (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="t_start" valueReference="37" description="time at which the move starts; the start state is held before it" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="move_time" valueReference="38" description="duration of the move; the end state is held after t_start + move_time" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="q_ref[1]" valueReference="39" description="reference position of channel 1 (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q_ref[2]" valueReference="40" description="reference position of channel 2 (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q_ref[3]" valueReference="41" description="reference position of channel 3 (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q_ref[4]" valueReference="42" description="reference position of channel 4 (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q_ref[5]" valueReference="43" description="reference position of channel 5 (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q_ref[6]" valueReference="44" description="reference position of channel 6 (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="qd_ref[1]" valueReference="45" description="reference rate of channel 1 (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="qd_ref[2]" valueReference="46" description="reference rate of channel 2 (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="qd_ref[3]" valueReference="47" description="reference rate of channel 3 (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="qd_ref[4]" valueReference="48" description="reference rate of channel 4 (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="qd_ref[5]" valueReference="49" description="reference rate of channel 5 (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="qd_ref[6]" valueReference="50" description="reference rate of channel 6 (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="qdd_ref[1]" valueReference="51" description="reference acceleration of channel 1 (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="qdd_ref[2]" valueReference="52" description="reference acceleration of channel 2 (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="qdd_ref[3]" valueReference="53" description="reference acceleration of channel 3 (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="qdd_ref[4]" valueReference="54" description="reference acceleration of channel 4 (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="qdd_ref[5]" valueReference="55" description="reference acceleration of channel 5 (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="qdd_ref[6]" valueReference="56" description="reference acceleration of channel 6 (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="40" dependencies=""/>
      <Unknown index="41" dependencies=""/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
