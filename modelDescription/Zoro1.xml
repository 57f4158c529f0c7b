<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Zoro1" guid="{7bf9e401-f62b-5954-9d89-2fdd05d38707}" description="ZORO-1 6-DOF serial arm, modified DH (the ZORO-1 paper), torque-driven" author="robofmu" version="0.1.0" license="MIT OR Apache-2.0" generationTool="robofmu 0.1.0" generationDateAndTime="2026-12-25T08:17:28Z" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="Zoro1" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="Zoro1" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
    <ScalarVariable name="q0[1]" valueReference="111" description="initial angle of joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q0[2]" valueReference="112" description="initial angle of joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q0[3]" valueReference="113" description="initial angle of joint 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q0[4]" valueReference="114" description="initial angle of joint 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q0[5]" valueReference="115" description="initial angle of joint 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q0[6]" valueReference="116" description="initial angle of joint 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd0[1]" valueReference="117" description="initial rate of joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd0[2]" valueReference="118" description="initial rate of joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd0[3]" valueReference="119" description="initial rate of joint 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd0[4]" valueReference="120" description="initial rate of joint 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd0[5]" valueReference="121" description="initial rate of joint 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd0[6]" valueReference="122" description="initial rate of joint 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[1]" valueReference="123" description="motor torque at joint 1" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[2]" valueReference="124" description="motor torque at joint 2" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[3]" valueReference="125" description="motor torque at joint 3" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[4]" valueReference="126" description="motor torque at joint 4" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[5]" valueReference="127" description="motor torque at joint 5" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[6]" valueReference="128" description="motor torque at joint 6" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q[1]" valueReference="129" description="angle of joint 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q[2]" valueReference="130" description="angle of joint 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q[3]" valueReference="131" description="angle of joint 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q[4]" valueReference="132" description="angle of joint 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q[5]" valueReference="133" description="angle of joint 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q[6]" valueReference="134" description="angle of joint 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="qd[1]" valueReference="135" description="rate of joint 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="qd[2]" valueReference="136" description="rate of joint 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="qd[3]" valueReference="137" description="rate of joint 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="qd[4]" valueReference="138" description="rate of joint 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="qd[5]" valueReference="139" description="rate of joint 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="qd[6]" valueReference="140" description="rate of joint 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="qdd[1]" valueReference="141" description="acceleration of joint 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="qdd[2]" valueReference="142" description="acceleration of joint 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="qdd[3]" valueReference="143" description="acceleration of joint 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="qdd[4]" valueReference="144" description="acceleration of joint 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="qdd[5]" valueReference="145" description="acceleration of joint 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="qdd[6]" valueReference="146" description="acceleration of joint 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="ee.p[1]" valueReference="147" description="end-effector position x (world)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ee.p[2]" valueReference="148" description="end-effector position y (world)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ee.p[3]" valueReference="149" description="end-effector position z (world)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ee.quat[1]" valueReference="150" description="end-effector orientation quaternion w (w &gt;= 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="ee.quat[2]" valueReference="151" description="end-effector orientation quaternion x (w &gt;= 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="ee.quat[3]" valueReference="152" description="end-effector orientation quaternion y (w &gt;= 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="ee.quat[4]" valueReference="153" description="end-effector orientation quaternion z (w &gt;= 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="ee.R[1,1]" valueReference="154" description="end-effector rotation matrix, row 1 column 1 (world from tool)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="ee.R[1,2]" valueReference="155" description="end-effector rotation matrix, row 1 column 2 (world from tool)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="ee.R[1,3]" valueReference="156" description="end-effector rotation matrix, row 1 column 3 (world from tool)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="ee.R[2,1]" valueReference="157" description="end-effector rotation matrix, row 2 column 1 (world from tool)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="ee.R[2,2]" valueReference="158" description="end-effector rotation matrix, row 2 column 2 (world from tool)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="ee.R[2,3]" valueReference="159" description="end-effector rotation matrix, row 2 column 3 (world from tool)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="ee.R[3,1]" valueReference="160" description="end-effector rotation matrix, row 3 column 1 (world from tool)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="ee.R[3,2]" valueReference="161" description="end-effector rotation matrix, row 3 column 2 (world from tool)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="ee.R[3,3]" valueReference="162" description="end-effector rotation matrix, row 3 column 3 (world from tool)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="ee.rpy[1]" valueReference="163" description="end-effector roll (about x), R = Rz(yaw) Ry(pitch) Rx(roll)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="ee.rpy[2]" valueReference="164" description="end-effector pitch (about y), R = Rz(yaw) Ry(pitch) Rx(roll)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="ee.rpy[3]" valueReference="165" description="end-effector yaw (about z), R = Rz(yaw) Ry(pitch) Rx(roll)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="ee.v[1]" valueReference="166" description="end-effector linear velocity x (world)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="ee.v[2]" valueReference="167" description="end-effector linear velocity y (world)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="ee.v[3]" valueReference="168" description="end-effector linear velocity z (world)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="ee.w[1]" valueReference="169" description="end-effector angular velocity x (world)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="ee.w[2]" valueReference="170" description="end-effector angular velocity y (world)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="ee.w[3]" valueReference="171" description="end-effector angular velocity z (world)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="manipulability" valueReference="172" description="Yoshikawa measure sqrt(det(J^T J)) of the geometric Jacobian: 0 at a singularity" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="energy.kinetic" valueReference="173" description="kinetic energy, rotors included" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.potential" valueReference="174" description="gravitational potential energy" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.dissipated" valueReference="175" description="energy dissipated by joint friction since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.input" valueReference="176" description="work done by the joint torques since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="power.input" valueReference="177" description="power of the joint torques, sum tau_i qd_i" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="joint[1].q_min" valueReference="178" description="lower end of the range of joint 1 (the stops act beyond it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-3.141592653589793"/>
    </ScalarVariable>
    <ScalarVariable name="joint[1].q_max" valueReference="179" description="upper end of the range of joint 1 (the stops act beyond it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="3.141592653589793"/>
    </ScalarVariable>
    <ScalarVariable name="joint[2].q_min" valueReference="180" description="lower end of the range of joint 2 (the stops act beyond it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-3.141592653589793"/>
    </ScalarVariable>
    <ScalarVariable name="joint[2].q_max" valueReference="181" description="upper end of the range of joint 2 (the stops act beyond it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="3.141592653589793"/>
    </ScalarVariable>
    <ScalarVariable name="joint[3].q_min" valueReference="182" description="lower end of the range of joint 3 (the stops act beyond it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-3.141592653589793"/>
    </ScalarVariable>
    <ScalarVariable name="joint[3].q_max" valueReference="183" description="upper end of the range of joint 3 (the stops act beyond it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="3.141592653589793"/>
    </ScalarVariable>
    <ScalarVariable name="joint[4].q_min" valueReference="184" description="lower end of the range of joint 4 (the stops act beyond it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-3.141592653589793"/>
    </ScalarVariable>
    <ScalarVariable name="joint[4].q_max" valueReference="185" description="upper end of the range of joint 4 (the stops act beyond it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="3.141592653589793"/>
    </ScalarVariable>
    <ScalarVariable name="joint[5].q_min" valueReference="186" description="lower end of the range of joint 5 (the stops act beyond it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-3.141592653589793"/>
    </ScalarVariable>
    <ScalarVariable name="joint[5].q_max" valueReference="187" description="upper end of the range of joint 5 (the stops act beyond it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="3.141592653589793"/>
    </ScalarVariable>
    <ScalarVariable name="joint[6].q_min" valueReference="188" description="lower end of the range of joint 6 (the stops act beyond it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-3.141592653589793"/>
    </ScalarVariable>
    <ScalarVariable name="joint[6].q_max" valueReference="189" description="upper end of the range of joint 6 (the stops act beyond it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="3.141592653589793"/>
    </ScalarVariable>
    <ScalarVariable name="stop.stiffness" valueReference="190" description="spring of the mechanical stops of the joints (torque k delta beyond [joint[i].q_min, joint[i].q_max]; off by default); 0 removes them" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="stop.damping" valueReference="191" description="Hunt-Crossley damper of the stops of the joints: torque d delta delta_dot while pressed in by delta (the stop pushes, never pulls)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad2" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="solver.method_index" valueReference="192" description="Integer twin of solver.method for masters without Enumeration support (libcosim): 0 = use solver.method; 1 dopri45, 2 rk4, 3 sdirk4, 4 rosw, 5 rosw4. Non-zero wins over a default solver.method; both set to different methods is an error at initialisation" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="state.q[1]" valueReference="193" description="joint angle" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="state.q[2]" valueReference="194" description="joint angle" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="state.q[3]" valueReference="195" description="joint angle" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="state.q[4]" valueReference="196" description="joint angle" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="state.q[5]" valueReference="197" description="joint angle" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="state.q[6]" valueReference="198" description="joint angle" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="state.qd[1]" valueReference="199" description="joint rate" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="state.qd[2]" valueReference="200" description="joint rate" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="state.qd[3]" valueReference="201" description="joint rate" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="state.qd[4]" valueReference="202" description="joint rate" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="state.qd[5]" valueReference="203" description="joint rate" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="state.qd[6]" valueReference="204" description="joint rate" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="state.energy.dissipated" valueReference="205" description="friction work" causality="local" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="state.energy.input" valueReference="206" description="actuator work" causality="local" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.q[1])" valueReference="207" description="time derivative of state.q[1]" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="194"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.q[2])" valueReference="208" description="time derivative of state.q[2]" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="195"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.q[3])" valueReference="209" description="time derivative of state.q[3]" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="196"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.q[4])" valueReference="210" description="time derivative of state.q[4]" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="197"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.q[5])" valueReference="211" description="time derivative of state.q[5]" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="198"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.q[6])" valueReference="212" description="time derivative of state.q[6]" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="199"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.qd[1])" valueReference="213" description="time derivative of state.qd[1]" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="200"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.qd[2])" valueReference="214" description="time derivative of state.qd[2]" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="201"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.qd[3])" valueReference="215" description="time derivative of state.qd[3]" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="202"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.qd[4])" valueReference="216" description="time derivative of state.qd[4]" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="203"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.qd[5])" valueReference="217" description="time derivative of state.qd[5]" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="204"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.qd[6])" valueReference="218" description="time derivative of state.qd[6]" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="205"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.energy.dissipated)" valueReference="219" description="time derivative of state.energy.dissipated" causality="local" variability="continuous" initial="calculated">
      <Real unit="W" derivative="206"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.energy.input)" valueReference="220" description="time derivative of state.energy.input" causality="local" variability="continuous" initial="calculated">
      <Real unit="W" derivative="207"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="130" dependencies="194" dependenciesKind="dependent"/>
      <Unknown index="131" dependencies="195" dependenciesKind="dependent"/>
      <Unknown index="132" dependencies="196" dependenciesKind="dependent"/>
      <Unknown index="133" dependencies="197" dependenciesKind="dependent"/>
      <Unknown index="134" dependencies="198" dependenciesKind="dependent"/>
      <Unknown index="135" dependencies="199" dependenciesKind="dependent"/>
      <Unknown index="136" dependencies="200" dependenciesKind="dependent"/>
      <Unknown index="137" dependencies="201" dependenciesKind="dependent"/>
      <Unknown index="138" dependencies="202" dependenciesKind="dependent"/>
      <Unknown index="139" dependencies="203" dependenciesKind="dependent"/>
      <Unknown index="140" dependencies="204" dependenciesKind="dependent"/>
      <Unknown index="141" dependencies="205" dependenciesKind="dependent"/>
      <Unknown index="142" dependencies="124 125 126 127 128 129 194 195 196 197 198 199 200 201 202 203 204 205" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="143" dependencies="124 125 126 127 128 129 194 195 196 197 198 199 200 201 202 203 204 205" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="144" dependencies="124 125 126 127 128 129 194 195 196 197 198 199 200 201 202 203 204 205" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="145" dependencies="124 125 126 127 128 129 194 195 196 197 198 199 200 201 202 203 204 205" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="146" dependencies="124 125 126 127 128 129 194 195 196 197 198 199 200 201 202 203 204 205" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="147" dependencies="124 125 126 127 128 129 194 195 196 197 198 199 200 201 202 203 204 205" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="148" dependencies="194 195 196 197 198 199" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="149" dependencies="194 195 196 197 198 199" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="150" dependencies="194 195 196 197 198 199" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="151" dependencies="194 195 196 197 198 199" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="152" dependencies="194 195 196 197 198 199" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="153" dependencies="194 195 196 197 198 199" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="154" dependencies="194 195 196 197 198 199" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="155" dependencies="194 195 196 197 198 199" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="156" dependencies="194 195 196 197 198 199" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="157" dependencies="194 195 196 197 198 199" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="158" dependencies="194 195 196 197 198 199" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="159" dependencies="194 195 196 197 198 199" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="160" dependencies="194 195 196 197 198 199" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="161" dependencies="194 195 196 197 198 199" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="162" dependencies="194 195 196 197 198 199" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="163" dependencies="194 195 196 197 198 199" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="164" dependencies="194 195 196 197 198 199" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="165" dependencies="194 195 196 197 198 199" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="166" dependencies="194 195 196 197 198 199" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="167" dependencies="194 195 196 197 198 199 200 201 202 203 204 205" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="168" dependencies="194 195 196 197 198 199 200 201 202 203 204 205" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="169" dependencies="194 195 196 197 198 199 200 201 202 203 204 205" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="170" dependencies="194 195 196 197 198 199 200 201 202 203 204 205" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="171" dependencies="194 195 196 197 198 199 200 201 202 203 204 205" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="172" dependencies="194 195 196 197 198 199 200 201 202 203 204 205" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="173" dependencies="195 196 197 198 199" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="174" dependencies="195 196 197 198 199 200 201 202 203 204 205" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="175" dependencies="194 195 196 197 198 199" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="176" dependencies="206" dependenciesKind="dependent"/>
      <Unknown index="177" dependencies="207" dependenciesKind="dependent"/>
      <Unknown index="178" dependencies="124 125 126 127 128 129 200 201 202 203 204 205" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </Outputs>
    <Derivatives>
      <Unknown index="208" dependencies="200" dependenciesKind="dependent"/>
      <Unknown index="209" dependencies="201" dependenciesKind="dependent"/>
      <Unknown index="210" dependencies="202" dependenciesKind="dependent"/>
      <Unknown index="211" dependencies="203" dependenciesKind="dependent"/>
      <Unknown index="212" dependencies="204" dependenciesKind="dependent"/>
      <Unknown index="213" dependencies="205" dependenciesKind="dependent"/>
      <Unknown index="214" dependencies="124 125 126 127 128 129 194 195 196 197 198 199 200 201 202 203 204 205" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="215" dependencies="124 125 126 127 128 129 194 195 196 197 198 199 200 201 202 203 204 205" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="216" dependencies="124 125 126 127 128 129 194 195 196 197 198 199 200 201 202 203 204 205" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="217" dependencies="124 125 126 127 128 129 194 195 196 197 198 199 200 201 202 203 204 205" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="218" dependencies="124 125 126 127 128 129 194 195 196 197 198 199 200 201 202 203 204 205" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="219" dependencies="124 125 126 127 128 129 194 195 196 197 198 199 200 201 202 203 204 205" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="220" dependencies="194 195 196 197 198 199 200 201 202 203 204 205" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="221" dependencies="124 125 126 127 128 129 200 201 202 203 204 205" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </Derivatives>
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
      <Unknown index="194"/>
      <Unknown index="195"/>
      <Unknown index="196"/>
      <Unknown index="197"/>
      <Unknown index="198"/>
      <Unknown index="199"/>
      <Unknown index="200"/>
      <Unknown index="201"/>
      <Unknown index="202"/>
      <Unknown index="203"/>
      <Unknown index="204"/>
      <Unknown index="205"/>
      <Unknown index="206"/>
      <Unknown index="207"/>
      <Unknown index="208"/>
      <Unknown index="209"/>
      <Unknown index="210"/>
      <Unknown index="211"/>
      <Unknown index="212"/>
      <Unknown index="213"/>
      <Unknown index="214"/>
      <Unknown index="215"/>
      <Unknown index="216"/>
      <Unknown index="217"/>
      <Unknown index="218"/>
      <Unknown index="219"/>
      <Unknown index="220"/>
      <Unknown index="221"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
