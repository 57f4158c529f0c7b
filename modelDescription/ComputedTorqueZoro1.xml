<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="ComputedTorqueZoro1" guid="{565942c7-db4d-5059-a96d-3d6be1ea7765}" description="joint-space computed-torque controller of ZORO-1 with its own arm model (the parallel-manipulator paper, eqs. 50-52)" author="robofmu" version="0.1.0" license="MIT OR Apache-2.0" generationTool="robofmu 0.1.0" generationDateAndTime="2026-12-24T20:59:19Z" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="ComputedTorqueZoro1" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="ComputedTorqueZoro1" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="1/s2">
      <BaseUnit s="-2"/>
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
  <DefaultExperiment startTime="0" stopTime="2" tolerance="1e-6" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="time" valueReference="0" description="simulation time" causality="independent" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="dh[1].alpha" valueReference="1" description="alpha_{i-1}, twist about x_{i-1} of DH row 1 (modified convention)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="dh[2].alpha" valueReference="2" description="alpha_{i-1}, twist about x_{i-1} of DH row 2 (modified convention)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="dh[3].alpha" valueReference="3" description="alpha_{i-1}, twist about x_{i-1} of DH row 3 (modified convention)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="dh[4].alpha" valueReference="4" description="alpha_{i-1}, twist about x_{i-1} of DH row 4 (modified convention)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="dh[5].alpha" valueReference="5" description="alpha_{i-1}, twist about x_{i-1} of DH row 5 (modified convention)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="dh[6].alpha" valueReference="6" description="alpha_{i-1}, twist about x_{i-1} of DH row 6 (modified convention)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="dh[1].a" valueReference="7" description="a_{i-1}, distance along x_{i-1} of DH row 1 (modified convention)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="dh[2].a" valueReference="8" description="a_{i-1}, distance along x_{i-1} of DH row 2 (modified convention)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="dh[3].a" valueReference="9" description="a_{i-1}, distance along x_{i-1} of DH row 3 (modified convention)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.19"/>
    </ScalarVariable>
    <ScalarVariable name="dh[4].a" valueReference="10" description="a_{i-1}, distance along x_{i-1} of DH row 4 (modified convention)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="dh[5].a" valueReference="11" description="a_{i-1}, distance along x_{i-1} of DH row 5 (modified convention)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="dh[6].a" valueReference="12" description="a_{i-1}, distance along x_{i-1} of DH row 6 (modified convention)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="dh[1].d" valueReference="13" description="d_i, offset along z_i of DH row 1 (modified convention)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.32"/>
    </ScalarVariable>
    <ScalarVariable name="dh[2].d" valueReference="14" description="d_i, offset along z_i of DH row 2 (modified convention)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="dh[3].d" valueReference="15" description="d_i, offset along z_i of DH row 3 (modified convention)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="dh[4].d" valueReference="16" description="d_i, offset along z_i of DH row 4 (modified convention)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.23"/>
    </ScalarVariable>
    <ScalarVariable name="dh[5].d" valueReference="17" description="d_i, offset along z_i of DH row 5 (modified convention)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="dh[6].d" valueReference="18" description="d_i, offset along z_i of DH row 6 (modified convention)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.11"/>
    </ScalarVariable>
    <ScalarVariable name="dh[1].theta_offset" valueReference="19" description="constant added to q_i in theta_i of DH row 1 (modified convention)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="dh[2].theta_offset" valueReference="20" description="constant added to q_i in theta_i of DH row 2 (modified convention)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="dh[3].theta_offset" valueReference="21" description="constant added to q_i in theta_i of DH row 3 (modified convention)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="dh[4].theta_offset" valueReference="22" description="constant added to q_i in theta_i of DH row 4 (modified convention)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="dh[5].theta_offset" valueReference="23" description="constant added to q_i in theta_i of DH row 5 (modified convention)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="dh[6].theta_offset" valueReference="24" description="constant added to q_i in theta_i of DH row 6 (modified convention)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[1].mass" valueReference="25" description="mass of link 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].mass" valueReference="26" description="mass of link 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="1.6"/>
    </ScalarVariable>
    <ScalarVariable name="link[3].mass" valueReference="27" description="mass of link 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="1.2"/>
    </ScalarVariable>
    <ScalarVariable name="link[4].mass" valueReference="28" description="mass of link 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="0.8"/>
    </ScalarVariable>
    <ScalarVariable name="link[5].mass" valueReference="29" description="mass of link 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="link[6].mass" valueReference="30" description="mass of link 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="link[1].com[1]" valueReference="31" description="centre of mass of link 1, x in link frame 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[1].com[2]" valueReference="32" description="centre of mass of link 1, y in link frame 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[1].com[3]" valueReference="33" description="centre of mass of link 1, z in link frame 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-0.06"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].com[1]" valueReference="34" description="centre of mass of link 2, x in link frame 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.095"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].com[2]" valueReference="35" description="centre of mass of link 2, y in link frame 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].com[3]" valueReference="36" description="centre of mass of link 2, z in link frame 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[3].com[1]" valueReference="37" description="centre of mass of link 3, x in link frame 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[3].com[2]" valueReference="38" description="centre of mass of link 3, y in link frame 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.045"/>
    </ScalarVariable>
    <ScalarVariable name="link[3].com[3]" valueReference="39" description="centre of mass of link 3, z in link frame 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[4].com[1]" valueReference="40" description="centre of mass of link 4, x in link frame 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[4].com[2]" valueReference="41" description="centre of mass of link 4, y in link frame 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[4].com[3]" valueReference="42" description="centre of mass of link 4, z in link frame 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-0.045"/>
    </ScalarVariable>
    <ScalarVariable name="link[5].com[1]" valueReference="43" description="centre of mass of link 5, x in link frame 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[5].com[2]" valueReference="44" description="centre of mass of link 5, y in link frame 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[5].com[3]" valueReference="45" description="centre of mass of link 5, z in link frame 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[6].com[1]" valueReference="46" description="centre of mass of link 6, x in link frame 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[6].com[2]" valueReference="47" description="centre of mass of link 6, y in link frame 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[6].com[3]" valueReference="48" description="centre of mass of link 6, z in link frame 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-0.055"/>
    </ScalarVariable>
    <ScalarVariable name="link[1].inertia[1]" valueReference="49" description="inertia Ixx of link 1 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="link[1].inertia[2]" valueReference="50" description="inertia Iyy of link 1 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="link[1].inertia[3]" valueReference="51" description="inertia Izz of link 1 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.006"/>
    </ScalarVariable>
    <ScalarVariable name="link[1].inertia[4]" valueReference="52" description="inertia Ixy of link 1 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[1].inertia[5]" valueReference="53" description="inertia Ixz of link 1 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[1].inertia[6]" valueReference="54" description="inertia Iyz of link 1 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].inertia[1]" valueReference="55" description="inertia Ixx of link 2 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.0008"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].inertia[2]" valueReference="56" description="inertia Iyy of link 2 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.0052"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].inertia[3]" valueReference="57" description="inertia Izz of link 2 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.0052"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].inertia[4]" valueReference="58" description="inertia Ixy of link 2 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].inertia[5]" valueReference="59" description="inertia Ixz of link 2 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].inertia[6]" valueReference="60" description="inertia Iyz of link 2 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[3].inertia[1]" valueReference="61" description="inertia Ixx of link 3 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.002"/>
    </ScalarVariable>
    <ScalarVariable name="link[3].inertia[2]" valueReference="62" description="inertia Iyy of link 3 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="link[3].inertia[3]" valueReference="63" description="inertia Izz of link 3 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.002"/>
    </ScalarVariable>
    <ScalarVariable name="link[3].inertia[4]" valueReference="64" description="inertia Ixy of link 3 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[3].inertia[5]" valueReference="65" description="inertia Ixz of link 3 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[3].inertia[6]" valueReference="66" description="inertia Iyz of link 3 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[4].inertia[1]" valueReference="67" description="inertia Ixx of link 4 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.0012"/>
    </ScalarVariable>
    <ScalarVariable name="link[4].inertia[2]" valueReference="68" description="inertia Iyy of link 4 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.0012"/>
    </ScalarVariable>
    <ScalarVariable name="link[4].inertia[3]" valueReference="69" description="inertia Izz of link 4 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.0004"/>
    </ScalarVariable>
    <ScalarVariable name="link[4].inertia[4]" valueReference="70" description="inertia Ixy of link 4 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[4].inertia[5]" valueReference="71" description="inertia Ixz of link 4 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[4].inertia[6]" valueReference="72" description="inertia Iyz of link 4 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[5].inertia[1]" valueReference="73" description="inertia Ixx of link 5 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.0002"/>
    </ScalarVariable>
    <ScalarVariable name="link[5].inertia[2]" valueReference="74" description="inertia Iyy of link 5 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.0002"/>
    </ScalarVariable>
    <ScalarVariable name="link[5].inertia[3]" valueReference="75" description="inertia Izz of link 5 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.0002"/>
    </ScalarVariable>
    <ScalarVariable name="link[5].inertia[4]" valueReference="76" description="inertia Ixy of link 5 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[5].inertia[5]" valueReference="77" description="inertia Ixz of link 5 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[5].inertia[6]" valueReference="78" description="inertia Iyz of link 5 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[6].inertia[1]" valueReference="79" description="inertia Ixx of link 6 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.0004"/>
    </ScalarVariable>
    <ScalarVariable name="link[6].inertia[2]" valueReference="80" description="inertia Iyy of link 6 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.0004"/>
    </ScalarVariable>
    <ScalarVariable name="link[6].inertia[3]" valueReference="81" description="inertia Izz of link 6 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="link[6].inertia[4]" valueReference="82" description="inertia Ixy of link 6 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[6].inertia[5]" valueReference="83" description="inertia Ixz of link 6 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="link[6].inertia[6]" valueReference="84" description="inertia Iyz of link 6 about its centre of mass, link frame axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="payload.mass" valueReference="85" description="point mass at the origin of the last frame (end effector)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="g" valueReference="86" description="gravitational acceleration, along -z of the base frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0" start="9.80665"/>
    </ScalarVariable>
    <ScalarVariable name="joint[1].viscous" valueReference="87" description="viscous friction coefficient of joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[2].viscous" valueReference="88" description="viscous friction coefficient of joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[3].viscous" valueReference="89" description="viscous friction coefficient of joint 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[4].viscous" valueReference="90" description="viscous friction coefficient of joint 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[5].viscous" valueReference="91" description="viscous friction coefficient of joint 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[6].viscous" valueReference="92" description="viscous friction coefficient of joint 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[1].coulomb" valueReference="93" description="Coulomb friction torque (tanh-regularised) of joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[2].coulomb" valueReference="94" description="Coulomb friction torque (tanh-regularised) of joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[3].coulomb" valueReference="95" description="Coulomb friction torque (tanh-regularised) of joint 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[4].coulomb" valueReference="96" description="Coulomb friction torque (tanh-regularised) of joint 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[5].coulomb" valueReference="97" description="Coulomb friction torque (tanh-regularised) of joint 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[6].coulomb" valueReference="98" description="Coulomb friction torque (tanh-regularised) of joint 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[1].armature" valueReference="99" description="rotor inertia reflected to the joint of joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[2].armature" valueReference="100" description="rotor inertia reflected to the joint of joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[3].armature" valueReference="101" description="rotor inertia reflected to the joint of joint 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[4].armature" valueReference="102" description="rotor inertia reflected to the joint of joint 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[5].armature" valueReference="103" description="rotor inertia reflected to the joint of joint 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[6].armature" valueReference="104" description="rotor inertia reflected to the joint of joint 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="kp[1]" valueReference="105" description="position gain of joint 1 (Kp in u = qdd_ref + Kd ed + Kp e)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="0" start="400"/>
    </ScalarVariable>
    <ScalarVariable name="kp[2]" valueReference="106" description="position gain of joint 2 (Kp in u = qdd_ref + Kd ed + Kp e)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="0" start="400"/>
    </ScalarVariable>
    <ScalarVariable name="kp[3]" valueReference="107" description="position gain of joint 3 (Kp in u = qdd_ref + Kd ed + Kp e)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="0" start="400"/>
    </ScalarVariable>
    <ScalarVariable name="kp[4]" valueReference="108" description="position gain of joint 4 (Kp in u = qdd_ref + Kd ed + Kp e)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="0" start="400"/>
    </ScalarVariable>
    <ScalarVariable name="kp[5]" valueReference="109" description="position gain of joint 5 (Kp in u = qdd_ref + Kd ed + Kp e)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="0" start="400"/>
    </ScalarVariable>
    <ScalarVariable name="kp[6]" valueReference="110" description="position gain of joint 6 (Kp in u = qdd_ref + Kd ed + Kp e)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="0" start="400"/>
    </ScalarVariable>
    <ScalarVariable name="kd[1]" valueReference="111" description="rate gain of joint 1 (Kd in u = qdd_ref + Kd ed + Kp e)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0" start="40"/>
    </ScalarVariable>
    <ScalarVariable name="kd[2]" valueReference="112" description="rate gain of joint 2 (Kd in u = qdd_ref + Kd ed + Kp e)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0" start="40"/>
    </ScalarVariable>
    <ScalarVariable name="kd[3]" valueReference="113" description="rate gain of joint 3 (Kd in u = qdd_ref + Kd ed + Kp e)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0" start="40"/>
    </ScalarVariable>
    <ScalarVariable name="kd[4]" valueReference="114" description="rate gain of joint 4 (Kd in u = qdd_ref + Kd ed + Kp e)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0" start="40"/>
    </ScalarVariable>
    <ScalarVariable name="kd[5]" valueReference="115" description="rate gain of joint 5 (Kd in u = qdd_ref + Kd ed + Kp e)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0" start="40"/>
    </ScalarVariable>
    <ScalarVariable name="kd[6]" valueReference="116" description="rate gain of joint 6 (Kd in u = qdd_ref + Kd ed + Kp e)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0" start="40"/>
    </ScalarVariable>
    <ScalarVariable name="limit_torque" valueReference="117" description="clamp the output torques to +-tau_max" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max[1]" valueReference="118" description="motor torque limit of joint 1 (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="40"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max[2]" valueReference="119" description="motor torque limit of joint 2 (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="40"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max[3]" valueReference="120" description="motor torque limit of joint 3 (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max[4]" valueReference="121" description="motor torque limit of joint 4 (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max[5]" valueReference="122" description="motor torque limit of joint 5 (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max[6]" valueReference="123" description="motor torque limit of joint 6 (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="q_ref[1]" valueReference="124" description="reference angle of joint 1" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_ref[2]" valueReference="125" description="reference angle of joint 2" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_ref[3]" valueReference="126" description="reference angle of joint 3" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_ref[4]" valueReference="127" description="reference angle of joint 4" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_ref[5]" valueReference="128" description="reference angle of joint 5" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_ref[6]" valueReference="129" description="reference angle of joint 6" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd_ref[1]" valueReference="130" description="reference rate of joint 1" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd_ref[2]" valueReference="131" description="reference rate of joint 2" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd_ref[3]" valueReference="132" description="reference rate of joint 3" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd_ref[4]" valueReference="133" description="reference rate of joint 4" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd_ref[5]" valueReference="134" description="reference rate of joint 5" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd_ref[6]" valueReference="135" description="reference rate of joint 6" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qdd_ref[1]" valueReference="136" description="reference acceleration of joint 1" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qdd_ref[2]" valueReference="137" description="reference acceleration of joint 2" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qdd_ref[3]" valueReference="138" description="reference acceleration of joint 3" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qdd_ref[4]" valueReference="139" description="reference acceleration of joint 4" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qdd_ref[5]" valueReference="140" description="reference acceleration of joint 5" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qdd_ref[6]" valueReference="141" description="reference acceleration of joint 6" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q[1]" valueReference="142" description="measured angle of joint 1" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q[2]" valueReference="143" description="measured angle of joint 2" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q[3]" valueReference="144" description="measured angle of joint 3" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q[4]" valueReference="145" description="measured angle of joint 4" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q[5]" valueReference="146" description="measured angle of joint 5" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q[6]" valueReference="147" description="measured angle of joint 6" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd[1]" valueReference="148" description="measured rate of joint 1" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd[2]" valueReference="149" description="measured rate of joint 2" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd[3]" valueReference="150" description="measured rate of joint 3" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd[4]" valueReference="151" description="measured rate of joint 4" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd[5]" valueReference="152" description="measured rate of joint 5" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd[6]" valueReference="153" description="measured rate of joint 6" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[1]" valueReference="154" description="motor torque of joint 1: (M(q) u + h(q, qd))_1, clamped when limit_torque" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[2]" valueReference="155" description="motor torque of joint 2: (M(q) u + h(q, qd))_2, clamped when limit_torque" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[3]" valueReference="156" description="motor torque of joint 3: (M(q) u + h(q, qd))_3, clamped when limit_torque" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[4]" valueReference="157" description="motor torque of joint 4: (M(q) u + h(q, qd))_4, clamped when limit_torque" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[5]" valueReference="158" description="motor torque of joint 5: (M(q) u + h(q, qd))_5, clamped when limit_torque" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[6]" valueReference="159" description="motor torque of joint 6: (M(q) u + h(q, qd))_6, clamped when limit_torque" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="e[1]" valueReference="160" description="tracking error q_ref - q of joint 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="e[2]" valueReference="161" description="tracking error q_ref - q of joint 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="e[3]" valueReference="162" description="tracking error q_ref - q of joint 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="e[4]" valueReference="163" description="tracking error q_ref - q of joint 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="e[5]" valueReference="164" description="tracking error q_ref - q of joint 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="e[6]" valueReference="165" description="tracking error q_ref - q of joint 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="155" dependencies="125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="156" dependencies="125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="157" dependencies="125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="158" dependencies="125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="159" dependencies="125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="160" dependencies="125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="161" dependencies="125 143" dependenciesKind="dependent dependent"/>
      <Unknown index="162" dependencies="126 144" dependenciesKind="dependent dependent"/>
      <Unknown index="163" dependencies="127 145" dependenciesKind="dependent dependent"/>
      <Unknown index="164" dependencies="128 146" dependenciesKind="dependent dependent"/>
      <Unknown index="165" dependencies="129 147" dependenciesKind="dependent dependent"/>
      <Unknown index="166" dependencies="130 148" dependenciesKind="dependent dependent"/>
    </Outputs>
    <InitialUnknowns>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
