<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="MobileFlex3" guid="{2918dd5b-d3af-5c4f-b95d-9167388a68d2}" description="3 viscoelastic Timoshenko links (18 assumed modes) on a differential-drive mobile base (Korayem &amp; Shafei, Gibbs-Appell), torque-driven" author="robofmu" version="0.1.0" license="MIT OR Apache-2.0" generationTool="robofmu 0.1.0" generationDateAndTime="2026-12-25T08:17:28Z" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="MobileFlex3" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="MobileFlex3" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
    <ScalarVariable name="link[1].bending_y.freq[2]" valueReference="19" description="natural frequency of bending along the link's y axis (in the plane its own joint drives) mode 2 of link 1, clamped-free, alone" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="link[1].bending_z.freq[1]" valueReference="20" description="natural frequency of bending along the link's z axis (out of its joint's plane) mode 1 of link 1, clamped-free, alone" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="link[1].bending_z.freq[2]" valueReference="21" description="natural frequency of bending along the link's z axis (out of its joint's plane) mode 2 of link 1, clamped-free, alone" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="link[1].axial.freq[1]" valueReference="22" description="natural frequency of axial (tension-compression) mode 1 of link 1, clamped-free, alone" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="link[1].torsion.freq[1]" valueReference="23" description="natural frequency of torsional mode 1 of link 1, clamped-free, alone" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="link[1].bending_y.delta[1]" valueReference="24" description="modal coordinate of bending along the link's y axis (in the plane its own joint drives) mode 1 of link 1 (tip deflection it contributes)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="link[1].bending_y.delta[2]" valueReference="25" description="modal coordinate of bending along the link's y axis (in the plane its own joint drives) mode 2 of link 1 (tip deflection it contributes)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="link[1].bending_y.deltad[1]" valueReference="26" description="rate of the modal coordinate of bending along the link's y axis (in the plane its own joint drives) mode 1 of link 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="link[1].bending_y.deltad[2]" valueReference="27" description="rate of the modal coordinate of bending along the link's y axis (in the plane its own joint drives) mode 2 of link 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="link[1].bending_z.delta[1]" valueReference="28" description="modal coordinate of bending along the link's z axis (out of its joint's plane) mode 1 of link 1 (tip deflection it contributes)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="link[1].bending_z.delta[2]" valueReference="29" description="modal coordinate of bending along the link's z axis (out of its joint's plane) mode 2 of link 1 (tip deflection it contributes)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="link[1].bending_z.deltad[1]" valueReference="30" description="rate of the modal coordinate of bending along the link's z axis (out of its joint's plane) mode 1 of link 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="link[1].bending_z.deltad[2]" valueReference="31" description="rate of the modal coordinate of bending along the link's z axis (out of its joint's plane) mode 2 of link 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="link[1].axial.delta[1]" valueReference="32" description="modal coordinate of axial (tension-compression) mode 1 of link 1 (tip elongation it contributes)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="link[1].axial.deltad[1]" valueReference="33" description="rate of the modal coordinate of axial (tension-compression) mode 1 of link 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="link[1].torsion.delta[1]" valueReference="34" description="modal coordinate of torsional mode 1 of link 1 (tip twist it contributes)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="link[1].torsion.deltad[1]" valueReference="35" description="rate of the modal coordinate of torsional mode 1 of link 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].E" valueReference="36" description="Young's modulus E of link 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="0" start="70000000000"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].rho" valueReference="37" description="density of link 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="0" start="2700"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].length" valueReference="38" description="length L of link 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].radius" valueReference="39" description="section radius (outer radius of a tube) of link 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].inner_radius" valueReference="40" description="inner radius of a hollow_tube section of link 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.008"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].width" valueReference="41" description="width along the link's y axis of a rectangle section of link 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].height" valueReference="42" description="height along the link's z axis of a rectangle section of link 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].gamma" valueReference="43" description="air damping gamma per unit length on the transverse velocities (Korayem &amp; Shafei, eq. 44) of link 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" min="0" start="0.025"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].kv" valueReference="44" description="Kelvin-Voigt coefficient K_v: sigma = E eps + K_v d(eps)/dt on the bending curvature (Korayem &amp; Shafei, eq. 44), axial strain and twist (retardation time K_v/E) of link 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" min="0" start="125"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].nu" valueReference="45" description="Poisson ratio of link 2: G = E/(2(1+nu)), Cowper shear factor" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-0.999" max="0.499" start="0.33"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].section" valueReference="46" description="cross-section shape of link 2" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="SectionShape" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].bending_y.freq[1]" valueReference="47" description="natural frequency of bending along the link's y axis (in the plane its own joint drives) mode 1 of link 2, clamped-free, alone" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].bending_y.freq[2]" valueReference="48" description="natural frequency of bending along the link's y axis (in the plane its own joint drives) mode 2 of link 2, clamped-free, alone" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].bending_z.freq[1]" valueReference="49" description="natural frequency of bending along the link's z axis (out of its joint's plane) mode 1 of link 2, clamped-free, alone" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].bending_z.freq[2]" valueReference="50" description="natural frequency of bending along the link's z axis (out of its joint's plane) mode 2 of link 2, clamped-free, alone" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].axial.freq[1]" valueReference="51" description="natural frequency of axial (tension-compression) mode 1 of link 2, clamped-free, alone" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].torsion.freq[1]" valueReference="52" description="natural frequency of torsional mode 1 of link 2, clamped-free, alone" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].bending_y.delta[1]" valueReference="53" description="modal coordinate of bending along the link's y axis (in the plane its own joint drives) mode 1 of link 2 (tip deflection it contributes)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].bending_y.delta[2]" valueReference="54" description="modal coordinate of bending along the link's y axis (in the plane its own joint drives) mode 2 of link 2 (tip deflection it contributes)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].bending_y.deltad[1]" valueReference="55" description="rate of the modal coordinate of bending along the link's y axis (in the plane its own joint drives) mode 1 of link 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].bending_y.deltad[2]" valueReference="56" description="rate of the modal coordinate of bending along the link's y axis (in the plane its own joint drives) mode 2 of link 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].bending_z.delta[1]" valueReference="57" description="modal coordinate of bending along the link's z axis (out of its joint's plane) mode 1 of link 2 (tip deflection it contributes)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].bending_z.delta[2]" valueReference="58" description="modal coordinate of bending along the link's z axis (out of its joint's plane) mode 2 of link 2 (tip deflection it contributes)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].bending_z.deltad[1]" valueReference="59" description="rate of the modal coordinate of bending along the link's z axis (out of its joint's plane) mode 1 of link 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].bending_z.deltad[2]" valueReference="60" description="rate of the modal coordinate of bending along the link's z axis (out of its joint's plane) mode 2 of link 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].axial.delta[1]" valueReference="61" description="modal coordinate of axial (tension-compression) mode 1 of link 2 (tip elongation it contributes)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].axial.deltad[1]" valueReference="62" description="rate of the modal coordinate of axial (tension-compression) mode 1 of link 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].torsion.delta[1]" valueReference="63" description="modal coordinate of torsional mode 1 of link 2 (tip twist it contributes)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="link[2].torsion.deltad[1]" valueReference="64" description="rate of the modal coordinate of torsional mode 1 of link 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="link[3].E" valueReference="65" description="Young's modulus E of link 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="0" start="70000000000"/>
    </ScalarVariable>
    <ScalarVariable name="link[3].rho" valueReference="66" description="density of link 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="0" start="2700"/>
    </ScalarVariable>
    <ScalarVariable name="link[3].length" valueReference="67" description="length L of link 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="link[3].radius" valueReference="68" description="section radius (outer radius of a tube) of link 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="link[3].inner_radius" valueReference="69" description="inner radius of a hollow_tube section of link 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.008"/>
    </ScalarVariable>
    <ScalarVariable name="link[3].width" valueReference="70" description="width along the link's y axis of a rectangle section of link 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="link[3].height" valueReference="71" description="height along the link's z axis of a rectangle section of link 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="link[3].gamma" valueReference="72" description="air damping gamma per unit length on the transverse velocities (Korayem &amp; Shafei, eq. 44) of link 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" min="0" start="0.025"/>
    </ScalarVariable>
    <ScalarVariable name="link[3].kv" valueReference="73" description="Kelvin-Voigt coefficient K_v: sigma = E eps + K_v d(eps)/dt on the bending curvature (Korayem &amp; Shafei, eq. 44), axial strain and twist (retardation time K_v/E) of link 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" min="0" start="125"/>
    </ScalarVariable>
    <ScalarVariable name="link[3].nu" valueReference="74" description="Poisson ratio of link 3: G = E/(2(1+nu)), Cowper shear factor" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-0.999" max="0.499" start="0.33"/>
    </ScalarVariable>
    <ScalarVariable name="link[3].section" valueReference="75" description="cross-section shape of link 3" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="SectionShape" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="link[3].bending_y.freq[1]" valueReference="76" description="natural frequency of bending along the link's y axis (in the plane its own joint drives) mode 1 of link 3, clamped-free, alone" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="link[3].bending_y.freq[2]" valueReference="77" description="natural frequency of bending along the link's y axis (in the plane its own joint drives) mode 2 of link 3, clamped-free, alone" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="link[3].bending_z.freq[1]" valueReference="78" description="natural frequency of bending along the link's z axis (out of its joint's plane) mode 1 of link 3, clamped-free, alone" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="link[3].bending_z.freq[2]" valueReference="79" description="natural frequency of bending along the link's z axis (out of its joint's plane) mode 2 of link 3, clamped-free, alone" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="link[3].axial.freq[1]" valueReference="80" description="natural frequency of axial (tension-compression) mode 1 of link 3, clamped-free, alone" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="link[3].torsion.freq[1]" valueReference="81" description="natural frequency of torsional mode 1 of link 3, clamped-free, alone" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="link[3].bending_y.delta[1]" valueReference="82" description="modal coordinate of bending along the link's y axis (in the plane its own joint drives) mode 1 of link 3 (tip deflection it contributes)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="link[3].bending_y.delta[2]" valueReference="83" description="modal coordinate of bending along the link's y axis (in the plane its own joint drives) mode 2 of link 3 (tip deflection it contributes)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="link[3].bending_y.deltad[1]" valueReference="84" description="rate of the modal coordinate of bending along the link's y axis (in the plane its own joint drives) mode 1 of link 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="link[3].bending_y.deltad[2]" valueReference="85" description="rate of the modal coordinate of bending along the link's y axis (in the plane its own joint drives) mode 2 of link 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="link[3].bending_z.delta[1]" valueReference="86" description="modal coordinate of bending along the link's z axis (out of its joint's plane) mode 1 of link 3 (tip deflection it contributes)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="link[3].bending_z.delta[2]" valueReference="87" description="modal coordinate of bending along the link's z axis (out of its joint's plane) mode 2 of link 3 (tip deflection it contributes)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="link[3].bending_z.deltad[1]" valueReference="88" description="rate of the modal coordinate of bending along the link's z axis (out of its joint's plane) mode 1 of link 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="link[3].bending_z.deltad[2]" valueReference="89" description="rate of the modal coordinate of bending along the link's z axis (out of its joint's plane) mode 2 of link 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="link[3].axial.delta[1]" valueReference="90" description="modal coordinate of axial (tension-compression) mode 1 of link 3 (tip elongation it contributes)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="link[3].axial.deltad[1]" valueReference="91" description="rate of the modal coordinate of axial (tension-compression) mode 1 of link 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="link[3].torsion.delta[1]" valueReference="92" description="modal coordinate of torsional mode 1 of link 3 (tip twist it contributes)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="link[3].torsion.deltad[1]" valueReference="93" description="rate of the modal coordinate of torsional mode 1 of link 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="tip.mass" valueReference="94" description="point mass at the tip of the last link" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="g" valueReference="95" description="gravitational acceleration, along -z of the world" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0" start="9.80665"/>
    </ScalarVariable>
    <ScalarVariable name="platform.mass" valueReference="96" description="M_pw: mass of platform and wheels" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="platform.yaw_inertia" valueReference="97" description="I_pw: yaw inertia of platform and wheels about the vertical through G" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="platform.wheel_inertia" valueReference="98" description="I_w: inertia of each driving wheel about its axle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="platform.wheel_radius" valueReference="99" description="r_a: radius of the driving wheels" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="platform.half_track" valueReference="100" description="b: distance from A (mid-axle) to each driving wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="platform.com_offset" valueReference="101" description="d: distance from A forward to G, the centre of mass below the arm base O1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="base.height" valueReference="102" description="height of the arm base O1 above G (enters only positions and gravity)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="q0[1]" valueReference="103" description="initial angle of joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q0[2]" valueReference="104" description="initial angle of joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q0[3]" valueReference="105" description="initial angle of joint 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd0[1]" valueReference="106" description="initial rate of joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd0[2]" valueReference="107" description="initial rate of joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd0[3]" valueReference="108" description="initial rate of joint 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="base.x0" valueReference="109" description="initial x of A (world)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="base.y0" valueReference="110" description="initial y of A (world)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="base.phi0" valueReference="111" description="initial heading of the platform" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="base.v0" valueReference="112" description="initial forward speed of A" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="base.phid0" valueReference="113" description="initial yaw rate" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[1]" valueReference="114" description="motor torque at joint 1" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[2]" valueReference="115" description="motor torque at joint 2" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[3]" valueReference="116" description="motor torque at joint 3" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tauR" valueReference="117" description="torque on the right driving wheel (positive drives forward)" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tauL" valueReference="118" description="torque on the left driving wheel (positive drives forward)" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q[1]" valueReference="119" description="angle of joint 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q[2]" valueReference="120" description="angle of joint 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q[3]" valueReference="121" description="angle of joint 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="qd[1]" valueReference="122" description="rate of joint 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="qd[2]" valueReference="123" description="rate of joint 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="qd[3]" valueReference="124" description="rate of joint 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="base.x" valueReference="125" description="x of A, the mid-point of the wheel axle (world)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="base.y" valueReference="126" description="y of A (world)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="base.phi" valueReference="127" description="heading of the platform, yaw about world z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="base.v" valueReference="128" description="forward speed v_A of A (no sideways slip)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="base.phid" valueReference="129" description="yaw rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelR.angle" valueReference="130" description="angle of the right driving wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelL.angle" valueReference="131" description="angle of the left driving wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelR.rate" valueReference="132" description="rate of the right driving wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelL.rate" valueReference="133" description="rate of the left driving wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="ee.p[1]" valueReference="134" description="end-effector (deflected tip of link 3) position x (world)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ee.p[2]" valueReference="135" description="end-effector (deflected tip of link 3) position y (world)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ee.p[3]" valueReference="136" description="end-effector (deflected tip of link 3) position z (world)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ee.quat[1]" valueReference="137" description="end-effector orientation quaternion w (w &gt;= 0), deflection included" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="ee.quat[2]" valueReference="138" description="end-effector orientation quaternion x (w &gt;= 0), deflection included" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="ee.quat[3]" valueReference="139" description="end-effector orientation quaternion y (w &gt;= 0), deflection included" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="ee.quat[4]" valueReference="140" description="end-effector orientation quaternion z (w &gt;= 0), deflection included" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="ee.R[1,1]" valueReference="141" description="end-effector rotation matrix, row 1 column 1 (world from tip frame)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="ee.R[1,2]" valueReference="142" description="end-effector rotation matrix, row 1 column 2 (world from tip frame)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="ee.R[1,3]" valueReference="143" description="end-effector rotation matrix, row 1 column 3 (world from tip frame)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="ee.R[2,1]" valueReference="144" description="end-effector rotation matrix, row 2 column 1 (world from tip frame)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="ee.R[2,2]" valueReference="145" description="end-effector rotation matrix, row 2 column 2 (world from tip frame)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="ee.R[2,3]" valueReference="146" description="end-effector rotation matrix, row 2 column 3 (world from tip frame)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="ee.R[3,1]" valueReference="147" description="end-effector rotation matrix, row 3 column 1 (world from tip frame)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="ee.R[3,2]" valueReference="148" description="end-effector rotation matrix, row 3 column 2 (world from tip frame)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="ee.R[3,3]" valueReference="149" description="end-effector rotation matrix, row 3 column 3 (world from tip frame)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="ee.p_rigid[1]" valueReference="150" description="end-effector position x of the rigid counterpart (same q and platform, all delta = 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ee.p_rigid[2]" valueReference="151" description="end-effector position y of the rigid counterpart (same q and platform, all delta = 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ee.p_rigid[3]" valueReference="152" description="end-effector position z of the rigid counterpart (same q and platform, all delta = 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="energy.kinetic" valueReference="153" description="kinetic energy T of platform, wheels and links" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.potential" valueReference="154" description="potential energy V: gravity of links and tip mass (A on the ground = 0) plus strain" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.dissipated" valueReference="155" description="energy dissipated by air damping and Kelvin-Voigt since the start (integral of 2D)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.input" valueReference="156" description="work done by joint and wheel torques since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="power.input" valueReference="157" description="power of the joint and wheel torques, sum tau_i qd_i + tauR wR + tauL wL" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="joint[1].armature" valueReference="158" description="reflected rotor inertia of the motor of joint 1, on the joint's diagonal of the mass matrix (0: the paper's case)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[2].armature" valueReference="159" description="reflected rotor inertia of the motor of joint 2, on the joint's diagonal of the mass matrix (0: the paper's case)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[3].armature" valueReference="160" description="reflected rotor inertia of the motor of joint 3, on the joint's diagonal of the mass matrix (0: the paper's case)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="model.quasi_static_axial_torsion" valueReference="161" description="axial and torsional modes quasi-static: their inertia and damping neglected, their stiffness kept (the deflection follows the load; their states stay 0, their delta outputs are the solved deflection, their deltad 0); off = the paper's model" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="model.start_at_static_deflection" valueReference="162" description="the modes start at their static deflection under gravity and the load of the initial rates (modal rates 0), so that a motion begins without the ringing of an undeformed start; off = undeformed, the paper's start" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="solver.method_index" valueReference="163" description="Integer twin of solver.method for masters without Enumeration support (libcosim): 0 = use solver.method; 1 dopri45, 2 rk4, 3 sdirk4, 4 rosw, 5 rosw4. Non-zero wins over a default solver.method; both set to different methods is an error at initialisation" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="state.theta[1]" valueReference="164" description="joint angle or modal amplitude" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="state.theta[2]" valueReference="165" description="joint angle or modal amplitude" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="state.theta[3]" valueReference="166" description="joint angle or modal amplitude" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="state.theta[4]" valueReference="167" description="joint angle or modal amplitude" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="state.theta[5]" valueReference="168" description="joint angle or modal amplitude" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="state.theta[6]" valueReference="169" description="joint angle or modal amplitude" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="state.theta[7]" valueReference="170" description="joint angle or modal amplitude" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="state.theta[8]" valueReference="171" description="joint angle or modal amplitude" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="state.theta[9]" valueReference="172" description="joint angle or modal amplitude" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="state.theta[10]" valueReference="173" description="joint angle or modal amplitude" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="state.theta[11]" valueReference="174" description="joint angle or modal amplitude" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="state.theta[12]" valueReference="175" description="joint angle or modal amplitude" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="state.theta[13]" valueReference="176" description="joint angle or modal amplitude" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="state.theta[14]" valueReference="177" description="joint angle or modal amplitude" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="state.theta[15]" valueReference="178" description="joint angle or modal amplitude" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="state.theta[16]" valueReference="179" description="joint angle or modal amplitude" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="state.theta[17]" valueReference="180" description="joint angle or modal amplitude" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="state.theta[18]" valueReference="181" description="joint angle or modal amplitude" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="state.theta[19]" valueReference="182" description="joint angle or modal amplitude" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="state.theta[20]" valueReference="183" description="joint angle or modal amplitude" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="state.theta[21]" valueReference="184" description="joint angle or modal amplitude" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="state.base.x" valueReference="185" description="x of A (world)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="state.base.y" valueReference="186" description="y of A (world)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="state.base.phi" valueReference="187" description="platform heading" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="state.wheel.angle[1]" valueReference="188" description="right, left wheel angle" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="state.wheel.angle[2]" valueReference="189" description="right, left wheel angle" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="state.u[1]" valueReference="190" description="quasi-velocity (Θ', v_A, φ')" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="state.u[2]" valueReference="191" description="quasi-velocity (Θ', v_A, φ')" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="state.u[3]" valueReference="192" description="quasi-velocity (Θ', v_A, φ')" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="state.u[4]" valueReference="193" description="quasi-velocity (Θ', v_A, φ')" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="state.u[5]" valueReference="194" description="quasi-velocity (Θ', v_A, φ')" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="state.u[6]" valueReference="195" description="quasi-velocity (Θ', v_A, φ')" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="state.u[7]" valueReference="196" description="quasi-velocity (Θ', v_A, φ')" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="state.u[8]" valueReference="197" description="quasi-velocity (Θ', v_A, φ')" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="state.u[9]" valueReference="198" description="quasi-velocity (Θ', v_A, φ')" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="state.u[10]" valueReference="199" description="quasi-velocity (Θ', v_A, φ')" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="state.u[11]" valueReference="200" description="quasi-velocity (Θ', v_A, φ')" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="state.u[12]" valueReference="201" description="quasi-velocity (Θ', v_A, φ')" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="state.u[13]" valueReference="202" description="quasi-velocity (Θ', v_A, φ')" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="state.u[14]" valueReference="203" description="quasi-velocity (Θ', v_A, φ')" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="state.u[15]" valueReference="204" description="quasi-velocity (Θ', v_A, φ')" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="state.u[16]" valueReference="205" description="quasi-velocity (Θ', v_A, φ')" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="state.u[17]" valueReference="206" description="quasi-velocity (Θ', v_A, φ')" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="state.u[18]" valueReference="207" description="quasi-velocity (Θ', v_A, φ')" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="state.u[19]" valueReference="208" description="quasi-velocity (Θ', v_A, φ')" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="state.u[20]" valueReference="209" description="quasi-velocity (Θ', v_A, φ')" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="state.u[21]" valueReference="210" description="quasi-velocity (Θ', v_A, φ')" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="state.u[22]" valueReference="211" description="quasi-velocity (Θ', v_A, φ')" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="state.u[23]" valueReference="212" description="quasi-velocity (Θ', v_A, φ')" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="state.energy.dissipated" valueReference="213" description="friction work" causality="local" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="state.energy.input" valueReference="214" description="actuator work" causality="local" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.theta[1])" valueReference="215" description="time derivative of state.theta[1]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="165"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.theta[2])" valueReference="216" description="time derivative of state.theta[2]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="166"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.theta[3])" valueReference="217" description="time derivative of state.theta[3]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="167"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.theta[4])" valueReference="218" description="time derivative of state.theta[4]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="168"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.theta[5])" valueReference="219" description="time derivative of state.theta[5]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="169"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.theta[6])" valueReference="220" description="time derivative of state.theta[6]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="170"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.theta[7])" valueReference="221" description="time derivative of state.theta[7]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="171"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.theta[8])" valueReference="222" description="time derivative of state.theta[8]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="172"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.theta[9])" valueReference="223" description="time derivative of state.theta[9]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="173"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.theta[10])" valueReference="224" description="time derivative of state.theta[10]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="174"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.theta[11])" valueReference="225" description="time derivative of state.theta[11]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="175"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.theta[12])" valueReference="226" description="time derivative of state.theta[12]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="176"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.theta[13])" valueReference="227" description="time derivative of state.theta[13]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="177"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.theta[14])" valueReference="228" description="time derivative of state.theta[14]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="178"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.theta[15])" valueReference="229" description="time derivative of state.theta[15]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="179"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.theta[16])" valueReference="230" description="time derivative of state.theta[16]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="180"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.theta[17])" valueReference="231" description="time derivative of state.theta[17]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="181"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.theta[18])" valueReference="232" description="time derivative of state.theta[18]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="182"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.theta[19])" valueReference="233" description="time derivative of state.theta[19]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="183"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.theta[20])" valueReference="234" description="time derivative of state.theta[20]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="184"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.theta[21])" valueReference="235" description="time derivative of state.theta[21]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="185"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.base.x)" valueReference="236" description="time derivative of state.base.x" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="186"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.base.y)" valueReference="237" description="time derivative of state.base.y" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="187"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.base.phi)" valueReference="238" description="time derivative of state.base.phi" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="188"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.wheel.angle[1])" valueReference="239" description="time derivative of state.wheel.angle[1]" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="189"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.wheel.angle[2])" valueReference="240" description="time derivative of state.wheel.angle[2]" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="190"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.u[1])" valueReference="241" description="time derivative of state.u[1]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="191"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.u[2])" valueReference="242" description="time derivative of state.u[2]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="192"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.u[3])" valueReference="243" description="time derivative of state.u[3]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="193"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.u[4])" valueReference="244" description="time derivative of state.u[4]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="194"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.u[5])" valueReference="245" description="time derivative of state.u[5]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="195"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.u[6])" valueReference="246" description="time derivative of state.u[6]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="196"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.u[7])" valueReference="247" description="time derivative of state.u[7]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="197"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.u[8])" valueReference="248" description="time derivative of state.u[8]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="198"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.u[9])" valueReference="249" description="time derivative of state.u[9]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="199"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.u[10])" valueReference="250" description="time derivative of state.u[10]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="200"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.u[11])" valueReference="251" description="time derivative of state.u[11]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="201"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.u[12])" valueReference="252" description="time derivative of state.u[12]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="202"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.u[13])" valueReference="253" description="time derivative of state.u[13]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="203"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.u[14])" valueReference="254" description="time derivative of state.u[14]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="204"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.u[15])" valueReference="255" description="time derivative of state.u[15]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="205"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.u[16])" valueReference="256" description="time derivative of state.u[16]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="206"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.u[17])" valueReference="257" description="time derivative of state.u[17]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="207"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.u[18])" valueReference="258" description="time derivative of state.u[18]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="208"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.u[19])" valueReference="259" description="time derivative of state.u[19]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="209"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.u[20])" valueReference="260" description="time derivative of state.u[20]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="210"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.u[21])" valueReference="261" description="time derivative of state.u[21]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="211"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.u[22])" valueReference="262" description="time derivative of state.u[22]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="212"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.u[23])" valueReference="263" description="time derivative of state.u[23]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="213"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.energy.dissipated)" valueReference="264" description="time derivative of state.energy.dissipated" causality="local" variability="continuous" initial="calculated">
      <Real unit="W" derivative="214"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.energy.input)" valueReference="265" description="time derivative of state.energy.input" causality="local" variability="continuous" initial="calculated">
      <Real unit="W" derivative="215"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="25" dependencies="166" dependenciesKind="dependent"/>
      <Unknown index="26" dependencies="167" dependenciesKind="dependent"/>
      <Unknown index="27" dependencies="192" dependenciesKind="dependent"/>
      <Unknown index="28" dependencies="193" dependenciesKind="dependent"/>
      <Unknown index="29" dependencies="168" dependenciesKind="dependent"/>
      <Unknown index="30" dependencies="169" dependenciesKind="dependent"/>
      <Unknown index="31" dependencies="194" dependenciesKind="dependent"/>
      <Unknown index="32" dependencies="195" dependenciesKind="dependent"/>
      <Unknown index="33" dependencies="115 116 117 118 119 165 166 167 168 169 170 172 173 174 175 176 179 180 181 182 183 191 192 193 194 195 198 199 200 201 202 205 206 207 208 209 212 213" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="34" dependencies="196" dependenciesKind="dependent"/>
      <Unknown index="35" dependencies="115 116 117 118 119 165 166 167 168 169 171 172 173 174 175 176 179 180 181 182 183 191 192 193 194 195 198 199 200 201 202 205 206 207 208 209 212 213" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="36" dependencies="197" dependenciesKind="dependent"/>
      <Unknown index="54" dependencies="173" dependenciesKind="dependent"/>
      <Unknown index="55" dependencies="174" dependenciesKind="dependent"/>
      <Unknown index="56" dependencies="199" dependenciesKind="dependent"/>
      <Unknown index="57" dependencies="200" dependenciesKind="dependent"/>
      <Unknown index="58" dependencies="175" dependenciesKind="dependent"/>
      <Unknown index="59" dependencies="176" dependenciesKind="dependent"/>
      <Unknown index="60" dependencies="201" dependenciesKind="dependent"/>
      <Unknown index="61" dependencies="202" dependenciesKind="dependent"/>
      <Unknown index="62" dependencies="115 116 117 118 119 165 166 167 168 169 172 173 174 175 176 177 179 180 181 182 183 191 192 193 194 195 198 199 200 201 202 205 206 207 208 209 212 213" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="63" dependencies="203" dependenciesKind="dependent"/>
      <Unknown index="64" dependencies="115 116 117 118 119 165 166 167 168 169 172 173 174 175 176 178 179 180 181 182 183 191 192 193 194 195 198 199 200 201 202 205 206 207 208 209 212 213" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="65" dependencies="204" dependenciesKind="dependent"/>
      <Unknown index="83" dependencies="180" dependenciesKind="dependent"/>
      <Unknown index="84" dependencies="181" dependenciesKind="dependent"/>
      <Unknown index="85" dependencies="206" dependenciesKind="dependent"/>
      <Unknown index="86" dependencies="207" dependenciesKind="dependent"/>
      <Unknown index="87" dependencies="182" dependenciesKind="dependent"/>
      <Unknown index="88" dependencies="183" dependenciesKind="dependent"/>
      <Unknown index="89" dependencies="208" dependenciesKind="dependent"/>
      <Unknown index="90" dependencies="209" dependenciesKind="dependent"/>
      <Unknown index="91" dependencies="115 116 117 118 119 165 166 167 168 169 172 173 174 175 176 179 180 181 182 183 184 191 192 193 194 195 198 199 200 201 202 205 206 207 208 209 212 213" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="92" dependencies="210" dependenciesKind="dependent"/>
      <Unknown index="93" dependencies="115 116 117 118 119 165 166 167 168 169 172 173 174 175 176 179 180 181 182 183 185 191 192 193 194 195 198 199 200 201 202 205 206 207 208 209 212 213" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="94" dependencies="211" dependenciesKind="dependent"/>
      <Unknown index="120" dependencies="165" dependenciesKind="dependent"/>
      <Unknown index="121" dependencies="172" dependenciesKind="dependent"/>
      <Unknown index="122" dependencies="179" dependenciesKind="dependent"/>
      <Unknown index="123" dependencies="191" dependenciesKind="dependent"/>
      <Unknown index="124" dependencies="198" dependenciesKind="dependent"/>
      <Unknown index="125" dependencies="205" dependenciesKind="dependent"/>
      <Unknown index="126" dependencies="186" dependenciesKind="dependent"/>
      <Unknown index="127" dependencies="187" dependenciesKind="dependent"/>
      <Unknown index="128" dependencies="188" dependenciesKind="dependent"/>
      <Unknown index="129" dependencies="212" dependenciesKind="dependent"/>
      <Unknown index="130" dependencies="213" dependenciesKind="dependent"/>
      <Unknown index="131" dependencies="189" dependenciesKind="dependent"/>
      <Unknown index="132" dependencies="190" dependenciesKind="dependent"/>
      <Unknown index="133" dependencies="212 213" dependenciesKind="dependent dependent"/>
      <Unknown index="134" dependencies="212 213" dependenciesKind="dependent dependent"/>
      <Unknown index="135" dependencies="115 116 117 118 119 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 186 188 191 192 193 194 195 198 199 200 201 202 205 206 207 208 209 212 213" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="136" dependencies="115 116 117 118 119 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 187 188 191 192 193 194 195 198 199 200 201 202 205 206 207 208 209 212 213" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="137" dependencies="115 116 117 118 119 165 166 167 168 169 171 172 173 174 175 176 177 178 179 180 181 182 183 184 191 192 193 194 195 198 199 200 201 202 205 206 207 208 209 212 213" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="138" dependencies="115 116 117 118 119 165 166 167 168 169 171 172 173 174 175 176 178 179 180 181 182 183 185 188 191 192 193 194 195 198 199 200 201 202 205 206 207 208 209 212 213" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="139" dependencies="115 116 117 118 119 165 166 167 168 169 171 172 173 174 175 176 178 179 180 181 182 183 185 188 191 192 193 194 195 198 199 200 201 202 205 206 207 208 209 212 213" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="140" dependencies="115 116 117 118 119 165 166 167 168 169 171 172 173 174 175 176 178 179 180 181 182 183 185 188 191 192 193 194 195 198 199 200 201 202 205 206 207 208 209 212 213" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="141" dependencies="115 116 117 118 119 165 166 167 168 169 171 172 173 174 175 176 178 179 180 181 182 183 185 188 191 192 193 194 195 198 199 200 201 202 205 206 207 208 209 212 213" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="142" dependencies="115 116 117 118 119 165 166 167 168 169 171 172 173 174 175 176 178 179 180 181 182 183 188 191 192 193 194 195 198 199 200 201 202 205 206 207 208 209 212 213" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="143" dependencies="115 116 117 118 119 165 166 167 168 169 171 172 173 174 175 176 178 179 180 181 182 183 185 188 191 192 193 194 195 198 199 200 201 202 205 206 207 208 209 212 213" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="144" dependencies="115 116 117 118 119 165 166 167 168 169 171 172 173 174 175 176 178 179 180 181 182 183 185 188 191 192 193 194 195 198 199 200 201 202 205 206 207 208 209 212 213" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="145" dependencies="115 116 117 118 119 165 166 167 168 169 171 172 173 174 175 176 178 179 180 181 182 183 188 191 192 193 194 195 198 199 200 201 202 205 206 207 208 209 212 213" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="146" dependencies="115 116 117 118 119 165 166 167 168 169 171 172 173 174 175 176 178 179 180 181 182 183 185 188 191 192 193 194 195 198 199 200 201 202 205 206 207 208 209 212 213" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="147" dependencies="115 116 117 118 119 165 166 167 168 169 171 172 173 174 175 176 178 179 180 181 182 183 185 188 191 192 193 194 195 198 199 200 201 202 205 206 207 208 209 212 213" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="148" dependencies="115 116 117 118 119 165 166 167 168 169 171 172 173 174 175 176 178 179 180 181 182 183 191 192 193 194 195 198 199 200 201 202 205 206 207 208 209 212 213" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="149" dependencies="115 116 117 118 119 165 166 167 168 169 171 172 173 174 175 176 178 179 180 181 182 183 185 191 192 193 194 195 198 199 200 201 202 205 206 207 208 209 212 213" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="150" dependencies="115 116 117 118 119 165 166 167 168 169 171 172 173 174 175 176 178 179 180 181 182 183 185 191 192 193 194 195 198 199 200 201 202 205 206 207 208 209 212 213" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="151" dependencies="165 172 179 186 188" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="152" dependencies="165 172 179 187 188" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="153" dependencies="172 179" dependenciesKind="dependent dependent"/>
      <Unknown index="154" dependencies="115 116 117 118 119 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="155" dependencies="115 116 117 118 119 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 191 192 193 194 195 198 199 200 201 202 205 206 207 208 209 212 213" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="156" dependencies="214" dependenciesKind="dependent"/>
      <Unknown index="157" dependencies="215" dependenciesKind="dependent"/>
      <Unknown index="158" dependencies="115 116 117 118 119 191 198 205 212 213" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </Outputs>
    <Derivatives>
      <Unknown index="216" dependencies="191" dependenciesKind="dependent"/>
      <Unknown index="217" dependencies="192" dependenciesKind="dependent"/>
      <Unknown index="218" dependencies="193" dependenciesKind="dependent"/>
      <Unknown index="219" dependencies="194" dependenciesKind="dependent"/>
      <Unknown index="220" dependencies="195" dependenciesKind="dependent"/>
      <Unknown index="221" dependencies="196" dependenciesKind="dependent"/>
      <Unknown index="222" dependencies="197" dependenciesKind="dependent"/>
      <Unknown index="223" dependencies="198" dependenciesKind="dependent"/>
      <Unknown index="224" dependencies="199" dependenciesKind="dependent"/>
      <Unknown index="225" dependencies="200" dependenciesKind="dependent"/>
      <Unknown index="226" dependencies="201" dependenciesKind="dependent"/>
      <Unknown index="227" dependencies="202" dependenciesKind="dependent"/>
      <Unknown index="228" dependencies="203" dependenciesKind="dependent"/>
      <Unknown index="229" dependencies="204" dependenciesKind="dependent"/>
      <Unknown index="230" dependencies="205" dependenciesKind="dependent"/>
      <Unknown index="231" dependencies="206" dependenciesKind="dependent"/>
      <Unknown index="232" dependencies="207" dependenciesKind="dependent"/>
      <Unknown index="233" dependencies="208" dependenciesKind="dependent"/>
      <Unknown index="234" dependencies="209" dependenciesKind="dependent"/>
      <Unknown index="235" dependencies="210" dependenciesKind="dependent"/>
      <Unknown index="236" dependencies="211" dependenciesKind="dependent"/>
      <Unknown index="237" dependencies="188 212" dependenciesKind="dependent dependent"/>
      <Unknown index="238" dependencies="188 212" dependenciesKind="dependent dependent"/>
      <Unknown index="239" dependencies="213" dependenciesKind="dependent"/>
      <Unknown index="240" dependencies="212 213" dependenciesKind="dependent dependent"/>
      <Unknown index="241" dependencies="212 213" dependenciesKind="dependent dependent"/>
      <Unknown index="242" dependencies="115 116 117 118 119 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="243" dependencies="115 116 117 118 119 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="244" dependencies="115 116 117 118 119 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="245" dependencies="115 116 117 118 119 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="246" dependencies="115 116 117 118 119 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="247" dependencies="115 116 117 118 119 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="248" dependencies="115 116 117 118 119 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="249" dependencies="115 116 117 118 119 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="250" dependencies="115 116 117 118 119 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="251" dependencies="115 116 117 118 119 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="252" dependencies="115 116 117 118 119 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="253" dependencies="115 116 117 118 119 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="254" dependencies="115 116 117 118 119 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="255" dependencies="115 116 117 118 119 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="256" dependencies="115 116 117 118 119 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="257" dependencies="115 116 117 118 119 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="258" dependencies="115 116 117 118 119 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="259" dependencies="115 116 117 118 119 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="260" dependencies="115 116 117 118 119 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="261" dependencies="115 116 117 118 119 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="262" dependencies="115 116 117 118 119 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="263" dependencies="115 116 117 118 119 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="264" dependencies="115 116 117 118 119 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="265" dependencies="192 193 194 195 196 197 199 200 201 202 203 204 206 207 208 209 210 211" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="266" dependencies="115 116 117 118 119 191 198 205 212 213" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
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
      <Unknown index="179"/>
      <Unknown index="180"/>
      <Unknown index="181"/>
      <Unknown index="182"/>
      <Unknown index="183"/>
      <Unknown index="184"/>
      <Unknown index="185"/>
      <Unknown index="186"/>
      <Unknown index="187"/>
      <Unknown index="188"/>
      <Unknown index="189"/>
      <Unknown index="190"/>
      <Unknown index="191"/>
      <Unknown index="192"/>
      <Unknown index="193"/>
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
      <Unknown index="222"/>
      <Unknown index="223"/>
      <Unknown index="224"/>
      <Unknown index="225"/>
      <Unknown index="226"/>
      <Unknown index="227"/>
      <Unknown index="228"/>
      <Unknown index="229"/>
      <Unknown index="230"/>
      <Unknown index="231"/>
      <Unknown index="232"/>
      <Unknown index="233"/>
      <Unknown index="234"/>
      <Unknown index="235"/>
      <Unknown index="236"/>
      <Unknown index="237"/>
      <Unknown index="238"/>
      <Unknown index="239"/>
      <Unknown index="240"/>
      <Unknown index="241"/>
      <Unknown index="242"/>
      <Unknown index="243"/>
      <Unknown index="244"/>
      <Unknown index="245"/>
      <Unknown index="246"/>
      <Unknown index="247"/>
      <Unknown index="248"/>
      <Unknown index="249"/>
      <Unknown index="250"/>
      <Unknown index="251"/>
      <Unknown index="252"/>
      <Unknown index="253"/>
      <Unknown index="254"/>
      <Unknown index="255"/>
      <Unknown index="256"/>
      <Unknown index="257"/>
      <Unknown index="258"/>
      <Unknown index="259"/>
      <Unknown index="260"/>
      <Unknown index="261"/>
      <Unknown index="262"/>
      <Unknown index="263"/>
      <Unknown index="264"/>
      <Unknown index="265"/>
      <Unknown index="266"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
