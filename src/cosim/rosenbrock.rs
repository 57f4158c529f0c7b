//! Fixed-cost linearly implicit integrators for real time, two Rosenbrock-W methods of Rang &
//! Angermann, "New Rosenbrock W-methods of order 3 for partial differential algebraic
//! equations of index 1" (BIT Numerical Mathematics 45, 2005), four stages each:
//! - `rosw` ([`RosenbrockW::new`]): ROS34PW2, order 3 for any approximation W of the
//!   Jacobian, L-stable (γ = 0.4358665215), stiffly accurate;
//! - `rosw4` ([`RosenbrockW::accurate`]): ROS34PW3, order 4 with the exact Jacobian and 3 with
//!   any W, A-stable with |R(∞)| = 0.63, and W nearly the Jacobian at the cost of one
//!   evaluation per call: the equations' estimate plus a [`LaggedCorrection`]. On the
//!   flexible mobile manipulator's PID motion rosw's error at 1 ms is its W's (its estimate
//!   leaves out the coupling terms), and rosw4 at 0.5 ms substeps is 17 times more accurate
//!   than rosw at the same cost (`benches/real_time.rs`).
//!
//! Why this method: the axial and torsional modes of a flexible link ring at kHz and are
//! barely damped, so an explicit method is held at its stability limit and an error-controlled
//! implicit one must resolve them. L-stability damps every mode far above the step frequency
//! instead; a W-method keeps its order with a Jacobian taken once per communication step and
//! reused over the substeps, and no Newton iteration means no convergence test and no step
//! rejection. Every call with the same number of substeps therefore costs the same: one
//! evaluation of f at the start, one per state for the forward-difference Jacobian, one for
//! ∂f/∂t, then four per substep minus the first stage of the first one
//! ([`RosenbrockW::evaluations_per_call`]); one LU factorisation. Equations that know their
//! stiff part give W themselves ([`Rhs::jacobian_estimate`]; the flexible links: the elastic
//! and viscous forces through I(Θ)⁻¹) and save the n + 1 evaluations: since the order holds
//! for any W, W only has to hold the modes the step cannot resolve.
//!
//! The step (HW II §IV.7, eq. 7.4, with t as an extra state so that ∂f/∂t enters as the
//! Jacobian's last column, which a W-method may also take at the start of the step):
//! `(I − γhJ) k_i = h f(t + α_i h, x + Σ_{j<i} α_ij k_j) + hJ Σ_{j<i} γ_ij k_j + γ_i h² ∂f/∂t`,
//! `x_1 = x + Σ b_i k_i`. There is no error estimate: accuracy is the caller's choice of
//! substep, measured in `benches/real_time.rs`.
// The kernels index several arrays with one loop variable.
#![allow(clippy::needless_range_loop)]

use super::iteration_matrix::IterationMatrix;
use super::lagged_correction::LaggedCorrection;
use super::solver::{Failure, Rhs, Stats};

/// Stages of the tableaus here.
const MAX_STAGES: usize = 4;

/// A Rosenbrock(-W) method in the form of HW II §IV.7 (eq. 7.4): α_ij and γ_ij strictly
/// lower, the diagonal γ, the weights b.
pub struct Tableau {
    stages: usize,
    gamma: f64,
    alpha: [[f64; MAX_STAGES]; MAX_STAGES],
    gamma_lower: [[f64; MAX_STAGES]; MAX_STAGES],
    b: [f64; MAX_STAGES],
}

const fn row<const K: usize>(v: [f64; K]) -> [f64; MAX_STAGES] {
    let mut r = [0.0; MAX_STAGES];
    let mut i = 0;
    while i < K {
        r[i] = v[i];
        i += 1;
    }
    r
}

const Z: [f64; MAX_STAGES] = [0.0; MAX_STAGES];

/// ROS34PW2 (Rang & Angermann 2005): order 3 for any W.
pub const ROS34PW2: Tableau = Tableau {
    stages: 4,
    gamma: 4.358_665_215_084_59e-1,
    alpha: [
        Z,
        row([8.717_330_430_169_18e-1]),
        row([8.445_706_001_536_942e-1, -1.129_906_423_648_418e-1]),
        row([0.0, 0.0, 1.0]),
    ],
    gamma_lower: [
        Z,
        row([-8.717_330_430_169_18e-1]),
        row([-9.033_805_701_304_408e-1, 5.418_067_238_809_533e-2]),
        row([
            2.421_238_070_609_535e-1,
            -1.223_250_583_904_515,
            5.452_602_553_351_021e-1,
        ]),
    ],
    b: row([
        2.421_238_070_609_535e-1,
        -1.223_250_583_904_515,
        1.545_260_255_335_102,
        4.358_665_215_084_59e-1,
    ]),
};

