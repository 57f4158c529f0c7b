//! The co-simulation driver: one generic unit that wraps any [`Model`], owns its parameters,
//! inputs, state and solver, and advances it over communication steps.
//!
//! The FMI layer talks to it through the object-safe [`Unit`] trait; it never sees a robot.

use super::integrator::{Integrator, Method, StepSettings};
use super::interface::{
    IntParamRef, Interface, InterfaceBuilder, Kind, ParamRef, Parameters, Slot, StartValues,
};
use super::model::{Model, Sketch};
use super::scene::Scene;
use super::solver::{Options, Rhs};
use serde::{Deserialize, Serialize};

/// Result of a communication step.
#[derive(Debug, Clone, PartialEq)]
pub enum StepOutcome {
    Ok,
    /// Only part of the step was done: the state stays at `t_reached`, the last good point.
    Discard {
        t_reached: f64,
        reason: String,
    },
}

/// Everything that evolves in a unit, as fmi2GetFMUstate captures it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct UnitState {
    pub initialized: bool,
    pub time: f64,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub tolerance: Option<f64>,
    pub values: StartValues,
    pub input_der1: Vec<f64>,
    pub input_der2: Vec<f64>,
    pub x: Vec<f64>,
    pub h_estimate: f64,
    /// What the solver carries between steps besides `x` and `h_estimate` (`rosw4`).
    pub solver_memory: Vec<f64>,
    pub last_successful_time: f64,
}

/// Object-safe face of a unit for the FMI layer. Value references are indices into
/// `interface().variables`; the caller has checked they exist and have the right base type.
pub trait Unit: Send {
    fn interface(&self) -> &Interface;
    fn setup_experiment(&mut self, tolerance: Option<f64>, start: f64, stop: Option<f64>);
    fn time(&self) -> f64;
    fn get_real(&mut self, vr: usize) -> Result<f64, String>;
    /// Would `value` be accepted for `vr` (finite, within min/max)? Changes nothing.
    fn check_real(&self, vr: usize, value: f64) -> Result<(), String>;
    fn set_real(&mut self, vr: usize, value: f64) -> Result<(), String>;
    fn check_integer(&self, vr: usize, value: i64) -> Result<(), String>;
    fn get_integer(&mut self, vr: usize) -> Result<i64, String>;
    fn set_integer(&mut self, vr: usize, value: i64) -> Result<(), String>;
    fn get_boolean(&mut self, vr: usize) -> Result<bool, String>;
    fn set_boolean(&mut self, vr: usize, value: bool) -> Result<(), String>;
    /// Builds the model from the current parameters (validation) and sets the initial state.
    fn exit_initialization(&mut self) -> Result<(), String>;
    fn do_step(&mut self, t: f64, h: f64) -> StepOutcome;
    fn reset(&mut self);
    fn state(&self) -> UnitState;
    fn set_state(&mut self, s: &UnitState) -> Result<(), String>;
    /// Derivative of order 1 or 2 of a real input, valid from the current time on.
    fn set_input_derivative(&mut self, vr: usize, order: i32, value: f64) -> Result<(), String>;
    /// Time derivative of order 1 of a real output at the current time.
    fn output_derivative(&mut self, vr: usize, order: i32) -> Result<f64, String>;
    fn last_successful_time(&self) -> f64;
    /// The model drawn at its current (or initial) state.
    fn sketch(&mut self) -> Result<Sketch, String>;

    // Model Exchange: the importer integrates `x' = f(t, x, u)` itself.

    /// Sets the time at which the next evaluations happen (inputs are held, not extrapolated).
    fn set_time(&mut self, t: f64);
    /// The continuous states (before initialisation: the initial state).
    fn continuous_states(&mut self, out: &mut [f64]) -> Result<(), String>;
    /// Replaces the continuous states; every value must be finite (checked by the caller).
    fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), String>;
    /// `f(t, x, u)` at the current time, states and inputs.
    fn state_derivatives(&mut self, dx: &mut [f64]) -> Result<(), String>;
    /// The exact directional derivative of the state derivatives (`dx`) and the outputs
    /// (`dy`) along the direction `(sx, su)` of the states and inputs, at the current time,
    /// state and inputs (see `Model::directional_derivative`).
    fn directional_derivative(
        &mut self,
        sx: &[f64],
        su: &[f64],
        dx: &mut [f64],
        dy: &mut [f64],
    ) -> Result<(), String>;
    /// After an accepted integrator step: refuses a state outside the model's domain, and
    /// returns whether its projection onto the model's manifold moves it by more than
    /// [`PROJECTION_EVENT_TOLERANCE`], so that an event should apply it.
    fn completed_integrator_step(&mut self) -> Result<bool, String>;
    /// In an event: projects the state onto its manifold; returns whether it changed.
    fn project_state(&mut self) -> Result<bool, String>;

    /// The model in 3D at its current (or initial) state.
    fn scene(&mut self) -> Result<Scene, String>;
    /// The outputs (indices in output order) a drawing of a recorded sample needs.
    fn scene_outputs(&mut self) -> Result<Vec<usize>, String>;
    /// The model in 3D at the state of a recorded sample with outputs `y` (output order).
    fn scene_from_outputs(&mut self, y: &[f64]) -> Result<Scene, String>;
}

