<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="InverseDynamicsGoughStewart" guid="{2c54f024-d78b-5bdc-8931-f05ab7b411d6}" description="Gough-Stewart inverse dynamics (the parallel-manipulator paper, eqs. 1, 13-26): pose, twist, twist rate to leg forces" author="robofmu" version="0.1.0" license="MIT OR Apache-2.0" generationTool="robofmu 0.1.0" generationDateAndTime="2026-12-24T21:07:29Z" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="InverseDynamicsGoughStewart" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="InverseDynamicsGoughStewart" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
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
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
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
  <DefaultExperiment startTime="0" stopTime="1" tolerance="1e-6" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="time" valueReference="0" description="simulation time" causality="independent" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="base.radius" valueReference="1" description="radius Rb of the circle of base joints A_i" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="platform.radius" valueReference="2" description="radius Rp of the circle of platform joints B_i (platform frame)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="base.angle[1]" valueReference="3" description="polar angle a_1 of base joint A_1 = Rb (cos a, sin a, 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-0.2617993877991494"/>
    </ScalarVariable>
    <ScalarVariable name="base.angle[2]" valueReference="4" description="polar angle a_2 of base joint A_2 = Rb (cos a, sin a, 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.2617993877991494"/>
    </ScalarVariable>
    <ScalarVariable name="base.angle[3]" valueReference="5" description="polar angle a_3 of base joint A_3 = Rb (cos a, sin a, 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="1.8325957145940461"/>
    </ScalarVariable>
    <ScalarVariable name="base.angle[4]" valueReference="6" description="polar angle a_4 of base joint A_4 = Rb (cos a, sin a, 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="2.356194490192345"/>
    </ScalarVariable>
    <ScalarVariable name="base.angle[5]" valueReference="7" description="polar angle a_5 of base joint A_5 = Rb (cos a, sin a, 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="3.9269908169872414"/>
    </ScalarVariable>
    <ScalarVariable name="base.angle[6]" valueReference="8" description="polar angle a_6 of base joint A_6 = Rb (cos a, sin a, 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="4.4505895925855405"/>
    </ScalarVariable>
    <ScalarVariable name="platform.angle[1]" valueReference="9" description="polar angle b_1 of platform joint B_1 = Rp (cos b, sin b, 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-0.7853981633974483"/>
    </ScalarVariable>
    <ScalarVariable name="platform.angle[2]" valueReference="10" description="polar angle b_2 of platform joint B_2 = Rp (cos b, sin b, 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.7853981633974483"/>
    </ScalarVariable>
    <ScalarVariable name="platform.angle[3]" valueReference="11" description="polar angle b_3 of platform joint B_3 = Rp (cos b, sin b, 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="1.3089969389957472"/>
    </ScalarVariable>
    <ScalarVariable name="platform.angle[4]" valueReference="12" description="polar angle b_4 of platform joint B_4 = Rp (cos b, sin b, 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="2.8797932657906435"/>
    </ScalarVariable>
    <ScalarVariable name="platform.angle[5]" valueReference="13" description="polar angle b_5 of platform joint B_5 = Rp (cos b, sin b, 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="3.4033920413889427"/>
    </ScalarVariable>
    <ScalarVariable name="platform.angle[6]" valueReference="14" description="polar angle b_6 of platform joint B_6 = Rp (cos b, sin b, 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="4.974188368183839"/>
    </ScalarVariable>
    <ScalarVariable name="platform.mass" valueReference="15" description="platform mass, centre of mass at the platform frame origin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="platform.inertia[1]" valueReference="16" description="platform inertia Ixx about its centre of mass, platform axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.225"/>
    </ScalarVariable>
    <ScalarVariable name="platform.inertia[2]" valueReference="17" description="platform inertia Iyy about its centre of mass, platform axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.225"/>
    </ScalarVariable>
    <ScalarVariable name="platform.inertia[3]" valueReference="18" description="platform inertia Izz about its centre of mass, platform axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.45"/>
    </ScalarVariable>
    <ScalarVariable name="platform.inertia[4]" valueReference="19" description="platform inertia Ixy about its centre of mass, platform axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="platform.inertia[5]" valueReference="20" description="platform inertia Ixz about its centre of mass, platform axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="platform.inertia[6]" valueReference="21" description="platform inertia Iyz about its centre of mass, platform axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg.lower.mass" valueReference="22" description="mass m_b of the lower (cylinder) body of each leg" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="leg.lower.com" valueReference="23" description="l_b: centre of the lower body at A_i + l_b u_i (the parallel-manipulator paper, eq. 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.25"/>
    </ScalarVariable>
    <ScalarVariable name="leg.lower.inertia" valueReference="24" description="transverse inertia of the lower body about its centre (no spin inertia, eq. 9)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="leg.upper.mass" valueReference="25" description="mass m_h of the upper (rod) body of each leg" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="leg.upper.com" valueReference="26" description="l_h: centre of the upper body at B_i - l_h u_i (the parallel-manipulator paper, eq. 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="leg.upper.inertia" valueReference="27" description="transverse inertia of the upper body about its centre (no spin inertia, eq. 9)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="leg.q_min" valueReference="28" description="shortest leg length (stroke): the robot's lower stop sits here" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.45"/>
    </ScalarVariable>
    <ScalarVariable name="leg.q_max" valueReference="29" description="longest leg length (stroke): the robot's upper stop sits here" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.95"/>
    </ScalarVariable>
    <ScalarVariable name="g" valueReference="30" description="gravitational acceleration, along -z of the world frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0" start="9.80665"/>
    </ScalarVariable>
    <ScalarVariable name="joint[1].viscous" valueReference="31" description="viscous friction of prismatic actuator 1 (force -c qd along the leg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[2].viscous" valueReference="32" description="viscous friction of prismatic actuator 2 (force -c qd along the leg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[3].viscous" valueReference="33" description="viscous friction of prismatic actuator 3 (force -c qd along the leg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[4].viscous" valueReference="34" description="viscous friction of prismatic actuator 4 (force -c qd along the leg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[5].viscous" valueReference="35" description="viscous friction of prismatic actuator 5 (force -c qd along the leg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[6].viscous" valueReference="36" description="viscous friction of prismatic actuator 6 (force -c qd along the leg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[1].coulomb" valueReference="37" description="Coulomb friction of prismatic actuator 1, c tanh(qd / friction_velocity)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[2].coulomb" valueReference="38" description="Coulomb friction of prismatic actuator 2, c tanh(qd / friction_velocity)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[3].coulomb" valueReference="39" description="Coulomb friction of prismatic actuator 3, c tanh(qd / friction_velocity)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[4].coulomb" valueReference="40" description="Coulomb friction of prismatic actuator 4, c tanh(qd / friction_velocity)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[5].coulomb" valueReference="41" description="Coulomb friction of prismatic actuator 5, c tanh(qd / friction_velocity)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[6].coulomb" valueReference="42" description="Coulomb friction of prismatic actuator 6, c tanh(qd / friction_velocity)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="friction_velocity" valueReference="43" description="leg rate at which Coulomb friction reaches tanh(1) = 76 % of its value" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="1e-12" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="condition_limit" valueReference="44" description="largest Frobenius condition number of the inverse kinematic Jacobian; beyond it the pose counts as singular (fmi2Discard); 13.9 at home" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1" start="1000"/>
    </ScalarVariable>
    <ScalarVariable name="pose.p[1]" valueReference="45" description="platform position (world) x" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pose.p[2]" valueReference="46" description="platform position (world) y" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pose.p[3]" valueReference="47" description="platform position (world) z" causality="input" variability="continuous">
      <Real unit="m" start="0.6"/>
    </ScalarVariable>
    <ScalarVariable name="pose.quat[1]" valueReference="48" description="platform orientation quaternion (platform to world) w" causality="input" variability="continuous">
      <Real unit="1" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="pose.quat[2]" valueReference="49" description="platform orientation quaternion (platform to world) x" causality="input" variability="continuous">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pose.quat[3]" valueReference="50" description="platform orientation quaternion (platform to world) y" causality="input" variability="continuous">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pose.quat[4]" valueReference="51" description="platform orientation quaternion (platform to world) z" causality="input" variability="continuous">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="twist.v[1]" valueReference="52" description="platform velocity (world) x" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="twist.v[2]" valueReference="53" description="platform velocity (world) y" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="twist.v[3]" valueReference="54" description="platform velocity (world) z" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="twist.w[1]" valueReference="55" description="platform angular velocity (world) x" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="twist.w[2]" valueReference="56" description="platform angular velocity (world) y" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="twist.w[3]" valueReference="57" description="platform angular velocity (world) z" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="twist_dot.v[1]" valueReference="58" description="rate of the platform velocity (world) x" causality="input" variability="continuous">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="twist_dot.v[2]" valueReference="59" description="rate of the platform velocity (world) y" causality="input" variability="continuous">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="twist_dot.v[3]" valueReference="60" description="rate of the platform velocity (world) z" causality="input" variability="continuous">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="twist_dot.w[1]" valueReference="61" description="rate of the platform angular velocity (world) x" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="twist_dot.w[2]" valueReference="62" description="rate of the platform angular velocity (world) y" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="twist_dot.w[3]" valueReference="63" description="rate of the platform angular velocity (world) z" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="f[1]" valueReference="64" description="force command for prismatic actuator 1 (positive extends)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="f[2]" valueReference="65" description="force command for prismatic actuator 2 (positive extends)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="f[3]" valueReference="66" description="force command for prismatic actuator 3 (positive extends)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="f[4]" valueReference="67" description="force command for prismatic actuator 4 (positive extends)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="f[5]" valueReference="68" description="force command for prismatic actuator 5 (positive extends)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="f[6]" valueReference="69" description="force command for prismatic actuator 6 (positive extends)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="65" dependencies="46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="66" dependencies="46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="67" dependencies="46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="68" dependencies="46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="69" dependencies="46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="70" dependencies="46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