/// ROS34PW3 (Rang & Angermann 2005): order 4 with the exact Jacobian and 3 for any W,
/// A-stable with |R(∞)| = 0.63 (coefficients as in OrdinaryDiffEq.jl's ROS34PW3 tableau,
/// transformed to the α, γ of eq. 7.4).
pub const ROS34PW3: Tableau = Tableau {
    stages: 4,
    gamma: 1.0685790213016289,
    alpha: [
        Z,
        row([2.5155456020628817]),
        row([0.5077728010314411, 0.75]),
        row([
            0.13959081404277213,
            -0.33111001065419327,
            0.8204055971271417,
        ]),
    ],
    gamma_lower: [
        Z,
        row([-2.5155456020628817]),
        row([-0.8799133921710651, -0.960141877661907]),
        row([-0.41731389379448786, 0.410910470358577, -1.3558873204765274]),
    ],
    b: row([
        0.22047681286931797,
        0.002782827833118562,
        0.007184478763513913,
        0.76955588053405,
    ]),
};

/// Workspace of the fixed-cost Rosenbrock-W integrator (allocated once).
pub struct RosenbrockW {
    m: IterationMatrix,
    t: &'static Tableau,
    k: [Vec<f64>; MAX_STAGES],
    f0: Vec<f64>,
    dfdt: Vec<f64>,
    stage_x: Vec<f64>,
    stage_f: Vec<f64>,
    coupling: Vec<f64>,
    j_coupling: Vec<f64>,
    x_new: Vec<f64>,
}

impl RosenbrockW {
    /// `rosw`: ROS34PW2, W the equations' estimate with its differenced columns fresh.
    pub fn new(n: usize) -> Self {
        Self::with(n, &ROS34PW2, false)
    }

    /// `rosw4`: ROS34PW3, W the equations' estimate plus a [`LaggedCorrection`] (one
    /// differenced column per call): with W near the Jacobian, the fourth order.
    pub fn accurate(n: usize) -> Self {
        Self::with(n, &ROS34PW3, true)
    }

    fn with(n: usize, t: &'static Tableau, lagged: bool) -> Self {
        let v = || vec![0.0; n];
        let mut m = IterationMatrix::new(n);
        m.lagged = lagged.then(|| LaggedCorrection::new(n));
        RosenbrockW {
            t,
            m,
            k: std::array::from_fn(|_| v()),
            f0: v(),
            dfdt: v(),
            stage_x: v(),
            stage_f: v(),
            coupling: v(),
            j_coupling: v(),
            x_new: v(),
        }
    }

    pub fn len(&self) -> usize {
        self.m.len()
    }

    pub fn is_empty(&self) -> bool {
        self.m.len() == 0
    }

    /// Substeps of one call over `span` with substeps of at most `h_max`.
    pub fn substeps(span: f64, h_max: f64) -> f64 {
        (span / h_max - 1e-9).ceil().max(1.0)
    }

    /// Right-hand-side evaluations of one call with `substeps` substeps when the Jacobian
    /// takes `differenced` forward differences: n + 1 for the whole Jacobian of n states
    /// (∂f/∂t the last column), or the [`Rhs::differenced_columns`] of an equations'
    /// estimate (then one [`Rhs::jacobian_estimate`] per call besides).
    pub fn evaluations_per_call(&self, differenced: usize, substeps: usize) -> usize {
        1 + differenced + self.t.stages * substeps - 1
    }

    /// Whether W carries a [`LaggedCorrection`] (`rosw4`): then equations with an estimate
    /// difference [`LaggedCorrection::PER_CALL`] columns per call, not their differenced
    /// columns.
    pub fn is_lagged(&self) -> bool {
        self.m.lagged.is_some()
    }

    /// Columns differenced per call for equations with an estimate.
    pub const LAGGED_PER_CALL: usize = LaggedCorrection::PER_CALL;

    /// What the solver carries from one call to the next (the lagged correction), for the
    /// FMU state; empty for `rosw`.
    pub fn memory(&self) -> Vec<f64> {
        self.m.lagged.as_ref().map_or_else(Vec::new, |c| c.memory())
    }

    /// Takes back [`Self::memory`].
    pub fn restore(&mut self, memory: &[f64]) -> Result<(), String> {
        match self.m.lagged.as_mut() {
            Some(c) => c.restore(memory),
            None => super::solver::restore_no_memory(memory),
        }
    }