/// Largest change (absolute, per state component) that projecting the state of a Model
/// Exchange instance (unit quaternions) may make before the FMU asks for an event to apply
/// it: the drift bound of the non-minimal state an ME importer integrates.
pub const PROJECTION_EVENT_TOLERANCE: f64 = 1e-9;

/// The interface of a model with the driver's own parameters, built once per FMU.
pub struct Described<M: Model> {
    pub interface: Interface,
    pub config: M::Config,
    pub layout: M::Layout,
    /// The solver's parameters: only a model with states has them.
    solver: Option<SolverParams>,
}

struct SolverParams {
    method: IntParamRef,
    /// The Integer twin of `method` for masters that cannot set Enumerations.
    method_index: IntParamRef,
    rel_tol: ParamRef,
    abs_tol: ParamRef,
    fixed_step: ParamRef,
    max_step: ParamRef,
    max_steps: IntParamRef,
}

const METHODS: &[(&str, &str)] = &[
    (
        "dopri45",
        "adaptive explicit Dormand-Prince 5(4), relative tolerance from fmi2SetupExperiment or solver.rel_tol",
    ),
    ("rk4", "fixed-step classical Runge-Kutta 4 with step solver.fixed_step"),
    (
        "sdirk4",
        "adaptive implicit L-stable SDIRK 4(3) with the model's Jacobian estimate where it has one (flexible links), else a numerical Jacobian, for stiff models (many flexible modes); same tolerances as dopri45",
    ),
    (
        "rosw",
        "fixed-cost real time: L-stable Rosenbrock-W ROS34PW2 (order 3 with any Jacobian estimate), one Jacobian per fmi2DoStep (the model's estimate where it has one, else numerical), equal substeps of at most solver.fixed_step, no error control: the same number of evaluations in every step",
    ),
    (
        "rosw4",
        "fixed-cost real time, more accurate: Rosenbrock-W ROS34PW3 (order 4 with the exact Jacobian, 3 with any; A-stable, |R(inf)| = 0.63), the model's Jacobian estimate plus a correction differenced one column per fmi2DoStep and kept (else a numerical Jacobian), equal substeps of at most solver.fixed_step: the same number of evaluations in every step",
    ),
];

impl<M: Model> Described<M> {
    /// Declares the driver's parameters (a model with states: the solver's), then the
    /// model's variables.
    pub fn new(config: M::Config, id: &str, name: &str, description: &str) -> Self {
        let mut b = InterfaceBuilder::new(id, name, description);
        let solver = M::HAS_STATES.then(|| declare_solver(&mut b));
        let layout = M::declare(&config, &mut b);
        // Declared after the model's variables so that theirs keep their value references.
        let solver = solver.map(|declare_twin| declare_twin(&mut b));
        let mut interface = b.finish();
        interface.provides_directional_derivative = M::provides_directional_derivative(&config);
        Described {
            interface,
            config,
            layout,
            solver,
        }
    }
}

/// Declares the solver's parameters but its Integer twin, which `solver.method_index` adds
/// after the model's variables (returned: call it then).
/// The methods as "1 dopri45, 2 rk4, …" through `item(index, name)`, for texts that list them.
fn method_list(item: fn(usize, &str) -> String) -> String {
    METHODS
        .iter()
        .enumerate()
        .map(|(i, (name, _))| item(i + 1, name))
        .collect::<Vec<_>>()
        .join(", ")
}

