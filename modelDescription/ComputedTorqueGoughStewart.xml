<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="ComputedTorqueGoughStewart" guid="{2be7f510-54b9-5507-88dd-a8cee9d0e287}" description="Gough-Stewart Cartesian computed-torque controller with pose feedback (the parallel-manipulator paper, eq. 53)" author="robofmu" version="0.1.0" license="MIT OR Apache-2.0" generationTool="robofmu 0.1.0" generationDateAndTime="2026-12-24T21:21:30Z" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="ComputedTorqueGoughStewart" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="ComputedTorqueGoughStewart" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
    <ScalarVariable name="pose.p[1]" valueReference="75" description="platform position (world) x" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pose.p[2]" valueReference="76" description="platform position (world) y" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pose.p[3]" valueReference="77" description="platform position (world) z" causality="input" variability="continuous">
      <Real unit="m" start="0.6"/>
    </ScalarVariable>
    <ScalarVariable name="pose.quat[1]" valueReference="78" description="platform orientation quaternion (platform to world) w" causality="input" variability="continuous">
      <Real unit="1" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="pose.quat[2]" valueReference="79" description="platform orientation quaternion (platform to world) x" causality="input" variability="continuous">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pose.quat[3]" valueReference="80" description="platform orientation quaternion (platform to world) y" causality="input" variability="continuous">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pose.quat[4]" valueReference="81" description="platform orientation quaternion (platform to world) z" causality="input" variability="continuous">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="twist.v[1]" valueReference="82" description="platform velocity (world) x" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="twist.v[2]" valueReference="83" description="platform velocity (world) y" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="twist.v[3]" valueReference="84" description="platform velocity (world) z" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="twist.w[1]" valueReference="85" description="platform angular velocity (world) x" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="twist.w[2]" valueReference="86" description="platform angular velocity (world) y" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="twist.w[3]" valueReference="87" description="platform angular velocity (world) z" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="f[1]" valueReference="88" description="force command for prismatic actuator 1 (positive extends)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="f[2]" valueReference="89" description="force command for prismatic actuator 2 (positive extends)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="f[3]" valueReference="90" description="force command for prismatic actuator 3 (positive extends)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="f[4]" valueReference="91" description="force command for prismatic actuator 4 (positive extends)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="f[5]" valueReference="92" description="force command for prismatic actuator 5 (positive extends)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="f[6]" valueReference="93" description="force command for prismatic actuator 6 (positive extends)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="error[1]" valueReference="94" description="tracking error e_1 = X_d - X, position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="error[2]" valueReference="95" description="tracking error e_2 = X_d - X, position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="error[3]" valueReference="96" description="tracking error e_3 = X_d - X, position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="error[4]" valueReference="97" description="tracking error e_4 = X_d - X, orientation (rotation vector, world, or yaw)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="error[5]" valueReference="98" description="tracking error e_5 = X_d - X, orientation (rotation vector, world, or yaw)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="error[6]" valueReference="99" description="tracking error e_6 = X_d - X, orientation (rotation vector, world, or yaw)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="u[1]" valueReference="100" description="auxiliary control u_1: the commanded twist rate (eq. 51)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="u[2]" valueReference="101" description="auxiliary control u_2: the commanded twist rate (eq. 51)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="u[3]" valueReference="102" description="auxiliary control u_3: the commanded twist rate (eq. 51)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="u[4]" valueReference="103" description="auxiliary control u_4: the commanded twist rate (eq. 51)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="u[5]" valueReference="104" description="auxiliary control u_5: the commanded twist rate (eq. 51)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="u[6]" valueReference="105" description="auxiliary control u_6: the commanded twist rate (eq. 51)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="89" dependencies="58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="90" dependencies="58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="91" dependencies="58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="92" dependencies="58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="93" dependencies="58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="94" dependencies="58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="95" dependencies="58 76" dependenciesKind="dependent dependent"/>
      <Unknown index="96" dependencies="59 77" dependenciesKind="dependent dependent"/>
      <Unknown index="97" dependencies="60 78" dependenciesKind="dependent dependent"/>
      <Unknown index="98" dependencies="61 62 63 79 80 81 82" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="99" dependencies="61 62 63 79 80 81 82" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="100" dependencies="61 62 63 79 80 81 82" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="101" dependencies="58 64 70 76 83" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="102" dependencies="59 65 71 77 84" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="103" dependencies="60 66 72 78 85" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="104" dependencies="61 62 63 67 68 69 73 74 79 80 81 82 86" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="105" dependencies="61 62 63 67 68 69 73 74 79 80 81 82 87" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="106" dependencies="61 62 63 67 68 69 73 75 79 80 81 82 88" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </Outputs>
    <InitialUnknowns>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