    /// Integrates from `t0` to `t1` in equal substeps no larger than `h_max`. On failure `x`
    /// holds the last accepted substep's state.
    pub fn integrate<F: Rhs>(
        &mut self,
        f: &mut F,
        t0: f64,
        t1: f64,
        x: &mut [f64],
        h_max: f64,
        max_steps: usize,
    ) -> Result<Stats, Failure> {
        let span = t1 - t0;
        let n_sub = Self::substeps(span, h_max);
        if n_sub > max_steps as f64 {
            return Err(Failure {
                t_reached: t0,
                reason: format!(
                    "a step of {span} s needs {n_sub} substeps of at most {h_max} s, more than \
                     solver.max_steps = {max_steps}"
                ),
            });
        }
        let n_sub = n_sub as usize;
        let h = span / n_sub as f64;
        let mut st = Stats::default();
        let fail = |t: f64, reason: String| Failure {
            t_reached: t,
            reason,
        };
        self.linearise(f, t0, x, h, &mut st)
            .map_err(|e| fail(t0, e))?;
        for s in 0..n_sub {
            let t = t0 + s as f64 * h;
            let t_next = if s + 1 == n_sub { t1 } else { t + h };
            self.substep(f, t, h, x, s == 0, &mut st)
                .and_then(|()| f.accept(t_next, &mut self.x_new).map(|_| ()))
                .map_err(|e| fail(t, e))?;
            x.copy_from_slice(&self.x_new);
            st.accepted += 1;
        }
        Ok(st)
    }

    /// f(t0, x), the forward-difference Jacobian, ∂f/∂t and the factors of I − γhJ.
    fn linearise<F: Rhs>(
        &mut self,
        f: &mut F,
        t0: f64,
        x: &[f64],
        h: f64,
        st: &mut Stats,
    ) -> Result<(), String> {
        st.evaluations += 1;
        f.eval(t0, x, &mut self.f0)
            .map_err(|e| format!("right-hand side failed at t = {t0}: {e}"))?;
        if self.f0.iter().any(|v| !v.is_finite()) {
            return Err(format!("non-finite derivative at t = {t0}"));
        }
        let estimated = self
            .m
            .linearise(f, t0, x, &self.f0, st)
            .map_err(|e| format!("Jacobian failed at t = {t0}: {e}"))?;
        if estimated {
            // The model's W stands for the whole Jacobian of the autonomous system, t
            // included: its ∂f/∂t column is taken as 0 (the order holds for any W).
            self.dfdt.iter_mut().for_each(|v| *v = 0.0);
        } else {
            // ∂f/∂t (inputs extrapolated over the step), forward difference as for the columns.
            let dt = (f64::EPSILON * t0.abs().max(1e-5)).sqrt();
            st.evaluations += 1;
            f.eval(t0 + dt, x, &mut self.dfdt)
                .map_err(|e| format!("right-hand side failed at t = {}: {e}", t0 + dt))?;
            for i in 0..x.len() {
                self.dfdt[i] = (self.dfdt[i] - self.f0[i]) / dt;
            }
        }
        self.m.factor(self.t.gamma * h).map_err(|()| {
            format!(
                "singular matrix I - gamma h J at h = {h:e}, t = {t0}: the Jacobian is not finite"
            )
        })
    }