fn declare_solver(b: &mut InterfaceBuilder) -> impl FnOnce(&mut InterfaceBuilder) -> SolverParams {
    let method = b.enumeration_parameter(
        "solver.method",
        "ODE solver used inside fmi2DoStep",
        "SolverMethod",
        METHODS,
        Method::DormandPrince45 as i64,
    );
    let rel_tol = b
        .real(
            "solver.rel_tol",
            "relative tolerance of the adaptive solver when fmi2SetupExperiment gives none",
        )
        .start(1e-6)
        .min(1e-14)
        .max(0.1)
        .parameter();
    let abs_tol = b
        .real(
            "solver.abs_tol",
            "absolute tolerance of the adaptive solver",
        )
        .start(1e-9)
        .min(1e-16)
        .max(1.0)
        .parameter();
    let fixed_step = b
        .real("solver.fixed_step", "largest step of the fixed-step solver")
        .unit("s")
        .start(1e-4)
        .min(1e-9)
        .parameter();
    let max_step = b
        .real(
            "solver.max_step",
            "largest internal step of the adaptive solver, 0 = none",
        )
        .unit("s")
        .start(0.0)
        .min(0.0)
        .parameter();
    let max_steps = b.integer_parameter(
        "solver.max_steps",
        "most internal steps in one fmi2DoStep; more is fmi2Discard",
        1_000_000,
        Some(1),
        None,
    );
    move |b: &mut InterfaceBuilder| SolverParams {
        method,
        method_index: b.integer_parameter(
            "solver.method_index",
            &format!(
                "Integer twin of solver.method for masters without Enumeration support \
                 (libcosim): 0 = use solver.method; {}. Non-zero wins over a default \
                 solver.method; both set to different methods is an error at initialisation",
                method_list(|i, name| format!("{i} {name}"))
            ),
            0,
            Some(0),
            Some(METHODS.len() as i64),
        ),
        rel_tol,
        abs_tol,
        fixed_step,
        max_step,
        max_steps,
    }
}

/// The generic unit: a [`Model`] plus parameters, inputs, state and solver.
pub struct Driven<M: Model> {
    d: &'static Described<M>,
    values: StartValues,
    der1: Vec<f64>,
    der2: Vec<f64>,
    u_scratch: Vec<f64>,
    y: Vec<f64>,
    y_scratch: Vec<f64>,
    c: Vec<f64>,
    model: Option<M>,
    /// The model must be rebuilt from `values` before it is used.
    dirty: bool,
    x: Vec<f64>,
    x_scratch: Vec<f64>,
    dx_scratch: Vec<f64>,
    /// State, inputs and input slopes at the start of the current step, to go back to when
    /// the step ends where the outputs cannot be evaluated.
    x_start: Vec<f64>,
    u_start: Vec<f64>,
    der1_start: Vec<f64>,
    outputs_valid: bool,
    initialized: bool,
    time: f64,
    start_time: f64,
    stop_time: Option<f64>,
    tolerance: Option<f64>,
    h_estimate: f64,
    last_successful_time: f64,
    /// The solver (none for a unit without states).
    integrator: Option<Box<dyn Integrator>>,
    options: Options,
    fixed_step: f64,
}

impl<M: Model> Driven<M> {
    pub fn new(d: &'static Described<M>) -> Self {
        let values = d.interface.start_values();
        let ni = d.interface.n_inputs;
        Driven {
            d,
            der1: vec![0.0; ni],
            der2: vec![0.0; ni],
            u_scratch: vec![0.0; ni],
            y: vec![0.0; d.interface.n_outputs],
            y_scratch: vec![0.0; d.interface.n_outputs],
            c: vec![0.0; d.interface.n_calculated],
            values,
            model: None,
            dirty: true,
            x: Vec::new(),
            x_scratch: Vec::new(),
            dx_scratch: Vec::new(),
            x_start: Vec::new(),
            u_start: vec![0.0; ni],
            der1_start: vec![0.0; ni],
            outputs_valid: false,
            initialized: false,
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            tolerance: None,
            h_estimate: 0.0,
            last_successful_time: 0.0,
            integrator: None,
            options: Options {
                rel_tol: 1e-6,
                abs_tol: 1e-9,
                max_steps: 1,
                max_step: 0.0,
            },
            fixed_step: 1e-4,
        }
    }

