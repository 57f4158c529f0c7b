//! One FMU instance: the state machines of FMI 2.0 Co-Simulation (§4.2.4) and Model Exchange
//! (§3.2.3) around a generic [`Unit`], with every argument checked before anything changes.
//!
//! Conventions: an argument that is wrong (unknown value reference, non-finite value, a call
//! the current state does not allow) returns fmi2Error with a log line and leaves the instance
//! as it was, so that an importer can correct itself; a failure of the model itself (invalid
//! parameters at initialisation) moves the instance into the error state, as the standard
//! prescribes; a panic moves it into the fatal state.

use super::logger::Logger;
use super::machine::{allowed, FmuKind, Machine};
use super::state_format::{self, SavedState};
use super::types::*;
use crate::cosim::interface::{Causality, Kind, Slot, Variability};
use crate::cosim::{StepOutcome, Unit};

const INSTANCE_MAGIC: u64 = 0x726f_626f_666d_7532; // "robofmu2"

pub struct Instance {
    magic: u64,
    pub logger: Logger,
    unit: Box<dyn Unit>,
    guid: &'static str,
    pub machine: Machine,
    kind: FmuKind,
    /// Why the last step was discarded, for fmi2GetBooleanStatus(fmi2Terminated).
    discard_is_terminal: bool,
}

/// What fmi2CompletedIntegratorStep reports.
pub struct StepReport {
    pub enter_event_mode: bool,
    pub terminate_simulation: bool,
}

/// Outcome of an operation: the status and, for anything but OK, the message to log.
pub type Outcome = Result<fmi2Status, (fmi2Status, String)>;

fn err<T>(msg: impl Into<String>) -> Result<T, (fmi2Status, String)> {
    Err((fmi2Error, msg.into()))
}

impl Instance {
    pub fn new(logger: Logger, unit: Box<dyn Unit>, guid: &'static str, kind: FmuKind) -> Self {
        Instance {
            magic: INSTANCE_MAGIC,
            logger,
            unit,
            guid,
            machine: Machine::Instantiated,
            kind,
            discard_is_terminal: false,
        }
    }

    pub fn kind(&self) -> FmuKind {
        self.kind
    }

    /// Refuses a function of the other interface (fmi2DoStep on a Model Exchange instance,
    /// fmi2GetDerivatives on a Co-Simulation one).
    pub fn require_kind(&self, function: &str, kind: FmuKind) -> Result<(), (fmi2Status, String)> {
        if self.kind == kind {
            return Ok(());
        }
        let name = |k: FmuKind| match k {
            FmuKind::ModelExchange => "Model Exchange (fmi2ModelExchange)",
            FmuKind::CoSimulation => "Co-Simulation (fmi2CoSimulation)",
        };
        err(format!(
            "{function} is a {} function; this instance was instantiated for {}",
            name(kind),
            name(self.kind)
        ))
    }

    pub fn is_valid(&self) -> bool {
        self.magic == INSTANCE_MAGIC
    }

    pub fn invalidate(&mut self) {
        self.magic = 0;
    }

    pub fn guid(&self) -> &str {
        self.guid
    }

    /// Refuses a call that the current state does not allow.
    pub fn require(&self, function: &str, states: &[Machine]) -> Result<(), (fmi2Status, String)> {
        if states.contains(&self.machine) {
            return Ok(());
        }
        let names: Vec<String> = states.iter().map(|s| format!("{s:?}")).collect();
        err(format!(
            "{function} is not allowed in state {:?}; it is allowed in {}",
            self.machine,
            names.join(", ")
        ))
    }

    fn variable(
        &self,
        vr: fmi2ValueReference,
    ) -> Result<&crate::cosim::interface::Variable, (fmi2Status, String)> {
        let iface = self.unit.interface();
        iface.variable(vr).ok_or_else(|| {
            (
                fmi2Error,
                format!(
                    "unknown value reference {vr} (this FMU has value references 0..{})",
                    iface.variables.len().saturating_sub(1)
                ),
            )
        })
    }

    fn check_type(
        &self,
        vr: fmi2ValueReference,
        want: &str,
    ) -> Result<usize, (fmi2Status, String)> {
        let v = self.variable(vr)?;
        let is = match v.kind {
            Kind::Real { .. } => "Real",
            Kind::Integer { .. } | Kind::Enumeration { .. } => "Integer",
            Kind::Boolean { .. } => "Boolean",
        };
        if is != want {
            return err(format!(
                "value reference {vr} ({}) is a {is} variable, not {want}",
                v.name
            ));
        }
        Ok(vr as usize)
    }