    /// One substep from (t, x) into `x_new`; `first` reuses f(t0, x) for the first stage.
    fn substep<F: Rhs>(
        &mut self,
        f: &mut F,
        t: f64,
        h: f64,
        x: &[f64],
        first: bool,
        st: &mut Stats,
    ) -> Result<(), String> {
        let n = x.len();
        let tb = self.t;
        for s in 0..tb.stages {
            let mut alpha_s = 0.0;
            let mut gamma_s = tb.gamma;
            for i in 0..n {
                let (mut dx, mut c) = (0.0, 0.0);
                for j in 0..s {
                    dx += tb.alpha[s][j] * self.k[j][i];
                    c += tb.gamma_lower[s][j] * self.k[j][i];
                }
                self.stage_x[i] = x[i] + dx;
                self.coupling[i] = c;
            }
            for j in 0..s {
                alpha_s += tb.alpha[s][j];
                gamma_s += tb.gamma_lower[s][j];
            }
            if s == 0 && first {
                self.stage_f.copy_from_slice(&self.f0);
            } else {
                st.evaluations += 1;
                f.eval(t + alpha_s * h, &self.stage_x, &mut self.stage_f)?;
            }
            self.m.jac_times(&self.coupling, &mut self.j_coupling);
            let rhs = &mut self.k[s];
            for i in 0..n {
                rhs[i] =
                    h * (self.stage_f[i] + self.j_coupling[i]) + gamma_s * h * h * self.dfdt[i];
            }
            self.m.solve(rhs);
        }
        for i in 0..n {
            let mut acc = 0.0;
            for s in 0..tb.stages {
                acc += tb.b[s] * self.k[s][i];
            }
            self.x_new[i] = x[i] + acc;
        }
        if self.x_new.iter().any(|v| !v.is_finite()) {
            return Err(format!("non-finite state after the substep at t = {t}"));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Harmonic oscillator x'' = −ω² x.
    struct Oscillator(f64);
    impl Rhs for Oscillator {
        fn eval(&mut self, _t: f64, x: &[f64], dx: &mut [f64]) -> Result<(), String> {
            dx[0] = x[1];
            dx[1] = -self.0 * self.0 * x[0];
            Ok(())
        }
    }

    /// x' = −λ(x − cos t) − sin t: solution cos t whatever λ (Prothero & Robinson), with
    /// explicit time dependence (∂f/∂t enters the method).
    struct ProtheroRobinson(f64);
    impl Rhs for ProtheroRobinson {
        fn eval(&mut self, t: f64, x: &[f64], dx: &mut [f64]) -> Result<(), String> {
            dx[0] = -self.0 * (x[0] - t.cos()) - t.sin();
            Ok(())
        }
    }

    /// Runs `t1 / h` calls of one substep each (a fresh Jacobian per call).
    fn run<F: Rhs>(f: &mut F, x0: &[f64], t1: f64, h: f64) -> (Vec<f64>, Vec<usize>) {
        run_with(RosenbrockW::new(x0.len()), f, x0, t1, h)
    }

    fn run_with<F: Rhs>(
        mut s: RosenbrockW,
        f: &mut F,
        x0: &[f64],
        t1: f64,
        h: f64,
    ) -> (Vec<f64>, Vec<usize>) {
        let mut x = x0.to_vec();
        let n = (t1 / h).round() as usize;
        let mut evals = Vec::new();
        for i in 0..n {
            let t = i as f64 * h;
            let st = s.integrate(f, t, t + h, &mut x, h, 10).unwrap();
            evals.push(st.evaluations);
        }
        (x, evals)
    }

    /// Observed orders on the oscillator from substeps 0.04, 0.02 and 0.01 (a fresh
    /// forward-difference Jacobian every call: W = J to 1e-8).
    fn oscillator_orders(name: &str, new: fn(usize) -> RosenbrockW) -> (f64, f64) {
        let err = |h: f64| {
            let (x, _) = run_with(new(2), &mut Oscillator(1.0), &[1.0, 0.0], 2.0, h);
            (x[0] - 2f64.cos()).abs() + (x[1] + 2f64.sin()).abs()
        };
        let (e1, e2, e3) = (err(0.04), err(0.02), err(0.01));
        let (p1, p2) = ((e1 / e2).log2(), (e2 / e3).log2());
        eprintln!("{name} oscillator errors {e1:e} {e2:e} {e3:e}, observed orders {p1:.3} {p2:.3}");
        (p1, p2)
    }

    #[test]
    fn ros34pw2_converges_at_third_order() {
        let (p1, p2) = oscillator_orders("ROS34PW2", RosenbrockW::new);
        assert!((p2 - 3.0).abs() < 0.2, "observed order {p2}");
        assert!((p1 - 3.0).abs() < 0.3, "observed order {p1}");
    }

    #[test]
    fn ros34pw3_converges_at_fourth_order_with_the_jacobian() {
        let (p1, p2) = oscillator_orders("ROS34PW3", RosenbrockW::accurate);
        assert!((p2 - 4.0).abs() < 0.25, "observed order {p2}");
        assert!((p1 - 4.0).abs() < 0.35, "observed order {p1}");
    }

    #[test]
    fn ros34pw3_damps_an_unresolved_undamped_mode() {
        // ω h = 37: A-stable, |R(∞)| = 0.63, so the amplitude decays over the steps.
        let w = 3.7e4;
        let (x, _) = run_with(
            RosenbrockW::accurate(2),
            &mut Oscillator(w),
            &[1.0, 0.0],
            0.05,
            1e-3,
        );
        let amp = (x[0] * x[0] + (x[1] / w).powi(2)).sqrt();
        eprintln!("ROS34PW3 ω h = 37: amplitude after 50 steps {amp:e}");
        assert!(amp < 1e-3, "amplitude {amp}");
    }

    /// Van der Pol, μ = 1: a Jacobian that varies along the solution.
    struct Vdp;
    impl Rhs for Vdp {
        fn eval(&mut self, _t: f64, x: &[f64], dx: &mut [f64]) -> Result<(), String> {
            dx[0] = x[1];
            dx[1] = (1.0 - x[0] * x[0]) * x[1] - x[0];
            Ok(())
        }
    }

    /// Order of the error over [0, 1] with 10 substeps per call on the Jacobian of the call's
    /// start (a W-method's W), from 10 and 20 calls.
    fn order_with_a_stale_jacobian(new: fn(usize) -> RosenbrockW) -> f64 {
        let solve = |calls: usize, substeps: usize| {
            let mut s = new(2);
            let mut x = [2.0, 0.0];
            let big = 1.0 / calls as f64;
            for i in 0..calls {
                let t = i as f64 * big;
                s.integrate(&mut Vdp, t, t + big, &mut x, big / substeps as f64, 100)
                    .unwrap();
            }
            x
        };
        // Reference: 1000 calls of 100 substeps (h = 1e-5; error ~1e-15).
        let r = solve(1000, 100);
        let e = |calls: usize| {
            let x = solve(calls, 10);
            (x[0] - r[0]).abs() + (x[1] - r[1]).abs()
        };
        let (e1, e2) = (e(10), e(20));
        eprintln!("Van der Pol, stale Jacobian: errors {e1:e} {e2:e}");
        (e1 / e2).log2()
    }

    #[test]
    fn ros34pw3_keeps_third_order_with_the_jacobian_of_the_step_start() {
        let p = order_with_a_stale_jacobian(RosenbrockW::accurate);
        eprintln!("ROS34PW3 Van der Pol, stale Jacobian: order {p:.3}");
        assert!(p > 2.65, "observed order {p}");
    }

    #[test]
    fn ros34pw2_keeps_its_order_with_the_jacobian_of_the_step_start() {
        // Order 3 must hold on a problem whose Jacobian varies.
        let p = order_with_a_stale_jacobian(RosenbrockW::new);
        eprintln!("ROS34PW2 Van der Pol, stale Jacobian: order {p:.3}");
        assert!((p - 3.0).abs() < 0.35, "observed order {p}");
    }

    #[test]
    fn ros34pw2_is_l_stable_and_exact_in_the_limit_on_prothero_robinson() {
        // λ = 1e8, h = 1e-2: hλ = 1e6. L-stability damps the transient in one step and the
        // error stays at the method's error on the smooth solution cos t.
        let (x, _) = run(&mut ProtheroRobinson(1e8), &[1.5], 1.0, 1e-2);
        let err = (x[0] - 1f64.cos()).abs();
        eprintln!("ROS34PW2 Prothero-Robinson λ = 1e8, h = 1e-2: error {err:e}");
        assert!(err < 1e-6, "error {err}");
    }

    #[test]
    fn ros34pw2_damps_an_unresolved_undamped_mode() {
        // ω h = 37 (a 5.9 kHz mode at 1 ms): the amplitude must decay, not grow.
        let w = 3.7e4;
        let (x, _) = run(&mut Oscillator(w), &[1.0, 0.0], 0.05, 1e-3);
        let amp = (x[0] * x[0] + (x[1] / w).powi(2)).sqrt();
        eprintln!("ROS34PW2 ω h = 37: amplitude after 50 steps {amp:e}");
        assert!(amp < 1e-3, "amplitude {amp}");
    }

    #[test]
    fn every_call_costs_the_same_evaluations() {
        let methods: [fn(usize) -> RosenbrockW; 2] = [RosenbrockW::new, RosenbrockW::accurate];
        for (new, substeps) in methods.into_iter().flat_map(|m| [(m, 1), (m, 3)]) {
            let mut s = new(2);
            let mut x = [1.0, 0.0];
            for i in 0..100 {
                let t = i as f64 * 1e-3;
                let st = s
                    .integrate(
                        &mut Oscillator(50.0),
                        t,
                        t + 1e-3,
                        &mut x,
                        1e-3 / substeps as f64,
                        10,
                    )
                    .unwrap();
                assert_eq!(st.evaluations, s.evaluations_per_call(2 + 1, substeps));
                assert_eq!((st.accepted, st.rejected), (substeps, 0));
            }
        }
    }

    #[test]
    fn too_many_substeps_is_a_failure_at_the_start() {
        let mut s = RosenbrockW::new(2);
        let mut x = [1.0, 0.0];
        let e = s
            .integrate(&mut Oscillator(1.0), 0.0, 1.0, &mut x, 1e-3, 10)
            .unwrap_err();
        assert!(e.reason.contains("max_steps"), "{}", e.reason);
        assert_eq!((e.t_reached, x), (0.0, [1.0, 0.0]));
    }
}