    fn params(&self) -> Parameters<'_> {
        Parameters {
            real: &self.values.real,
            int: &self.values.int,
            boolean: &self.values.boolean,
        }
    }

    /// Rebuilds the model from the parameters; before initialisation also the initial state.
    fn ensure_model(&mut self) -> Result<(), String> {
        if !self.dirty && self.model.is_some() {
            return Ok(());
        }
        let mut m = M::build(&self.d.config, &self.d.layout, &self.params())?;
        let n = m.state_len();
        if n != self.d.interface.n_states {
            return Err(format!(
                "internal error: the model has {n} states but declares {} state variables",
                self.d.interface.n_states
            ));
        }
        if !self.initialized {
            self.x = vec![0.0; n];
            m.initial_state(&mut self.x)?;
            if let Some(bad) = self.x.iter().position(|v| !v.is_finite()) {
                return Err(format!("initial state component {bad} is not finite"));
            }
        } else if self.x.len() != n {
            return Err("a parameter change would alter the number of states".into());
        }
        m.calculated(&mut self.c);
        self.configure_solver(n)?;
        self.model = Some(m);
        self.dirty = false;
        self.outputs_valid = false;
        Ok(())
    }

    fn configure_solver(&mut self, n: usize) -> Result<(), String> {
        let Some(p) = &self.d.solver else {
            // No states, nothing to integrate: a step only advances the time.
            self.integrator = None;
            return Ok(());
        };
        let (by_enum, by_index) = (
            self.values.int[p.method.0],
            self.values.int[p.method_index.0],
        );
        let chosen = match (by_enum, by_index) {
            (e, 0) => e,
            (e, i) if e == i || e == Method::DormandPrince45 as i64 => i,
            (e, i) => {
                return Err(format!(
                    "solver.method = {e} and solver.method_index = {i} name different solvers; \
                     set one of them (solver.method_index = 0 follows solver.method)"
                ))
            }
        };
        let method = Method::from_index(chosen).ok_or_else(|| {
            format!(
                "solver.method = {chosen} is not one of {}",
                method_list(|i, name| format!("{i} ({name})"))
            )
        })?;
        let rel = self.tolerance.unwrap_or(self.values.real[p.rel_tol.0]);
        self.options = Options {
            rel_tol: rel,
            abs_tol: self.values.real[p.abs_tol.0],
            max_steps: self.values.int[p.max_steps.0].max(1) as usize,
            max_step: self.values.real[p.max_step.0],
        };
        self.fixed_step = self.values.real[p.fixed_step.0];
        let fits = match &mut self.integrator {
            Some(s) => s.method() == method && s.reuse(n),
            None => false,
        };
        if !fits {
            self.integrator = Some(method.integrator(n));
        }
        self.x_scratch = vec![0.0; n];
        self.dx_scratch = vec![0.0; n];
        self.x_start = vec![0.0; n];
        Ok(())
    }

    /// The model built and, before initialisation, the initial state set from the inputs.
    fn ensure_state(&mut self) -> Result<(), String> {
        self.ensure_model()?;
        let m = self.model.as_mut().expect("built");
        if !self.initialized {
            m.initial_state_from_inputs(self.time, &self.values.inputs, &mut self.x)?;
        }
        Ok(())
    }

    fn ensure_outputs(&mut self) -> Result<(), String> {
        self.ensure_model()?;
        if !self.outputs_valid {
            self.ensure_state()?;
            let m = self.model.as_mut().expect("built");
            m.outputs(self.time, &self.x, &self.values.inputs, &mut self.y)?;
            if let Some(i) = self.y.iter().position(|v| !v.is_finite()) {
                let name = self.output_name(i);
                return Err(format!("output {name} is not finite at t = {}", self.time));
            }
            self.outputs_valid = true;
        }
        Ok(())
    }

    fn output_name(&self, i: usize) -> String {
        self.d
            .interface
            .variables
            .iter()
            .find(|v| v.slot == Slot::Output(i))
            .map(|v| v.name.clone())
            .unwrap_or_default()
    }

    fn slot(&self, vr: usize) -> Slot {
        self.d.interface.variables[vr].slot
    }

    fn check_limits(&self, vr: usize, value: f64) -> Result<(), String> {
        let v = &self.d.interface.variables[vr];
        if !value.is_finite() {
            return Err(format!("{} = {value}: values must be finite", v.name));
        }
        if let Kind::Real { min, max, .. } = v.kind {
            if min.is_some_and(|m| value < m) || max.is_some_and(|m| value > m) {
                return Err(format!(
                    "{} = {value} is outside its range [{}, {}]",
                    v.name,
                    min.map_or("-inf".into(), |m| m.to_string()),
                    max.map_or("inf".into(), |m| m.to_string())
                ));
            }
        }
        Ok(())
    }

    /// Output `i` at `time + dt`, the state moved by `dt·f(t, x, u)`.
    fn shifted_output(&mut self, m: &mut M, i: usize, dt: f64) -> Result<f64, String> {
        let mut u = std::mem::take(&mut self.u_scratch);
        self.inputs_at(self.time + dt, &mut u);
        let r = (|| {
            m.derivatives(
                self.time,
                &self.x,
                &self.values.inputs,
                &mut self.dx_scratch,
            )?;
            for k in 0..self.x.len() {
                self.x_scratch[k] = self.x[k] + dt * self.dx_scratch[k];
            }
            m.outputs(self.time + dt, &self.x_scratch, &u, &mut self.y_scratch)?;
            Ok(self.y_scratch[i])
        })();
        self.u_scratch = u;
        r
    }

    fn inputs_at(&self, t: f64, u: &mut [f64]) {
        let tau = t - self.time;
        for (i, ui) in u.iter_mut().enumerate() {
            *ui = self.values.inputs[i] + tau * (self.der1[i] + 0.5 * tau * self.der2[i]);
        }
    }
}

