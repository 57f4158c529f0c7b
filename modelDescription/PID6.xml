<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="PID6" guid="{45558395-0220-5c64-88ee-b0ac13db594e}" description="6-joint PID under motor torque limits, back-calculation anti-windup, bumpless start; defaults for ZORO-1" author="robofmu" version="0.1.0" license="MIT OR Apache-2.0" generationTool="robofmu 0.1.0" generationDateAndTime="2026-12-25T08:17:28Z" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="PID6" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="PID6" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
      <Real unit="N.m/rad" min="0" start="77"/>
    </ScalarVariable>
    <ScalarVariable name="kp[2]" valueReference="8" description="joint 2: proportional gain" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0" start="190"/>
    </ScalarVariable>
    <ScalarVariable name="kp[3]" valueReference="9" description="joint 3: proportional gain" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0" start="140"/>
    </ScalarVariable>
    <ScalarVariable name="kp[4]" valueReference="10" description="joint 4: proportional gain" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0" start="2.8"/>
    </ScalarVariable>
    <ScalarVariable name="kp[5]" valueReference="11" description="joint 5: proportional gain" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0" start="9.1"/>
    </ScalarVariable>
    <ScalarVariable name="kp[6]" valueReference="12" description="joint 6: proportional gain" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0" start="0.12"/>
    </ScalarVariable>
    <ScalarVariable name="ki[1]" valueReference="13" description="joint 1: integral gain" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/(rad.s)" min="0" start="510"/>
    </ScalarVariable>
    <ScalarVariable name="ki[2]" valueReference="14" description="joint 2: integral gain" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/(rad.s)" min="0" start="1200"/>
    </ScalarVariable>
    <ScalarVariable name="ki[3]" valueReference="15" description="joint 3: integral gain" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/(rad.s)" min="0" start="920"/>
    </ScalarVariable>
    <ScalarVariable name="ki[4]" valueReference="16" description="joint 4: integral gain" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/(rad.s)" min="0" start="19"/>
    </ScalarVariable>
    <ScalarVariable name="ki[5]" valueReference="17" description="joint 5: integral gain" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/(rad.s)" min="0" start="60"/>
    </ScalarVariable>
    <ScalarVariable name="ki[6]" valueReference="18" description="joint 6: integral gain" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/(rad.s)" min="0" start="0.8"/>
    </ScalarVariable>
    <ScalarVariable name="kd[1]" valueReference="19" description="joint 1: derivative gain (on the measured rate error)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="3.9"/>
    </ScalarVariable>
    <ScalarVariable name="kd[2]" valueReference="20" description="joint 2: derivative gain (on the measured rate error)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="9.3"/>
    </ScalarVariable>
    <ScalarVariable name="kd[3]" valueReference="21" description="joint 3: derivative gain (on the measured rate error)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="6.9"/>
    </ScalarVariable>
    <ScalarVariable name="kd[4]" valueReference="22" description="joint 4: derivative gain (on the measured rate error)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="0.14"/>
    </ScalarVariable>
    <ScalarVariable name="kd[5]" valueReference="23" description="joint 5: derivative gain (on the measured rate error)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="0.45"/>
    </ScalarVariable>
    <ScalarVariable name="kd[6]" valueReference="24" description="joint 6: derivative gain (on the measured rate error)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="0.006"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max[1]" valueReference="25" description="joint 1: motor torque limit, &gt; 0; tau is clamped to +-tau_max" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="40"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max[2]" valueReference="26" description="joint 2: motor torque limit, &gt; 0; tau is clamped to +-tau_max" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="40"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max[3]" valueReference="27" description="joint 3: motor torque limit, &gt; 0; tau is clamped to +-tau_max" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max[4]" valueReference="28" description="joint 4: motor torque limit, &gt; 0; tau is clamped to +-tau_max" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max[5]" valueReference="29" description="joint 5: motor torque limit, &gt; 0; tau is clamped to +-tau_max" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max[6]" valueReference="30" description="joint 6: motor torque limit, &gt; 0; tau is clamped to +-tau_max" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="tracking_time[1]" valueReference="31" description="joint 1: back-calculation anti-windup time constant, &gt; 0: dI/dt = ki e + (tau - v)/tracking_time" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="tracking_time[2]" valueReference="32" description="joint 2: back-calculation anti-windup time constant, &gt; 0: dI/dt = ki e + (tau - v)/tracking_time" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="tracking_time[3]" valueReference="33" description="joint 3: back-calculation anti-windup time constant, &gt; 0: dI/dt = ki e + (tau - v)/tracking_time" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="tracking_time[4]" valueReference="34" description="joint 4: back-calculation anti-windup time constant, &gt; 0: dI/dt = ki e + (tau - v)/tracking_time" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="tracking_time[5]" valueReference="35" description="joint 5: back-calculation anti-windup time constant, &gt; 0: dI/dt = ki e + (tau - v)/tracking_time" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="tracking_time[6]" valueReference="36" description="joint 6: back-calculation anti-windup time constant, &gt; 0: dI/dt = ki e + (tau - v)/tracking_time" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="tau0[1]" valueReference="37" description="torque of joint 1 before the controller starts: the integrator starts at tau0 - kp e0 - kd ed0 so that the first feedback torque is tau0 (bumpless start)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau0[2]" valueReference="38" description="torque of joint 2 before the controller starts: the integrator starts at tau0 - kp e0 - kd ed0 so that the first feedback torque is tau0 (bumpless start)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau0[3]" valueReference="39" description="torque of joint 3 before the controller starts: the integrator starts at tau0 - kp e0 - kd ed0 so that the first feedback torque is tau0 (bumpless start)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau0[4]" valueReference="40" description="torque of joint 4 before the controller starts: the integrator starts at tau0 - kp e0 - kd ed0 so that the first feedback torque is tau0 (bumpless start)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau0[5]" valueReference="41" description="torque of joint 5 before the controller starts: the integrator starts at tau0 - kp e0 - kd ed0 so that the first feedback torque is tau0 (bumpless start)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau0[6]" valueReference="42" description="torque of joint 6 before the controller starts: the integrator starts at tau0 - kp e0 - kd ed0 so that the first feedback torque is tau0 (bumpless start)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_ref[1]" valueReference="43" description="reference angle of joint 1" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_ref[2]" valueReference="44" description="reference angle of joint 2" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_ref[3]" valueReference="45" description="reference angle of joint 3" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_ref[4]" valueReference="46" description="reference angle of joint 4" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_ref[5]" valueReference="47" description="reference angle of joint 5" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_ref[6]" valueReference="48" description="reference angle of joint 6" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd_ref[1]" valueReference="49" description="reference rate of joint 1" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd_ref[2]" valueReference="50" description="reference rate of joint 2" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd_ref[3]" valueReference="51" description="reference rate of joint 3" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd_ref[4]" valueReference="52" description="reference rate of joint 4" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd_ref[5]" valueReference="53" description="reference rate of joint 5" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd_ref[6]" valueReference="54" description="reference rate of joint 6" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q[1]" valueReference="55" description="measured angle of joint 1" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q[2]" valueReference="56" description="measured angle of joint 2" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q[3]" valueReference="57" description="measured angle of joint 3" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q[4]" valueReference="58" description="measured angle of joint 4" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q[5]" valueReference="59" description="measured angle of joint 5" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q[6]" valueReference="60" description="measured angle of joint 6" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd[1]" valueReference="61" description="measured rate of joint 1" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd[2]" valueReference="62" description="measured rate of joint 2" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd[3]" valueReference="63" description="measured rate of joint 3" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd[4]" valueReference="64" description="measured rate of joint 4" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd[5]" valueReference="65" description="measured rate of joint 5" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd[6]" valueReference="66" description="measured rate of joint 6" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_ff[1]" valueReference="67" description="feed-forward torque of joint 1 (e.g. gravity), added before the limit" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_ff[2]" valueReference="68" description="feed-forward torque of joint 2 (e.g. gravity), added before the limit" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_ff[3]" valueReference="69" description="feed-forward torque of joint 3 (e.g. gravity), added before the limit" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_ff[4]" valueReference="70" description="feed-forward torque of joint 4 (e.g. gravity), added before the limit" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_ff[5]" valueReference="71" description="feed-forward torque of joint 5 (e.g. gravity), added before the limit" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_ff[6]" valueReference="72" description="feed-forward torque of joint 6 (e.g. gravity), added before the limit" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[1]" valueReference="73" description="motor torque of joint 1, clamp(kp e + kd ed + I + tau_ff, +-tau_max)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[2]" valueReference="74" description="motor torque of joint 2, clamp(kp e + kd ed + I + tau_ff, +-tau_max)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[3]" valueReference="75" description="motor torque of joint 3, clamp(kp e + kd ed + I + tau_ff, +-tau_max)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[4]" valueReference="76" description="motor torque of joint 4, clamp(kp e + kd ed + I + tau_ff, +-tau_max)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[5]" valueReference="77" description="motor torque of joint 5, clamp(kp e + kd ed + I + tau_ff, +-tau_max)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[6]" valueReference="78" description="motor torque of joint 6, clamp(kp e + kd ed + I + tau_ff, +-tau_max)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="e[1]" valueReference="79" description="tracking error q_ref - q of joint 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="e[2]" valueReference="80" description="tracking error q_ref - q of joint 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="e[3]" valueReference="81" description="tracking error q_ref - q of joint 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="e[4]" valueReference="82" description="tracking error q_ref - q of joint 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="e[5]" valueReference="83" description="tracking error q_ref - q of joint 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="e[6]" valueReference="84" description="tracking error q_ref - q of joint 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="solver.method_index" valueReference="85" description="Integer twin of solver.method for masters without Enumeration support (libcosim): 0 = use solver.method; 1 dopri45, 2 rk4, 3 sdirk4, 4 rosw, 5 rosw4. Non-zero wins over a default solver.method; both set to different methods is an error at initialisation" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="state.integral[1]" valueReference="86" description="integral term I of joint 1" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="state.integral[2]" valueReference="87" description="integral term I of joint 2" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="state.integral[3]" valueReference="88" description="integral term I of joint 3" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="state.integral[4]" valueReference="89" description="integral term I of joint 4" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="state.integral[5]" valueReference="90" description="integral term I of joint 5" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="state.integral[6]" valueReference="91" description="integral term I of joint 6" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.integral[1])" valueReference="92" description="time derivative of state.integral[1]" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m/s" derivative="87"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.integral[2])" valueReference="93" description="time derivative of state.integral[2]" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m/s" derivative="88"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.integral[3])" valueReference="94" description="time derivative of state.integral[3]" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m/s" derivative="89"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.integral[4])" valueReference="95" description="time derivative of state.integral[4]" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m/s" derivative="90"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.integral[5])" valueReference="96" description="time derivative of state.integral[5]" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m/s" derivative="91"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.integral[6])" valueReference="97" description="time derivative of state.integral[6]" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m/s" derivative="92"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="74" dependencies="44 50 56 62 68 87" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="75" dependencies="45 51 57 63 69 88" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="76" dependencies="46 52 58 64 70 89" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="77" dependencies="47 53 59 65 71 90" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="78" dependencies="48 54 60 66 72 91" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="79" dependencies="49 55 61 67 73 92" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="80" dependencies="44 56" dependenciesKind="dependent dependent"/>
      <Unknown index="81" dependencies="45 57" dependenciesKind="dependent dependent"/>
      <Unknown index="82" dependencies="46 58" dependenciesKind="dependent dependent"/>
      <Unknown index="83" dependencies="47 59" dependenciesKind="dependent dependent"/>
      <Unknown index="84" dependencies="48 60" dependenciesKind="dependent dependent"/>
      <Unknown index="85" dependencies="49 61" dependenciesKind="dependent dependent"/>
    </Outputs>
    <Derivatives>
      <Unknown index="93" dependencies="44 50 56 62 68 87" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="94" dependencies="45 51 57 63 69 88" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="95" dependencies="46 52 58 64 70 89" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="96" dependencies="47 53 59 65 71 90" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="97" dependencies="48 54 60 66 72 91" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="98" dependencies="49 55 61 67 73 92" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    </Derivatives>
    <InitialUnknowns>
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
      <Unknown index="87"/>
      <Unknown index="88"/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
