<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="InverseDynamicsRRR" guid="{b37c5839-6702-5981-a8e5-a4a55e95ea72}" description="inverse dynamics (recursive Newton-Euler) of the R-R-R arm: joint torques and their gravity part" author="robofmu" version="0.1.0" license="MIT OR Apache-2.0" generationTool="robofmu 0.1.0" generationDateAndTime="2026-12-24T21:02:31Z" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="InverseDynamicsRRR" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="InverseDynamicsRRR" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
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
    <ScalarVariable name="L[1]" valueReference="1" description="length L1 (d1 of the DH table: base height)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="L[2]" valueReference="2" description="length L2 (d2: offset along joint 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="L[3]" valueReference="3" description="length L3 (d3: upper arm)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="L[4]" valueReference="4" description="length L4 (a4: tool link (fixed 4th DH row))" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="m[1]" valueReference="5" description="point mass m1 at the origin of frame 1 (distal end of link 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="m[2]" valueReference="6" description="point mass m2 at the origin of frame 2 (distal end of link 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="m[3]" valueReference="7" description="point mass m3 at the origin of frame 3 (distal end of link 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="m[4]" valueReference="8" description="point mass m4 at the origin of frame 4 (distal end of link 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="payload.mass" valueReference="9" description="payload at the tool origin, added to m4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="g" valueReference="10" description="gravitational acceleration, along -z of the base frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0" start="9.80665"/>
    </ScalarVariable>
    <ScalarVariable name="joint[1].viscous" valueReference="11" description="viscous friction coefficient of joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[2].viscous" valueReference="12" description="viscous friction coefficient of joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[3].viscous" valueReference="13" description="viscous friction coefficient of joint 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[1].coulomb" valueReference="14" description="Coulomb friction torque (tanh-regularised) of joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[2].coulomb" valueReference="15" description="Coulomb friction torque (tanh-regularised) of joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[3].coulomb" valueReference="16" description="Coulomb friction torque (tanh-regularised) of joint 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[1].armature" valueReference="17" description="rotor inertia reflected to the joint of joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[2].armature" valueReference="18" description="rotor inertia reflected to the joint of joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[3].armature" valueReference="19" description="rotor inertia reflected to the joint of joint 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q[1]" valueReference="20" description="angle of joint 1" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q[2]" valueReference="21" description="angle of joint 2" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q[3]" valueReference="22" description="angle of joint 3" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd[1]" valueReference="23" description="rate of joint 1" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd[2]" valueReference="24" description="rate of joint 2" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd[3]" valueReference="25" description="rate of joint 3" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qdd[1]" valueReference="26" description="acceleration of joint 1" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qdd[2]" valueReference="27" description="acceleration of joint 2" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qdd[3]" valueReference="28" description="acceleration of joint 3" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[1]" valueReference="29" description="torque of joint 1 that produces qdd at (q, qd): M(q) qdd + h(q, qd), friction included" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[2]" valueReference="30" description="torque of joint 2 that produces qdd at (q, qd): M(q) qdd + h(q, qd), friction included" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[3]" valueReference="31" description="torque of joint 3 that produces qdd at (q, qd): M(q) qdd + h(q, qd), friction included" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_gravity[1]" valueReference="32" description="gravity part g(q) of the torque of joint 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_gravity[2]" valueReference="33" description="gravity part g(q) of the torque of joint 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_gravity[3]" valueReference="34" description="gravity part g(q) of the torque of joint 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="30" dependencies="22 23 24 25 26 27 28 29" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="31" dependencies="22 23 24 25 26 27 28 29" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="32" dependencies="22 23 24 25 26 27 28 29" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="33" dependencies="22 23" dependenciesKind="dependent dependent"/>
      <Unknown index="34" dependencies="22 23" dependenciesKind="dependent dependent"/>
      <Unknown index="35" dependencies="22 23" dependenciesKind="dependent dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