/// The right-hand side seen by the solver: the model with inputs extrapolated over the step.
struct StepRhs<'a, M: Model> {
    model: &'a mut M,
    t0: f64,
    u0: &'a [f64],
    der1: &'a [f64],
    der2: &'a [f64],
    u: &'a mut [f64],
}

impl<M: Model> StepRhs<'_, M> {
    fn extrapolate_inputs(&mut self, t: f64) {
        let tau = t - self.t0;
        for i in 0..self.u.len() {
            self.u[i] = self.u0[i] + tau * (self.der1[i] + 0.5 * tau * self.der2[i]);
        }
    }
}

impl<M: Model> Rhs for StepRhs<'_, M> {
    #[inline]
    fn eval(&mut self, t: f64, x: &[f64], dx: &mut [f64]) -> Result<(), String> {
        self.extrapolate_inputs(t);
        self.model.derivatives(t, x, self.u, dx)
    }

    fn jacobian_estimate(
        &mut self,
        t: f64,
        x: &[f64],
        w: &mut nalgebra::DMatrix<f64>,
    ) -> Result<bool, String> {
        self.extrapolate_inputs(t);
        self.model.jacobian_estimate(t, x, self.u, w)
    }

    fn differenced_columns(&self) -> &[usize] {
        self.model.differenced_columns()
    }

    fn corrected_columns(&self) -> &[usize] {
        self.model.corrected_columns()
    }

    fn rate_pairs(&self) -> &[(usize, usize)] {
        self.model.rate_pairs()
    }

    fn accept(&mut self, _t: f64, x: &mut [f64]) -> Result<bool, String> {
        self.model.accept_state(x)
    }
}

impl<M: Model> Unit for Driven<M> {
    fn interface(&self) -> &Interface {
        &self.d.interface
    }

    fn setup_experiment(&mut self, tolerance: Option<f64>, start: f64, stop: Option<f64>) {
        self.tolerance = tolerance;
        self.start_time = start;
        self.stop_time = stop;
        self.time = start;
        self.last_successful_time = start;
        self.dirty = true;
    }

    fn time(&self) -> f64 {
        self.time
    }

    fn get_real(&mut self, vr: usize) -> Result<f64, String> {
        Ok(match self.slot(vr) {
            Slot::Time => self.time,
            Slot::RealParam(i) => self.values.real[i],
            Slot::Input(i) => self.values.inputs[i],
            Slot::Output(i) => {
                self.ensure_outputs()?;
                self.y[i]
            }
            Slot::Calculated(i) => {
                self.ensure_model()?;
                self.c[i]
            }
            Slot::State(i) => {
                self.ensure_state()?;
                self.x[i]
            }
            Slot::Derivative(i) => {
                let mut dx = std::mem::take(&mut self.dx_scratch);
                let r = self.state_derivatives(&mut dx);
                let v = dx.get(i).copied();
                self.dx_scratch = dx;
                r?;
                v.ok_or_else(|| format!("state {i} does not exist"))?
            }
            s => return Err(format!("slot {s:?} is not real")),
        })
    }

    fn check_real(&self, vr: usize, value: f64) -> Result<(), String> {
        self.check_limits(vr, value)
    }

    fn set_real(&mut self, vr: usize, value: f64) -> Result<(), String> {
        self.check_limits(vr, value)?;
        match self.slot(vr) {
            Slot::RealParam(i) => {
                let old = self.values.real[i];
                if old != value {
                    self.values.real[i] = value;
                    self.dirty = true;
                    if self.initialized {
                        // A tunable parameter: rebuild now so that a bad value is refused now,
                        // and keep the old one.
                        if let Err(e) = self.ensure_model() {
                            self.values.real[i] = old;
                            self.dirty = true;
                            self.ensure_model()?;
                            return Err(e);
                        }
                    }
                }
            }
            Slot::Input(i) => {
                self.values.inputs[i] = value;
                self.der1[i] = 0.0;
                self.der2[i] = 0.0;
                self.outputs_valid = false;
            }
            s => return Err(format!("slot {s:?} cannot be set")),
        }
        Ok(())
    }

