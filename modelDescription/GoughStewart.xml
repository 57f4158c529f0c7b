<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="GoughStewart" guid="{6fb2bc86-b0c0-54fb-baf2-629fbd0c17bf}" description="Gough-Stewart 6-UPS platform (the parallel-manipulator paper, §3.1), Cartesian state, leg-force driven" author="robofmu" version="0.1.0" license="MIT OR Apache-2.0" generationTool="robofmu 0.1.0" generationDateAndTime="2026-12-25T08:17:28Z" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="GoughStewart" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="GoughStewart" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m.s/rad2">
      <BaseUnit kg="1" m="2" s="-1" rad="-2"/>
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N.s/m2">
      <BaseUnit kg="1" m="-1" s="-1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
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
  <TypeDefinitions>
    <SimpleType name="SolverMethod">
      <Enumeration>
        <Item name="dopri45" value="1" description="adaptive explicit Dormand-Prince 5(4), relative tolerance from fmi2SetupExperiment or solver.rel_tol"/>
        <Item name="rk4" value="2" description="fixed-step classical Runge-Kutta 4 with step solver.fixed_step"/>
        <Item name="sdirk4" value="3" description="adaptive implicit L-stable SDIRK 4(3) with the model's Jacobian estimate where it has one (flexible links), else a numerical Jacobian, for stiff models (many flexible modes); same tolerances as dopri45"/>
        <Item name="rosw" value="4" description="fixed-cost real time: L-stable Rosenbrock-W ROS34PW2 (order 3 with any Jacobian estimate), one Jacobian per fmi2DoStep (the model's estimate where it has one, else numerical), equal substeps of at most solver.fixed_step, no error control: the same number of evaluations in every step"/>
        <Item name="rosw4" value="5" description="fixed-cost real time, more accurate: Rosenbrock-W ROS34PW3 (order 4 with the exact Jacobian, 3 with any; A-stable, |R(inf)| = 0.63), the model's Jacobian estimate plus a correction differenced one column per fmi2DoStep and kept (else a numerical Jacobian), equal substeps of at most solver.fixed_step: the same number of evaluations in every step"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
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
    <ScalarVariable name="solver.method" valueReference="1" description="ODE solver used inside fmi2DoStep" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="SolverMethod" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="solver.rel_tol" valueReference="2" description="relative tolerance of the adaptive solver when fmi2SetupExperiment gives none" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-14" max="0.1" start="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="solver.abs_tol" valueReference="3" description="absolute tolerance of the adaptive solver" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-16" max="1" start="1e-9"/>
    </ScalarVariable>
    <ScalarVariable name="solver.fixed_step" valueReference="4" description="largest step of the fixed-step solver" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-9" start="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="solver.max_step" valueReference="5" description="largest internal step of the adaptive solver, 0 = none" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="solver.max_steps" valueReference="6" description="most internal steps in one fmi2DoStep; more is fmi2Discard" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" start="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="base.radius" valueReference="7" description="radius Rb of the circle of base joints A_i" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="platform.radius" valueReference="8" description="radius Rp of the circle of platform joints B_i (platform frame)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="base.angle[1]" valueReference="9" description="polar angle a_1 of base joint A_1 = Rb (cos a, sin a, 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-0.2617993877991494"/>
    </ScalarVariable>
    <ScalarVariable name="base.angle[2]" valueReference="10" description="polar angle a_2 of base joint A_2 = Rb (cos a, sin a, 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.2617993877991494"/>
    </ScalarVariable>
    <ScalarVariable name="base.angle[3]" valueReference="11" description="polar angle a_3 of base joint A_3 = Rb (cos a, sin a, 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="1.8325957145940461"/>
    </ScalarVariable>
    <ScalarVariable name="base.angle[4]" valueReference="12" description="polar angle a_4 of base joint A_4 = Rb (cos a, sin a, 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="2.356194490192345"/>
    </ScalarVariable>
    <ScalarVariable name="base.angle[5]" valueReference="13" description="polar angle a_5 of base joint A_5 = Rb (cos a, sin a, 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="3.9269908169872414"/>
    </ScalarVariable>
    <ScalarVariable name="base.angle[6]" valueReference="14" description="polar angle a_6 of base joint A_6 = Rb (cos a, sin a, 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="4.4505895925855405"/>
    </ScalarVariable>
    <ScalarVariable name="platform.angle[1]" valueReference="15" description="polar angle b_1 of platform joint B_1 = Rp (cos b, sin b, 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-0.7853981633974483"/>
    </ScalarVariable>
    <ScalarVariable name="platform.angle[2]" valueReference="16" description="polar angle b_2 of platform joint B_2 = Rp (cos b, sin b, 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.7853981633974483"/>
    </ScalarVariable>
    <ScalarVariable name="platform.angle[3]" valueReference="17" description="polar angle b_3 of platform joint B_3 = Rp (cos b, sin b, 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="1.3089969389957472"/>
    </ScalarVariable>
    <ScalarVariable name="platform.angle[4]" valueReference="18" description="polar angle b_4 of platform joint B_4 = Rp (cos b, sin b, 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="2.8797932657906435"/>
    </ScalarVariable>
    <ScalarVariable name="platform.angle[5]" valueReference="19" description="polar angle b_5 of platform joint B_5 = Rp (cos b, sin b, 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="3.4033920413889427"/>
    </ScalarVariable>
    <ScalarVariable name="platform.angle[6]" valueReference="20" description="polar angle b_6 of platform joint B_6 = Rp (cos b, sin b, 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="4.974188368183839"/>
    </ScalarVariable>
    <ScalarVariable name="platform.mass" valueReference="21" description="platform mass, centre of mass at the platform frame origin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="platform.inertia[1]" valueReference="22" description="platform inertia Ixx about its centre of mass, platform axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.225"/>
    </ScalarVariable>
    <ScalarVariable name="platform.inertia[2]" valueReference="23" description="platform inertia Iyy about its centre of mass, platform axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.225"/>
    </ScalarVariable>
    <ScalarVariable name="platform.inertia[3]" valueReference="24" description="platform inertia Izz about its centre of mass, platform axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.45"/>
    </ScalarVariable>
    <ScalarVariable name="platform.inertia[4]" valueReference="25" description="platform inertia Ixy about its centre of mass, platform axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="platform.inertia[5]" valueReference="26" description="platform inertia Ixz about its centre of mass, platform axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="platform.inertia[6]" valueReference="27" description="platform inertia Iyz about its centre of mass, platform axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg.lower.mass" valueReference="28" description="mass m_b of the lower (cylinder) body of each leg" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="leg.lower.com" valueReference="29" description="l_b: centre of the lower body at A_i + l_b u_i (the parallel-manipulator paper, eq. 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.25"/>
    </ScalarVariable>
    <ScalarVariable name="leg.lower.inertia" valueReference="30" description="transverse inertia of the lower body about its centre (no spin inertia, eq. 9)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="leg.upper.mass" valueReference="31" description="mass m_h of the upper (rod) body of each leg" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="leg.upper.com" valueReference="32" description="l_h: centre of the upper body at B_i - l_h u_i (the parallel-manipulator paper, eq. 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="leg.upper.inertia" valueReference="33" description="transverse inertia of the upper body about its centre (no spin inertia, eq. 9)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="leg.q_min" valueReference="34" description="shortest leg length (stroke): the robot's lower stop sits here" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.45"/>
    </ScalarVariable>
    <ScalarVariable name="leg.q_max" valueReference="35" description="longest leg length (stroke): the robot's upper stop sits here" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.95"/>
    </ScalarVariable>
    <ScalarVariable name="g" valueReference="36" description="gravitational acceleration, along -z of the world frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0" start="9.80665"/>
    </ScalarVariable>
    <ScalarVariable name="joint[1].viscous" valueReference="37" description="viscous friction of prismatic actuator 1 (force -c qd along the leg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[2].viscous" valueReference="38" description="viscous friction of prismatic actuator 2 (force -c qd along the leg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[3].viscous" valueReference="39" description="viscous friction of prismatic actuator 3 (force -c qd along the leg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[4].viscous" valueReference="40" description="viscous friction of prismatic actuator 4 (force -c qd along the leg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[5].viscous" valueReference="41" description="viscous friction of prismatic actuator 5 (force -c qd along the leg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[6].viscous" valueReference="42" description="viscous friction of prismatic actuator 6 (force -c qd along the leg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[1].coulomb" valueReference="43" description="Coulomb friction of prismatic actuator 1, c tanh(qd / friction_velocity)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[2].coulomb" valueReference="44" description="Coulomb friction of prismatic actuator 2, c tanh(qd / friction_velocity)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[3].coulomb" valueReference="45" description="Coulomb friction of prismatic actuator 3, c tanh(qd / friction_velocity)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[4].coulomb" valueReference="46" description="Coulomb friction of prismatic actuator 4, c tanh(qd / friction_velocity)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[5].coulomb" valueReference="47" description="Coulomb friction of prismatic actuator 5, c tanh(qd / friction_velocity)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[6].coulomb" valueReference="48" description="Coulomb friction of prismatic actuator 6, c tanh(qd / friction_velocity)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="friction_velocity" valueReference="49" description="leg rate at which Coulomb friction reaches tanh(1) = 76 % of its value" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="1e-12" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="condition_limit" valueReference="50" description="largest Frobenius condition number of the inverse kinematic Jacobian; beyond it the pose counts as singular (fmi2Discard); 13.9 at home" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1" start="1000"/>
    </ScalarVariable>
    <ScalarVariable name="stop.stiffness" valueReference="51" description="spring of the mechanical stops of every leg's stroke (force k delta beyond leg.q_min or leg.q_max; without them leaving the stroke is fmi2Discard); 0 removes them" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" start="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="stop.damping" valueReference="52" description="Hunt-Crossley damper of the stops of every leg's stroke: force d delta delta_dot while pressed in by delta (the stop pushes, never pulls)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m2" min="0" start="10000000"/>
    </ScalarVariable>
    <ScalarVariable name="stop.joint_angle" valueReference="53" description="range of every leg's passive joints: the largest angle between a leg and its direction at home; beyond it the joint presses into its stop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.5235987755982988"/>
    </ScalarVariable>
    <ScalarVariable name="stop.joint_stiffness" valueReference="54" description="spring of the mechanical stops of the legs' passive joints (torque k delta beyond stop.joint_angle); 0 removes them" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0" start="10000"/>
    </ScalarVariable>
    <ScalarVariable name="stop.joint_damping" valueReference="55" description="Hunt-Crossley damper of the stops of the legs' passive joints: torque d delta delta_dot while pressed in by delta (the stop pushes, never pulls)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad2" min="0" start="20000"/>
    </ScalarVariable>
    <ScalarVariable name="pose0.p[1]" valueReference="56" description="initial platform position x (world)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pose0.p[2]" valueReference="57" description="initial platform position y (world)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pose0.p[3]" valueReference="58" description="initial platform position z (world)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.6"/>
    </ScalarVariable>
    <ScalarVariable name="pose0.rpy[1]" valueReference="59" description="initial platform roll (about x), R = Rz(yaw) Ry(pitch) Rx(roll)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pose0.rpy[2]" valueReference="60" description="initial platform pitch (about y), R = Rz(yaw) Ry(pitch) Rx(roll)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pose0.rpy[3]" valueReference="61" description="initial platform yaw (about z), R = Rz(yaw) Ry(pitch) Rx(roll)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="twist0.v[1]" valueReference="62" description="initial platform velocity x (world)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="twist0.v[2]" valueReference="63" description="initial platform velocity y (world)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="twist0.v[3]" valueReference="64" description="initial platform velocity z (world)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="twist0.w[1]" valueReference="65" description="initial platform angular velocity x (world)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="twist0.w[2]" valueReference="66" description="initial platform angular velocity y (world)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="twist0.w[3]" valueReference="67" description="initial platform angular velocity z (world)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="f[1]" valueReference="68" description="force of prismatic actuator 1 (positive extends the leg); starts at the force that holds the default platform at home" causality="input" variability="continuous">
      <Real unit="N" start="29.438484008704144"/>
    </ScalarVariable>
    <ScalarVariable name="f[2]" valueReference="69" description="force of prismatic actuator 2 (positive extends the leg); starts at the force that holds the default platform at home" causality="input" variability="continuous">
      <Real unit="N" start="29.438484008704183"/>
    </ScalarVariable>
    <ScalarVariable name="f[3]" valueReference="70" description="force of prismatic actuator 3 (positive extends the leg); starts at the force that holds the default platform at home" causality="input" variability="continuous">
      <Real unit="N" start="29.438484008704158"/>
    </ScalarVariable>
    <ScalarVariable name="f[4]" valueReference="71" description="force of prismatic actuator 4 (positive extends the leg); starts at the force that holds the default platform at home" causality="input" variability="continuous">
      <Real unit="N" start="29.43848400870417"/>
    </ScalarVariable>
    <ScalarVariable name="f[5]" valueReference="72" description="force of prismatic actuator 5 (positive extends the leg); starts at the force that holds the default platform at home" causality="input" variability="continuous">
      <Real unit="N" start="29.438484008704155"/>
    </ScalarVariable>
    <ScalarVariable name="f[6]" valueReference="73" description="force of prismatic actuator 6 (positive extends the leg); starts at the force that holds the default platform at home" causality="input" variability="continuous">
      <Real unit="N" start="29.43848400870417"/>
    </ScalarVariable>
    <ScalarVariable name="pose.p[1]" valueReference="74" description="platform position (world) x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="pose.p[2]" valueReference="75" description="platform position (world) y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="pose.p[3]" valueReference="76" description="platform position (world) z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="pose.quat[1]" valueReference="77" description="platform orientation quaternion (platform to world, w &gt;= 0) w" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="pose.quat[2]" valueReference="78" description="platform orientation quaternion (platform to world, w &gt;= 0) x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="pose.quat[3]" valueReference="79" description="platform orientation quaternion (platform to world, w &gt;= 0) y" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="pose.quat[4]" valueReference="80" description="platform orientation quaternion (platform to world, w &gt;= 0) z" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="pose.rpy[1]" valueReference="81" description="platform orientation, R = Rz(yaw) Ry(pitch) Rx(roll): roll (about x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="pose.rpy[2]" valueReference="82" description="platform orientation, R = Rz(yaw) Ry(pitch) Rx(roll): pitch (about y)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="pose.rpy[3]" valueReference="83" description="platform orientation, R = Rz(yaw) Ry(pitch) Rx(roll): yaw (about z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="twist.v[1]" valueReference="84" description="platform velocity (world) x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="twist.v[2]" valueReference="85" description="platform velocity (world) y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="twist.v[3]" valueReference="86" description="platform velocity (world) z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="twist.w[1]" valueReference="87" description="platform angular velocity (world) x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="twist.w[2]" valueReference="88" description="platform angular velocity (world) y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="twist.w[3]" valueReference="89" description="platform angular velocity (world) z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="twist_dot.v[1]" valueReference="90" description="platform acceleration (world) x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="twist_dot.v[2]" valueReference="91" description="platform acceleration (world) y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="twist_dot.v[3]" valueReference="92" description="platform acceleration (world) z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="twist_dot.w[1]" valueReference="93" description="platform angular acceleration (world) x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="twist_dot.w[2]" valueReference="94" description="platform angular acceleration (world) y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="twist_dot.w[3]" valueReference="95" description="platform angular acceleration (world) z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].q" valueReference="96" description="length q_1 of leg 1 (A_i to B_i)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].q" valueReference="97" description="length q_2 of leg 2 (A_i to B_i)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].q" valueReference="98" description="length q_3 of leg 3 (A_i to B_i)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[4].q" valueReference="99" description="length q_4 of leg 4 (A_i to B_i)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[5].q" valueReference="100" description="length q_5 of leg 5 (A_i to B_i)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[6].q" valueReference="101" description="length q_6 of leg 6 (A_i to B_i)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].qd" valueReference="102" description="rate of leg length 1 (the parallel-manipulator paper, eq. 16)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].qd" valueReference="103" description="rate of leg length 2 (the parallel-manipulator paper, eq. 16)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].qd" valueReference="104" description="rate of leg length 3 (the parallel-manipulator paper, eq. 16)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[4].qd" valueReference="105" description="rate of leg length 4 (the parallel-manipulator paper, eq. 16)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[5].qd" valueReference="106" description="rate of leg length 5 (the parallel-manipulator paper, eq. 16)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[6].qd" valueReference="107" description="rate of leg length 6 (the parallel-manipulator paper, eq. 16)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].u[1]" valueReference="108" description="unit direction u_1 of leg 1 (A_i to B_i, world), x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].u[2]" valueReference="109" description="unit direction u_1 of leg 1 (A_i to B_i, world), y" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].u[3]" valueReference="110" description="unit direction u_1 of leg 1 (A_i to B_i, world), z" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].u[1]" valueReference="111" description="unit direction u_2 of leg 2 (A_i to B_i, world), x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].u[2]" valueReference="112" description="unit direction u_2 of leg 2 (A_i to B_i, world), y" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].u[3]" valueReference="113" description="unit direction u_2 of leg 2 (A_i to B_i, world), z" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].u[1]" valueReference="114" description="unit direction u_3 of leg 3 (A_i to B_i, world), x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].u[2]" valueReference="115" description="unit direction u_3 of leg 3 (A_i to B_i, world), y" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].u[3]" valueReference="116" description="unit direction u_3 of leg 3 (A_i to B_i, world), z" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="leg[4].u[1]" valueReference="117" description="unit direction u_4 of leg 4 (A_i to B_i, world), x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="leg[4].u[2]" valueReference="118" description="unit direction u_4 of leg 4 (A_i to B_i, world), y" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="leg[4].u[3]" valueReference="119" description="unit direction u_4 of leg 4 (A_i to B_i, world), z" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="leg[5].u[1]" valueReference="120" description="unit direction u_5 of leg 5 (A_i to B_i, world), x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="leg[5].u[2]" valueReference="121" description="unit direction u_5 of leg 5 (A_i to B_i, world), y" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="leg[5].u[3]" valueReference="122" description="unit direction u_5 of leg 5 (A_i to B_i, world), z" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="leg[6].u[1]" valueReference="123" description="unit direction u_6 of leg 6 (A_i to B_i, world), x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="leg[6].u[2]" valueReference="124" description="unit direction u_6 of leg 6 (A_i to B_i, world), y" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="leg[6].u[3]" valueReference="125" description="unit direction u_6 of leg 6 (A_i to B_i, world), z" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].ud[1]" valueReference="126" description="rate of the direction of leg 1 (the parallel-manipulator paper, eq. 17), x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].ud[2]" valueReference="127" description="rate of the direction of leg 1 (the parallel-manipulator paper, eq. 17), y" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].ud[3]" valueReference="128" description="rate of the direction of leg 1 (the parallel-manipulator paper, eq. 17), z" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].ud[1]" valueReference="129" description="rate of the direction of leg 2 (the parallel-manipulator paper, eq. 17), x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].ud[2]" valueReference="130" description="rate of the direction of leg 2 (the parallel-manipulator paper, eq. 17), y" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].ud[3]" valueReference="131" description="rate of the direction of leg 2 (the parallel-manipulator paper, eq. 17), z" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].ud[1]" valueReference="132" description="rate of the direction of leg 3 (the parallel-manipulator paper, eq. 17), x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].ud[2]" valueReference="133" description="rate of the direction of leg 3 (the parallel-manipulator paper, eq. 17), y" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].ud[3]" valueReference="134" description="rate of the direction of leg 3 (the parallel-manipulator paper, eq. 17), z" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[4].ud[1]" valueReference="135" description="rate of the direction of leg 4 (the parallel-manipulator paper, eq. 17), x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[4].ud[2]" valueReference="136" description="rate of the direction of leg 4 (the parallel-manipulator paper, eq. 17), y" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[4].ud[3]" valueReference="137" description="rate of the direction of leg 4 (the parallel-manipulator paper, eq. 17), z" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[5].ud[1]" valueReference="138" description="rate of the direction of leg 5 (the parallel-manipulator paper, eq. 17), x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[5].ud[2]" valueReference="139" description="rate of the direction of leg 5 (the parallel-manipulator paper, eq. 17), y" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[5].ud[3]" valueReference="140" description="rate of the direction of leg 5 (the parallel-manipulator paper, eq. 17), z" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[6].ud[1]" valueReference="141" description="rate of the direction of leg 6 (the parallel-manipulator paper, eq. 17), x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[6].ud[2]" valueReference="142" description="rate of the direction of leg 6 (the parallel-manipulator paper, eq. 17), y" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[6].ud[3]" valueReference="143" description="rate of the direction of leg 6 (the parallel-manipulator paper, eq. 17), z" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="jacobian.condition" valueReference="144" description="Frobenius condition number of the inverse kinematic Jacobian (checked against condition_limit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="energy.kinetic" valueReference="145" description="kinetic energy of platform and legs" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.potential" valueReference="146" description="gravitational potential energy (zero at z = 0) plus the energy in the stops' springs" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.dissipated" valueReference="147" description="energy dissipated by actuator friction and the stops' dampers since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.input" valueReference="148" description="work done by the leg forces since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="power.input" valueReference="149" description="power of the leg forces, sum f_i qd_i" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="solver.method_index" valueReference="150" description="Integer twin of solver.method for masters without Enumeration support (libcosim): 0 = use solver.method; 1 dopri45, 2 rk4, 3 sdirk4, 4 rosw, 5 rosw4. Non-zero wins over a default solver.method; both set to different methods is an error at initialisation" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="state.p[1]" valueReference="151" description="platform position" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="state.p[2]" valueReference="152" description="platform position" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="state.p[3]" valueReference="153" description="platform position" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="state.quat[1]" valueReference="154" description="platform quaternion" causality="local" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="state.quat[2]" valueReference="155" description="platform quaternion" causality="local" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="state.quat[3]" valueReference="156" description="platform quaternion" causality="local" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="state.quat[4]" valueReference="157" description="platform quaternion" causality="local" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="state.v[1]" valueReference="158" description="platform velocity" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="state.v[2]" valueReference="159" description="platform velocity" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="state.v[3]" valueReference="160" description="platform velocity" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="state.w[1]" valueReference="161" description="platform angular velocity" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="state.w[2]" valueReference="162" description="platform angular velocity" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="state.w[3]" valueReference="163" description="platform angular velocity" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="state.energy.dissipated" valueReference="164" description="friction work" causality="local" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="state.energy.input" valueReference="165" description="actuator work" causality="local" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.p[1])" valueReference="166" description="time derivative of state.p[1]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="152"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.p[2])" valueReference="167" description="time derivative of state.p[2]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="153"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.p[3])" valueReference="168" description="time derivative of state.p[3]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="154"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.quat[1])" valueReference="169" description="time derivative of state.quat[1]" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="155"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.quat[2])" valueReference="170" description="time derivative of state.quat[2]" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="156"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.quat[3])" valueReference="171" description="time derivative of state.quat[3]" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="157"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.quat[4])" valueReference="172" description="time derivative of state.quat[4]" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="158"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.v[1])" valueReference="173" description="time derivative of state.v[1]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="159"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.v[2])" valueReference="174" description="time derivative of state.v[2]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="160"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.v[3])" valueReference="175" description="time derivative of state.v[3]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="161"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.w[1])" valueReference="176" description="time derivative of state.w[1]" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="162"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.w[2])" valueReference="177" description="time derivative of state.w[2]" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="163"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.w[3])" valueReference="178" description="time derivative of state.w[3]" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="164"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.energy.dissipated)" valueReference="179" description="time derivative of state.energy.dissipated" causality="local" variability="continuous" initial="calculated">
      <Real unit="W" derivative="165"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.energy.input)" valueReference="180" description="time derivative of state.energy.input" causality="local" variability="continuous" initial="calculated">
      <Real unit="W" derivative="166"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="75" dependencies="152" dependenciesKind="dependent"/>
      <Unknown index="76" dependencies="153" dependenciesKind="dependent"/>
      <Unknown index="77" dependencies="154" dependenciesKind="dependent"/>
      <Unknown index="78" dependencies="155" dependenciesKind="dependent"/>
      <Unknown index="79" dependencies="156" dependenciesKind="dependent"/>
      <Unknown index="80" dependencies="157" dependenciesKind="dependent"/>
      <Unknown index="81" dependencies="158" dependenciesKind="dependent"/>
      <Unknown index="82" dependencies="155 156 157 158" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="83" dependencies="155 156 157 158" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="84" dependencies="155 156 157 158" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="85" dependencies="159" dependenciesKind="dependent"/>
      <Unknown index="86" dependencies="160" dependenciesKind="dependent"/>
      <Unknown index="87" dependencies="161" dependenciesKind="dependent"/>
      <Unknown index="88" dependencies="162" dependenciesKind="dependent"/>
      <Unknown index="89" dependencies="163" dependenciesKind="dependent"/>
      <Unknown index="90" dependencies="164" dependenciesKind="dependent"/>
      <Unknown index="91" dependencies="69 70 71 72 73 74 152 153 154 155 156 157 158 159 160 161 162 163 164" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="92" dependencies="69 70 71 72 73 74 152 153 154 155 156 157 158 159 160 161 162 163 164" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="93" dependencies="69 70 71 72 73 74 152 153 154 155 156 157 158 159 160 161 162 163 164" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="94" dependencies="69 70 71 72 73 74 152 153 154 155 156 157 158 159 160 161 162 163 164" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="95" dependencies="69 70 71 72 73 74 152 153 154 155 156 157 158 159 160 161 162 163 164" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="96" dependencies="69 70 71 72 73 74 152 153 154 155 156 157 158 159 160 161 162 163 164" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="97" dependencies="152 153 154 155 156 157 158" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="98" dependencies="152 153 154 155 156 157 158" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="99" dependencies="152 153 154 155 156 157 158" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="100" dependencies="152 153 154 155 156 157 158" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="101" dependencies="152 153 154 155 156 157 158" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="102" dependencies="152 153 154 155 156 157 158" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="103" dependencies="152 153 154 155 156 157 158 159 160 161 162 163 164" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="104" dependencies="152 153 154 155 156 157 158 159 160 161 162 163 164" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="105" dependencies="152 153 154 155 156 157 158 159 160 161 162 163 164" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="106" dependencies="152 153 154 155 156 157 158 159 160 161 162 163 164" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="107" dependencies="152 153 154 155 156 157 158 159 160 161 162 163 164" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="108" dependencies="152 153 154 155 156 157 158 159 160 161 162 163 164" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="109" dependencies="152 153 154 155 156 157 158" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="110" dependencies="152 153 154 155 156 157 158" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="111" dependencies="152 153 154 155 156 157 158" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="112" dependencies="152 153 154 155 156 157 158" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="113" dependencies="152 153 154 155 156 157 158" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="114" dependencies="152 153 154 155 156 157 158" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="115" dependencies="152 153 154 155 156 157 158" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="116" dependencies="152 153 154 155 156 157 158" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="117" dependencies="152 153 154 155 156 157 158" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="118" dependencies="152 153 154 155 156 157 158" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="119" dependencies="152 153 154 155 156 157 158" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="120" dependencies="152 153 154 155 156 157 158" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="121" dependencies="152 153 154 155 156 157 158" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="122" dependencies="152 153 154 155 156 157 158" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="123" dependencies="152 153 154 155 156 157 158" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="124" dependencies="152 153 154 155 156 157 158" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="125" dependencies="152 153 154 155 156 157 158" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="126" dependencies="152 153 154 155 156 157 158" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="127" dependencies="152 153 154 155 156 157 158 159 160 161 162 163 164" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="128" dependencies="152 153 154 155 156 157 158 159 160 161 162 163 164" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="129" dependencies="152 153 154 155 156 157 158 159 160 161 162 163 164" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="130" dependencies="152 153 154 155 156 157 158 159 160 161 162 163 164" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="131" dependencies="152 153 154 155 156 157 158 159 160 161 162 163 164" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="132" dependencies="152 153 154 155 156 157 158 159 160 161 162 163 164" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="133" dependencies="152 153 154 155 156 157 158 159 160 161 162 163 164" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="134" dependencies="152 153 154 155 156 157 158 159 160 161 162 163 164" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="135" dependencies="152 153 154 155 156 157 158 159 160 161 162 163 164" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="136" dependencies="152 153 154 155 156 157 158 159 160 161 162 163 164" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="137" dependencies="152 153 154 155 156 157 158 159 160 161 162 163 164" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="138" dependencies="152 153 154 155 156 157 158 159 160 161 162 163 164" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="139" dependencies="152 153 154 155 156 157 158 159 160 161 162 163 164" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="140" dependencies="152 153 154 155 156 157 158 159 160 161 162 163 164" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="141" dependencies="152 153 154 155 156 157 158 159 160 161 162 163 164" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="142" dependencies="152 153 154 155 156 157 158 159 160 161 162 163 164" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="143" dependencies="152 153 154 155 156 157 158 159 160 161 162 163 164" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="144" dependencies="152 153 154 155 156 157 158 159 160 161 162 163 164" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="145" dependencies="152 153 154 155 156 157 158" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="146" dependencies="152 153 154 155 156 157 158 159 160 161 162 163 164" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="147" dependencies="152 153 154 155 156 157 158" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="148" dependencies="165" dependenciesKind="dependent"/>
      <Unknown index="149" dependencies="166" dependenciesKind="dependent"/>
      <Unknown index="150" dependencies="69 70 71 72 73 74 152 153 154 155 156 157 158 159 160 161 162 163 164" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </Outputs>
    <Derivatives>
      <Unknown index="167" dependencies="159" dependenciesKind="dependent"/>
      <Unknown index="168" dependencies="160" dependenciesKind="dependent"/>
      <Unknown index="169" dependencies="161" dependenciesKind="dependent"/>
      <Unknown index="170" dependencies="156 157 158 162 163 164" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="171" dependencies="155 157 158 162 163 164" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="172" dependencies="155 156 158 162 163 164" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="173" dependencies="155 156 157 162 163 164" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="174" dependencies="69 70 71 72 73 74 152 153 154 155 156 157 158 159 160 161 162 163 164" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="175" dependencies="69 70 71 72 73 74 152 153 154 155 156 157 158 159 160 161 162 163 164" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="176" dependencies="69 70 71 72 73 74 152 153 154 155 156 157 158 159 160 161 162 163 164" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="177" dependencies="69 70 71 72 73 74 152 153 154 155 156 157 158 159 160 161 162 163 164" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="178" dependencies="69 70 71 72 73 74 152 153 154 155 156 157 158 159 160 161 162 163 164" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="179" dependencies="69 70 71 72 73 74 152 153 154 155 156 157 158 159 160 161 162 163 164" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="180" dependencies="152 153 154 155 156 157 158 159 160 161 162 163 164" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="181" dependencies="69 70 71 72 73 74 152 153 154 155 156 157 158 159 160 161 162 163 164" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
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
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="166"/>
      <Unknown index="167"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="170"/>
      <Unknown index="171"/>
      <Unknown index="172"/>
      <Unknown index="173"/>
      <Unknown index="174"/>
      <Unknown index="175"/>
      <Unknown index="176"/>
      <Unknown index="177"/>
      <Unknown index="178"/>
      <Unknown index="179"/>
      <Unknown index="180"/>
      <Unknown index="181"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
