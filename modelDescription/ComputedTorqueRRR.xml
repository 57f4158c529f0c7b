<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="ComputedTorqueRRR" guid="{c99c031f-79d8-5f3b-9077-523154f7759a}" description="joint-space computed-torque controller of the R-R-R arm with its own arm model (the parallel-manipulator paper, eqs. 50-52)" author="robofmu" version="0.1.0" license="MIT OR Apache-2.0" generationTool="robofmu 0.1.0" generationDateAndTime="2026-12-24T20:59:19Z" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="ComputedTorqueRRR" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="ComputedTorqueRRR" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="1/s2">
      <BaseUnit s="-2"/>
    </Unit>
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
    <ScalarVariable name="kp[1]" valueReference="20" description="position gain of joint 1 (Kp in u = qdd_ref + Kd ed + Kp e)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="0" start="400"/>
    </ScalarVariable>
    <ScalarVariable name="kp[2]" valueReference="21" description="position gain of joint 2 (Kp in u = qdd_ref + Kd ed + Kp e)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="0" start="400"/>
    </ScalarVariable>
    <ScalarVariable name="kp[3]" valueReference="22" description="position gain of joint 3 (Kp in u = qdd_ref + Kd ed + Kp e)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="0" start="400"/>
    </ScalarVariable>
    <ScalarVariable name="kd[1]" valueReference="23" description="rate gain of joint 1 (Kd in u = qdd_ref + Kd ed + Kp e)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0" start="40"/>
    </ScalarVariable>
    <ScalarVariable name="kd[2]" valueReference="24" description="rate gain of joint 2 (Kd in u = qdd_ref + Kd ed + Kp e)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0" start="40"/>
    </ScalarVariable>
    <ScalarVariable name="kd[3]" valueReference="25" description="rate gain of joint 3 (Kd in u = qdd_ref + Kd ed + Kp e)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0" start="40"/>
    </ScalarVariable>
    <ScalarVariable name="limit_torque" valueReference="26" description="clamp the output torques to +-tau_max" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max[1]" valueReference="27" description="motor torque limit of joint 1 (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max[2]" valueReference="28" description="motor torque limit of joint 2 (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="30"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max[3]" valueReference="29" description="motor torque limit of joint 3 (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="q_ref[1]" valueReference="30" description="reference angle of joint 1" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_ref[2]" valueReference="31" description="reference angle of joint 2" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_ref[3]" valueReference="32" description="reference angle of joint 3" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd_ref[1]" valueReference="33" description="reference rate of joint 1" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd_ref[2]" valueReference="34" description="reference rate of joint 2" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd_ref[3]" valueReference="35" description="reference rate of joint 3" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qdd_ref[1]" valueReference="36" description="reference acceleration of joint 1" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qdd_ref[2]" valueReference="37" description="reference acceleration of joint 2" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qdd_ref[3]" valueReference="38" description="reference acceleration of joint 3" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q[1]" valueReference="39" description="measured angle of joint 1" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q[2]" valueReference="40" description="measured angle of joint 2" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q[3]" valueReference="41" description="measured angle of joint 3" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd[1]" valueReference="42" description="measured rate of joint 1" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd[2]" valueReference="43" description="measured rate of joint 2" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd[3]" valueReference="44" description="measured rate of joint 3" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[1]" valueReference="45" description="motor torque of joint 1: (M(q) u + h(q, qd))_1, clamped when limit_torque" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[2]" valueReference="46" description="motor torque of joint 2: (M(q) u + h(q, qd))_2, clamped when limit_torque" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[3]" valueReference="47" description="motor torque of joint 3: (M(q) u + h(q, qd))_3, clamped when limit_torque" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="e[1]" valueReference="48" description="tracking error q_ref - q of joint 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="e[2]" valueReference="49" description="tracking error q_ref - q of joint 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="e[3]" valueReference="50" description="tracking error q_ref - q of joint 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="46" dependencies="31 32 33 34 35 36 37 38 39 40 41 42 43 44 45" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="47" dependencies="31 32 33 34 35 36 37 38 39 40 41 42 43 44 45" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="48" dependencies="31 32 33 34 35 36 37 38 39 40 41 42 43 44 45" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="49" dependencies="31 40" dependenciesKind="dependent dependent"/>
      <Unknown index="50" dependencies="32 41" dependenciesKind="dependent dependent"/>
      <Unknown index="51" dependencies="33 42" dependenciesKind="dependent dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
