<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="ComputedTorqueQuattro" guid="{33ef09fa-ffa9-5472-9c19-de8c110ca5a9}" description="Quattro Cartesian computed-torque controller with pose feedback (the parallel-manipulator paper, eq. 53)" author="robofmu" version="0.1.0" license="MIT OR Apache-2.0" generationTool="robofmu 0.1.0" generationDateAndTime="2026-12-24T21:21:30Z" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="ComputedTorqueQuattro" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="ComputedTorqueQuattro" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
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
    <ScalarVariable name="pose.p[1]" valueReference="57" description="nacelle point t_e (world) x" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pose.p[2]" valueReference="58" description="nacelle point t_e (world) y" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pose.p[3]" valueReference="59" description="nacelle point t_e (world) z" causality="input" variability="continuous">
      <Real unit="m" start="-0.8205342140136693"/>
    </ScalarVariable>
    <ScalarVariable name="pose.theta" valueReference="60" description="nacelle yaw" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="twist.v[1]" valueReference="61" description="nacelle velocity (world) x" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="twist.v[2]" valueReference="62" description="nacelle velocity (world) y" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="twist.v[3]" valueReference="63" description="nacelle velocity (world) z" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="twist.wz" valueReference="64" description="nacelle yaw rate" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[1]" valueReference="65" description="torque command for actuator 1 (positive turns the arm down)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[2]" valueReference="66" description="torque command for actuator 2 (positive turns the arm down)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[3]" valueReference="67" description="torque command for actuator 3 (positive turns the arm down)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[4]" valueReference="68" description="torque command for actuator 4 (positive turns the arm down)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="error[1]" valueReference="69" description="tracking error e_1 = X_d - X, position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="error[2]" valueReference="70" description="tracking error e_2 = X_d - X, position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="error[3]" valueReference="71" description="tracking error e_3 = X_d - X, position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="error[4]" valueReference="72" description="tracking error e_4 = X_d - X, orientation (rotation vector, world, or yaw)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="u[1]" valueReference="73" description="auxiliary control u_1: the commanded twist rate (eq. 51)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="u[2]" valueReference="74" description="auxiliary control u_2: the commanded twist rate (eq. 51)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="u[3]" valueReference="75" description="auxiliary control u_3: the commanded twist rate (eq. 51)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="u[4]" valueReference="76" description="auxiliary control u_4: the commanded twist rate (eq. 51)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="66" dependencies="46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="67" dependencies="46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="68" dependencies="46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="69" dependencies="46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="70" dependencies="46 58" dependenciesKind="dependent dependent"/>
      <Unknown index="71" dependencies="47 59" dependenciesKind="dependent dependent"/>
      <Unknown index="72" dependencies="48 60" dependenciesKind="dependent dependent"/>
      <Unknown index="73" dependencies="49 61" dependenciesKind="dependent dependent"/>
      <Unknown index="74" dependencies="46 50 54 58 62" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="75" dependencies="47 51 55 59 63" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="76" dependencies="48 52 56 60 64" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="77" dependencies="49 53 57 61 65" dependenciesKind="dependent dependent dependent dependent dependent"/>
    </Outputs>
    <InitialUnknowns>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