    /// May `vr` be set now? FMI 2.0 §4.2.4: before initialisation parameters and inputs; in
    /// initialisation mode also; at communication points only inputs and tunable parameters.
    fn check_settable(&self, vr: fmi2ValueReference) -> Result<(), (fmi2Status, String)> {
        let v = self.variable(vr)?;
        let before_init = matches!(
            self.machine,
            Machine::Instantiated | Machine::InitializationMode
        );
        let ok = match v.causality {
            Causality::Input => true,
            // FMI 2.0 §3.2.3: tunable parameters change in Event Mode, not while integrating.
            Causality::Parameter => {
                before_init
                    || (v.variability == Variability::Tunable
                        && self.machine != Machine::ContinuousTimeMode)
            }
            _ => false,
        };
        if ok {
            return Ok(());
        }
        let why = match v.causality {
            Causality::Parameter if v.variability == Variability::Tunable => format!(
                "{} is a tunable parameter: set it in Event Mode, not in Continuous-Time Mode",
                v.name
            ),
            Causality::Parameter => format!(
                "{} is a fixed parameter: set it before fmi2ExitInitializationMode",
                v.name
            ),
            c => format!("{} has causality {c:?} and cannot be set", v.name),
        };
        err(why)
    }

    fn unit_err(status: fmi2Status) -> impl Fn(String) -> (fmi2Status, String) {
        move |m| (status, m)
    }

    pub fn setup_experiment(&mut self, tol: Option<f64>, start: f64, stop: Option<f64>) -> Outcome {
        self.require("fmi2SetupExperiment", allowed::SETUP)?;
        if !start.is_finite() {
            return err(format!("startTime = {start} must be finite"));
        }
        if let Some(t) = tol {
            if !(t.is_finite() && t > 0.0) {
                return err(format!("tolerance = {t} must be positive and finite"));
            }
        }
        if let Some(s) = stop {
            if !(s.is_finite() && s >= start) {
                return err(format!(
                    "stopTime = {s} must be finite and not before startTime = {start}"
                ));
            }
        }
        self.unit.setup_experiment(tol, start, stop);
        Ok(fmi2OK)
    }

    pub fn enter_initialization_mode(&mut self) -> Outcome {
        self.require("fmi2EnterInitializationMode", allowed::ENTER_INIT)?;
        self.machine = Machine::InitializationMode;
        Ok(fmi2OK)
    }

    pub fn exit_initialization_mode(&mut self) -> Outcome {
        self.require("fmi2ExitInitializationMode", allowed::EXIT_INIT)?;
        match self.unit.exit_initialization() {
            Ok(()) => {
                self.machine = match self.kind {
                    FmuKind::CoSimulation => Machine::StepComplete,
                    FmuKind::ModelExchange => Machine::EventMode,
                };
                Ok(fmi2OK)
            }
            Err(e) => {
                self.machine = Machine::Error;
                err(format!("initialisation failed: {e}"))
            }
        }
    }

    pub fn terminate(&mut self) -> Outcome {
        self.require("fmi2Terminate", allowed::TERMINATE)?;
        self.machine = Machine::Terminated;
        Ok(fmi2OK)
    }

    pub fn reset(&mut self) -> Outcome {
        self.require("fmi2Reset", allowed::RESET)?;
        self.unit.reset();
        self.machine = Machine::Instantiated;
        self.discard_is_terminal = false;
        Ok(fmi2OK)
    }

    pub fn get_real(&mut self, vrs: &[fmi2ValueReference], out: &mut [f64]) -> Outcome {
        self.require("fmi2GetReal", allowed::GET)?;
        for &vr in vrs {
            self.check_type(vr, "Real")?;
        }
        for (o, &vr) in out.iter_mut().zip(vrs) {
            *o = self
                .unit
                .get_real(vr as usize)
                .map_err(Self::unit_err(fmi2Error))?;
        }
        Ok(fmi2OK)
    }

