<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="PID3" guid="{d22e421b-e138-5d3d-9567-b660b7537beb}" description="3-joint PID under motor torque limits, back-calculation anti-windup, bumpless start; defaults for the R-R-R arm" author="robofmu" version="0.1.0" license="MIT OR Apache-2.0" generationTool="robofmu 0.1.0" generationDateAndTime="2026-12-25T08:17:28Z" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="PID3" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="PID3" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="N.m/(rad.s)">
      <BaseUnit kg="1" m="2" s="-3" rad="-1"/>
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
    </Unit>
    <Unit name="N.m/s">
      <BaseUnit kg="1" m="2" s="-3"/>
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
    <ScalarVariable name="kp[1]" valueReference="7" description="joint 1: proportional gain" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0" start="170"/>
    </ScalarVariable>
    <ScalarVariable name="kp[2]" valueReference="8" description="joint 2: proportional gain" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0" start="600"/>
    </ScalarVariable>
    <ScalarVariable name="kp[3]" valueReference="9" description="joint 3: proportional gain" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0" start="40"/>
    </ScalarVariable>
    <ScalarVariable name="ki[1]" valueReference="10" description="joint 1: integral gain" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/(rad.s)" min="0" start="1100"/>
    </ScalarVariable>
    <ScalarVariable name="ki[2]" valueReference="11" description="joint 2: integral gain" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/(rad.s)" min="0" start="4000"/>
    </ScalarVariable>
    <ScalarVariable name="ki[3]" valueReference="12" description="joint 3: integral gain" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/(rad.s)" min="0" start="270"/>
    </ScalarVariable>
    <ScalarVariable name="kd[1]" valueReference="13" description="joint 1: derivative gain (on the measured rate error)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="8.6"/>
    </ScalarVariable>
    <ScalarVariable name="kd[2]" valueReference="14" description="joint 2: derivative gain (on the measured rate error)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="30"/>
    </ScalarVariable>
    <ScalarVariable name="kd[3]" valueReference="15" description="joint 3: derivative gain (on the measured rate error)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max[1]" valueReference="16" description="joint 1: motor torque limit, &gt; 0; tau is clamped to +-tau_max" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max[2]" valueReference="17" description="joint 2: motor torque limit, &gt; 0; tau is clamped to +-tau_max" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="30"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max[3]" valueReference="18" description="joint 3: motor torque limit, &gt; 0; tau is clamped to +-tau_max" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="tracking_time[1]" valueReference="19" description="joint 1: back-calculation anti-windup time constant, &gt; 0: dI/dt = ki e + (tau - v)/tracking_time" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="tracking_time[2]" valueReference="20" description="joint 2: back-calculation anti-windup time constant, &gt; 0: dI/dt = ki e + (tau - v)/tracking_time" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="tracking_time[3]" valueReference="21" description="joint 3: back-calculation anti-windup time constant, &gt; 0: dI/dt = ki e + (tau - v)/tracking_time" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="tau0[1]" valueReference="22" description="torque of joint 1 before the controller starts: the integrator starts at tau0 - kp e0 - kd ed0 so that the first feedback torque is tau0 (bumpless start)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau0[2]" valueReference="23" description="torque of joint 2 before the controller starts: the integrator starts at tau0 - kp e0 - kd ed0 so that the first feedback torque is tau0 (bumpless start)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau0[3]" valueReference="24" description="torque of joint 3 before the controller starts: the integrator starts at tau0 - kp e0 - kd ed0 so that the first feedback torque is tau0 (bumpless start)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_ref[1]" valueReference="25" description="reference angle of joint 1" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_ref[2]" valueReference="26" description="reference angle of joint 2" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_ref[3]" valueReference="27" description="reference angle of joint 3" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd_ref[1]" valueReference="28" description="reference rate of joint 1" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd_ref[2]" valueReference="29" description="reference rate of joint 2" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd_ref[3]" valueReference="30" description="reference rate of joint 3" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q[1]" valueReference="31" description="measured angle of joint 1" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q[2]" valueReference="32" description="measured angle of joint 2" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q[3]" valueReference="33" description="measured angle of joint 3" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd[1]" valueReference="34" description="measured rate of joint 1" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd[2]" valueReference="35" description="measured rate of joint 2" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd[3]" valueReference="36" description="measured rate of joint 3" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_ff[1]" valueReference="37" description="feed-forward torque of joint 1 (e.g. gravity), added before the limit" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_ff[2]" valueReference="38" description="feed-forward torque of joint 2 (e.g. gravity), added before the limit" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_ff[3]" valueReference="39" description="feed-forward torque of joint 3 (e.g. gravity), added before the limit" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[1]" valueReference="40" description="motor torque of joint 1, clamp(kp e + kd ed + I + tau_ff, +-tau_max)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[2]" valueReference="41" description="motor torque of joint 2, clamp(kp e + kd ed + I + tau_ff, +-tau_max)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[3]" valueReference="42" description="motor torque of joint 3, clamp(kp e + kd ed + I + tau_ff, +-tau_max)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="e[1]" valueReference="43" description="tracking error q_ref - q of joint 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="e[2]" valueReference="44" description="tracking error q_ref - q of joint 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="e[3]" valueReference="45" description="tracking error q_ref - q of joint 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="solver.method_index" valueReference="46" description="Integer twin of solver.method for masters without Enumeration support (libcosim): 0 = use solver.method; 1 dopri45, 2 rk4, 3 sdirk4, 4 rosw, 5 rosw4. Non-zero wins over a default solver.method; both set to different methods is an error at initialisation" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="state.integral[1]" valueReference="47" description="integral term I of joint 1" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="state.integral[2]" valueReference="48" description="integral term I of joint 2" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="state.integral[3]" valueReference="49" description="integral term I of joint 3" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.integral[1])" valueReference="50" description="time derivative of state.integral[1]" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m/s" derivative="48"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.integral[2])" valueReference="51" description="time derivative of state.integral[2]" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m/s" derivative="49"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.integral[3])" valueReference="52" description="time derivative of state.integral[3]" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m/s" derivative="50"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="41" dependencies="26 29 32 35 38 48" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="42" dependencies="27 30 33 36 39 49" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="43" dependencies="28 31 34 37 40 50" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="44" dependencies="26 32" dependenciesKind="dependent dependent"/>
      <Unknown index="45" dependencies="27 33" dependenciesKind="dependent dependent"/>
      <Unknown index="46" dependencies="28 34" dependenciesKind="dependent dependent"/>
    </Outputs>
    <Derivatives>
      <Unknown index="51" dependencies="26 29 32 35 38 48" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="52" dependencies="27 30 33 36 39 49" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="53" dependencies="28 31 34 37 40 50" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
