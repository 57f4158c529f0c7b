<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="SensorCTGoughStewart" guid="{3b016cb4-c83f-52ed-813d-3868e31e99da}" description="Gough-Stewart sensor-based computed torque on leg directions and lengths (the parallel-manipulator paper, eqs. 54, 56)" author="robofmu" version="0.1.0" license="MIT OR Apache-2.0" generationTool="robofmu 0.1.0" generationDateAndTime="2026-12-24T21:21:30Z" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="SensorCTGoughStewart" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="SensorCTGoughStewart" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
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
    <ScalarVariable name="gain.omega[1]" valueReference="45" description="natural frequency of the closed loop on Cartesian coordinate 1 (kp = omega^2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="gain.omega[2]" valueReference="46" description="natural frequency of the closed loop on Cartesian coordinate 2 (kp = omega^2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="gain.omega[3]" valueReference="47" description="natural frequency of the closed loop on Cartesian coordinate 3 (kp = omega^2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="gain.omega[4]" valueReference="48" description="natural frequency of the closed loop on Cartesian coordinate 4 (kp = omega^2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="gain.omega[5]" valueReference="49" description="natural frequency of the closed loop on Cartesian coordinate 5 (kp = omega^2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="gain.omega[6]" valueReference="50" description="natural frequency of the closed loop on Cartesian coordinate 6 (kp = omega^2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="gain.zeta[1]" valueReference="51" description="damping ratio on Cartesian coordinate 1 (kd = 2 zeta omega)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="gain.zeta[2]" valueReference="52" description="damping ratio on Cartesian coordinate 2 (kd = 2 zeta omega)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="gain.zeta[3]" valueReference="53" description="damping ratio on Cartesian coordinate 3 (kd = 2 zeta omega)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="gain.zeta[4]" valueReference="54" description="damping ratio on Cartesian coordinate 4 (kd = 2 zeta omega)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="gain.zeta[5]" valueReference="55" description="damping ratio on Cartesian coordinate 5 (kd = 2 zeta omega)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="gain.zeta[6]" valueReference="56" description="damping ratio on Cartesian coordinate 6 (kd = 2 zeta omega)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="ref.p[1]" valueReference="57" description="desired platform position x" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="ref.p[2]" valueReference="58" description="desired platform position y" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="ref.p[3]" valueReference="59" description="desired platform position z" causality="input" variability="continuous">
      <Real unit="m" start="0.6"/>
    </ScalarVariable>
    <ScalarVariable name="ref.rpy[1]" valueReference="60" description="desired platform orientation, R = Rz(yaw) Ry(pitch) Rx(roll): roll (about x)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="ref.rpy[2]" valueReference="61" description="desired platform orientation, R = Rz(yaw) Ry(pitch) Rx(roll): pitch (about y)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="ref.rpy[3]" valueReference="62" description="desired platform orientation, R = Rz(yaw) Ry(pitch) Rx(roll): yaw (about z)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="ref.pd[1]" valueReference="63" description="rate of the desired platform position x" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="ref.pd[2]" valueReference="64" description="rate of the desired platform position y" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="ref.pd[3]" valueReference="65" description="rate of the desired platform position z" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="ref.rpyd[1]" valueReference="66" description="rate of the desired platform orientation, R = Rz(yaw) Ry(pitch) Rx(roll): roll (about x)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="ref.rpyd[2]" valueReference="67" description="rate of the desired platform orientation, R = Rz(yaw) Ry(pitch) Rx(roll): pitch (about y)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="ref.rpyd[3]" valueReference="68" description="rate of the desired platform orientation, R = Rz(yaw) Ry(pitch) Rx(roll): yaw (about z)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="ref.pdd[1]" valueReference="69" description="second rate of the desired platform position x" causality="input" variability="continuous">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="ref.pdd[2]" valueReference="70" description="second rate of the desired platform position y" causality="input" variability="continuous">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="ref.pdd[3]" valueReference="71" description="second rate of the desired platform position z" causality="input" variability="continuous">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="ref.rpydd[1]" valueReference="72" description="second rate of the desired platform orientation, R = Rz(yaw) Ry(pitch) Rx(roll): roll (about x)" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="ref.rpydd[2]" valueReference="73" description="second rate of the desired platform orientation, R = Rz(yaw) Ry(pitch) Rx(roll): pitch (about y)" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="ref.rpydd[3]" valueReference="74" description="second rate of the desired platform orientation, R = Rz(yaw) Ry(pitch) Rx(roll): yaw (about z)" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].q" valueReference="75" description="length q_1 of leg 1 (A_i to B_i)" causality="input" variability="continuous">
      <Real unit="m" start="0.6634699532493302"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].q" valueReference="76" description="length q_2 of leg 2 (A_i to B_i)" causality="input" variability="continuous">
      <Real unit="m" start="0.6634699532493302"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].q" valueReference="77" description="length q_3 of leg 3 (A_i to B_i)" causality="input" variability="continuous">
      <Real unit="m" start="0.6634699532493302"/>
    </ScalarVariable>
    <ScalarVariable name="leg[4].q" valueReference="78" description="length q_4 of leg 4 (A_i to B_i)" causality="input" variability="continuous">
      <Real unit="m" start="0.6634699532493302"/>
    </ScalarVariable>
    <ScalarVariable name="leg[5].q" valueReference="79" description="length q_5 of leg 5 (A_i to B_i)" causality="input" variability="continuous">
      <Real unit="m" start="0.6634699532493302"/>
    </ScalarVariable>
    <ScalarVariable name="leg[6].q" valueReference="80" description="length q_6 of leg 6 (A_i to B_i)" causality="input" variability="continuous">
      <Real unit="m" start="0.6634699532493301"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].qd" valueReference="81" description="rate of leg length 1 (the parallel-manipulator paper, eq. 16)" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].qd" valueReference="82" description="rate of leg length 2 (the parallel-manipulator paper, eq. 16)" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].qd" valueReference="83" description="rate of leg length 3 (the parallel-manipulator paper, eq. 16)" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[4].qd" valueReference="84" description="rate of leg length 4 (the parallel-manipulator paper, eq. 16)" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[5].qd" valueReference="85" description="rate of leg length 5 (the parallel-manipulator paper, eq. 16)" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[6].qd" valueReference="86" description="rate of leg length 6 (the parallel-manipulator paper, eq. 16)" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].u[1]" valueReference="87" description="unit direction u_1 of leg 1 (A_i to B_i, world), x" causality="input" variability="continuous">
      <Real unit="1" start="-0.4082036834707907"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].u[2]" valueReference="88" description="unit direction u_1 of leg 1 (A_i to B_i, world), y" causality="input" variability="continuous">
      <Real unit="1" start="-0.12468162484159544"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].u[3]" valueReference="89" description="unit direction u_1 of leg 1 (A_i to B_i, world), z" causality="input" variability="continuous">
      <Real unit="1" start="0.9043363562456936"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].u[1]" valueReference="90" description="unit direction u_2 of leg 2 (A_i to B_i, world), x" causality="input" variability="continuous">
      <Real unit="1" start="-0.4082036834707907"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].u[2]" valueReference="91" description="unit direction u_2 of leg 2 (A_i to B_i, world), y" causality="input" variability="continuous">
      <Real unit="1" start="0.12468162484159544"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].u[3]" valueReference="92" description="unit direction u_2 of leg 2 (A_i to B_i, world), z" causality="input" variability="continuous">
      <Real unit="1" start="0.9043363562456936"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].u[1]" valueReference="93" description="unit direction u_3 of leg 3 (A_i to B_i, world), x" causality="input" variability="continuous">
      <Real unit="1" start="0.312079296233338"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].u[2]" valueReference="94" description="unit direction u_3 of leg 3 (A_i to B_i, world), y" causality="input" variability="continuous">
      <Real unit="1" start="-0.29117394738328894"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].u[3]" valueReference="95" description="unit direction u_3 of leg 3 (A_i to B_i, world), z" causality="input" variability="continuous">
      <Real unit="1" start="0.9043363562456936"/>
    </ScalarVariable>
    <ScalarVariable name="leg[4].u[1]" valueReference="96" description="unit direction u_4 of leg 4 (A_i to B_i, world), x" causality="input" variability="continuous">
      <Real unit="1" start="0.09612438723745273"/>
    </ScalarVariable>
    <ScalarVariable name="leg[4].u[2]" valueReference="97" description="unit direction u_4 of leg 4 (A_i to B_i, world), y" causality="input" variability="continuous">
      <Real unit="1" start="-0.4158555722248844"/>
    </ScalarVariable>
    <ScalarVariable name="leg[4].u[3]" valueReference="98" description="unit direction u_4 of leg 4 (A_i to B_i, world), z" causality="input" variability="continuous">
      <Real unit="1" start="0.9043363562456936"/>
    </ScalarVariable>
    <ScalarVariable name="leg[5].u[1]" valueReference="99" description="unit direction u_5 of leg 5 (A_i to B_i, world), x" causality="input" variability="continuous">
      <Real unit="1" start="0.09612438723745281"/>
    </ScalarVariable>
    <ScalarVariable name="leg[5].u[2]" valueReference="100" description="unit direction u_5 of leg 5 (A_i to B_i, world), y" causality="input" variability="continuous">
      <Real unit="1" start="0.4158555722248844"/>
    </ScalarVariable>
    <ScalarVariable name="leg[5].u[3]" valueReference="101" description="unit direction u_5 of leg 5 (A_i to B_i, world), z" causality="input" variability="continuous">
      <Real unit="1" start="0.9043363562456936"/>
    </ScalarVariable>
    <ScalarVariable name="leg[6].u[1]" valueReference="102" description="unit direction u_6 of leg 6 (A_i to B_i, world), x" causality="input" variability="continuous">
      <Real unit="1" start="0.3120792962333377"/>
    </ScalarVariable>
    <ScalarVariable name="leg[6].u[2]" valueReference="103" description="unit direction u_6 of leg 6 (A_i to B_i, world), y" causality="input" variability="continuous">
      <Real unit="1" start="0.291173947383289"/>
    </ScalarVariable>
    <ScalarVariable name="leg[6].u[3]" valueReference="104" description="unit direction u_6 of leg 6 (A_i to B_i, world), z" causality="input" variability="continuous">
      <Real unit="1" start="0.9043363562456938"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].ud[1]" valueReference="105" description="rate of the direction of leg 1 (the parallel-manipulator paper, eq. 17), x" causality="input" variability="continuous">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].ud[2]" valueReference="106" description="rate of the direction of leg 1 (the parallel-manipulator paper, eq. 17), y" causality="input" variability="continuous">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].ud[3]" valueReference="107" description="rate of the direction of leg 1 (the parallel-manipulator paper, eq. 17), z" causality="input" variability="continuous">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].ud[1]" valueReference="108" description="rate of the direction of leg 2 (the parallel-manipulator paper, eq. 17), x" causality="input" variability="continuous">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].ud[2]" valueReference="109" description="rate of the direction of leg 2 (the parallel-manipulator paper, eq. 17), y" causality="input" variability="continuous">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].ud[3]" valueReference="110" description="rate of the direction of leg 2 (the parallel-manipulator paper, eq. 17), z" causality="input" variability="continuous">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].ud[1]" valueReference="111" description="rate of the direction of leg 3 (the parallel-manipulator paper, eq. 17), x" causality="input" variability="continuous">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].ud[2]" valueReference="112" description="rate of the direction of leg 3 (the parallel-manipulator paper, eq. 17), y" causality="input" variability="continuous">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].ud[3]" valueReference="113" description="rate of the direction of leg 3 (the parallel-manipulator paper, eq. 17), z" causality="input" variability="continuous">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[4].ud[1]" valueReference="114" description="rate of the direction of leg 4 (the parallel-manipulator paper, eq. 17), x" causality="input" variability="continuous">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[4].ud[2]" valueReference="115" description="rate of the direction of leg 4 (the parallel-manipulator paper, eq. 17), y" causality="input" variability="continuous">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[4].ud[3]" valueReference="116" description="rate of the direction of leg 4 (the parallel-manipulator paper, eq. 17), z" causality="input" variability="continuous">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[5].ud[1]" valueReference="117" description="rate of the direction of leg 5 (the parallel-manipulator paper, eq. 17), x" causality="input" variability="continuous">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[5].ud[2]" valueReference="118" description="rate of the direction of leg 5 (the parallel-manipulator paper, eq. 17), y" causality="input" variability="continuous">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[5].ud[3]" valueReference="119" description="rate of the direction of leg 5 (the parallel-manipulator paper, eq. 17), z" causality="input" variability="continuous">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[6].ud[1]" valueReference="120" description="rate of the direction of leg 6 (the parallel-manipulator paper, eq. 17), x" causality="input" variability="continuous">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[6].ud[2]" valueReference="121" description="rate of the direction of leg 6 (the parallel-manipulator paper, eq. 17), y" causality="input" variability="continuous">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[6].ud[3]" valueReference="122" description="rate of the direction of leg 6 (the parallel-manipulator paper, eq. 17), z" causality="input" variability="continuous">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="est.pose.p[1]" valueReference="123" description="platform position (world) x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="est.pose.p[2]" valueReference="124" description="platform position (world) y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="est.pose.p[3]" valueReference="125" description="platform position (world) z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="est.pose.quat[1]" valueReference="126" description="platform orientation quaternion (platform to world) w" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="est.pose.quat[2]" valueReference="127" description="platform orientation quaternion (platform to world) x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="est.pose.quat[3]" valueReference="128" description="platform orientation quaternion (platform to world) y" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="est.pose.quat[4]" valueReference="129" description="platform orientation quaternion (platform to world) z" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="est.twist.v[1]" valueReference="130" description="platform velocity (world) x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="est.twist.v[2]" valueReference="131" description="platform velocity (world) y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="est.twist.v[3]" valueReference="132" description="platform velocity (world) z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="est.twist.w[1]" valueReference="133" description="platform angular velocity (world) x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="est.twist.w[2]" valueReference="134" description="platform angular velocity (world) y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="est.twist.w[3]" valueReference="135" description="platform angular velocity (world) z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="f[1]" valueReference="136" description="force command for prismatic actuator 1 (positive extends)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="f[2]" valueReference="137" description="force command for prismatic actuator 2 (positive extends)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="f[3]" valueReference="138" description="force command for prismatic actuator 3 (positive extends)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="f[4]" valueReference="139" description="force command for prismatic actuator 4 (positive extends)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="f[5]" valueReference="140" description="force command for prismatic actuator 5 (positive extends)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="f[6]" valueReference="141" description="force command for prismatic actuator 6 (positive extends)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="error[1]" valueReference="142" description="tracking error e_1 = X_d - X, position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="error[2]" valueReference="143" description="tracking error e_2 = X_d - X, position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="error[3]" valueReference="144" description="tracking error e_3 = X_d - X, position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="error[4]" valueReference="145" description="tracking error e_4 = X_d - X, orientation (rotation vector, world, or yaw)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="error[5]" valueReference="146" description="tracking error e_5 = X_d - X, orientation (rotation vector, world, or yaw)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="error[6]" valueReference="147" description="tracking error e_6 = X_d - X, orientation (rotation vector, world, or yaw)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="u[1]" valueReference="148" description="auxiliary control u_1: the commanded twist rate (eq. 51)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="u[2]" valueReference="149" description="auxiliary control u_2: the commanded twist rate (eq. 51)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="u[3]" valueReference="150" description="auxiliary control u_3: the commanded twist rate (eq. 51)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="u[4]" valueReference="151" description="auxiliary control u_4: the commanded twist rate (eq. 51)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="u[5]" valueReference="152" description="auxiliary control u_5: the commanded twist rate (eq. 51)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="u[6]" valueReference="153" description="auxiliary control u_6: the commanded twist rate (eq. 51)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="124" dependencies="76 77 78 79 80 81 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="125" dependencies="76 77 78 79 80 81 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="126" dependencies="76 77 78 79 80 81 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="127" dependencies="76 77 78 79 80 81 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="128" dependencies="76 77 78 79 80 81 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="129" dependencies="76 77 78 79 80 81 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="130" dependencies="76 77 78 79 80 81 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="131" dependencies="76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="132" dependencies="76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="133" dependencies="76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="134" dependencies="76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="135" dependencies="76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="136" dependencies="76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="137" dependencies="58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="138" dependencies="58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="139" dependencies="58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="140" dependencies="58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="141" dependencies="58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="142" dependencies="58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="143" dependencies="58 76 77 78 79 80 81 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="144" dependencies="59 76 77 78 79 80 81 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="145" dependencies="60 76 77 78 79 80 81 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="146" dependencies="61 62 63 76 77 78 79 80 81 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="147" dependencies="61 62 63 76 77 78 79 80 81 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="148" dependencies="61 62 63 76 77 78 79 80 81 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="149" dependencies="58 64 70 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="150" dependencies="59 65 71 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="151" dependencies="60 66 72 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="152" dependencies="61 62 63 67 68 69 73 74 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="153" dependencies="61 62 63 67 68 69 73 74 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="154" dependencies="61 62 63 67 68 69 73 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
