<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="InverseDynamicsZoro1" guid="{5f1815e4-b0a3-5288-9478-138fd2b748fb}" description="inverse dynamics (recursive Newton-Euler) of ZORO-1: joint torques and their gravity part" author="robofmu" version="0.1.0" license="MIT OR Apache-2.0" generationTool="robofmu 0.1.0" generationDateAndTime="2026-12-16T22:54:58Z" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="InverseDynamicsZoro1" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="InverseDynamicsZoro1" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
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
  <TypeDefinitions>
    <SimpleType name="SolverMethod">
      <Enumeration>
        <Item name="dopri45" value="1" description="adaptive explicit Dormand-Prince 5(4), relative tolerance from fmi2SetupExperiment or solver.rel_tol"/>
        <Item name="rk4" value="2" description="fixed-step classical Runge-Kutta 4 with step solver.fixed_step"/>
        <Item name="sdirk4" value="3" description="adaptive implicit L-stable SDIRK 4(3) with a numerical Jacobian, for stiff models (many flexible modes); same tolerances as dopri45"/>
        <Item name="rosw" value="4" description="fixed-cost real time: L-stable Rosenbrock-W ROS34PW2 (order 3), numerical Jacobian once per fmi2DoStep, equal substeps of at most solver.fixed_step, no error control: the same number of evaluations in every step"/>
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
  <DefaultExperiment startTime="0" stopTime="2" tolerance="1e-6" stepSize="0.001"/>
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
    <ScalarVariable name="dh[1].alpha" valueReference="7" description="alpha_{i-1}, twist about x_{i-1} of DH row 1 (modified convention)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="dh[2].alpha" valueReference="8" description="alpha_{i-1}, twist about x_{i-1} of DH row 2 (modified convention)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="dh[3].alpha" valueReference="9" description="alpha_{i-1}, twist about x_{i-1} of DH row 3 (modified convention)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="dh[4].alpha" valueReference="10" description="alpha_{i-1}, twist about x_{i-1} of DH row 4 (modified convention)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="dh[5].alpha" valueReference="11" description="alpha_{i-1}, twist about x_{i-1} of DH row 5 (modified convention)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="dh[6].alpha" valueReference="12" description="alpha_{i-1}, twist about x_{i-1} of DH row 6 (modified convention)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="dh[1].a" valueReference="13" description="a_{i-1}, distance along x_{i-1} of DH row 1 (modified convention)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="dh[2].a" valueReference="14" description="a_{i-1}, distance along x_{i-1} of DH row 2 (modified convention)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="dh[3].a" valueReference="15" description="a_{i-1}, distance along x_{i-1} of DH row 3 (modified convention)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.19"/>
    </ScalarVariable>
    <ScalarVariable name="dh[4].a" valueReference="16" description="a_{i-1}, distance along x_{i-1} of DH row 4 (modified convention)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="dh[5].a" valueReference="17" description="a_{i-1}, distance along x_{i-1} of DH row 5 (modified convention)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="dh[6].a" valueReference="18" description="a_{i-1}, distance along x_{i-1} of DH row 6 (modified convention)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="dh[1].d" valueReference="19" description="d_i, offset along z_i of DH row 1 (modified convention)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.32"/>
    </ScalarVariable>
    <ScalarVariable name="dh[2].d" valueReference="20" description="d_i, offset along z_i of DH row 2 (modified convention)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="dh[3].d" valueReference="21" description="d_i, offset along z_i of DH row 3 (modified convention)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="dh[4].d" valueReference="22" description="d_i, offset along z_i of DH row 4 (modified convention)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.23"/>
    </ScalarVariable>
    <ScalarVariable name="dh[5].d" valueReference="23" description="d_i, offset along z_i of DH row 5 (modified convention)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="dh[6].d" valueReference="24" description="d_i, offset along z_i of DH row 6 (modified convention)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.11"/>
    </ScalarVariable>
    <ScalarVariable name="dh[1].theta_offset" valueReference="25" description="constant added to q_i in theta_i of DH row 1 (modified convention)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="dh[2].theta_offset" valueReference="26" description="constant added to q_i in theta_i of DH row 2 (modified convention)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="dh[3].theta_offset" valueReference="27" description="constant added to q_i in theta_i of DH row 3 (modified convention)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="dh[4].theta_offset" valueReference="28" description="constant added to q_i in theta_i of DH row 4 (modified convention)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="dh[5].theta_offset" valueReference="29" description="constant added to q_i in theta_i of DH row 5 (modified convention)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="dh[6].theta_offset" valueReference="30" description="constant added to q_i in theta_i of DH row 6 (modified convention)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[1].mass" valueReference="31" description="mass of link 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].mass" valueReference="32" description="mass of link 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="1.6"/>
    </ScalarVariable>
    <ScalarVariable name="link[3].mass" valueReference="33" description="mass of link 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="1.2"/>
    </ScalarVariable>
    <ScalarVariable name="link[4].mass" valueReference="34" description="mass of link 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="0.8"/>
    </ScalarVariable>
    <ScalarVariable name="link[5].mass" valueReference="35" description="mass of link 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="link[6].mass" valueReference="36" description="mass of link 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="link[1].com[1]" valueReference="37" description="centre of mass of link 1, x in link frame 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[1].com[2]" valueReference="38" description="centre of mass of link 1, y in link frame 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[1].com[3]" valueReference="39" description="centre of mass of link 1, z in link frame 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-0.06"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].com[1]" valueReference="40" description="centre of mass of link 2, x in link frame 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.095"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].com[2]" valueReference="41" description="centre of mass of link 2, y in link frame 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].com[3]" valueReference="42" description="centre of mass of link 2, z in link frame 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[3].com[1]" valueReference="43" description="centre of mass of link 3, x in link frame 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[3].com[2]" valueReference="44" description="centre of mass of link 3, y in link frame 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.045"/>
    </ScalarVariable>
    <ScalarVariable name="link[3].com[3]" valueReference="45" description="centre of mass of link 3, z in link frame 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[4].com[1]" valueReference="46" description="centre of mass of link 4, x in link frame 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[4].com[2]" valueReference="47" description="centre of mass of link 4, y in link frame 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[4].com[3]" valueReference="48" description="centre of mass of link 4, z in link frame 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-0.045"/>
    </ScalarVariable>
    <ScalarVariable name="link[5].com[1]" valueReference="49" description="centre of mass of link 5, x in link frame 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[5].com[2]" valueReference="50" description="centre of mass of link 5, y in link frame 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[5].com[3]" valueReference="51" description="centre of mass of link 5, z in link frame 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[6].com[1]" valueReference="52" description="centre of mass of link 6, x in link frame 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[6].com[2]" valueReference="53" description="centre of mass of link 6, y in link frame 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[6].com[3]" valueReference="54" description="centre of mass of link 6, z in link frame 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-0.055"/>
    </ScalarVariable>
    <ScalarVariable name="link[1].inertia[1]" valueReference="55" description="inertia Ixx of link 1 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="link[1].inertia[2]" valueReference="56" description="inertia Iyy of link 1 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="link[1].inertia[3]" valueReference="57" description="inertia Izz of link 1 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.006"/>
    </ScalarVariable>
    <ScalarVariable name="link[1].inertia[4]" valueReference="58" description="inertia Ixy of link 1 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[1].inertia[5]" valueReference="59" description="inertia Ixz of link 1 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[1].inertia[6]" valueReference="60" description="inertia Iyz of link 1 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].inertia[1]" valueReference="61" description="inertia Ixx of link 2 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.0008"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].inertia[2]" valueReference="62" description="inertia Iyy of link 2 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.0052"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].inertia[3]" valueReference="63" description="inertia Izz of link 2 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.0052"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].inertia[4]" valueReference="64" description="inertia Ixy of link 2 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].inertia[5]" valueReference="65" description="inertia Ixz of link 2 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].inertia[6]" valueReference="66" description="inertia Iyz of link 2 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[3].inertia[1]" valueReference="67" description="inertia Ixx of link 3 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.002"/>
    </ScalarVariable>
    <ScalarVariable name="link[3].inertia[2]" valueReference="68" description="inertia Iyy of link 3 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="link[3].inertia[3]" valueReference="69" description="inertia Izz of link 3 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.002"/>
    </ScalarVariable>
    <ScalarVariable name="link[3].inertia[4]" valueReference="70" description="inertia Ixy of link 3 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[3].inertia[5]" valueReference="71" description="inertia Ixz of link 3 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[3].inertia[6]" valueReference="72" description="inertia Iyz of link 3 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[4].inertia[1]" valueReference="73" description="inertia Ixx of link 4 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.0012"/>
    </ScalarVariable>
    <ScalarVariable name="link[4].inertia[2]" valueReference="74" description="inertia Iyy of link 4 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.0012"/>
    </ScalarVariable>
    <ScalarVariable name="link[4].inertia[3]" valueReference="75" description="inertia Izz of link 4 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.0004"/>
    </ScalarVariable>
    <ScalarVariable name="link[4].inertia[4]" valueReference="76" description="inertia Ixy of link 4 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[4].inertia[5]" valueReference="77" description="inertia Ixz of link 4 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[4].inertia[6]" valueReference="78" description="inertia Iyz of link 4 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[5].inertia[1]" valueReference="79" description="inertia Ixx of link 5 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.0002"/>
    </ScalarVariable>
    <ScalarVariable name="link[5].inertia[2]" valueReference="80" description="inertia Iyy of link 5 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.0002"/>
    </ScalarVariable>
    <ScalarVariable name="link[5].inertia[3]" valueReference="81" description="inertia Izz of link 5 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.0002"/>
    </ScalarVariable>
    <ScalarVariable name="link[5].inertia[4]" valueReference="82" description="inertia Ixy of link 5 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[5].inertia[5]" valueReference="83" description="inertia Ixz of link 5 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[5].inertia[6]" valueReference="84" description="inertia Iyz of link 5 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[6].inertia[1]" valueReference="85" description="inertia Ixx of link 6 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.0004"/>
    </ScalarVariable>
    <ScalarVariable name="link[6].inertia[2]" valueReference="86" description="inertia Iyy of link 6 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.0004"/>
    </ScalarVariable>
    <ScalarVariable name="link[6].inertia[3]" valueReference="87" description="inertia Izz of link 6 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="link[6].inertia[4]" valueReference="88" description="inertia Ixy of link 6 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[6].inertia[5]" valueReference="89" description="inertia Ixz of link 6 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[6].inertia[6]" valueReference="90" description="inertia Iyz of link 6 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="payload.mass" valueReference="91" description="point mass at the origin of the last frame (end effector)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="g" valueReference="92" description="gravitational acceleration, along -z of the base frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0" start="9.80665"/>
    </ScalarVariable>
    <ScalarVariable name="joint[1].viscous" valueReference="93" description="viscous friction coefficient of joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[2].viscous" valueReference="94" description="viscous friction coefficient of joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[3].viscous" valueReference="95" description="viscous friction coefficient of joint 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[4].viscous" valueReference="96" description="viscous friction coefficient of joint 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[5].viscous" valueReference="97" description="viscous friction coefficient of joint 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[6].viscous" valueReference="98" description="viscous friction coefficient of joint 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[1].coulomb" valueReference="99" description="Coulomb friction torque (tanh-regularised) of joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[2].coulomb" valueReference="100" description="Coulomb friction torque (tanh-regularised) of joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[3].coulomb" valueReference="101" description="Coulomb friction torque (tanh-regularised) of joint 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[4].coulomb" valueReference="102" description="Coulomb friction torque (tanh-regularised) of joint 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[5].coulomb" valueReference="103" description="Coulomb friction torque (tanh-regularised) of joint 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[6].coulomb" valueReference="104" description="Coulomb friction torque (tanh-regularised) of joint 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[1].armature" valueReference="105" description="rotor inertia reflected to the joint of joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[2].armature" valueReference="106" description="rotor inertia reflected to the joint of joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[3].armature" valueReference="107" description="rotor inertia reflected to the joint of joint 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[4].armature" valueReference="108" description="rotor inertia reflected to the joint of joint 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[5].armature" valueReference="109" description="rotor inertia reflected to the joint of joint 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[6].armature" valueReference="110" description="rotor inertia reflected to the joint of joint 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q[1]" valueReference="111" description="angle of joint 1" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q[2]" valueReference="112" description="angle of joint 2" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q[3]" valueReference="113" description="angle of joint 3" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q[4]" valueReference="114" description="angle of joint 4" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q[5]" valueReference="115" description="angle of joint 5" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q[6]" valueReference="116" description="angle of joint 6" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd[1]" valueReference="117" description="rate of joint 1" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd[2]" valueReference="118" description="rate of joint 2" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd[3]" valueReference="119" description="rate of joint 3" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd[4]" valueReference="120" description="rate of joint 4" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd[5]" valueReference="121" description="rate of joint 5" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd[6]" valueReference="122" description="rate of joint 6" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qdd[1]" valueReference="123" description="acceleration of joint 1" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qdd[2]" valueReference="124" description="acceleration of joint 2" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qdd[3]" valueReference="125" description="acceleration of joint 3" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qdd[4]" valueReference="126" description="acceleration of joint 4" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qdd[5]" valueReference="127" description="acceleration of joint 5" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qdd[6]" valueReference="128" description="acceleration of joint 6" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[1]" valueReference="129" description="torque of joint 1 that produces qdd at (q, qd): M(q) qdd + h(q, qd), friction included" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[2]" valueReference="130" description="torque of joint 2 that produces qdd at (q, qd): M(q) qdd + h(q, qd), friction included" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[3]" valueReference="131" description="torque of joint 3 that produces qdd at (q, qd): M(q) qdd + h(q, qd), friction included" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[4]" valueReference="132" description="torque of joint 4 that produces qdd at (q, qd): M(q) qdd + h(q, qd), friction included" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[5]" valueReference="133" description="torque of joint 5 that produces qdd at (q, qd): M(q) qdd + h(q, qd), friction included" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[6]" valueReference="134" description="torque of joint 6 that produces qdd at (q, qd): M(q) qdd + h(q, qd), friction included" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_gravity[1]" valueReference="135" description="gravity part g(q) of the torque of joint 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_gravity[2]" valueReference="136" description="gravity part g(q) of the torque of joint 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_gravity[3]" valueReference="137" description="gravity part g(q) of the torque of joint 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_gravity[4]" valueReference="138" description="gravity part g(q) of the torque of joint 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_gravity[5]" valueReference="139" description="gravity part g(q) of the torque of joint 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_gravity[6]" valueReference="140" description="gravity part g(q) of the torque of joint 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="solver.method_index" valueReference="141" description="Integer twin of solver.method for masters without Enumeration support (libcosim): 0 = use solver.method; 1 dopri45, 2 rk4, 3 sdirk4, 4 rosw. Non-zero wins over a default solver.method; both set to different methods is an error at initialisation" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="4" start="0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="130" dependencies="112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="131" dependencies="112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="132" dependencies="112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="133" dependencies="112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="134" dependencies="112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="135" dependencies="112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="136" dependencies="112 113 114 115 116 117" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="137" dependencies="112 113 114 115 116 117" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="138" dependencies="112 113 114 115 116 117" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="139" dependencies="112 113 114 115 116 117" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="140" dependencies="112 113 114 115 116 117" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="141" dependencies="112 113 114 115 116 117" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    </Outputs>
    <InitialUnknowns>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