    fn get_integer(&mut self, vr: usize) -> Result<i64, String> {
        match self.slot(vr) {
            Slot::IntParam(i) => Ok(self.values.int[i]),
            s => Err(format!("slot {s:?} is not an integer")),
        }
    }

    fn check_integer(&self, vr: usize, value: i64) -> Result<(), String> {
        let v = &self.d.interface.variables[vr];
        let ok = match &v.kind {
            Kind::Integer { min, max, .. } => {
                !(min.is_some_and(|m| value < m) || max.is_some_and(|m| value > m))
            }
            Kind::Enumeration { type_index, .. } => {
                value >= 1
                    && value as usize <= self.d.interface.enumerations[*type_index].items.len()
            }
            _ => false,
        };
        if !ok {
            return Err(format!(
                "{} = {value} is outside its allowed values",
                v.name
            ));
        }
        Ok(())
    }

    fn set_integer(&mut self, vr: usize, value: i64) -> Result<(), String> {
        self.check_integer(vr, value)?;
        match self.slot(vr) {
            Slot::IntParam(i) => {
                self.values.int[i] = value;
                self.dirty = true;
                Ok(())
            }
            s => Err(format!("slot {s:?} cannot be set")),
        }
    }

    fn get_boolean(&mut self, vr: usize) -> Result<bool, String> {
        match self.slot(vr) {
            Slot::BoolParam(i) => Ok(self.values.boolean[i]),
            s => Err(format!("slot {s:?} is not a boolean")),
        }
    }

    fn set_boolean(&mut self, vr: usize, value: bool) -> Result<(), String> {
        match self.slot(vr) {
            Slot::BoolParam(i) => {
                self.values.boolean[i] = value;
                self.dirty = true;
                Ok(())
            }
            s => Err(format!("slot {s:?} cannot be set")),
        }
    }

    fn exit_initialization(&mut self) -> Result<(), String> {
        self.ensure_model()?;
        self.ensure_outputs()?;
        self.initialized = true;
        self.last_successful_time = self.time;
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64) -> StepOutcome {
        if let Err(reason) = self.ensure_model() {
            return StepOutcome::Discard {
                t_reached: self.time,
                reason,
            };
        }
        // The master's communication point is authoritative: adopting it keeps the FMU's clock
        // from drifting away over millions of steps.
        self.time = t;
        self.x_start.copy_from_slice(&self.x);
        self.u_start.copy_from_slice(&self.values.inputs);
        self.der1_start.copy_from_slice(&self.der1);
        let t1 = t + h;
        let model = self.model.as_mut().expect("built");
        let mut rhs = StepRhs {
            model,
            t0: t,
            u0: &self.values.inputs,
            der1: &self.der1,
            der2: &self.der2,
            u: &mut self.u_scratch,
        };
        let result = match self.integrator.as_mut() {
            // A stateless unit: its outputs follow the time and the inputs.
            None => Ok(Default::default()),
            Some(s) => s.integrate(
                &mut rhs,
                t,
                t1,
                &mut self.x,
                StepSettings {
                    h_estimate: &mut self.h_estimate,
                    options: &self.options,
                    fixed_step: self.fixed_step,
                },
            ),
        };
        let t_reached = match &result {
            Ok(_) => t1,
            Err(f) => f.t_reached,
        };
        // Inputs follow their extrapolation to where the state now is.
        let mut u = std::mem::take(&mut self.u_scratch);
        self.inputs_at(t_reached, &mut u);
        let tau = t_reached - self.time;
        for i in 0..u.len() {
            self.der1[i] += tau * self.der2[i];
        }
        std::mem::swap(&mut self.values.inputs, &mut u);
        self.u_scratch = u;
        self.time = t_reached;
        self.outputs_valid = false;
        // A state whose outputs cannot be evaluated (they overflow, or the model refuses it
        // although every solver stage was fine, as RK4 never evaluates its end point) is no
        // good point: found by tests/fuzz_abi.rs, the step is discarded back to its start,
        // so that the master can always read the outputs of the state the FMU is in.
        if let Err(why) = self.ensure_outputs() {
            self.x.copy_from_slice(&self.x_start);
            self.values.inputs.copy_from_slice(&self.u_start);
            self.der1.copy_from_slice(&self.der1_start);
            self.time = t;
            self.outputs_valid = false;
            self.last_successful_time = t;
            return StepOutcome::Discard {
                t_reached: t,
                reason: format!(
                    "the state reached at t = {t_reached} has no valid outputs ({why}); the \
                     state stays at the start of the step"
                ),
            };
        }
        match result {
            Ok(_) => {
                self.last_successful_time = t1;
                StepOutcome::Ok
            }
            Err(f) => {
                self.last_successful_time = f.t_reached;
                StepOutcome::Discard {
                    t_reached: f.t_reached,
                    reason: f.reason,
                }
            }
        }
    }

