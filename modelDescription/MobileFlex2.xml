<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="MobileFlex2" guid="{b00e7ca8-94f0-569f-aebd-6461dc3259ca}" description="2 viscoelastic Timoshenko links (2 assumed modes) on a differential-drive mobile base (Korayem &amp; Shafei, Gibbs-Appell), torque-driven" author="robofmu" version="0.1.0" license="MIT OR Apache-2.0" generationTool="robofmu 0.1.0" generationDateAndTime="2026-12-25T08:17:28Z" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="MobileFlex2" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="MobileFlex2" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
    </Unit>
    <Unit name="Pa.s">
      <BaseUnit kg="1" m="-1" s="-1"/>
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
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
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
    <SimpleType name="SectionShape">
      <Enumeration>
        <Item name="solid_circle" value="1" description="solid circle of radius link[i].radius"/>
        <Item name="hollow_tube" value="2" description="circular tube, outer radius link[i].radius, inner radius link[i].inner_radius"/>
        <Item name="rectangle" value="3" description="solid rectangle, link[i].width along the link's y axis, link[i].height along z"/>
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
  <DefaultExperiment startTime="0" stopTime="5" tolerance="1e-6" stepSize="0.001"/>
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
    <ScalarVariable name="link[1].E" valueReference="7" description="Young's modulus E of link 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="0" start="70000000000"/>
    </ScalarVariable>
    <ScalarVariable name="link[1].rho" valueReference="8" description="density of link 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="0" start="2700"/>
    </ScalarVariable>
    <ScalarVariable name="link[1].length" valueReference="9" description="length L of link 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="link[1].radius" valueReference="10" description="section radius (outer radius of a tube) of link 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="link[1].inner_radius" valueReference="11" description="inner radius of a hollow_tube section of link 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.008"/>
    </ScalarVariable>
    <ScalarVariable name="link[1].width" valueReference="12" description="width along the link's y axis of a rectangle section of link 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="link[1].height" valueReference="13" description="height along the link's z axis of a rectangle section of link 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="link[1].gamma" valueReference="14" description="air damping gamma per unit length on the transverse velocities (Korayem &amp; Shafei, eq. 44) of link 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" min="0" start="0.025"/>
    </ScalarVariable>
    <ScalarVariable name="link[1].kv" valueReference="15" description="Kelvin-Voigt coefficient K_v: sigma = E eps + K_v d(eps)/dt on the bending curvature (Korayem &amp; Shafei, eq. 44), axial strain and twist (retardation time K_v/E) of link 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" min="0" start="125"/>
    </ScalarVariable>
    <ScalarVariable name="link[1].nu" valueReference="16" description="Poisson ratio of link 1: G = E/(2(1+nu)), Cowper shear factor" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-0.999" max="0.499" start="0.33"/>
    </ScalarVariable>
    <ScalarVariable name="link[1].section" valueReference="17" description="cross-section shape of link 1" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="SectionShape" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="link[1].bending_y.freq[1]" valueReference="18" description="natural frequency of bending along the link's y axis (in the plane its own joint drives) mode 1 of link 1, clamped-free, alone" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="link[1].bending_y.delta[1]" valueReference="19" description="modal coordinate of bending along the link's y axis (in the plane its own joint drives) mode 1 of link 1 (tip deflection it contributes)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="link[1].bending_y.deltad[1]" valueReference="20" description="rate of the modal coordinate of bending along the link's y axis (in the plane its own joint drives) mode 1 of link 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].E" valueReference="21" description="Young's modulus E of link 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="0" start="70000000000"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].rho" valueReference="22" description="density of link 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="0" start="2700"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].length" valueReference="23" description="length L of link 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].radius" valueReference="24" description="section radius (outer radius of a tube) of link 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].inner_radius" valueReference="25" description="inner radius of a hollow_tube section of link 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.008"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].width" valueReference="26" description="width along the link's y axis of a rectangle section of link 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].height" valueReference="27" description="height along the link's z axis of a rectangle section of link 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].gamma" valueReference="28" description="air damping gamma per unit length on the transverse velocities (Korayem &amp; Shafei, eq. 44) of link 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" min="0" start="0.025"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].kv" valueReference="29" description="Kelvin-Voigt coefficient K_v: sigma = E eps + K_v d(eps)/dt on the bending curvature (Korayem &amp; Shafei, eq. 44), axial strain and twist (retardation time K_v/E) of link 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" min="0" start="125"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].nu" valueReference="30" description="Poisson ratio of link 2: G = E/(2(1+nu)), Cowper shear factor" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-0.999" max="0.499" start="0.33"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].section" valueReference="31" description="cross-section shape of link 2" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="SectionShape" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].bending_y.freq[1]" valueReference="32" description="natural frequency of bending along the link's y axis (in the plane its own joint drives) mode 1 of link 2, clamped-free, alone" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].bending_y.delta[1]" valueReference="33" description="modal coordinate of bending along the link's y axis (in the plane its own joint drives) mode 1 of link 2 (tip deflection it contributes)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].bending_y.deltad[1]" valueReference="34" description="rate of the modal coordinate of bending along the link's y axis (in the plane its own joint drives) mode 1 of link 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="tip.mass" valueReference="35" description="point mass at the tip of the last link" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="g" valueReference="36" description="gravitational acceleration, along -z of the world" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0" start="9.80665"/>
    </ScalarVariable>
    <ScalarVariable name="platform.mass" valueReference="37" description="M_pw: mass of platform and wheels" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="platform.yaw_inertia" valueReference="38" description="I_pw: yaw inertia of platform and wheels about the vertical through G" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="platform.wheel_inertia" valueReference="39" description="I_w: inertia of each driving wheel about its axle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="platform.wheel_radius" valueReference="40" description="r_a: radius of the driving wheels" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="platform.half_track" valueReference="41" description="b: distance from A (mid-axle) to each driving wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="platform.com_offset" valueReference="42" description="d: distance from A forward to G, the centre of mass below the arm base O1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="base.height" valueReference="43" description="height of the arm base O1 above G (enters only positions and gravity)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="q0[1]" valueReference="44" description="initial angle of joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q0[2]" valueReference="45" description="initial angle of joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd0[1]" valueReference="46" description="initial rate of joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd0[2]" valueReference="47" description="initial rate of joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="base.x0" valueReference="48" description="initial x of A (world)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="base.y0" valueReference="49" description="initial y of A (world)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="base.phi0" valueReference="50" description="initial heading of the platform" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="base.v0" valueReference="51" description="initial forward speed of A" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="base.phid0" valueReference="52" description="initial yaw rate" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[1]" valueReference="53" description="motor torque at joint 1" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[2]" valueReference="54" description="motor torque at joint 2" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tauR" valueReference="55" description="torque on the right driving wheel (positive drives forward)" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tauL" valueReference="56" description="torque on the left driving wheel (positive drives forward)" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q[1]" valueReference="57" description="angle of joint 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q[2]" valueReference="58" description="angle of joint 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="qd[1]" valueReference="59" description="rate of joint 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="qd[2]" valueReference="60" description="rate of joint 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="base.x" valueReference="61" description="x of A, the mid-point of the wheel axle (world)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="base.y" valueReference="62" description="y of A (world)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="base.phi" valueReference="63" description="heading of the platform, yaw about world z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="base.v" valueReference="64" description="forward speed v_A of A (no sideways slip)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="base.phid" valueReference="65" description="yaw rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelR.angle" valueReference="66" description="angle of the right driving wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelL.angle" valueReference="67" description="angle of the left driving wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelR.rate" valueReference="68" description="rate of the right driving wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelL.rate" valueReference="69" description="rate of the left driving wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="ee.p[1]" valueReference="70" description="end-effector (deflected tip of link 2) position x (world)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ee.p[2]" valueReference="71" description="end-effector (deflected tip of link 2) position y (world)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ee.p[3]" valueReference="72" description="end-effector (deflected tip of link 2) position z (world)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ee.quat[1]" valueReference="73" description="end-effector orientation quaternion w (w &gt;= 0), deflection included" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="ee.quat[2]" valueReference="74" description="end-effector orientation quaternion x (w &gt;= 0), deflection included" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="ee.quat[3]" valueReference="75" description="end-effector orientation quaternion y (w &gt;= 0), deflection included" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="ee.quat[4]" valueReference="76" description="end-effector orientation quaternion z (w &gt;= 0), deflection included" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="ee.R[1,1]" valueReference="77" description="end-effector rotation matrix, row 1 column 1 (world from tip frame)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="ee.R[1,2]" valueReference="78" description="end-effector rotation matrix, row 1 column 2 (world from tip frame)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="ee.R[1,3]" valueReference="79" description="end-effector rotation matrix, row 1 column 3 (world from tip frame)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="ee.R[2,1]" valueReference="80" description="end-effector rotation matrix, row 2 column 1 (world from tip frame)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="ee.R[2,2]" valueReference="81" description="end-effector rotation matrix, row 2 column 2 (world from tip frame)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="ee.R[2,3]" valueReference="82" description="end-effector rotation matrix, row 2 column 3 (world from tip frame)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="ee.R[3,1]" valueReference="83" description="end-effector rotation matrix, row 3 column 1 (world from tip frame)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="ee.R[3,2]" valueReference="84" description="end-effector rotation matrix, row 3 column 2 (world from tip frame)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="ee.R[3,3]" valueReference="85" description="end-effector rotation matrix, row 3 column 3 (world from tip frame)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="ee.p_rigid[1]" valueReference="86" description="end-effector position x of the rigid counterpart (same q and platform, all delta = 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ee.p_rigid[2]" valueReference="87" description="end-effector position y of the rigid counterpart (same q and platform, all delta = 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ee.p_rigid[3]" valueReference="88" description="end-effector position z of the rigid counterpart (same q and platform, all delta = 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="energy.kinetic" valueReference="89" description="kinetic energy T of platform, wheels and links" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.potential" valueReference="90" description="potential energy V: gravity of links and tip mass (A on the ground = 0) plus strain" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.dissipated" valueReference="91" description="energy dissipated by air damping and Kelvin-Voigt since the start (integral of 2D)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.input" valueReference="92" description="work done by joint and wheel torques since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="power.input" valueReference="93" description="power of the joint and wheel torques, sum tau_i qd_i + tauR wR + tauL wL" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="joint[1].armature" valueReference="94" description="reflected rotor inertia of the motor of joint 1, on the joint's diagonal of the mass matrix (0: the paper's case)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[2].armature" valueReference="95" description="reflected rotor inertia of the motor of joint 2, on the joint's diagonal of the mass matrix (0: the paper's case)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="model.quasi_static_axial_torsion" valueReference="96" description="axial and torsional modes quasi-static: their inertia and damping neglected, their stiffness kept (the deflection follows the load; their states stay 0, their delta outputs are the solved deflection, their deltad 0); off = the paper's model" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="model.start_at_static_deflection" valueReference="97" description="the modes start at their static deflection under gravity and the load of the initial rates (modal rates 0), so that a motion begins without the ringing of an undeformed start; off = undeformed, the paper's start" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="solver.method_index" valueReference="98" description="Integer twin of solver.method for masters without Enumeration support (libcosim): 0 = use solver.method; 1 dopri45, 2 rk4, 3 sdirk4, 4 rosw, 5 rosw4. Non-zero wins over a default solver.method; both set to different methods is an error at initialisation" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="state.theta[1]" valueReference="99" description="joint angle or modal amplitude" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="state.theta[2]" valueReference="100" description="joint angle or modal amplitude" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="state.theta[3]" valueReference="101" description="joint angle or modal amplitude" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="state.theta[4]" valueReference="102" description="joint angle or modal amplitude" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="state.base.x" valueReference="103" description="x of A (world)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="state.base.y" valueReference="104" description="y of A (world)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="state.base.phi" valueReference="105" description="platform heading" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="state.wheel.angle[1]" valueReference="106" description="right, left wheel angle" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="state.wheel.angle[2]" valueReference="107" description="right, left wheel angle" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="state.u[1]" valueReference="108" description="quasi-velocity (Θ', v_A, φ')" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="state.u[2]" valueReference="109" description="quasi-velocity (Θ', v_A, φ')" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="state.u[3]" valueReference="110" description="quasi-velocity (Θ', v_A, φ')" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="state.u[4]" valueReference="111" description="quasi-velocity (Θ', v_A, φ')" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="state.u[5]" valueReference="112" description="quasi-velocity (Θ', v_A, φ')" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="state.u[6]" valueReference="113" description="quasi-velocity (Θ', v_A, φ')" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="state.energy.dissipated" valueReference="114" description="friction work" causality="local" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="state.energy.input" valueReference="115" description="actuator work" causality="local" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.theta[1])" valueReference="116" description="time derivative of state.theta[1]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="100"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.theta[2])" valueReference="117" description="time derivative of state.theta[2]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="101"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.theta[3])" valueReference="118" description="time derivative of state.theta[3]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="102"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.theta[4])" valueReference="119" description="time derivative of state.theta[4]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="103"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.base.x)" valueReference="120" description="time derivative of state.base.x" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="104"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.base.y)" valueReference="121" description="time derivative of state.base.y" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="105"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.base.phi)" valueReference="122" description="time derivative of state.base.phi" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="106"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.wheel.angle[1])" valueReference="123" description="time derivative of state.wheel.angle[1]" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="107"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.wheel.angle[2])" valueReference="124" description="time derivative of state.wheel.angle[2]" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="108"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.u[1])" valueReference="125" description="time derivative of state.u[1]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="109"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.u[2])" valueReference="126" description="time derivative of state.u[2]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="110"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.u[3])" valueReference="127" description="time derivative of state.u[3]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="111"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.u[4])" valueReference="128" description="time derivative of state.u[4]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="112"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.u[5])" valueReference="129" description="time derivative of state.u[5]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="113"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.u[6])" valueReference="130" description="time derivative of state.u[6]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="114"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.energy.dissipated)" valueReference="131" description="time derivative of state.energy.dissipated" causality="local" variability="continuous" initial="calculated">
      <Real unit="W" derivative="115"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.energy.input)" valueReference="132" description="time derivative of state.energy.input" causality="local" variability="continuous" initial="calculated">
      <Real unit="W" derivative="116"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="20" dependencies="101" dependenciesKind="dependent"/>
      <Unknown index="21" dependencies="110" dependenciesKind="dependent"/>
      <Unknown index="34" dependencies="103" dependenciesKind="dependent"/>
      <Unknown index="35" dependencies="112" dependenciesKind="dependent"/>
      <Unknown index="58" dependencies="100" dependenciesKind="dependent"/>
      <Unknown index="59" dependencies="102" dependenciesKind="dependent"/>
      <Unknown index="60" dependencies="109" dependenciesKind="dependent"/>
      <Unknown index="61" dependencies="111" dependenciesKind="dependent"/>
      <Unknown index="62" dependencies="104" dependenciesKind="dependent"/>
      <Unknown index="63" dependencies="105" dependenciesKind="dependent"/>
      <Unknown index="64" dependencies="106" dependenciesKind="dependent"/>
      <Unknown index="65" dependencies="113" dependenciesKind="dependent"/>
      <Unknown index="66" dependencies="114" dependenciesKind="dependent"/>
      <Unknown index="67" dependencies="107" dependenciesKind="dependent"/>
      <Unknown index="68" dependencies="108" dependenciesKind="dependent"/>
      <Unknown index="69" dependencies="113 114" dependenciesKind="dependent dependent"/>
      <Unknown index="70" dependencies="113 114" dependenciesKind="dependent dependent"/>
      <Unknown index="71" dependencies="100 101 102 103 104 106" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="72" dependencies="100 101 102 103 105 106" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="73" dependencies="102 103" dependenciesKind="dependent dependent"/>
      <Unknown index="74" dependencies="100 101 102 103 106" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="75" dependencies="100 101 102 103 106" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="76" dependencies="100 101 102 103 106" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="77" dependencies="100 101 102 103 106" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="78" dependencies="100 101 102 103 106" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="79" dependencies="100 101 102 103 106" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="80" dependencies="100 101 106" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="81" dependencies="100 101 102 103 106" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="82" dependencies="100 101 102 103 106" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="83" dependencies="100 101 106" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="84" dependencies="102 103" dependenciesKind="dependent dependent"/>
      <Unknown index="85" dependencies="102 103" dependenciesKind="dependent dependent"/>
      <Unknown index="86" dependencies=""/>
      <Unknown index="87" dependencies="100 102 104 106" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="88" dependencies="100 102 105 106" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="89" dependencies="102" dependenciesKind="dependent"/>
      <Unknown index="90" dependencies="100 101 102 103 109 110 111 112 113 114" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="91" dependencies="101 102 103" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="92" dependencies="115" dependenciesKind="dependent"/>
      <Unknown index="93" dependencies="116" dependenciesKind="dependent"/>
      <Unknown index="94" dependencies="54 55 56 57 109 111 113 114" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </Outputs>
    <Derivatives>
      <Unknown index="117" dependencies="109" dependenciesKind="dependent"/>
      <Unknown index="118" dependencies="110" dependenciesKind="dependent"/>
      <Unknown index="119" dependencies="111" dependenciesKind="dependent"/>
      <Unknown index="120" dependencies="112" dependenciesKind="dependent"/>
      <Unknown index="121" dependencies="106 113" dependenciesKind="dependent dependent"/>
      <Unknown index="122" dependencies="106 113" dependenciesKind="dependent dependent"/>
      <Unknown index="123" dependencies="114" dependenciesKind="dependent"/>
      <Unknown index="124" dependencies="113 114" dependenciesKind="dependent dependent"/>
      <Unknown index="125" dependencies="113 114" dependenciesKind="dependent dependent"/>
      <Unknown index="126" dependencies="54 55 56 57 100 101 102 103 109 110 111 112 113 114" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="127" dependencies="54 55 56 57 100 101 102 103 109 110 111 112 113 114" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="128" dependencies="54 55 56 57 100 101 102 103 109 110 111 112 113 114" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="129" dependencies="54 55 56 57 100 101 102 103 109 110 111 112 113 114" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="130" dependencies="54 55 56 57 100 101 102 103 109 110 111 112 113 114" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="131" dependencies="54 55 56 57 100 101 102 103 109 110 111 112 113 114" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="132" dependencies="110 112" dependenciesKind="dependent dependent"/>
      <Unknown index="133" dependencies="54 55 56 57 109 111 113 114" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
