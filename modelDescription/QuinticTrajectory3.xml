<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="QuinticTrajectory3" guid="{508b9075-6b2b-51e5-95a2-40ac6d8052fe}" description="quintic point-to-point reference for 3 channels (the ZORO-1 paper, section 2.4)" author="robofmu" version="0.1.0" license="MIT OR Apache-2.0" generationTool="robofmu 0.1.0" generationDateAndTime="2026-12-24T17:40:43Z" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="QuinticTrajectory3" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="QuinticTrajectory3" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <ScalarVariable name="q_end[1]" valueReference="4" description="position of channel 1 at the end of the move (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_end[2]" valueReference="5" description="position of channel 2 at the end of the move (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_end[3]" valueReference="6" description="position of channel 3 at the end of the move (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd_start[1]" valueReference="7" description="rate of channel 1 at the start of the move (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd_start[2]" valueReference="8" description="rate of channel 2 at the start of the move (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd_start[3]" valueReference="9" description="rate of channel 3 at the start of the move (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd_end[1]" valueReference="10" description="rate of channel 1 at the end of the move (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd_end[2]" valueReference="11" description="rate of channel 2 at the end of the move (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd_end[3]" valueReference="12" description="rate of channel 3 at the end of the move (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qdd_start[1]" valueReference="13" description="acceleration of channel 1 at the start of the move (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qdd_start[2]" valueReference="14" description="acceleration of channel 2 at the start of the move (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qdd_start[3]" valueReference="15" description="acceleration of channel 3 at the start of the move (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qdd_end[1]" valueReference="16" description="acceleration of channel 1 at the end of the move (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qdd_end[2]" valueReference="17" description="acceleration of channel 2 at the end of the move (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qdd_end[3]" valueReference="18" description="acceleration of channel 3 at the end of the move (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="t_start" valueReference="19" description="time at which the move starts; the start state is held before it" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="move_time" valueReference="20" description="duration of the move; the end state is held after t_start + move_time" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="q_ref[1]" valueReference="21" description="reference position of channel 1 (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q_ref[2]" valueReference="22" description="reference position of channel 2 (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q_ref[3]" valueReference="23" description="reference position of channel 3 (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="qd_ref[1]" valueReference="24" description="reference rate of channel 1 (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="qd_ref[2]" valueReference="25" description="reference rate of channel 2 (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="qd_ref[3]" valueReference="26" description="reference rate of channel 3 (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="qdd_ref[1]" valueReference="27" description="reference acceleration of channel 1 (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="qdd_ref[2]" valueReference="28" description="reference acceleration of channel 2 (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="qdd_ref[3]" valueReference="29" description="reference acceleration of channel 3 (rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
