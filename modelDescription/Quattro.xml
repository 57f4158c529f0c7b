<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Quattro" guid="{38030754-51ba-53f3-8cd2-d613ed5ddc4d}" description="Quattro 4-RPa parallel robot (the parallel-manipulator paper, §3.2), Cartesian state, torque-driven" author="robofmu" version="0.1.0" license="MIT OR Apache-2.0" generationTool="robofmu 0.1.0" generationDateAndTime="2026-12-25T08:17:28Z" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="Quattro" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="Quattro" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="N.m.s/rad2">
      <BaseUnit kg="1" m="2" s="-1" rad="-2"/>
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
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
    <SimpleType name="ElbowBranch">
      <Enumeration>
        <Item name="out" value="1" description="elbow outside, y_p . x_a &gt; 0 (the home configuration, arms at 30 deg)"/>
        <Item name="in" value="2" description="elbow folded inwards, y_p . x_a &lt; 0"/>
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
    <ScalarVariable name="base.radius" valueReference="7" description="radius Rb of the circle of actuator pivots P_i" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.275"/>
    </ScalarVariable>
    <ScalarVariable name="base.angle[1]" valueReference="8" description="polar angle psi_1 of pivot P_1 = Rb (cos psi, sin psi, 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="5.497787143782138"/>
    </ScalarVariable>
    <ScalarVariable name="base.angle[2]" valueReference="9" description="polar angle psi_2 of pivot P_2 = Rb (cos psi, sin psi, 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.7853981633974483"/>
    </ScalarVariable>
    <ScalarVariable name="base.angle[3]" valueReference="10" description="polar angle psi_3 of pivot P_3 = Rb (cos psi, sin psi, 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="2.356194490192345"/>
    </ScalarVariable>
    <ScalarVariable name="base.angle[4]" valueReference="11" description="polar angle psi_4 of pivot P_4 = Rb (cos psi, sin psi, 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="3.9269908169872414"/>
    </ScalarVariable>
    <ScalarVariable name="arm.length" valueReference="12" description="arm length l (pivot to elbow)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.375"/>
    </ScalarVariable>
    <ScalarVariable name="forearm.length" valueReference="13" description="forearm (parallelogram) length L" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.825"/>
    </ScalarVariable>
    <ScalarVariable name="nacelle.h" valueReference="14" description="distance h between the rotating nacelle joints along x_e" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="nacelle.w" valueReference="15" description="lateral offset w of the nacelle joints, c_i = (0, s_i w, 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="arm.mass" valueReference="16" description="arm mass, centre at l/2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="1.2"/>
    </ScalarVariable>
    <ScalarVariable name="arm.inertia" valueReference="17" description="arm inertia about its centre, about the actuator axis direction" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.015"/>
    </ScalarVariable>
    <ScalarVariable name="forearm.mass" valueReference="18" description="forearm mass (both bars), centre at L/2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="forearm.inertia" valueReference="19" description="transverse inertia of the forearm about its centre" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.023"/>
    </ScalarVariable>
    <ScalarVariable name="nacelle.mass" valueReference="20" description="translating nacelle mass at t_e" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="nacelle.inertia" valueReference="21" description="inertia of the rotating nacelle parts about z (lumped eqs. 29-30, 49)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.002"/>
    </ScalarVariable>
    <ScalarVariable name="payload.mass" valueReference="22" description="payload, a point mass at t_e" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="g" valueReference="23" description="gravitational acceleration, along -z of the world frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0" start="9.80665"/>
    </ScalarVariable>
    <ScalarVariable name="joint[1].armature" valueReference="24" description="rotor inertia reflected of actuator 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[2].armature" valueReference="25" description="rotor inertia reflected of actuator 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[3].armature" valueReference="26" description="rotor inertia reflected of actuator 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[4].armature" valueReference="27" description="rotor inertia reflected of actuator 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[1].viscous" valueReference="28" description="viscous friction coefficient of actuator 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[2].viscous" valueReference="29" description="viscous friction coefficient of actuator 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[3].viscous" valueReference="30" description="viscous friction coefficient of actuator 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[4].viscous" valueReference="31" description="viscous friction coefficient of actuator 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[1].coulomb" valueReference="32" description="Coulomb friction torque, c tanh(qd / friction_velocity), of actuator 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[2].coulomb" valueReference="33" description="Coulomb friction torque, c tanh(qd / friction_velocity), of actuator 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[3].coulomb" valueReference="34" description="Coulomb friction torque, c tanh(qd / friction_velocity), of actuator 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[4].coulomb" valueReference="35" description="Coulomb friction torque, c tanh(qd / friction_velocity), of actuator 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="friction_velocity" valueReference="36" description="joint rate at which Coulomb friction reaches tanh(1) = 76 % of its value" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="1e-12" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].elbow" valueReference="37" description="inverse kinematic branch of leg 1" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="ElbowBranch" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].elbow" valueReference="38" description="inverse kinematic branch of leg 2" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="ElbowBranch" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].elbow" valueReference="39" description="inverse kinematic branch of leg 3" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="ElbowBranch" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="leg[4].elbow" valueReference="40" description="inverse kinematic branch of leg 4" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="ElbowBranch" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="singularity.serial_tol" valueReference="41" description="a leg is singular (the parallel-manipulator paper, eq. 38, fmi2Discard) when |y_p . x_a| falls below this" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="singularity.parallel_tol" valueReference="42" description="the mechanism is singular (fmi2Discard) when |det| of the leg direction matrix falls below this" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="stop.q_min" valueReference="43" description="smallest arm angle (arm raised) of every arm's range: beyond it the arm presses into its stop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-0.6981317007977318"/>
    </ScalarVariable>
    <ScalarVariable name="stop.q_max" valueReference="44" description="largest arm angle (arm lowered) of every arm's range: beyond it the arm presses into its stop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="1.3962634015954636"/>
    </ScalarVariable>
    <ScalarVariable name="stop.stiffness" valueReference="45" description="spring of the mechanical stops of every arm (torque k delta beyond stop.q_min or stop.q_max); 0 removes them" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0" start="10000"/>
    </ScalarVariable>
    <ScalarVariable name="stop.damping" valueReference="46" description="Hunt-Crossley damper of the stops of every arm: torque d delta delta_dot while pressed in by delta (the stop pushes, never pulls)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad2" min="0" start="100000"/>
    </ScalarVariable>
    <ScalarVariable name="pose0.p[1]" valueReference="47" description="initial nacelle point t_e, x (world); the default is home (see home.z)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pose0.p[2]" valueReference="48" description="initial nacelle point t_e, y (world); the default is home (see home.z)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pose0.p[3]" valueReference="49" description="initial nacelle point t_e, z (world); the default is home (see home.z)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-0.8205342140136693"/>
    </ScalarVariable>
    <ScalarVariable name="pose0.theta" valueReference="50" description="initial nacelle yaw" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="twist0.v[1]" valueReference="51" description="initial nacelle velocity x (world)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="twist0.v[2]" valueReference="52" description="initial nacelle velocity y (world)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="twist0.v[3]" valueReference="53" description="initial nacelle velocity z (world)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="twist0.wz" valueReference="54" description="initial nacelle yaw rate" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="home.z" valueReference="55" description="home height z_h: the nacelle height at which every arm sits at q = 30 deg (theta = 0)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[1]" valueReference="56" description="torque of actuator 1 (positive turns the arm down); starts at the torque that holds the default robot at home" causality="input" variability="continuous">
      <Real unit="N.m" start="-5.262709581259758"/>
    </ScalarVariable>
    <ScalarVariable name="tau[2]" valueReference="57" description="torque of actuator 2 (positive turns the arm down); starts at the torque that holds the default robot at home" causality="input" variability="continuous">
      <Real unit="N.m" start="-5.262709581259761"/>
    </ScalarVariable>
    <ScalarVariable name="tau[3]" valueReference="58" description="torque of actuator 3 (positive turns the arm down); starts at the torque that holds the default robot at home" causality="input" variability="continuous">
      <Real unit="N.m" start="-5.2627095812597595"/>
    </ScalarVariable>
    <ScalarVariable name="tau[4]" valueReference="59" description="torque of actuator 4 (positive turns the arm down); starts at the torque that holds the default robot at home" causality="input" variability="continuous">
      <Real unit="N.m" start="-5.262709581259758"/>
    </ScalarVariable>
    <ScalarVariable name="pose.p[1]" valueReference="60" description="nacelle point t_e (world) x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="pose.p[2]" valueReference="61" description="nacelle point t_e (world) y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="pose.p[3]" valueReference="62" description="nacelle point t_e (world) z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="pose.theta" valueReference="63" description="nacelle yaw theta, x_e = (cos, sin, 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="twist.v[1]" valueReference="64" description="nacelle velocity (world) x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="twist.v[2]" valueReference="65" description="nacelle velocity (world) y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="twist.v[3]" valueReference="66" description="nacelle velocity (world) z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="twist.wz" valueReference="67" description="nacelle yaw rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="twist_dot.v[1]" valueReference="68" description="nacelle acceleration (world) x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="twist_dot.v[2]" valueReference="69" description="nacelle acceleration (world) y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="twist_dot.v[3]" valueReference="70" description="nacelle acceleration (world) z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="twist_dot.wz" valueReference="71" description="nacelle yaw acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="q[1]" valueReference="72" description="angle q_1 of actuated arm 1 (0 horizontal, positive down)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q[2]" valueReference="73" description="angle q_2 of actuated arm 2 (0 horizontal, positive down)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q[3]" valueReference="74" description="angle q_3 of actuated arm 3 (0 horizontal, positive down)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q[4]" valueReference="75" description="angle q_4 of actuated arm 4 (0 horizontal, positive down)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="qd[1]" valueReference="76" description="rate of arm 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="qd[2]" valueReference="77" description="rate of arm 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="qd[3]" valueReference="78" description="rate of arm 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="qd[4]" valueReference="79" description="rate of arm 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="forearm[1].x[1]" valueReference="80" description="unit direction x_a1 of forearm 1 (elbow to nacelle, world), x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="forearm[1].x[2]" valueReference="81" description="unit direction x_a1 of forearm 1 (elbow to nacelle, world), y" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="forearm[1].x[3]" valueReference="82" description="unit direction x_a1 of forearm 1 (elbow to nacelle, world), z" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="forearm[2].x[1]" valueReference="83" description="unit direction x_a2 of forearm 2 (elbow to nacelle, world), x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="forearm[2].x[2]" valueReference="84" description="unit direction x_a2 of forearm 2 (elbow to nacelle, world), y" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="forearm[2].x[3]" valueReference="85" description="unit direction x_a2 of forearm 2 (elbow to nacelle, world), z" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="forearm[3].x[1]" valueReference="86" description="unit direction x_a3 of forearm 3 (elbow to nacelle, world), x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="forearm[3].x[2]" valueReference="87" description="unit direction x_a3 of forearm 3 (elbow to nacelle, world), y" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="forearm[3].x[3]" valueReference="88" description="unit direction x_a3 of forearm 3 (elbow to nacelle, world), z" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="forearm[4].x[1]" valueReference="89" description="unit direction x_a4 of forearm 4 (elbow to nacelle, world), x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="forearm[4].x[2]" valueReference="90" description="unit direction x_a4 of forearm 4 (elbow to nacelle, world), y" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="forearm[4].x[3]" valueReference="91" description="unit direction x_a4 of forearm 4 (elbow to nacelle, world), z" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="forearm[1].xd[1]" valueReference="92" description="rate of the direction of forearm 1 (the parallel-manipulator paper, eq. 39), x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="forearm[1].xd[2]" valueReference="93" description="rate of the direction of forearm 1 (the parallel-manipulator paper, eq. 39), y" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="forearm[1].xd[3]" valueReference="94" description="rate of the direction of forearm 1 (the parallel-manipulator paper, eq. 39), z" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="forearm[2].xd[1]" valueReference="95" description="rate of the direction of forearm 2 (the parallel-manipulator paper, eq. 39), x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="forearm[2].xd[2]" valueReference="96" description="rate of the direction of forearm 2 (the parallel-manipulator paper, eq. 39), y" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="forearm[2].xd[3]" valueReference="97" description="rate of the direction of forearm 2 (the parallel-manipulator paper, eq. 39), z" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="forearm[3].xd[1]" valueReference="98" description="rate of the direction of forearm 3 (the parallel-manipulator paper, eq. 39), x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="forearm[3].xd[2]" valueReference="99" description="rate of the direction of forearm 3 (the parallel-manipulator paper, eq. 39), y" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="forearm[3].xd[3]" valueReference="100" description="rate of the direction of forearm 3 (the parallel-manipulator paper, eq. 39), z" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="forearm[4].xd[1]" valueReference="101" description="rate of the direction of forearm 4 (the parallel-manipulator paper, eq. 39), x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="forearm[4].xd[2]" valueReference="102" description="rate of the direction of forearm 4 (the parallel-manipulator paper, eq. 39), y" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="forearm[4].xd[3]" valueReference="103" description="rate of the direction of forearm 4 (the parallel-manipulator paper, eq. 39), z" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="arm[1].x[1]" valueReference="104" description="unit direction x_p1 of arm 1 (pivot to elbow, world), x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm[1].x[2]" valueReference="105" description="unit direction x_p1 of arm 1 (pivot to elbow, world), y" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm[1].x[3]" valueReference="106" description="unit direction x_p1 of arm 1 (pivot to elbow, world), z" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm[2].x[1]" valueReference="107" description="unit direction x_p2 of arm 2 (pivot to elbow, world), x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm[2].x[2]" valueReference="108" description="unit direction x_p2 of arm 2 (pivot to elbow, world), y" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm[2].x[3]" valueReference="109" description="unit direction x_p2 of arm 2 (pivot to elbow, world), z" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm[3].x[1]" valueReference="110" description="unit direction x_p3 of arm 3 (pivot to elbow, world), x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm[3].x[2]" valueReference="111" description="unit direction x_p3 of arm 3 (pivot to elbow, world), y" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm[3].x[3]" valueReference="112" description="unit direction x_p3 of arm 3 (pivot to elbow, world), z" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm[4].x[1]" valueReference="113" description="unit direction x_p4 of arm 4 (pivot to elbow, world), x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm[4].x[2]" valueReference="114" description="unit direction x_p4 of arm 4 (pivot to elbow, world), y" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm[4].x[3]" valueReference="115" description="unit direction x_p4 of arm 4 (pivot to elbow, world), z" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm[1].xd[1]" valueReference="116" description="rate of the direction of arm 1, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="arm[1].xd[2]" valueReference="117" description="rate of the direction of arm 1, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="arm[1].xd[3]" valueReference="118" description="rate of the direction of arm 1, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="arm[2].xd[1]" valueReference="119" description="rate of the direction of arm 2, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="arm[2].xd[2]" valueReference="120" description="rate of the direction of arm 2, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="arm[2].xd[3]" valueReference="121" description="rate of the direction of arm 2, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="arm[3].xd[1]" valueReference="122" description="rate of the direction of arm 3, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="arm[3].xd[2]" valueReference="123" description="rate of the direction of arm 3, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="arm[3].xd[3]" valueReference="124" description="rate of the direction of arm 3, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="arm[4].xd[1]" valueReference="125" description="rate of the direction of arm 4, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="arm[4].xd[2]" valueReference="126" description="rate of the direction of arm 4, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="arm[4].xd[3]" valueReference="127" description="rate of the direction of arm 4, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].singularity" valueReference="128" description="y_p . x_a of leg 1 (the parallel-manipulator paper, eq. 38): 0 at a serial singularity" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].singularity" valueReference="129" description="y_p . x_a of leg 2 (the parallel-manipulator paper, eq. 38): 0 at a serial singularity" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].singularity" valueReference="130" description="y_p . x_a of leg 3 (the parallel-manipulator paper, eq. 38): 0 at a serial singularity" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="leg[4].singularity" valueReference="131" description="y_p . x_a of leg 4 (the parallel-manipulator paper, eq. 38): 0 at a serial singularity" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="parallel.singularity" valueReference="132" description="det of the leg direction matrix: 0 at a parallel singularity" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="energy.kinetic" valueReference="133" description="kinetic energy of arms, forearms and nacelle" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.potential" valueReference="134" description="gravitational potential energy (zero at z = 0) plus the energy in the stops' springs" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.dissipated" valueReference="135" description="energy dissipated by joint friction and the stops' dampers since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.input" valueReference="136" description="work done by the actuator torques since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="power.input" valueReference="137" description="power of the actuator torques, sum tau_i qd_i" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="solver.method_index" valueReference="138" description="Integer twin of solver.method for masters without Enumeration support (libcosim): 0 = use solver.method; 1 dopri45, 2 rk4, 3 sdirk4, 4 rosw, 5 rosw4. Non-zero wins over a default solver.method; both set to different methods is an error at initialisation" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="state.t[1]" valueReference="139" description="nacelle point" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="state.t[2]" valueReference="140" description="nacelle point" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="state.t[3]" valueReference="141" description="nacelle point" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="state.theta[1]" valueReference="142" description="nacelle rotation" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="state.v[1]" valueReference="143" description="nacelle velocity" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="state.v[2]" valueReference="144" description="nacelle velocity" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="state.v[3]" valueReference="145" description="nacelle velocity" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="state.thetad[1]" valueReference="146" description="nacelle rotation rate" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="state.energy.dissipated" valueReference="147" description="friction work" causality="local" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="state.energy.input" valueReference="148" description="actuator work" causality="local" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.t[1])" valueReference="149" description="time derivative of state.t[1]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="140"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.t[2])" valueReference="150" description="time derivative of state.t[2]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="141"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.t[3])" valueReference="151" description="time derivative of state.t[3]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="142"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.theta[1])" valueReference="152" description="time derivative of state.theta[1]" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="143"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.v[1])" valueReference="153" description="time derivative of state.v[1]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="144"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.v[2])" valueReference="154" description="time derivative of state.v[2]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="145"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.v[3])" valueReference="155" description="time derivative of state.v[3]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="146"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.thetad[1])" valueReference="156" description="time derivative of state.thetad[1]" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="147"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.energy.dissipated)" valueReference="157" description="time derivative of state.energy.dissipated" causality="local" variability="continuous" initial="calculated">
      <Real unit="W" derivative="148"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.energy.input)" valueReference="158" description="time derivative of state.energy.input" causality="local" variability="continuous" initial="calculated">
      <Real unit="W" derivative="149"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="61" dependencies="140" dependenciesKind="dependent"/>
      <Unknown index="62" dependencies="141" dependenciesKind="dependent"/>
      <Unknown index="63" dependencies="142" dependenciesKind="dependent"/>
      <Unknown index="64" dependencies="143" dependenciesKind="dependent"/>
      <Unknown index="65" dependencies="144" dependenciesKind="dependent"/>
      <Unknown index="66" dependencies="145" dependenciesKind="dependent"/>
      <Unknown index="67" dependencies="146" dependenciesKind="dependent"/>
      <Unknown index="68" dependencies="147" dependenciesKind="dependent"/>
      <Unknown index="69" dependencies="57 58 59 60 140 141 142 143 144 145 146 147" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="70" dependencies="57 58 59 60 140 141 142 143 144 145 146 147" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="71" dependencies="57 58 59 60 140 141 142 143 144 145 146 147" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="72" dependencies="57 58 59 60 140 141 142 143 144 145 146 147" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="73" dependencies="140 141 142 143" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="74" dependencies="140 141 142 143" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="75" dependencies="140 141 142 143" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="76" dependencies="140 141 142 143" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="77" dependencies="140 141 142 143 144 145 146 147" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="78" dependencies="140 141 142 143 144 145 146 147" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="79" dependencies="140 141 142 143 144 145 146 147" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="80" dependencies="140 141 142 143 144 145 146 147" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="81" dependencies="140 141 142 143" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="82" dependencies="140 141 142 143" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="83" dependencies="140 141 142 143" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="84" dependencies="140 141 142 143" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="85" dependencies="140 141 142 143" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="86" dependencies="140 141 142 143" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="87" dependencies="140 141 142 143" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="88" dependencies="140 141 142 143" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="89" dependencies="140 141 142 143" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="90" dependencies="140 141 142 143" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="91" dependencies="140 141 142 143" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="92" dependencies="140 141 142 143" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="93" dependencies="140 141 142 143 144 145 146 147" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="94" dependencies="140 141 142 143 144 145 146 147" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="95" dependencies="140 141 142 143 144 145 146 147" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="96" dependencies="140 141 142 143 144 145 146 147" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="97" dependencies="140 141 142 143 144 145 146 147" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="98" dependencies="140 141 142 143 144 145 146 147" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="99" dependencies="140 141 142 143 144 145 146 147" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="100" dependencies="140 141 142 143 144 145 146 147" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="101" dependencies="140 141 142 143 144 145 146 147" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="102" dependencies="140 141 142 143 144 145 146 147" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="103" dependencies="140 141 142 143 144 145 146 147" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="104" dependencies="140 141 142 143 144 145 146 147" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="105" dependencies="140 141 142 143" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="106" dependencies="140 141 142 143" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="107" dependencies="140 141 142 143" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="108" dependencies="140 141 142 143" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="109" dependencies="140 141 142 143" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="110" dependencies="140 141 142 143" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="111" dependencies="140 141 142 143" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="112" dependencies="140 141 142 143" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="113" dependencies="140 141 142 143" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="114" dependencies="140 141 142 143" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="115" dependencies="140 141 142 143" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="116" dependencies="140 141 142 143" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="117" dependencies="140 141 142 143 144 145 146 147" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="118" dependencies="140 141 142 143 144 145 146 147" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="119" dependencies="140 141 142 143 144 145 146 147" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="120" dependencies="140 141 142 143 144 145 146 147" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="121" dependencies="140 141 142 143 144 145 146 147" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="122" dependencies="140 141 142 143 144 145 146 147" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="123" dependencies="140 141 142 143 144 145 146 147" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="124" dependencies="140 141 142 143 144 145 146 147" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="125" dependencies="140 141 142 143 144 145 146 147" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="126" dependencies="140 141 142 143 144 145 146 147" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="127" dependencies="140 141 142 143 144 145 146 147" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="128" dependencies="140 141 142 143 144 145 146 147" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="129" dependencies="140 141 142 143" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="130" dependencies="140 141 142 143" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="131" dependencies="140 141 142 143" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="132" dependencies="140 141 142 143" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="133" dependencies="140 141 142 143" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="134" dependencies="140 141 142 143 144 145 146 147" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="135" dependencies="140 141 142 143" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="136" dependencies="148" dependenciesKind="dependent"/>
      <Unknown index="137" dependencies="149" dependenciesKind="dependent"/>
      <Unknown index="138" dependencies="57 58 59 60 140 141 142 143 144 145 146 147" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </Outputs>
    <Derivatives>
      <Unknown index="150" dependencies="144" dependenciesKind="dependent"/>
      <Unknown index="151" dependencies="145" dependenciesKind="dependent"/>
      <Unknown index="152" dependencies="146" dependenciesKind="dependent"/>
      <Unknown index="153" dependencies="147" dependenciesKind="dependent"/>
      <Unknown index="154" dependencies="57 58 59 60 140 141 142 143 144 145 146 147" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="155" dependencies="57 58 59 60 140 141 142 143 144 145 146 147" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="156" dependencies="57 58 59 60 140 141 142 143 144 145 146 147" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="157" dependencies="57 58 59 60 140 141 142 143 144 145 146 147" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="158" dependencies="140 141 142 143 144 145 146 147" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="159" dependencies="57 58 59 60 140 141 142 143 144 145 146 147" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="56"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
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
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