    pub fn get_integer(&mut self, vrs: &[fmi2ValueReference], out: &mut [fmi2Integer]) -> Outcome {
        self.require("fmi2GetInteger", allowed::GET)?;
        for &vr in vrs {
            self.check_type(vr, "Integer")?;
        }
        for (o, &vr) in out.iter_mut().zip(vrs) {
            let v = self
                .unit
                .get_integer(vr as usize)
                .map_err(Self::unit_err(fmi2Error))?;
            *o = v as fmi2Integer;
        }
        Ok(fmi2OK)
    }

    pub fn get_boolean(&mut self, vrs: &[fmi2ValueReference], out: &mut [fmi2Boolean]) -> Outcome {
        self.require("fmi2GetBoolean", allowed::GET)?;
        for &vr in vrs {
            self.check_type(vr, "Boolean")?;
        }
        for (o, &vr) in out.iter_mut().zip(vrs) {
            let v = self
                .unit
                .get_boolean(vr as usize)
                .map_err(Self::unit_err(fmi2Error))?;
            *o = if v { fmi2True } else { fmi2False };
        }
        Ok(fmi2OK)
    }

    /// Checks every value before setting any, so that a refused call changes nothing.
    pub fn set_real(&mut self, vrs: &[fmi2ValueReference], values: &[f64]) -> Outcome {
        self.require("fmi2SetReal", allowed::SET)?;
        for (&vr, &v) in vrs.iter().zip(values) {
            self.check_type(vr, "Real")?;
            self.check_settable(vr)?;
            self.unit
                .check_real(vr as usize, v)
                .map_err(Self::unit_err(fmi2Error))?;
        }
        for (&vr, &v) in vrs.iter().zip(values) {
            self.unit
                .set_real(vr as usize, v)
                .map_err(Self::unit_err(fmi2Error))?;
        }
        Ok(fmi2OK)
    }

    pub fn set_integer(&mut self, vrs: &[fmi2ValueReference], values: &[fmi2Integer]) -> Outcome {
        self.require("fmi2SetInteger", allowed::SET)?;
        for (&vr, &v) in vrs.iter().zip(values) {
            self.check_type(vr, "Integer")?;
            self.check_settable(vr)?;
            self.unit
                .check_integer(vr as usize, v as i64)
                .map_err(Self::unit_err(fmi2Error))?;
        }
        for (&vr, &v) in vrs.iter().zip(values) {
            self.unit
                .set_integer(vr as usize, v as i64)
                .map_err(Self::unit_err(fmi2Error))?;
        }
        Ok(fmi2OK)
    }

    pub fn set_boolean(&mut self, vrs: &[fmi2ValueReference], values: &[fmi2Boolean]) -> Outcome {
        self.require("fmi2SetBoolean", allowed::SET)?;
        for &vr in vrs {
            self.check_type(vr, "Boolean")?;
            self.check_settable(vr)?;
        }
        for (&vr, &v) in vrs.iter().zip(values) {
            self.unit
                .set_boolean(vr as usize, v != fmi2False)
                .map_err(Self::unit_err(fmi2Error))?;
        }
        Ok(fmi2OK)
    }

    /// This FMU has no String variables: any value reference is unknown.
    pub fn strings(
        &mut self,
        function: &str,
        vrs: &[fmi2ValueReference],
        states: &[Machine],
    ) -> Outcome {
        self.require(function, states)?;
        for &vr in vrs {
            self.check_type(vr, "String")?;
        }
        Ok(fmi2OK)
    }

    pub fn do_step(&mut self, t: f64, h: f64) -> Outcome {
        self.require_kind("fmi2DoStep", FmuKind::CoSimulation)?;
        self.require("fmi2DoStep", allowed::DO_STEP)?;
        if !t.is_finite() || !h.is_finite() {
            return err(format!(
                "currentCommunicationPoint = {t} and communicationStepSize = {h} must be finite"
            ));
        }
        if h <= 0.0 {
            return err(format!("communicationStepSize = {h} must be positive"));
        }
        let now = self.unit.time();
        // Masters accumulate communication points in floating point; accept a few ulps of
        // difference, refuse anything larger.
        let slack = 1e-9 * now.abs().max(1.0);
        if (t - now).abs() > slack {
            return err(format!(
                "currentCommunicationPoint = {t} is not the current time {now} of the FMU \
                 (restore an FMU state with fmi2SetFMUstate to go back)"
            ));
        }
        match self.unit.do_step(t, h) {
            StepOutcome::Ok => Ok(fmi2OK),
            StepOutcome::Discard { t_reached, reason } => {
                self.machine = Machine::StepFailed;
                self.discard_is_terminal = false;
                Err((
                    fmi2Discard,
                    format!(
                        "step from t = {t} by {h} s discarded at t = {t_reached} (state kept \
                         there; roll back with fmi2SetFMUstate or retry smaller): {reason}"
                    ),
                ))
            }
        }
    }

