//! The contracts between a model and the co-simulation driver, with parameters fixed at
//! initialisation: a [`Model`] has continuous states, `x' = f(t, x, u)`, `y = g(t, x, u)`,
//! and its FMU a solver; a [`StatelessModel`] (trajectory, controller) is `y = g(t, u)`
//! alone, and the driver sees it through [`Stateless`], a model without states whose FMU
//! declares no solver parameters.

use super::interface::{InterfaceBuilder, Parameters};
use super::scene::Scene;
use num_dual::Dual64;

/// A continuous-time model, as the co-simulation driver sees it. It knows nothing of FMI: it
/// declares named variables, builds itself from parameter values and evaluates its equations.
pub trait Model: Send + Sized + 'static {
    /// Whether the model has continuous states, and so its unit a solver and the `solver.*`
    /// parameters. Only [`Stateless`] says no.
    const HAS_STATES: bool = true;

    /// Structural choices fixed when the FMU is generated (joint count, mode counts, …).
    type Config: Send + Sync + 'static;
    /// Handles to the declared variables, kept by the driver and passed to `build`.
    type Layout: Send + Sync + 'static;

    /// Declares parameters, inputs, outputs and calculated parameters, in value-reference order.
    fn declare(config: &Self::Config, b: &mut InterfaceBuilder) -> Self::Layout;

    /// Builds the immutable model and its workspace from parameter values. Every physically
    /// illegal value is refused with a message that names the variable, the value and the rule.
    fn build(
        config: &'static Self::Config,
        layout: &'static Self::Layout,
        p: &Parameters,
    ) -> Result<Self, String>;

    /// Number of continuous states.
    fn state_len(&self) -> usize;

    /// Initial state from the parameters (e.g. `q0`, `qd0`), or why it is not admissible.
    fn initial_state(&mut self, x: &mut [f64]) -> Result<(), String>;

    /// The initial state adjusted to the inputs present at the end of initialisation, for a
    /// model whose initial state depends on them (a controller's integrator started
    /// bumplessly). Called after `initial_state` whenever outputs are evaluated before
    /// fmi2ExitInitializationMode, and at it; it must set `x` from the parameters and `u`
    /// alone, so that calling it again with the same inputs changes nothing.
    fn initial_state_from_inputs(
        &mut self,
        _t: f64,
        _u: &[f64],
        _x: &mut [f64],
    ) -> Result<(), String> {
        Ok(())
    }

    /// `dx = f(t, x, u)`. An error (singularity, leaving the workspace) rejects the trial step.
    fn derivatives(&mut self, t: f64, x: &[f64], u: &[f64], dx: &mut [f64]) -> Result<(), String>;

    /// `y = g(t, x, u)`, every output in declaration order.
    fn outputs(&mut self, t: f64, x: &[f64], u: &[f64], y: &mut [f64]) -> Result<(), String>;

    /// Whether the model implements [`Model::dual_equations`] (or overrides
    /// [`Model::directional_derivative`]) for this configuration
    /// (`providesDirectionalDerivative` of the model description).
    fn provides_directional_derivative(_config: &Self::Config) -> bool {
        false
    }

    /// `f` and `g` evaluated in dual numbers: the same equations as [`Model::derivatives`]
    /// and [`Model::outputs`], written generic in the scalar, on a workspace of the model's
    /// own in `Dual64`. A model that has it provides exact directional derivatives.
    fn dual_equations(
        &mut self,
        _t: f64,
        _x: &[Dual64],
        _u: &[Dual64],
        _dx: &mut [Dual64],
        _dy: &mut [Dual64],
    ) -> Result<(), String> {
        Err("this model provides no directional derivatives".into())
    }

    /// The exact directional derivative of `f` and `g` at `(t, x, u)` along the direction
    /// `(sx, su)`: `dx = ∂f/∂x·sx + ∂f/∂u·su`, `dy = ∂g/∂x·sx + ∂g/∂u·su` (every output in
    /// declaration order). Exact means forward-mode automatic differentiation
    /// ([`Model::dual_equations`] evaluated once on the point seeded with the direction) or
    /// analytical derivatives, not finite differences. Where a function is piecewise (a
    /// saturation), the derivative is the one of the branch that is active at the point.
    #[allow(clippy::too_many_arguments)]
    fn directional_derivative(
        &mut self,
        t: f64,
        x: &[f64],
        u: &[f64],
        sx: &[f64],
        su: &[f64],
        dx: &mut [f64],
        dy: &mut [f64],
    ) -> Result<(), String> {
        forward_mode(x, u, sx, su, dx, dy, |x, u, fx, gy| {
            self.dual_equations(t, x, u, fx, gy)
        })
    }

    /// Calculated parameters, in declaration order, after `build`.
    fn calculated(&self, _c: &mut [f64]) {}

    /// Called on every accepted solver step: project the state back onto its manifold (unit
    /// quaternions) and refuse states outside the model's domain (leg stroke, singularity).
    /// Returns whether `x` was changed.
    fn accept_state(&mut self, _x: &mut [f64]) -> Result<bool, String> {
        Ok(false)
    }

    /// An approximation W ≈ ∂f/∂x of the state equations from their structure, for the
    /// real-time W-method (`solver.method = rosw`, which keeps its order with any W and only
    /// needs W to hold the stiff part); `Ok(false)` when the model gives none: then the
    /// solver takes forward differences, one evaluation of f per state.
    fn jacobian_estimate(
        &mut self,
        _t: f64,
        _x: &[f64],
        _u: &[f64],
        _w: &mut nalgebra::DMatrix<f64>,
    ) -> Result<bool, String> {
        Ok(false)
    }

    /// Columns of the estimate that the solver should take by forward differences instead
    /// (one evaluation each), after [`Self::jacobian_estimate`].
    fn differenced_columns(&self) -> &[usize] {
        &[]
    }

    /// Columns where W is the estimate plus a lagged forward-difference correction
    /// ([`crate::cosim::solver::Rhs::corrected_columns`]).
    fn corrected_columns(&self) -> &[usize] {
        &[]
    }

    /// States (i, j) with f_i = x_j exactly for every state and input (a position and its
    /// rate): the implicit solvers eliminate x_i from their linear systems.
    fn rate_pairs(&self) -> &[(usize, usize)] {
        &[]
    }

    /// Geometry for the FMU's `model.png`: polylines in the world frame at state `x`.
    fn sketch(&mut self, _x: &[f64]) -> Sketch {
        Sketch::default()
    }

    /// 3D drawing at state `x` (world frame, z up): links, joints along their axes, frames.
    /// The parts must be the same, in the same order, at every state (a viewer moves them).
    /// The default draws the sketch.
    fn scene(&mut self, x: &[f64]) -> Scene {
        Scene::from_sketch(&self.sketch(x))
    }

    /// Which outputs (indices into `y` of `outputs`) `state_from_outputs` reads. A run's
    /// record (fmpy's CSV, `packaging simulate`'s) holds outputs, not states, so this is how
    /// a viewer draws it: outputs → state → `scene`. Empty for a model whose drawing does not
    /// move (controllers draw the robot they were designed for at home).
    fn scene_outputs(&self) -> Vec<usize> {
        Vec::new()
    }

    /// Sets in `x` (which holds the initial state) the part of the state `scene` draws, from
    /// the outputs `y` of one sample; only the entries `scene_outputs` names are meaningful.
    fn state_from_outputs(&mut self, _y: &[f64], _x: &mut [f64]) -> Result<(), String> {
        Ok(())
    }
}

