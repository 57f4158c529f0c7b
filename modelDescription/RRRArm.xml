<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="RRRArm" guid="{98f88c72-9d66-5dad-9366-1c5cfad3ddb6}" description="3-DOF R-R-R arm with point masses (Parekh, Lagrange-Euler), torque-driven" author="robofmu" version="0.1.0" license="MIT OR Apache-2.0" generationTool="robofmu 0.1.0" generationDateAndTime="2026-12-25T08:17:28Z" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="RRRArm" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="RRRArm" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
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
    <ScalarVariable name="L[1]" valueReference="7" description="length L1 (d1 of the DH table: base height)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="L[2]" valueReference="8" description="length L2 (d2: offset along joint 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="L[3]" valueReference="9" description="length L3 (d3: upper arm)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="L[4]" valueReference="10" description="length L4 (a4: tool link (fixed 4th DH row))" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="m[1]" valueReference="11" description="point mass m1 at the origin of frame 1 (distal end of link 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="m[2]" valueReference="12" description="point mass m2 at the origin of frame 2 (distal end of link 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="m[3]" valueReference="13" description="point mass m3 at the origin of frame 3 (distal end of link 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="m[4]" valueReference="14" description="point mass m4 at the origin of frame 4 (distal end of link 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="payload.mass" valueReference="15" description="payload at the tool origin, added to m4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="g" valueReference="16" description="gravitational acceleration, along -z of the base frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0" start="9.80665"/>
    </ScalarVariable>
    <ScalarVariable name="joint[1].viscous" valueReference="17" description="viscous friction coefficient of joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[2].viscous" valueReference="18" description="viscous friction coefficient of joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[3].viscous" valueReference="19" description="viscous friction coefficient of joint 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[1].coulomb" valueReference="20" description="Coulomb friction torque (tanh-regularised) of joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[2].coulomb" valueReference="21" description="Coulomb friction torque (tanh-regularised) of joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[3].coulomb" valueReference="22" description="Coulomb friction torque (tanh-regularised) of joint 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[1].armature" valueReference="23" description="rotor inertia reflected to the joint of joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[2].armature" valueReference="24" description="rotor inertia reflected to the joint of joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[3].armature" valueReference="25" description="rotor inertia reflected to the joint of joint 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q0[1]" valueReference="26" description="initial angle of joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q0[2]" valueReference="27" description="initial angle of joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q0[3]" valueReference="28" description="initial angle of joint 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd0[1]" valueReference="29" description="initial rate of joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd0[2]" valueReference="30" description="initial rate of joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd0[3]" valueReference="31" description="initial rate of joint 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[1]" valueReference="32" description="motor torque at joint 1" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[2]" valueReference="33" description="motor torque at joint 2" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[3]" valueReference="34" description="motor torque at joint 3" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q[1]" valueReference="35" description="angle of joint 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q[2]" valueReference="36" description="angle of joint 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q[3]" valueReference="37" description="angle of joint 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="qd[1]" valueReference="38" description="rate of joint 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="qd[2]" valueReference="39" description="rate of joint 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="qd[3]" valueReference="40" description="rate of joint 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="qdd[1]" valueReference="41" description="acceleration of joint 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="qdd[2]" valueReference="42" description="acceleration of joint 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="qdd[3]" valueReference="43" description="acceleration of joint 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="ee.p[1]" valueReference="44" description="end-effector position x (world)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ee.p[2]" valueReference="45" description="end-effector position y (world)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ee.p[3]" valueReference="46" description="end-effector position z (world)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ee.quat[1]" valueReference="47" description="end-effector orientation quaternion w (w &gt;= 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="ee.quat[2]" valueReference="48" description="end-effector orientation quaternion x (w &gt;= 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="ee.quat[3]" valueReference="49" description="end-effector orientation quaternion y (w &gt;= 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="ee.quat[4]" valueReference="50" description="end-effector orientation quaternion z (w &gt;= 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="ee.R[1,1]" valueReference="51" description="end-effector rotation matrix, row 1 column 1 (world from tool)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="ee.R[1,2]" valueReference="52" description="end-effector rotation matrix, row 1 column 2 (world from tool)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="ee.R[1,3]" valueReference="53" description="end-effector rotation matrix, row 1 column 3 (world from tool)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="ee.R[2,1]" valueReference="54" description="end-effector rotation matrix, row 2 column 1 (world from tool)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="ee.R[2,2]" valueReference="55" description="end-effector rotation matrix, row 2 column 2 (world from tool)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="ee.R[2,3]" valueReference="56" description="end-effector rotation matrix, row 2 column 3 (world from tool)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="ee.R[3,1]" valueReference="57" description="end-effector rotation matrix, row 3 column 1 (world from tool)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="ee.R[3,2]" valueReference="58" description="end-effector rotation matrix, row 3 column 2 (world from tool)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="ee.R[3,3]" valueReference="59" description="end-effector rotation matrix, row 3 column 3 (world from tool)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="ee.rpy[1]" valueReference="60" description="end-effector roll (about x), R = Rz(yaw) Ry(pitch) Rx(roll)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="ee.rpy[2]" valueReference="61" description="end-effector pitch (about y), R = Rz(yaw) Ry(pitch) Rx(roll)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="ee.rpy[3]" valueReference="62" description="end-effector yaw (about z), R = Rz(yaw) Ry(pitch) Rx(roll)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="ee.v[1]" valueReference="63" description="end-effector linear velocity x (world)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="ee.v[2]" valueReference="64" description="end-effector linear velocity y (world)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="ee.v[3]" valueReference="65" description="end-effector linear velocity z (world)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="ee.w[1]" valueReference="66" description="end-effector angular velocity x (world)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="ee.w[2]" valueReference="67" description="end-effector angular velocity y (world)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="ee.w[3]" valueReference="68" description="end-effector angular velocity z (world)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="manipulability" valueReference="69" description="Yoshikawa measure sqrt(det(J^T J)) of the geometric Jacobian: 0 at a singularity" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="energy.kinetic" valueReference="70" description="kinetic energy, rotors included" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.potential" valueReference="71" description="gravitational potential energy" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.dissipated" valueReference="72" description="energy dissipated by joint friction since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.input" valueReference="73" description="work done by the joint torques since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="power.input" valueReference="74" description="power of the joint torques, sum tau_i qd_i" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="joint[1].q_min" valueReference="75" description="lower end of the range of joint 1 (the stops act beyond it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-3.141592653589793"/>
    </ScalarVariable>
    <ScalarVariable name="joint[1].q_max" valueReference="76" description="upper end of the range of joint 1 (the stops act beyond it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="3.141592653589793"/>
    </ScalarVariable>
    <ScalarVariable name="joint[2].q_min" valueReference="77" description="lower end of the range of joint 2 (the stops act beyond it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-3.141592653589793"/>
    </ScalarVariable>
    <ScalarVariable name="joint[2].q_max" valueReference="78" description="upper end of the range of joint 2 (the stops act beyond it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="3.141592653589793"/>
    </ScalarVariable>
    <ScalarVariable name="joint[3].q_min" valueReference="79" description="lower end of the range of joint 3 (the stops act beyond it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-3.141592653589793"/>
    </ScalarVariable>
    <ScalarVariable name="joint[3].q_max" valueReference="80" description="upper end of the range of joint 3 (the stops act beyond it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="3.141592653589793"/>
    </ScalarVariable>
    <ScalarVariable name="stop.stiffness" valueReference="81" description="spring of the mechanical stops of the joints (torque k delta beyond [joint[i].q_min, joint[i].q_max]; off by default); 0 removes them" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="stop.damping" valueReference="82" description="Hunt-Crossley damper of the stops of the joints: torque d delta delta_dot while pressed in by delta (the stop pushes, never pulls)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad2" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="solver.method_index" valueReference="83" description="Integer twin of solver.method for masters without Enumeration support (libcosim): 0 = use solver.method; 1 dopri45, 2 rk4, 3 sdirk4, 4 rosw, 5 rosw4. Non-zero wins over a default solver.method; both set to different methods is an error at initialisation" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="state.q[1]" valueReference="84" description="joint angle" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="state.q[2]" valueReference="85" description="joint angle" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="state.q[3]" valueReference="86" description="joint angle" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="state.qd[1]" valueReference="87" description="joint rate" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="state.qd[2]" valueReference="88" description="joint rate" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="state.qd[3]" valueReference="89" description="joint rate" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="state.energy.dissipated" valueReference="90" description="friction work" causality="local" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="state.energy.input" valueReference="91" description="actuator work" causality="local" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.q[1])" valueReference="92" description="time derivative of state.q[1]" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="85"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.q[2])" valueReference="93" description="time derivative of state.q[2]" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="86"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.q[3])" valueReference="94" description="time derivative of state.q[3]" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="87"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.qd[1])" valueReference="95" description="time derivative of state.qd[1]" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="88"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.qd[2])" valueReference="96" description="time derivative of state.qd[2]" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="89"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.qd[3])" valueReference="97" description="time derivative of state.qd[3]" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="90"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.energy.dissipated)" valueReference="98" description="time derivative of state.energy.dissipated" causality="local" variability="continuous" initial="calculated">
      <Real unit="W" derivative="91"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.energy.input)" valueReference="99" description="time derivative of state.energy.input" causality="local" variability="continuous" initial="calculated">
      <Real unit="W" derivative="92"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="36" dependencies="85" dependenciesKind="dependent"/>
      <Unknown index="37" dependencies="86" dependenciesKind="dependent"/>
      <Unknown index="38" dependencies="87" dependenciesKind="dependent"/>
      <Unknown index="39" dependencies="88" dependenciesKind="dependent"/>
      <Unknown index="40" dependencies="89" dependenciesKind="dependent"/>
      <Unknown index="41" dependencies="90" dependenciesKind="dependent"/>
      <Unknown index="42" dependencies="33 34 35 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="43" dependencies="33 34 35 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="44" dependencies="33 34 35 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="45" dependencies="85 86 87" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="46" dependencies="85 86 87" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="47" dependencies="85 86 87" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="48" dependencies="85 86 87" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="49" dependencies="85 86 87" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="50" dependencies="85 86 87" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="51" dependencies="85 86 87" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="52" dependencies="85 86 87" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="53" dependencies="85 86 87" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="54" dependencies="85 86 87" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="55" dependencies="85 86 87" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="56" dependencies="85 86 87" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="57" dependencies="85 86 87" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="58" dependencies="85 86 87" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="59" dependencies="85 86 87" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="60" dependencies="85 86 87" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="61" dependencies="85 86 87" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="62" dependencies="85 86 87" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="63" dependencies="85 86 87" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="64" dependencies="85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="65" dependencies="85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="66" dependencies="85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="67" dependencies="85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="68" dependencies="85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="69" dependencies="85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="70" dependencies="86 87" dependenciesKind="dependent dependent"/>
      <Unknown index="71" dependencies="86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="72" dependencies="85 86 87" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="73" dependencies="91" dependenciesKind="dependent"/>
      <Unknown index="74" dependencies="92" dependenciesKind="dependent"/>
      <Unknown index="75" dependencies="33 34 35 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    </Outputs>
    <Derivatives>
      <Unknown index="93" dependencies="88" dependenciesKind="dependent"/>
      <Unknown index="94" dependencies="89" dependenciesKind="dependent"/>
      <Unknown index="95" dependencies="90" dependenciesKind="dependent"/>
      <Unknown index="96" dependencies="33 34 35 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="97" dependencies="33 34 35 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="98" dependencies="33 34 35 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="99" dependencies="85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="100" dependencies="33 34 35 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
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
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