    pub fn get_fmu_state(&self) -> Result<SavedState, (fmi2Status, String)> {
        self.require("fmi2GetFMUstate", allowed::FMU_STATE)?;
        Ok(SavedState::new(self.guid, self.machine, self.unit.state()))
    }

    pub fn set_fmu_state(&mut self, s: &SavedState) -> Outcome {
        self.require("fmi2SetFMUstate", allowed::FMU_STATE)?;
        if s.guid != self.guid {
            return err(format!(
                "the FMU state belongs to the FMU with GUID {}, this instance is {}",
                s.guid, self.guid
            ));
        }
        if s.machine == Machine::Fatal {
            return err("cannot restore a state taken in the fatal state");
        }
        if !s.machine.belongs_to(self.kind) {
            return err(format!(
                "the FMU state was taken in state {:?}, which a {:?} instance cannot be in",
                s.machine, self.kind
            ));
        }
        self.unit
            .set_state(&s.unit)
            .map_err(Self::unit_err(fmi2Error))?;
        self.machine = s.machine;
        Ok(fmi2OK)
    }

    pub fn serialize(&self, s: &SavedState) -> Vec<u8> {
        state_format::encode(s)
    }

    pub fn deserialize(&self, bytes: &[u8]) -> Result<SavedState, (fmi2Status, String)> {
        self.require("fmi2DeSerializeFMUstate", allowed::FMU_STATE)?;
        let s = state_format::decode(bytes).map_err(Self::unit_err(fmi2Error))?;
        if s.guid != self.guid {
            return err(format!(
                "the serialized FMU state belongs to the FMU with GUID {}, this instance is {}",
                s.guid, self.guid
            ));
        }
        Ok(s)
    }

    pub fn set_input_derivatives(
        &mut self,
        vrs: &[fmi2ValueReference],
        orders: &[fmi2Integer],
        values: &[f64],
    ) -> Outcome {
        self.require_kind("fmi2SetRealInputDerivatives", FmuKind::CoSimulation)?;
        self.require("fmi2SetRealInputDerivatives", allowed::INPUT_DERIVATIVES)?;
        for &vr in vrs {
            let v = self.variable(vr)?;
            if v.causality != Causality::Input {
                return err(format!("{} is not an input", v.name));
            }
        }
        for ((&vr, &o), &v) in vrs.iter().zip(orders).zip(values) {
            self.unit
                .set_input_derivative(vr as usize, o, v)
                .map_err(Self::unit_err(fmi2Error))?;
        }
        Ok(fmi2OK)
    }

    pub fn get_output_derivatives(
        &mut self,
        vrs: &[fmi2ValueReference],
        orders: &[fmi2Integer],
        out: &mut [f64],
    ) -> Outcome {
        self.require_kind("fmi2GetRealOutputDerivatives", FmuKind::CoSimulation)?;
        self.require("fmi2GetRealOutputDerivatives", allowed::OUTPUT_DERIVATIVES)?;
        for &vr in vrs {
            let v = self.variable(vr)?;
            if v.causality != Causality::Output {
                return err(format!("{} is not an output", v.name));
            }
        }
        for ((o, &vr), &k) in out.iter_mut().zip(vrs).zip(orders) {
            *o = self
                .unit
                .output_derivative(vr as usize, k)
                .map_err(Self::unit_err(fmi2Error))?;
        }
        Ok(fmi2OK)
    }

    pub fn real_status(&self, kind: fmi2StatusKind) -> Result<f64, (fmi2Status, String)> {
        self.require("fmi2GetRealStatus", allowed::STATUS)?;
        match kind {
            fmi2LastSuccessfulTime => Ok(self.unit.last_successful_time()),
            k => err(format!("fmi2GetRealStatus: status kind {k} is not a real status (use fmi2LastSuccessfulTime = 2)")),
        }
    }

    pub fn boolean_status(&self, kind: fmi2StatusKind) -> Result<bool, (fmi2Status, String)> {
        self.require("fmi2GetBooleanStatus", allowed::STATUS)?;
        match kind {
            fmi2Terminated => Ok(self.discard_is_terminal),
            k => err(format!("fmi2GetBooleanStatus: status kind {k} is not a boolean status (use fmi2Terminated = 3)")),
        }
    }