/// Forward-mode AD of equations written generic in the scalar: `eval(x, u, dx, dy)` runs once
/// on `x + ε·sx`, `u + ε·su` in dual numbers, and the ε parts of its results are the exact
/// directional derivatives.
#[allow(clippy::too_many_arguments)]
pub fn forward_mode(
    x: &[f64],
    u: &[f64],
    sx: &[f64],
    su: &[f64],
    dx: &mut [f64],
    dy: &mut [f64],
    eval: impl FnOnce(&[Dual64], &[Dual64], &mut [Dual64], &mut [Dual64]) -> Result<(), String>,
) -> Result<(), String> {
    let seeded = |v: &[f64], s: &[f64]| -> Vec<Dual64> {
        v.iter().zip(s).map(|(&a, &b)| Dual64::new(a, b)).collect()
    };
    let mut fx = vec![Dual64::from(0.0); dx.len()];
    let mut gy = vec![Dual64::from(0.0); dy.len()];
    eval(&seeded(x, sx), &seeded(u, su), &mut fx, &mut gy)?;
    for (d, v) in dx.iter_mut().zip(&fx).chain(dy.iter_mut().zip(&gy)) {
        *d = v.eps;
    }
    Ok(())
}

/// A model without continuous states: its outputs follow from time and inputs alone
/// (trajectories, controllers, inverse dynamics). Its unit has no solver, so its FMU declares
/// no `solver.*` parameters. Registered as [`Stateless<S>`].
pub trait StatelessModel: Send + Sized + 'static {
    /// Structural choices fixed when the FMU is generated.
    type Config: Send + Sync + 'static;
    /// Handles to the declared variables, kept by the driver and passed to `build`.
    type Layout: Send + Sync + 'static;

    /// Declares parameters, inputs and outputs, in value-reference order.
    fn declare(config: &Self::Config, b: &mut InterfaceBuilder) -> Self::Layout;

    /// Builds the model from parameter values, refusing illegal ones with a message.
    fn build(
        config: &'static Self::Config,
        layout: &'static Self::Layout,
        p: &Parameters,
    ) -> Result<Self, String>;

    /// `y = g(t, u)`, every output in declaration order.
    fn outputs(&mut self, t: f64, u: &[f64], y: &mut [f64]) -> Result<(), String>;

    /// Whether the model implements [`StatelessModel::dual_outputs`] for this configuration
    /// (`providesDirectionalDerivative`). A model without inputs has nothing to
    /// differentiate with respect to and keeps the default, false.
    fn provides_directional_derivative(_config: &Self::Config) -> bool {
        false
    }

    /// `g` evaluated in dual numbers: the same equations as [`StatelessModel::outputs`],
    /// written generic in the scalar, on a workspace of the model's own in `Dual64`; the
    /// driver seeds `u` with a direction and reads `∂g/∂u·su` off the ε parts.
    fn dual_outputs(&mut self, _t: f64, _u: &[Dual64], _y: &mut [Dual64]) -> Result<(), String> {
        Err("this model provides no directional derivatives".into())
    }

    /// Geometry for the FMU's `model.png` (a controller draws the robot it was designed for).
    fn sketch(&mut self) -> Sketch {
        Sketch::default()
    }
}

