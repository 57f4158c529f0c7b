//! One FMU instance: the state machine of FMI 2.0 Co-Simulation (§4.2.4) around a generic
//! co-simulation [`Unit`], with every argument checked before anything changes.
//!
//! Conventions: an argument that is wrong (unknown value reference, non-finite value, a call
//! the current state does not allow) returns fmi2Error with a log line and leaves the instance
//! as it was, so that an importer can correct itself; a failure of the model itself (invalid
//! parameters at initialisation) moves the instance into the error state, as the standard
//! prescribes; a panic moves it into the fatal state.

use super::logger::Logger;
use super::state_format;
use super::types::*;
use crate::cosim::interface::{Causality, Kind, Variability};
use crate::cosim::{StepOutcome, Unit, UnitState};

/// States of the FMI 2.0 Co-Simulation state machine that a synchronous slave can be in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Machine {
    Instantiated = 0,
    InitializationMode = 1,
    StepComplete = 2,
    StepFailed = 3,
    Terminated = 4,
    Error = 5,
    Fatal = 6,
}

impl Machine {
    pub fn from_u8(v: u8) -> Option<Machine> {
        use Machine::*;
        [
            Instantiated,
            InitializationMode,
            StepComplete,
            StepFailed,
            Terminated,
            Error,
            Fatal,
        ]
        .get(v as usize)
        .copied()
    }
}

/// Which states allow a call, per the table of FMI 2.0 §4.2.4.
pub mod allowed {
    use super::Machine::{self, *};
    pub const SETUP: &[Machine] = &[Instantiated];
    pub const ENTER_INIT: &[Machine] = &[Instantiated];
    pub const EXIT_INIT: &[Machine] = &[InitializationMode];
    pub const TERMINATE: &[Machine] = &[StepComplete, StepFailed];
    pub const RESET: &[Machine] = &[
        Instantiated,
        InitializationMode,
        StepComplete,
        StepFailed,
        Terminated,
        Error,
    ];
    pub const GET: &[Machine] = &[
        InitializationMode,
        StepComplete,
        StepFailed,
        Terminated,
        Error,
    ];
    pub const SET: &[Machine] = &[Instantiated, InitializationMode, StepComplete];
    pub const FMU_STATE: &[Machine] = RESET;
    pub const INPUT_DERIVATIVES: &[Machine] = &[Instantiated, InitializationMode, StepComplete];
    pub const OUTPUT_DERIVATIVES: &[Machine] = &[StepComplete, StepFailed, Terminated, Error];
    pub const DO_STEP: &[Machine] = &[StepComplete];
    pub const STATUS: &[Machine] = &[StepComplete, StepFailed, Terminated];
    pub const DEBUG_LOGGING: &[Machine] = RESET;
    pub const DIRECTIONAL: &[Machine] = GET;
}

/// A stored FMU state (fmi2GetFMUstate): the unit's state plus the machine state.
pub struct SavedState {
    magic: u64,
    pub guid: String,
    pub machine: Machine,
    pub unit: UnitState,
}

const INSTANCE_MAGIC: u64 = 0x726f_626f_666d_7532; // "robofmu2"
const STATE_MAGIC: u64 = 0x726f_626f_7374_6174; // "robostat"

impl SavedState {
    pub fn new(guid: &str, machine: Machine, unit: UnitState) -> Self {
        SavedState {
            magic: STATE_MAGIC,
            guid: guid.to_string(),
            machine,
            unit,
        }
    }
    pub fn is_valid(&self) -> bool {
        self.magic == STATE_MAGIC
    }
    pub fn invalidate(&mut self) {
        self.magic = 0;
    }
}

pub struct Instance {
    magic: u64,
    pub logger: Logger,
    unit: Box<dyn Unit>,
    guid: &'static str,
    pub machine: Machine,
    /// Why the last step was discarded, for fmi2GetBooleanStatus(fmi2Terminated).
    discard_is_terminal: bool,
}

/// Outcome of an operation: the status and, for anything but OK, the message to log.
pub type Outcome = Result<fmi2Status, (fmi2Status, String)>;

fn err<T>(msg: impl Into<String>) -> Result<T, (fmi2Status, String)> {
    Err((fmi2Error, msg.into()))
}

impl Instance {
    pub fn new(logger: Logger, unit: Box<dyn Unit>, guid: &'static str) -> Self {
        Instance {
            magic: INSTANCE_MAGIC,
            logger,
            unit,
            guid,
            machine: Machine::Instantiated,
            discard_is_terminal: false,
        }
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
        let ok = match v.causality {
            Causality::Input => true,
            Causality::Parameter => {
                self.machine != Machine::StepComplete || v.variability == Variability::Tunable
            }
            _ => false,
        };
        if ok {
            return Ok(());
        }
        let why = match v.causality {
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
                self.machine = Machine::StepComplete;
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
}