    pub fn interface(&self) -> &crate::cosim::Interface {
        self.unit.interface()
    }

    // ---- Model Exchange (FMI 2.0 §3.2) ----

    fn require_me(&self, function: &str, states: &[Machine]) -> Result<(), (fmi2Status, String)> {
        self.require_kind(function, FmuKind::ModelExchange)?;
        self.require(function, states)
    }

    /// Refuses an array whose length is not the number of continuous states.
    fn check_nx(&self, function: &str, nx: usize) -> Result<(), (fmi2Status, String)> {
        let n = self.unit.interface().n_states;
        if nx != n {
            return err(format!(
                "{function}: nx = {nx}, but this FMU has {n} continuous states"
            ));
        }
        Ok(())
    }

    pub fn enter_event_mode(&mut self) -> Outcome {
        self.require_me("fmi2EnterEventMode", allowed::ENTER_EVENT_MODE)?;
        self.machine = Machine::EventMode;
        Ok(fmi2OK)
    }

    /// No discrete states: the only event action is projecting the continuous state.
    pub fn new_discrete_states(&mut self) -> Result<fmi2EventInfo, (fmi2Status, String)> {
        self.require_me("fmi2NewDiscreteStates", allowed::NEW_DISCRETE_STATES)?;
        let changed = self
            .unit
            .project_state()
            .map_err(|e| (fmi2Error, format!("the state cannot be projected: {e}")))?;
        Ok(fmi2EventInfo {
            valuesOfContinuousStatesChanged: if changed { fmi2True } else { fmi2False },
            ..fmi2EventInfo::default()
        })
    }

    pub fn enter_continuous_time_mode(&mut self) -> Outcome {
        self.require_me(
            "fmi2EnterContinuousTimeMode",
            allowed::ENTER_CONTINUOUS_TIME_MODE,
        )?;
        self.machine = Machine::ContinuousTimeMode;
        Ok(fmi2OK)
    }

    /// A state outside the model's domain (leg stroke, singularity) asks the importer to
    /// terminate, with a warning saying why.
    pub fn completed_integrator_step(&mut self) -> Result<StepReport, (fmi2Status, String)> {
        self.require_me(
            "fmi2CompletedIntegratorStep",
            allowed::COMPLETED_INTEGRATOR_STEP,
        )?;
        match self.unit.completed_integrator_step() {
            Ok(enter_event_mode) => Ok(StepReport {
                enter_event_mode,
                terminate_simulation: false,
            }),
            Err(why) => {
                let t = self.unit.time();
                self.logger.warning(&format!(
                    "fmi2CompletedIntegratorStep: terminateSimulation at t = {t}: {why}"
                ));
                Ok(StepReport {
                    enter_event_mode: false,
                    terminate_simulation: true,
                })
            }
        }
    }

    pub fn set_time(&mut self, t: f64) -> Outcome {
        self.require_me("fmi2SetTime", allowed::SET_TIME)?;
        if !t.is_finite() {
            return err(format!("time = {t} must be finite"));
        }
        self.unit.set_time(t);
        Ok(fmi2OK)
    }

    pub fn set_continuous_states(&mut self, x: &[f64]) -> Outcome {
        self.require_me("fmi2SetContinuousStates", allowed::SET_CONTINUOUS_STATES)?;
        self.check_nx("fmi2SetContinuousStates", x.len())?;
        if let Some(k) = x.iter().position(|v| !v.is_finite()) {
            return err(format!(
                "x[{k}] = {} must be finite; the states are unchanged",
                x[k]
            ));
        }
        self.unit
            .set_continuous_states(x)
            .map_err(Self::unit_err(fmi2Error))?;
        Ok(fmi2OK)
    }

    pub fn get_continuous_states(&mut self, out: &mut [f64]) -> Outcome {
        self.require_me("fmi2GetContinuousStates", allowed::GET_CONTINUOUS_STATES)?;
        self.check_nx("fmi2GetContinuousStates", out.len())?;
        self.unit
            .continuous_states(out)
            .map_err(Self::unit_err(fmi2Error))?;
        Ok(fmi2OK)
    }

