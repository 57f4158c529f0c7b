<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="InverseDynamicsZoro1" guid="{e0180f80-305b-5491-b9bc-fdae494269a0}" description="inverse dynamics (recursive Newton-Euler) of ZORO-1: joint torques and their gravity part" author="robofmu" version="0.1.0" license="MIT OR Apache-2.0" generationTool="robofmu 0.1.0" generationDateAndTime="2026-12-24T21:02:31Z" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="InverseDynamicsZoro1" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="InverseDynamicsZoro1" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
    <ScalarVariable name="q[1]" valueReference="105" description="angle of joint 1" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q[2]" valueReference="106" description="angle of joint 2" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q[3]" valueReference="107" description="angle of joint 3" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q[4]" valueReference="108" description="angle of joint 4" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q[5]" valueReference="109" description="angle of joint 5" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q[6]" valueReference="110" description="angle of joint 6" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd[1]" valueReference="111" description="rate of joint 1" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd[2]" valueReference="112" description="rate of joint 2" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd[3]" valueReference="113" description="rate of joint 3" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd[4]" valueReference="114" description="rate of joint 4" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd[5]" valueReference="115" description="rate of joint 5" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd[6]" valueReference="116" description="rate of joint 6" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qdd[1]" valueReference="117" description="acceleration of joint 1" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qdd[2]" valueReference="118" description="acceleration of joint 2" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qdd[3]" valueReference="119" description="acceleration of joint 3" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qdd[4]" valueReference="120" description="acceleration of joint 4" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qdd[5]" valueReference="121" description="acceleration of joint 5" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qdd[6]" valueReference="122" description="acceleration of joint 6" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[1]" valueReference="123" description="torque of joint 1 that produces qdd at (q, qd): M(q) qdd + h(q, qd), friction included" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[2]" valueReference="124" description="torque of joint 2 that produces qdd at (q, qd): M(q) qdd + h(q, qd), friction included" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[3]" valueReference="125" description="torque of joint 3 that produces qdd at (q, qd): M(q) qdd + h(q, qd), friction included" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[4]" valueReference="126" description="torque of joint 4 that produces qdd at (q, qd): M(q) qdd + h(q, qd), friction included" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[5]" valueReference="127" description="torque of joint 5 that produces qdd at (q, qd): M(q) qdd + h(q, qd), friction included" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[6]" valueReference="128" description="torque of joint 6 that produces qdd at (q, qd): M(q) qdd + h(q, qd), friction included" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_gravity[1]" valueReference="129" description="gravity part g(q) of the torque of joint 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_gravity[2]" valueReference="130" description="gravity part g(q) of the torque of joint 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_gravity[3]" valueReference="131" description="gravity part g(q) of the torque of joint 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_gravity[4]" valueReference="132" description="gravity part g(q) of the torque of joint 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_gravity[5]" valueReference="133" description="gravity part g(q) of the torque of joint 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_gravity[6]" valueReference="134" description="gravity part g(q) of the torque of joint 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="124" dependencies="107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="125" dependencies="107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="126" dependencies="107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="127" dependencies="107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="128" dependencies="107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="129" dependencies="107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="130" dependencies="107 108 109 110 111" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="131" dependencies="107 108 109 110 111" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="132" dependencies="107 108 109 110 111" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="133" dependencies="107 108 109 110 111" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="134" dependencies="107 108 109 110 111" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="135" dependencies="107 108 109 110 111" dependenciesKind="dependent dependent dependent dependent dependent"/>
    </Outputs>
    <InitialUnknowns>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
