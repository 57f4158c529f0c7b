<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="SensorCTQuattro" guid="{127ddd9a-83d1-5d73-9fad-84aee9508af1}" description="Quattro sensor-based computed torque on forearm directions and arm angles (the parallel-manipulator paper, eqs. 54, 56)" author="robofmu" version="0.1.0" license="MIT OR Apache-2.0" generationTool="robofmu 0.1.0" generationDateAndTime="2026-12-24T21:27:20Z" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="SensorCTQuattro" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="SensorCTQuattro" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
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
    <ScalarVariable name="base.radius" valueReference="1" description="radius Rb of the circle of actuator pivots P_i" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.275"/>
    </ScalarVariable>
    <ScalarVariable name="base.angle[1]" valueReference="2" description="polar angle psi_1 of pivot P_1 = Rb (cos psi, sin psi, 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="5.497787143782138"/>
    </ScalarVariable>
    <ScalarVariable name="base.angle[2]" valueReference="3" description="polar angle psi_2 of pivot P_2 = Rb (cos psi, sin psi, 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.7853981633974483"/>
    </ScalarVariable>
    <ScalarVariable name="base.angle[3]" valueReference="4" description="polar angle psi_3 of pivot P_3 = Rb (cos psi, sin psi, 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="2.356194490192345"/>
    </ScalarVariable>
    <ScalarVariable name="base.angle[4]" valueReference="5" description="polar angle psi_4 of pivot P_4 = Rb (cos psi, sin psi, 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="3.9269908169872414"/>
    </ScalarVariable>
    <ScalarVariable name="arm.length" valueReference="6" description="arm length l (pivot to elbow)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.375"/>
    </ScalarVariable>
    <ScalarVariable name="forearm.length" valueReference="7" description="forearm (parallelogram) length L" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.825"/>
    </ScalarVariable>
    <ScalarVariable name="nacelle.h" valueReference="8" description="distance h between the rotating nacelle joints along x_e" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="nacelle.w" valueReference="9" description="lateral offset w of the nacelle joints, c_i = (0, s_i w, 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="arm.mass" valueReference="10" description="arm mass, centre at l/2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="1.2"/>
    </ScalarVariable>
    <ScalarVariable name="arm.inertia" valueReference="11" description="arm inertia about its centre, about the actuator axis direction" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.015"/>
    </ScalarVariable>
    <ScalarVariable name="forearm.mass" valueReference="12" description="forearm mass (both bars), centre at L/2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="forearm.inertia" valueReference="13" description="transverse inertia of the forearm about its centre" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.023"/>
    </ScalarVariable>
    <ScalarVariable name="nacelle.mass" valueReference="14" description="translating nacelle mass at t_e" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="nacelle.inertia" valueReference="15" description="inertia of the rotating nacelle parts about z (lumped eqs. 29-30, 49)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.002"/>
    </ScalarVariable>
    <ScalarVariable name="payload.mass" valueReference="16" description="payload, a point mass at t_e" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="g" valueReference="17" description="gravitational acceleration, along -z of the world frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0" start="9.80665"/>
    </ScalarVariable>
    <ScalarVariable name="joint[1].armature" valueReference="18" description="rotor inertia reflected of actuator 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[2].armature" valueReference="19" description="rotor inertia reflected of actuator 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[3].armature" valueReference="20" description="rotor inertia reflected of actuator 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[4].armature" valueReference="21" description="rotor inertia reflected of actuator 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[1].viscous" valueReference="22" description="viscous friction coefficient of actuator 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[2].viscous" valueReference="23" description="viscous friction coefficient of actuator 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[3].viscous" valueReference="24" description="viscous friction coefficient of actuator 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[4].viscous" valueReference="25" description="viscous friction coefficient of actuator 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[1].coulomb" valueReference="26" description="Coulomb friction torque, c tanh(qd / friction_velocity), of actuator 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[2].coulomb" valueReference="27" description="Coulomb friction torque, c tanh(qd / friction_velocity), of actuator 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[3].coulomb" valueReference="28" description="Coulomb friction torque, c tanh(qd / friction_velocity), of actuator 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[4].coulomb" valueReference="29" description="Coulomb friction torque, c tanh(qd / friction_velocity), of actuator 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="friction_velocity" valueReference="30" description="joint rate at which Coulomb friction reaches tanh(1) = 76 % of its value" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="1e-12" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].elbow" valueReference="31" description="inverse kinematic branch of leg 1" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="ElbowBranch" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].elbow" valueReference="32" description="inverse kinematic branch of leg 2" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="ElbowBranch" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].elbow" valueReference="33" description="inverse kinematic branch of leg 3" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="ElbowBranch" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="leg[4].elbow" valueReference="34" description="inverse kinematic branch of leg 4" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="ElbowBranch" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="singularity.serial_tol" valueReference="35" description="a leg is singular (the parallel-manipulator paper, eq. 38, fmi2Discard) when |y_p . x_a| falls below this" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="singularity.parallel_tol" valueReference="36" description="the mechanism is singular (fmi2Discard) when |det| of the leg direction matrix falls below this" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="gain.omega[1]" valueReference="37" description="natural frequency of the closed loop on Cartesian coordinate 1 (kp = omega^2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="gain.omega[2]" valueReference="38" description="natural frequency of the closed loop on Cartesian coordinate 2 (kp = omega^2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="gain.omega[3]" valueReference="39" description="natural frequency of the closed loop on Cartesian coordinate 3 (kp = omega^2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="gain.omega[4]" valueReference="40" description="natural frequency of the closed loop on Cartesian coordinate 4 (kp = omega^2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="gain.zeta[1]" valueReference="41" description="damping ratio on Cartesian coordinate 1 (kd = 2 zeta omega)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="gain.zeta[2]" valueReference="42" description="damping ratio on Cartesian coordinate 2 (kd = 2 zeta omega)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="gain.zeta[3]" valueReference="43" description="damping ratio on Cartesian coordinate 3 (kd = 2 zeta omega)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="gain.zeta[4]" valueReference="44" description="damping ratio on Cartesian coordinate 4 (kd = 2 zeta omega)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="ref.p[1]" valueReference="45" description="desired nacelle point x" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="ref.p[2]" valueReference="46" description="desired nacelle point y" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="ref.p[3]" valueReference="47" description="desired nacelle point z" causality="input" variability="continuous">
      <Real unit="m" start="-0.8205342140136693"/>
    </ScalarVariable>
    <ScalarVariable name="ref.theta" valueReference="48" description="desired nacelle yaw" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="ref.pd[1]" valueReference="49" description="rate of the desired nacelle point x" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="ref.pd[2]" valueReference="50" description="rate of the desired nacelle point y" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="ref.pd[3]" valueReference="51" description="rate of the desired nacelle point z" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="ref.thetad" valueReference="52" description="rate of the desired nacelle yaw" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="ref.pdd[1]" valueReference="53" description="second rate of the desired nacelle point x" causality="input" variability="continuous">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="ref.pdd[2]" valueReference="54" description="second rate of the desired nacelle point y" causality="input" variability="continuous">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="ref.pdd[3]" valueReference="55" description="second rate of the desired nacelle point z" causality="input" variability="continuous">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="ref.thetadd" valueReference="56" description="second rate of the desired nacelle yaw" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q[1]" valueReference="57" description="angle q_1 of actuated arm 1 (0 horizontal, positive down)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.5235987755982988"/>
    </ScalarVariable>
    <ScalarVariable name="q[2]" valueReference="58" description="angle q_2 of actuated arm 2 (0 horizontal, positive down)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.5235987755982988"/>
    </ScalarVariable>
    <ScalarVariable name="q[3]" valueReference="59" description="angle q_3 of actuated arm 3 (0 horizontal, positive down)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.5235987755982988"/>
    </ScalarVariable>
    <ScalarVariable name="q[4]" valueReference="60" description="angle q_4 of actuated arm 4 (0 horizontal, positive down)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.5235987755982989"/>
    </ScalarVariable>
    <ScalarVariable name="qd[1]" valueReference="61" description="rate of arm 1" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd[2]" valueReference="62" description="rate of arm 2" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd[3]" valueReference="63" description="rate of arm 3" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd[4]" valueReference="64" description="rate of arm 4" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="forearm[1].x[1]" valueReference="65" description="unit direction x_a1 of forearm 1 (elbow to nacelle, world), x" causality="input" variability="continuous">
      <Real unit="1" start="-0.4534473069239072"/>
    </ScalarVariable>
    <ScalarVariable name="forearm[1].x[2]" valueReference="66" description="unit direction x_a1 of forearm 1 (elbow to nacelle, world), y" causality="input" variability="continuous">
      <Real unit="1" start="0.4534473069239074"/>
    </ScalarVariable>
    <ScalarVariable name="forearm[1].x[3]" valueReference="67" description="unit direction x_a1 of forearm 1 (elbow to nacelle, world), z" causality="input" variability="continuous">
      <Real unit="1" start="-0.7673141988044477"/>
    </ScalarVariable>
    <ScalarVariable name="forearm[2].x[1]" valueReference="68" description="unit direction x_a2 of forearm 2 (elbow to nacelle, world), x" causality="input" variability="continuous">
      <Real unit="1" start="-0.45344730692390733"/>
    </ScalarVariable>
    <ScalarVariable name="forearm[2].x[2]" valueReference="69" description="unit direction x_a2 of forearm 2 (elbow to nacelle, world), y" causality="input" variability="continuous">
      <Real unit="1" start="-0.4534473069239073"/>
    </ScalarVariable>
    <ScalarVariable name="forearm[2].x[3]" valueReference="70" description="unit direction x_a2 of forearm 2 (elbow to nacelle, world), z" causality="input" variability="continuous">
      <Real unit="1" start="-0.7673141988044477"/>
    </ScalarVariable>
    <ScalarVariable name="forearm[3].x[1]" valueReference="71" description="unit direction x_a3 of forearm 3 (elbow to nacelle, world), x" causality="input" variability="continuous">
      <Real unit="1" start="0.4534473069239073"/>
    </ScalarVariable>
    <ScalarVariable name="forearm[3].x[2]" valueReference="72" description="unit direction x_a3 of forearm 3 (elbow to nacelle, world), y" causality="input" variability="continuous">
      <Real unit="1" start="-0.45344730692390733"/>
    </ScalarVariable>
    <ScalarVariable name="forearm[3].x[3]" valueReference="73" description="unit direction x_a3 of forearm 3 (elbow to nacelle, world), z" causality="input" variability="continuous">
      <Real unit="1" start="-0.7673141988044477"/>
    </ScalarVariable>
    <ScalarVariable name="forearm[4].x[1]" valueReference="74" description="unit direction x_a4 of forearm 4 (elbow to nacelle, world), x" causality="input" variability="continuous">
      <Real unit="1" start="0.4534473069239074"/>
    </ScalarVariable>
    <ScalarVariable name="forearm[4].x[2]" valueReference="75" description="unit direction x_a4 of forearm 4 (elbow to nacelle, world), y" causality="input" variability="continuous">
      <Real unit="1" start="0.4534473069239073"/>
    </ScalarVariable>
    <ScalarVariable name="forearm[4].x[3]" valueReference="76" description="unit direction x_a4 of forearm 4 (elbow to nacelle, world), z" causality="input" variability="continuous">
      <Real unit="1" start="-0.7673141988044477"/>
    </ScalarVariable>
    <ScalarVariable name="forearm[1].xd[1]" valueReference="77" description="rate of the direction of forearm 1 (the parallel-manipulator paper, eq. 39), x" causality="input" variability="continuous">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="forearm[1].xd[2]" valueReference="78" description="rate of the direction of forearm 1 (the parallel-manipulator paper, eq. 39), y" causality="input" variability="continuous">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="forearm[1].xd[3]" valueReference="79" description="rate of the direction of forearm 1 (the parallel-manipulator paper, eq. 39), z" causality="input" variability="continuous">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="forearm[2].xd[1]" valueReference="80" description="rate of the direction of forearm 2 (the parallel-manipulator paper, eq. 39), x" causality="input" variability="continuous">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="forearm[2].xd[2]" valueReference="81" description="rate of the direction of forearm 2 (the parallel-manipulator paper, eq. 39), y" causality="input" variability="continuous">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="forearm[2].xd[3]" valueReference="82" description="rate of the direction of forearm 2 (the parallel-manipulator paper, eq. 39), z" causality="input" variability="continuous">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="forearm[3].xd[1]" valueReference="83" description="rate of the direction of forearm 3 (the parallel-manipulator paper, eq. 39), x" causality="input" variability="continuous">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="forearm[3].xd[2]" valueReference="84" description="rate of the direction of forearm 3 (the parallel-manipulator paper, eq. 39), y" causality="input" variability="continuous">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="forearm[3].xd[3]" valueReference="85" description="rate of the direction of forearm 3 (the parallel-manipulator paper, eq. 39), z" causality="input" variability="continuous">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="forearm[4].xd[1]" valueReference="86" description="rate of the direction of forearm 4 (the parallel-manipulator paper, eq. 39), x" causality="input" variability="continuous">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="forearm[4].xd[2]" valueReference="87" description="rate of the direction of forearm 4 (the parallel-manipulator paper, eq. 39), y" causality="input" variability="continuous">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="forearm[4].xd[3]" valueReference="88" description="rate of the direction of forearm 4 (the parallel-manipulator paper, eq. 39), z" causality="input" variability="continuous">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="est.pose.p[1]" valueReference="89" description="nacelle point t_e (world) x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="est.pose.p[2]" valueReference="90" description="nacelle point t_e (world) y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="est.pose.p[3]" valueReference="91" description="nacelle point t_e (world) z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="est.pose.theta" valueReference="92" description="nacelle yaw" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="est.twist.v[1]" valueReference="93" description="nacelle velocity (world) x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="est.twist.v[2]" valueReference="94" description="nacelle velocity (world) y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="est.twist.v[3]" valueReference="95" description="nacelle velocity (world) z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="est.twist.wz" valueReference="96" description="nacelle yaw rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="tau[1]" valueReference="97" description="torque command for actuator 1 (positive turns the arm down)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[2]" valueReference="98" description="torque command for actuator 2 (positive turns the arm down)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[3]" valueReference="99" description="torque command for actuator 3 (positive turns the arm down)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[4]" valueReference="100" description="torque command for actuator 4 (positive turns the arm down)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="error[1]" valueReference="101" description="tracking error e_1 = X_d - X, position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="error[2]" valueReference="102" description="tracking error e_2 = X_d - X, position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="error[3]" valueReference="103" description="tracking error e_3 = X_d - X, position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="error[4]" valueReference="104" description="tracking error e_4 = X_d - X, orientation (rotation vector, world, or yaw)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="u[1]" valueReference="105" description="auxiliary control u_1: the commanded twist rate (eq. 51)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="u[2]" valueReference="106" description="auxiliary control u_2: the commanded twist rate (eq. 51)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="u[3]" valueReference="107" description="auxiliary control u_3: the commanded twist rate (eq. 51)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="u[4]" valueReference="108" description="auxiliary control u_4: the commanded twist rate (eq. 51)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="90" dependencies="58 59 60 61 66 67 68 69 70 71 72 73 74 75 76 77" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="91" dependencies="58 59 60 61 66 67 68 69 70 71 72 73 74 75 76 77" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="92" dependencies="58 59 60 61 66 67 68 69 70 71 72 73 74 75 76 77" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="93" dependencies="58 59 60 61 66 67 68 69 70 71 72 73 74 75 76 77" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="94" dependencies="58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="95" dependencies="58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="96" dependencies="58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="97" dependencies="58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="98" dependencies="46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="99" dependencies="46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="100" dependencies="46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="101" dependencies="46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="102" dependencies="46 58 59 60 61 66 67 68 69 70 71 72 73 74 75 76 77" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="103" dependencies="47 58 59 60 61 66 67 68 69 70 71 72 73 74 75 76 77" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="104" dependencies="48 58 59 60 61 66 67 68 69 70 71 72 73 74 75 76 77" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="105" dependencies="49 58 59 60 61 66 67 68 69 70 71 72 73 74 75 76 77" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="106" dependencies="46 50 54 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="107" dependencies="47 51 55 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="108" dependencies="48 52 56 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="109" dependencies="49 53 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </Outputs>
    <InitialUnknowns>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