    /// A model that cannot evaluate `f` at the state (singularity, out of its domain) returns
    /// fmi2Discard, which FMI 2.0 §2.1.3 tells an ME importer to answer with a smaller step.
    pub fn get_derivatives(&mut self, out: &mut [f64]) -> Outcome {
        self.require_me("fmi2GetDerivatives", allowed::DERIVATIVES)?;
        self.check_nx("fmi2GetDerivatives", out.len())?;
        let t = self.unit.time();
        self.unit.state_derivatives(out).map_err(|e| {
            (
                fmi2Discard,
                format!("the derivatives cannot be evaluated at t = {t}: {e}"),
            )
        })?;
        Ok(fmi2OK)
    }

    /// fmi2GetDirectionalDerivative (FMI 2.0 §2.1.9): `dvUnknown = J · dvKnown` with J the
    /// Jacobian of the unknowns (state derivatives, outputs) with respect to the knowns
    /// (continuous states, inputs), exact, at the current time, states and inputs. The
    /// knowns become one seeded direction; the model evaluates its equations once along it.
    pub fn get_directional_derivative(
        &mut self,
        unknown: &[fmi2ValueReference],
        known: &[fmi2ValueReference],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> Outcome {
        const F: &str = "fmi2GetDirectionalDerivative";
        self.require(F, allowed::DIRECTIONAL)?;
        let iface = self.unit.interface();
        if !iface.provides_directional_derivative {
            return err("not provided by this FMU (providesDirectionalDerivative = false)");
        }
        let mut sx = vec![0.0; iface.n_states];
        let mut su = vec![0.0; iface.n_inputs];
        let mut seeded = vec![false; iface.variables.len()];
        for (k, (&vr, &dv)) in known.iter().zip(dv_known).enumerate() {
            let v = self.variable(vr)?;
            let slot = match v.slot {
                Slot::State(i) => &mut sx[i],
                Slot::Input(i) => &mut su[i],
                _ => {
                    return err(format!(
                        "vKnown_ref[{k}] = {vr} ({}) is neither a continuous state nor an input",
                        v.name
                    ))
                }
            };
            if !dv.is_finite() {
                return err(format!(
                    "dvKnown[{k}] = {dv} (for {}) must be finite",
                    v.name
                ));
            }
            if std::mem::replace(&mut seeded[vr as usize], true) {
                return err(format!(
                    "vKnown_ref[{k}] = {vr} ({}) is listed twice",
                    v.name
                ));
            }
            *slot = dv;
        }
        let mut take = Vec::with_capacity(unknown.len());
        for (k, &vr) in unknown.iter().enumerate() {
            let v = self.variable(vr)?;
            take.push(match v.slot {
                Slot::Derivative(i) => (true, i),
                Slot::Output(i) => (false, i),
                _ => {
                    return err(format!(
                        "vUnknown_ref[{k}] = {vr} ({}) is neither a state derivative nor an output",
                        v.name
                    ))
                }
            });
        }
        let mut dx = vec![0.0; iface.n_states];
        let mut dy = vec![0.0; iface.n_outputs];
        let t = self.unit.time();
        self.unit
            .directional_derivative(&sx, &su, &mut dx, &mut dy)
            .map_err(|e| {
                (
                    fmi2Error,
                    format!("the derivatives cannot be evaluated at t = {t}: {e}"),
                )
            })?;
        for (o, &(is_derivative, i)) in dv_unknown.iter_mut().zip(&take) {
            *o = if is_derivative { dx[i] } else { dy[i] };
        }
        Ok(fmi2OK)
    }

    /// Nominal values 1, FMI's default: the importer scales its tolerances by them.
    pub fn get_nominals(&mut self, out: &mut [f64]) -> Outcome {
        self.require_me("fmi2GetNominalsOfContinuousStates", allowed::NOMINALS)?;
        self.check_nx("fmi2GetNominalsOfContinuousStates", out.len())?;
        out.fill(1.0);
        Ok(fmi2OK)
    }

    /// No model has state events (numberOfEventIndicators = 0).
    pub fn get_event_indicators(&mut self, ni: usize) -> Outcome {
        self.require_me("fmi2GetEventIndicators", allowed::EVENT_INDICATORS)?;
        if ni != 0 {
            return err(format!(
                "ni = {ni}, but this FMU has no event indicators (numberOfEventIndicators = 0)"
            ));
        }
        Ok(fmi2OK)
    }
}
