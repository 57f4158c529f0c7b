//! The FMI 2.0 state machines of Co-Simulation (§4.2.4) and Model Exchange (§3.2.3): the
//! states an instance can be in and which states allow each call.

/// Which interface an instance was instantiated for (`fmuType` of fmi2Instantiate).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FmuKind {
    ModelExchange,
    CoSimulation,
}

/// States of the FMI 2.0 state machines: those of a synchronous Co-Simulation slave, and
/// Event Mode and Continuous-Time Mode of Model Exchange. (The numbers are the byte of a
/// serialized FMU state.)
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Machine {
    Instantiated = 0,
    InitializationMode = 1,
    StepComplete = 2,
    StepFailed = 3,
    Terminated = 4,
    Error = 5,
    Fatal = 6,
    EventMode = 7,
    ContinuousTimeMode = 8,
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
            EventMode,
            ContinuousTimeMode,
        ]
        .get(v as usize)
        .copied()
    }

    /// Can an instance of `kind` be in this state?
    pub fn belongs_to(self, kind: FmuKind) -> bool {
        use Machine::*;
        match self {
            StepComplete | StepFailed => kind == FmuKind::CoSimulation,
            EventMode | ContinuousTimeMode => kind == FmuKind::ModelExchange,
            _ => true,
        }
    }
}

/// Which states allow a call, per the tables of FMI 2.0 §4.2.4 (Co-Simulation) and §3.2.3
/// (Model Exchange). An instance of one kind never reaches the other kind's own states, so
/// one list serves both; functions of only one kind are refused by [`Instance::require_kind`].
pub mod allowed {
    use super::Machine::{self, *};
    pub const SETUP: &[Machine] = &[Instantiated];
    pub const ENTER_INIT: &[Machine] = &[Instantiated];
    pub const EXIT_INIT: &[Machine] = &[InitializationMode];
    pub const TERMINATE: &[Machine] = &[StepComplete, StepFailed, EventMode, ContinuousTimeMode];
    pub const RESET: &[Machine] = &[
        Instantiated,
        InitializationMode,
        StepComplete,
        StepFailed,
        EventMode,
        ContinuousTimeMode,
        Terminated,
        Error,
    ];
    pub const GET: &[Machine] = &[
        InitializationMode,
        StepComplete,
        StepFailed,
        EventMode,
        ContinuousTimeMode,
        Terminated,
        Error,
    ];
    pub const SET: &[Machine] = &[
        Instantiated,
        InitializationMode,
        StepComplete,
        EventMode,
        ContinuousTimeMode,
    ];
    pub const FMU_STATE: &[Machine] = RESET;
    pub const INPUT_DERIVATIVES: &[Machine] = &[Instantiated, InitializationMode, StepComplete];
    pub const OUTPUT_DERIVATIVES: &[Machine] = &[StepComplete, StepFailed, Terminated, Error];
    pub const DO_STEP: &[Machine] = &[StepComplete];
    pub const STATUS: &[Machine] = &[StepComplete, StepFailed, Terminated];
    pub const DEBUG_LOGGING: &[Machine] = RESET;
    pub const DIRECTIONAL: &[Machine] = GET;
    // Model Exchange only.
    pub const ENTER_EVENT_MODE: &[Machine] = &[EventMode, ContinuousTimeMode];
    pub const NEW_DISCRETE_STATES: &[Machine] = &[EventMode];
    pub const ENTER_CONTINUOUS_TIME_MODE: &[Machine] = &[EventMode];
    pub const COMPLETED_INTEGRATOR_STEP: &[Machine] = &[ContinuousTimeMode];
    pub const SET_TIME: &[Machine] = &[EventMode, ContinuousTimeMode];
    pub const SET_CONTINUOUS_STATES: &[Machine] = &[ContinuousTimeMode];
    pub const GET_CONTINUOUS_STATES: &[Machine] = &[
        InitializationMode,
        EventMode,
        ContinuousTimeMode,
        Terminated,
        Error,
    ];
    pub const EVENT_INDICATORS: &[Machine] = GET_CONTINUOUS_STATES;
    pub const DERIVATIVES: &[Machine] = &[EventMode, ContinuousTimeMode, Terminated, Error];
    pub const NOMINALS: &[Machine] = &[
        Instantiated,
        EventMode,
        ContinuousTimeMode,
        Terminated,
        Error,
    ];
}