/// A [`StatelessModel`] as the driver's [`Model`]: zero states, no solver.
pub struct Stateless<S>(S);

impl<S: StatelessModel> Model for Stateless<S> {
    const HAS_STATES: bool = false;
    type Config = S::Config;
    type Layout = S::Layout;

    fn declare(config: &Self::Config, b: &mut InterfaceBuilder) -> Self::Layout {
        S::declare(config, b)
    }

    fn build(
        config: &'static Self::Config,
        layout: &'static Self::Layout,
        p: &Parameters,
    ) -> Result<Self, String> {
        S::build(config, layout, p).map(Stateless)
    }

    fn state_len(&self) -> usize {
        0
    }

    fn initial_state(&mut self, _x: &mut [f64]) -> Result<(), String> {
        Ok(())
    }

    fn derivatives(&mut self, _: f64, _: &[f64], _: &[f64], _: &mut [f64]) -> Result<(), String> {
        Ok(())
    }

    fn outputs(&mut self, t: f64, _x: &[f64], u: &[f64], y: &mut [f64]) -> Result<(), String> {
        self.0.outputs(t, u, y)
    }

    fn provides_directional_derivative(config: &Self::Config) -> bool {
        S::provides_directional_derivative(config)
    }

    /// No states: `dx` is empty, the outputs are the model's `g(t, u)`.
    fn dual_equations(
        &mut self,
        t: f64,
        _x: &[Dual64],
        u: &[Dual64],
        _dx: &mut [Dual64],
        y: &mut [Dual64],
    ) -> Result<(), String> {
        self.0.dual_outputs(t, u, y)
    }

    fn sketch(&mut self, _x: &[f64]) -> Sketch {
        self.0.sketch()
    }
}

/// Line drawing of a model: polylines (links) and dots (masses), world frame, metres.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Sketch {
    pub polylines: Vec<Vec<[f64; 3]>>,
    pub dots: Vec<[f64; 3]>,
}