    fn reset(&mut self) {
        *self = Driven::new(self.d);
    }

    fn state(&self) -> UnitState {
        UnitState {
            initialized: self.initialized,
            time: self.time,
            start_time: self.start_time,
            stop_time: self.stop_time,
            tolerance: self.tolerance,
            values: self.values.clone(),
            input_der1: self.der1.clone(),
            input_der2: self.der2.clone(),
            x: self.x.clone(),
            h_estimate: self.h_estimate,
            solver_memory: self
                .integrator
                .as_ref()
                .map_or_else(Vec::new, |s| s.memory()),
            last_successful_time: self.last_successful_time,
        }
    }

    fn set_state(&mut self, s: &UnitState) -> Result<(), String> {
        let iface = &self.d.interface;
        let shape_ok = s.values.real.len() == iface.n_real_params
            && s.values.int.len() == iface.n_int_params
            && s.values.boolean.len() == iface.n_bool_params
            && s.values.inputs.len() == iface.n_inputs
            && s.input_der1.len() == iface.n_inputs
            && s.input_der2.len() == iface.n_inputs;
        if !shape_ok {
            return Err("the FMU state does not match this model's variables".into());
        }
        let finite = s
            .values
            .real
            .iter()
            .chain(&s.values.inputs)
            .chain(&s.x)
            .all(|v| v.is_finite())
            && s.time.is_finite();
        if !finite {
            return Err("the FMU state holds non-finite values".into());
        }
        // A state passes the same range checks as values set one by one.
        for (vr, v) in iface.variables.iter().enumerate() {
            match v.slot {
                Slot::RealParam(i) => self.check_limits(vr, s.values.real[i]),
                Slot::IntParam(i) => self.check_integer(vr, s.values.int[i]),
                _ => Ok(()),
            }
            .map_err(|e| format!("the FMU state holds an illegal value: {e}"))?;
        }
        let mut next = Driven::new(self.d);
        next.values = s.values.clone();
        next.tolerance = s.tolerance;
        next.initialized = false;
        if s.initialized {
            // Build from the stored parameters, then take the stored state as is.
            next.ensure_model()?;
            if next.x.len() != s.x.len() {
                return Err(format!(
                    "the FMU state has {} continuous states, this model {}",
                    s.x.len(),
                    next.x.len()
                ));
            }
            next.x.copy_from_slice(&s.x);
            if let Some(i) = next.integrator.as_mut() {
                i.restore(&s.solver_memory)
                    .map_err(|e| format!("the FMU state does not fit the solver: {e}"))?;
            }
            next.initialized = true;
        } else if !s.solver_memory.is_empty() {
            return Err("the FMU state holds solver memory but no initialised model".into());
        }
        next.time = s.time;
        next.start_time = s.start_time;
        next.stop_time = s.stop_time;
        next.der1 = s.input_der1.clone();
        next.der2 = s.input_der2.clone();
        next.h_estimate = s.h_estimate;
        next.last_successful_time = s.last_successful_time;
        next.outputs_valid = false;
        *self = next;
        Ok(())
    }

    fn set_input_derivative(&mut self, vr: usize, order: i32, value: f64) -> Result<(), String> {
        let name = &self.d.interface.variables[vr].name;
        if !value.is_finite() {
            return Err(format!("derivative of {name} = {value}: must be finite"));
        }
        match (self.slot(vr), order) {
            (Slot::Input(i), 1) => self.der1[i] = value,
            (Slot::Input(i), 2) => self.der2[i] = value,
            (Slot::Input(_), o) => {
                return Err(format!(
                    "input derivatives of order {o} are not supported (1 or 2)"
                ))
            }
            _ => return Err(format!("{name} is not a real input")),
        }
        Ok(())
    }

