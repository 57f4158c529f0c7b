//! One contract for the ODE solvers a unit can be given (`solver.method`): integrate the
//! state over a communication step, and say whether the solver can serve again after the
//! model was rebuilt. The driver (`unit.rs`) holds a `Box<dyn Integrator>` and knows no
//! solver by name beyond [`Method::integrator`].

use super::implicit::Sdirk4;
use super::rosenbrock::RosenbrockW;
use super::solver::{DormandPrince, Failure, Options, Rhs, RungeKutta4, Stats};

/// Solver selected by the `solver.method` parameter (enumeration values from 1).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Method {
    DormandPrince45 = 1,
    RungeKutta4 = 2,
    Sdirk4 = 3,
    RosenbrockW = 4,
    RosenbrockW4 = 5,
}

impl Method {
    /// The method of a `solver.method` value, if it names one.
    pub fn from_index(v: i64) -> Option<Method> {
        [
            Method::DormandPrince45,
            Method::RungeKutta4,
            Method::Sdirk4,
            Method::RosenbrockW,
            Method::RosenbrockW4,
        ]
        .into_iter()
        .find(|m| *m as i64 == v)
    }

    /// A fresh solver of this method for `n` states.
    pub fn integrator(self, n: usize) -> Box<dyn Integrator> {
        match self {
            Method::DormandPrince45 => Box::new(DormandPrince::new(n)),
            Method::RungeKutta4 => Box::new(RungeKutta4::new(n)),
            Method::Sdirk4 => Box::new(Sdirk4::new(n)),
            Method::RosenbrockW => Box::new(RosenbrockW::new(n)),
            Method::RosenbrockW4 => Box::new(RosenbrockW::accurate(n)),
        }
    }
}

/// What a step needs besides the equations: the step-size estimate the adaptive methods carry
/// from one communication step to the next (0 = unknown), their tolerances and limits, and
/// the largest step of the fixed-step methods.
pub struct StepSettings<'a> {
    pub h_estimate: &'a mut f64,
    pub options: &'a Options,
    pub fixed_step: f64,
}

/// An ODE solver as the driver sees it.
pub trait Integrator: Send {
    /// Which `solver.method` this is.
    fn method(&self) -> Method;

    /// Integrates `x` from `t0` to `t1`. On failure `x` holds the last accepted state.
    fn integrate(
        &mut self,
        f: &mut dyn Rhs,
        t0: f64,
        t1: f64,
        x: &mut [f64],
        s: StepSettings<'_>,
    ) -> Result<Stats, Failure>;

    /// Readies the solver for a rebuilt model with `n` states (other parameters, the same
    /// equations' shape); false when it must be replaced by a fresh one.
    fn reuse(&mut self, n: usize) -> bool {
        let _ = n;
        false
    }

    /// What the solver carries from one step to the next besides the state and the
    /// step-size estimate, for the FMU state (`rosw4`'s Jacobian correction); empty for most.
    fn memory(&self) -> Vec<f64> {
        Vec::new()
    }

    /// Takes back [`Self::memory`] (from an FMU state of the same model and method).
    fn restore(&mut self, memory: &[f64]) -> Result<(), String> {
        super::solver::restore_no_memory(memory)
    }
}

/// The equations behind a trait object, for the solvers' generic loops.
impl Rhs for &mut (dyn Rhs + '_) {
    fn eval(&mut self, t: f64, x: &[f64], dx: &mut [f64]) -> Result<(), String> {
        (**self).eval(t, x, dx)
    }
    fn accept(&mut self, t: f64, x: &mut [f64]) -> Result<bool, String> {
        (**self).accept(t, x)
    }
    fn jacobian_estimate(
        &mut self,
        t: f64,
        x: &[f64],
        w: &mut nalgebra::DMatrix<f64>,
    ) -> Result<bool, String> {
        (**self).jacobian_estimate(t, x, w)
    }
    fn differenced_columns(&self) -> &[usize] {
        (**self).differenced_columns()
    }
    fn corrected_columns(&self) -> &[usize] {
        (**self).corrected_columns()
    }
    fn rate_pairs(&self) -> &[(usize, usize)] {
        (**self).rate_pairs()
    }
}

impl Integrator for DormandPrince {
    fn method(&self) -> Method {
        Method::DormandPrince45
    }
    fn integrate(
        &mut self,
        mut f: &mut dyn Rhs,
        t0: f64,
        t1: f64,
        x: &mut [f64],
        s: StepSettings<'_>,
    ) -> Result<Stats, Failure> {
        DormandPrince::integrate(self, &mut f, t0, t1, x, s.h_estimate, s.options)
    }
    /// Keeps nothing that depends on the parameters.
    fn reuse(&mut self, n: usize) -> bool {
        self.len() == n
    }
}

impl Integrator for Sdirk4 {
    fn method(&self) -> Method {
        Method::Sdirk4
    }
    fn integrate(
        &mut self,
        mut f: &mut dyn Rhs,
        t0: f64,
        t1: f64,
        x: &mut [f64],
        s: StepSettings<'_>,
    ) -> Result<Stats, Failure> {
        Sdirk4::integrate(self, &mut f, t0, t1, x, s.h_estimate, s.options)
    }
    /// A rebuilt model may have other parameters: the Jacobian is stale.
    fn reuse(&mut self, n: usize) -> bool {
        self.invalidate();
        self.len() == n
    }
}

impl Integrator for RungeKutta4 {
    fn method(&self) -> Method {
        Method::RungeKutta4
    }
    fn integrate(
        &mut self,
        mut f: &mut dyn Rhs,
        t0: f64,
        t1: f64,
        x: &mut [f64],
        s: StepSettings<'_>,
    ) -> Result<Stats, Failure> {
        RungeKutta4::integrate(self, &mut f, t0, t1, x, s.fixed_step, s.options.max_steps)
    }
}

impl Integrator for RosenbrockW {
    fn method(&self) -> Method {
        if self.is_lagged() {
            Method::RosenbrockW4
        } else {
            Method::RosenbrockW
        }
    }
    fn memory(&self) -> Vec<f64> {
        RosenbrockW::memory(self)
    }
    fn restore(&mut self, memory: &[f64]) -> Result<(), String> {
        RosenbrockW::restore(self, memory)
    }
    fn integrate(
        &mut self,
        mut f: &mut dyn Rhs,
        t0: f64,
        t1: f64,
        x: &mut [f64],
        s: StepSettings<'_>,
    ) -> Result<Stats, Failure> {
        RosenbrockW::integrate(self, &mut f, t0, t1, x, s.fixed_step, s.options.max_steps)
    }
}