    fn output_derivative(&mut self, vr: usize, order: i32) -> Result<f64, String> {
        let Slot::Output(i) = self.slot(vr) else {
            return Err(format!(
                "{} is not an output",
                self.d.interface.variables[vr].name
            ));
        };
        if order != 1 {
            return Err(format!(
                "output derivatives of order {order} are not provided (only 1)"
            ));
        }
        self.ensure_outputs()?;
        // Central difference along the trajectory: y' = (g(t+ε) − g(t−ε)) / 2ε with the state
        // moved along f and the inputs along their derivatives. Truncation error O(ε²).
        let eps = 1e-6 * self.time.abs().max(1.0);
        let mut m = self.model.take().expect("built");
        let plus = self.shifted_output(&mut m, i, eps);
        let minus = self.shifted_output(&mut m, i, -eps);
        self.model = Some(m);
        Ok((plus? - minus?) / (2.0 * eps))
    }

    fn last_successful_time(&self) -> f64 {
        self.last_successful_time
    }

    fn sketch(&mut self) -> Result<Sketch, String> {
        self.ensure_model()?;
        let m = self.model.as_mut().expect("built");
        Ok(m.sketch(&self.x))
    }

    fn set_time(&mut self, t: f64) {
        if t != self.time {
            self.time = t;
            self.outputs_valid = false;
        }
    }

    fn continuous_states(&mut self, out: &mut [f64]) -> Result<(), String> {
        self.ensure_state()?;
        out.copy_from_slice(&self.x);
        Ok(())
    }

    fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), String> {
        self.ensure_model()?;
        self.x.copy_from_slice(x);
        self.outputs_valid = false;
        Ok(())
    }

    fn state_derivatives(&mut self, dx: &mut [f64]) -> Result<(), String> {
        self.ensure_state()?;
        let m = self.model.as_mut().expect("built");
        m.derivatives(self.time, &self.x, &self.values.inputs, dx)?;
        if let Some(k) = dx.iter().position(|v| !v.is_finite()) {
            return Err(format!(
                "derivative of state {k} is not finite at t = {}",
                self.time
            ));
        }
        Ok(())
    }

    fn directional_derivative(
        &mut self,
        sx: &[f64],
        su: &[f64],
        dx: &mut [f64],
        dy: &mut [f64],
    ) -> Result<(), String> {
        self.ensure_state()?;
        let m = self.model.as_mut().expect("built");
        m.directional_derivative(self.time, &self.x, &self.values.inputs, sx, su, dx, dy)?;
        if let Some(k) = dx.iter().position(|v| !v.is_finite()) {
            return Err(format!(
                "the derivative of the derivative of state {k} is not finite at t = {}",
                self.time
            ));
        }
        if let Some(i) = dy.iter().position(|v| !v.is_finite()) {
            let name = self.output_name(i);
            return Err(format!(
                "the derivative of output {name} is not finite at t = {}",
                self.time
            ));
        }
        Ok(())
    }

    fn completed_integrator_step(&mut self) -> Result<bool, String> {
        self.ensure_model()?;
        let m = self.model.as_mut().expect("built");
        let mut projected = std::mem::take(&mut self.x_scratch);
        projected.copy_from_slice(&self.x);
        let r = m.accept_state(&mut projected);
        let drift = projected
            .iter()
            .zip(&self.x)
            .map(|(p, x)| (p - x).abs())
            .fold(0.0, f64::max);
        self.x_scratch = projected;
        r?;
        Ok(drift > PROJECTION_EVENT_TOLERANCE)
    }

    fn project_state(&mut self) -> Result<bool, String> {
        self.ensure_model()?;
        let m = self.model.as_mut().expect("built");
        let changed = m.accept_state(&mut self.x)?;
        if changed {
            self.outputs_valid = false;
        }
        Ok(changed)
    }

    fn scene(&mut self) -> Result<Scene, String> {
        self.ensure_model()?;
        let m = self.model.as_mut().expect("built");
        Ok(m.scene(&self.x))
    }

    fn scene_outputs(&mut self) -> Result<Vec<usize>, String> {
        self.ensure_model()?;
        Ok(self.model.as_ref().expect("built").scene_outputs())
    }

    fn scene_from_outputs(&mut self, y: &[f64]) -> Result<Scene, String> {
        self.ensure_model()?;
        let m = self.model.as_mut().expect("built");
        let mut x = self.x.clone();
        m.state_from_outputs(y, &mut x)?;
        Ok(m.scene(&x))
    }
}
