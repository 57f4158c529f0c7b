//! Adaptive implicit integrator for stiff models (many flexible modes): the L-stable,
//! stiffly accurate SDIRK method of order 4 with embedded order 3 of Hairer & Wanner
//! (Solving ODEs II, §IV.6, Table 6.5, γ = 1/4), simplified Newton iterations on
//! `I − γhJ` with a forward-difference Jacobian (or the equations' own estimate,
//! [`Rhs::jacobian_estimate`]: simplified Newton converges with any J close enough to the
//! stiff part), and the error estimate filtered through `(I − γhJ)⁻¹` (ibid. §IV.8) so that
//! stiff components do not force tiny steps.
//!
//! Written here for the reasons `solver.rs` gives (no allocation per step, state owned by
//! the FMU, the accept hook); the Jacobian and the LU factors are an [`IterationMatrix`].
//! The Jacobian is kept across steps and recomputed only when Newton converges badly.
// The kernels index several arrays with one loop variable.
#![allow(clippy::needless_range_loop)]

use super::iteration_matrix::IterationMatrix;
use super::solver::{
    budget_exhausted, trial_step, underflow, Failure, Options, Rhs, Stats, StepControl,
};

const GAMMA: f64 = 0.25;
const STAGES: usize = 5;
const C: [f64; STAGES] = [0.25, 0.75, 11.0 / 20.0, 0.5, 1.0];
/// Strictly lower part of the Butcher matrix (diagonal γ); the last row is b (stiffly
/// accurate).
const A: [[f64; 4]; STAGES] = [
    [0.0, 0.0, 0.0, 0.0],
    [0.5, 0.0, 0.0, 0.0],
    [17.0 / 50.0, -1.0 / 25.0, 0.0, 0.0],
    [371.0 / 1360.0, -137.0 / 2720.0, 15.0 / 544.0, 0.0],
    [25.0 / 24.0, -49.0 / 48.0, 125.0 / 16.0, -85.0 / 12.0],
];
const B: [f64; STAGES] = [25.0 / 24.0, -49.0 / 48.0, 125.0 / 16.0, -85.0 / 12.0, 0.25];
/// Embedded third-order weights.
const B_HAT: [f64; STAGES] = [59.0 / 48.0, -17.0 / 96.0, 225.0 / 32.0, -85.0 / 12.0, 0.0];
/// The embedded error estimate of SDIRK 4(3) is of order 3.
const CONTROL: StepControl = StepControl::for_estimate_order(3);
/// Newton iterations per stage before the step is retried with a fresh Jacobian / smaller h.
const MAX_NEWTON: usize = 8;

/// Why a trial step failed. Kept as data and formatted only when the integration gives up, so
/// that a Newton failure the step-size control recovers from allocates nothing.
#[derive(Debug)]
enum TrialFailure {
    Singular {
        h: f64,
    },
    Diverged {
        t: f64,
    },
    Slow {
        rate: f64,
        t: f64,
    },
    NotConverged {
        t: f64,
    },
    /// The model's right-hand side refused the stage value (its own message).
    Rhs(String),
}

impl std::fmt::Display for TrialFailure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            TrialFailure::Singular { h } => {
                write!(f, "singular Newton matrix I - gamma h J at h = {h:e}")
            }
            TrialFailure::Diverged { t } => write!(f, "Newton iteration diverged at t = {t}"),
            TrialFailure::Slow { rate, t } => write!(
                f,
                "Newton iteration converges too slowly (rate {rate:.2}) at t = {t}"
            ),
            TrialFailure::NotConverged { t } => write!(
                f,
                "Newton iteration did not converge in {MAX_NEWTON} iterations at t = {t}"
            ),
            TrialFailure::Rhs(e) => f.write_str(e),
        }
    }
}

/// Workspace of the SDIRK4 integrator (allocated once).
pub struct Sdirk4 {
    n: usize,
    /// J and the factors of I − γhJ.
    m: IterationMatrix,
    jac_current: bool,
    k: [Vec<f64>; STAGES],
    f0: Vec<f64>,
    y_stage: Vec<f64>,
    base: Vec<f64>,
    delta: Vec<f64>,
    err: Vec<f64>,
    y_new: Vec<f64>,
}

impl Sdirk4 {
    pub fn new(n: usize) -> Self {
        Sdirk4 {
            n,
            m: IterationMatrix::new(n),
            jac_current: false,
            k: std::array::from_fn(|_| vec![0.0; n]),
            f0: vec![0.0; n],
            y_stage: vec![0.0; n],
            base: vec![0.0; n],
            delta: vec![0.0; n],
            err: vec![0.0; n],
            y_new: vec![0.0; n],
        }
    }

    pub fn len(&self) -> usize {
        self.n
    }

    pub fn is_empty(&self) -> bool {
        self.n == 0
    }

    /// One trial step: Ok(error norm), or Err if Newton failed (the caller retries).
    fn attempt<F: Rhs>(
        &mut self,
        f: &mut F,
        t: f64,
        h: f64,
        x: &[f64],
        o: &Options,
        st: &mut Stats,
    ) -> Result<f64, TrialFailure> {
        if self.m.factored_for != GAMMA * h {
            self.m
                .factor(GAMMA * h)
                .map_err(|()| TrialFailure::Singular { h })?;
        }
        let n = self.n;
        // Newton tolerance on the stage increments, a fraction of the error tolerance.
        let newton_tol = 0.03_f64.max(10.0 * f64::EPSILON / o.rel_tol);
        for s in 0..STAGES {
            for i in 0..n {
                let mut acc = 0.0;
                for j in 0..s {
                    acc += A[s][j] * self.k[j][i];
                }
                self.base[i] = x[i] + h * acc;
            }
            // Predictor: the previous stage's slope (f(t, x) for the first stage).
            let guess = if s == 0 { &self.f0 } else { &self.k[s - 1] };
            for i in 0..n {
                self.y_stage[i] = self.base[i] + GAMMA * h * guess[i];
            }
            let ts = t + C[s] * h;
            let mut prev_norm = f64::INFINITY;
            let mut converged = false;
            for it in 0..MAX_NEWTON {
                f.eval(ts, &self.y_stage, &mut self.k[s])
                    .map_err(TrialFailure::Rhs)?;
                st.evaluations += 1;
                // Residual G(Y) = Y − base − γh f(Y); Newton step Δ = −M⁻¹G.
                for i in 0..n {
                    self.delta[i] = -(self.y_stage[i] - self.base[i] - GAMMA * h * self.k[s][i]);
                }
                self.m.solve(&mut self.delta);
                for i in 0..n {
                    self.y_stage[i] += self.delta[i];
                }
                let norm = o.error_norm(x, x, |i| self.delta[i]);
                if !norm.is_finite() {
                    return Err(TrialFailure::Diverged { t: ts });
                }
                let rate = norm / prev_norm;
                if it > 0 && rate >= 0.9 {
                    return Err(TrialFailure::Slow { rate, t: ts });
                }
                // Stop when the estimated remaining error is small (HW II, eq. IV.8.10).
                let est = if it == 0 {
                    norm
                } else {
                    rate / (1.0 - rate) * norm
                };
                prev_norm = norm;
                if est <= newton_tol || norm <= 1e-14 {
                    converged = true;
                    break;
                }
            }
            if !converged {
                return Err(TrialFailure::NotConverged { t: ts });
            }
            // The stage slope at the converged stage value: k_s = (Y_s − base)/(γh), exact
            // for the converged implicit equation and without another evaluation.
            for i in 0..n {
                self.k[s][i] = (self.y_stage[i] - self.base[i]) / (GAMMA * h);
            }
        }
        // Stiffly accurate: the last stage is the new state.
        self.y_new.copy_from_slice(&self.y_stage);
        for i in 0..n {
            let mut e = 0.0;
            for s in 0..STAGES {
                e += (B[s] - B_HAT[s]) * self.k[s][i];
            }
            self.err[i] = h * e;
        }
        self.m.solve(&mut self.err);
        Ok(o.error_norm(x, &self.y_new, |i| self.err[i]))
    }

    /// Integrates from `t0` to `t1`; `h` carries the step-size estimate between calls (0 =
    /// unknown). On failure `x` holds the last accepted state.
    pub fn integrate<F: Rhs>(
        &mut self,
        f: &mut F,
        t0: f64,
        t1: f64,
        x: &mut [f64],
        h: &mut f64,
        o: &Options,
    ) -> Result<Stats, Failure> {
        let mut st = Stats::default();
        let mut t = t0;
        let fail = |t: f64, reason: String| Failure {
            t_reached: t,
            reason,
        };
        if !(h.is_finite() && *h > 0.0) {
            *h = (t1 - t0).clamp(1e-8, 1e-3);
        }
        let mut need_f0 = true;
        let mut last_rejected = false;
        let mut last_reason: Option<TrialFailure> = None;
        // A new step starts with the old Jacobian; it is refreshed after a Newton failure.
        self.jac_current = false;
        let mut have_jac = self.m.factored_for != 0.0;
        while t < t1 {
            if st.accepted + st.rejected >= o.max_steps {
                return Err(fail(t, budget_exhausted(o, t, t1)));
            }
            if need_f0 {
                if let Err(e) = f.eval(t, x, &mut self.f0) {
                    return Err(fail(t, format!("right-hand side failed at t = {t}: {e}")));
                }
                st.evaluations += 1;
                need_f0 = false;
            }
            if !have_jac {
                if let Err(e) = self.m.linearise(f, t, x, &self.f0, &mut st) {
                    return Err(fail(t, format!("Jacobian failed at t = {t}: {e}")));
                }
                self.jac_current = true;
                have_jac = true;
            }
            let (hs, remaining, h_min) = trial_step(h, t, t1, o);
            match self.attempt(f, t, hs, x, o, &mut st) {
                Ok(err) if err <= 1.0 => {
                    let t_new = if hs == remaining { t1 } else { t + hs };
                    if let Err(e) = f.accept(t_new, &mut self.y_new) {
                        return Err(fail(t, e));
                    }
                    x.copy_from_slice(&self.y_new);
                    t = t_new;
                    st.accepted += 1;
                    need_f0 = true;
                    self.jac_current = false;
                    let fac = CONTROL.after_accept(err, last_rejected);
                    // Keep the factorisation when the step would change only a little.
                    if !(1.0..=1.2).contains(&fac) {
                        *h = hs * fac;
                    } else {
                        *h = hs;
                    }
                    last_rejected = false;
                }
                Ok(err) => {
                    st.rejected += 1;
                    *h = hs * CONTROL.after_reject(err);
                    last_rejected = true;
                }
                Err(reason) => {
                    // Newton failed: refresh the Jacobian if it is old, else halve the step.
                    st.rejected += 1;
                    last_reason = Some(reason);
                    if self.jac_current {
                        *h = hs * 0.25;
                    } else {
                        have_jac = false;
                        *h = hs * 0.5;
                    }
                    last_rejected = true;
                }
            }
            if *h < h_min {
                let why = last_reason
                    .as_ref()
                    .map(|r| r.to_string())
                    .unwrap_or_default();
                return Err(fail(t, underflow(*h, t, &why)));
            }
        }
        Ok(st)
    }

    /// Forgets the Jacobian (e.g. after the state was set from outside).
    pub fn invalidate(&mut self) {
        self.m.factored_for = 0.0;
        self.jac_current = false;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn opts(tol: f64) -> Options {
        Options {
            rel_tol: tol,
            abs_tol: tol,
            max_steps: 1_000_000,
            max_step: 0.0,
        }
    }

    /// Harmonic oscillator x'' = −ω² x.
    struct Oscillator(f64);
    impl Rhs for Oscillator {
        fn eval(&mut self, _t: f64, x: &[f64], dx: &mut [f64]) -> Result<(), String> {
            dx[0] = x[1];
            dx[1] = -self.0 * self.0 * x[0];
            Ok(())
        }
    }

    /// Prothero–Robinson-type stiff linear system with known solution:
    /// x1' = −λ(x1 − cos t) − sin t (solution cos t), x2' = −x2 + … coupled:
    /// y' = A y with A = [[−1, 1], [0, −λ]], solution in closed form.
    struct StiffLinear {
        lambda: f64,
    }
    impl Rhs for StiffLinear {
        fn eval(&mut self, t: f64, x: &[f64], dx: &mut [f64]) -> Result<(), String> {
            dx[0] = -self.lambda * (x[0] - t.cos()) - t.sin();
            dx[1] = -x[1] + x[0];
            Ok(())
        }
    }
    /// Exact solution of [`StiffLinear`] from x(0) = (1, 0): x1 = cos t,
    /// x2 = (cos t + sin t)/2 − e^{−t}/2.
    fn stiff_exact(t: f64) -> [f64; 2] {
        [t.cos(), 0.5 * (t.cos() + t.sin()) - 0.5 * (-t).exp()]
    }

    /// Fixed-step runs (huge tolerance so every step is accepted, max_step fixes h).
    fn fixed_run<F: Rhs>(f: &mut F, x0: [f64; 2], t1: f64, h: f64) -> [f64; 2] {
        let mut s = Sdirk4::new(2);
        let mut x = x0;
        let mut hh = h;
        let o = Options {
            rel_tol: 1e3,
            abs_tol: 1e3,
            max_steps: 1_000_000,
            max_step: h,
        };
        let n = (t1 / h).round() as usize;
        for i in 0..n {
            let t = i as f64 * h;
            s.integrate(f, t, t + h, &mut x, &mut hh, &o).unwrap();
        }
        x
    }

    #[test]
    fn sdirk4_converges_at_fourth_order() {
        let err = |h: f64| {
            let x = fixed_run(&mut Oscillator(1.0), [1.0, 0.0], 2.0, h);
            (x[0] - 2f64.cos()).abs() + (x[1] + 2f64.sin()).abs()
        };
        let (e1, e2, e3) = (err(0.1), err(0.05), err(0.025));
        let p1 = (e1 / e2).log2();
        let p2 = (e2 / e3).log2();
        eprintln!("SDIRK4 oscillator errors {e1:e} {e2:e} {e3:e}, observed orders {p1:.3} {p2:.3}");
        assert!((p2 - 4.0).abs() < 0.3, "observed order {p2}");
        assert!((p1 - 4.0).abs() < 0.5, "observed order {p1}");
    }

    #[test]
    fn sdirk4_adaptive_error_follows_tolerance() {
        let mut prev = f64::INFINITY;
        for tol in [1e-4, 1e-6, 1e-8] {
            let mut s = Sdirk4::new(2);
            let mut x = [1.0, 0.0];
            let mut h = 0.0;
            s.integrate(&mut Oscillator(3.0), 0.0, 5.0, &mut x, &mut h, &opts(tol))
                .unwrap();
            let err = (x[0] - 15f64.cos()).abs() + (x[1] + 3.0 * 15f64.sin()).abs();
            eprintln!("SDIRK4 tol {tol:e}: error {err:e}");
            assert!(err < 300.0 * tol, "tol {tol}: err {err}");
            assert!(err < prev);
            prev = err;
        }
    }

    #[test]
    fn sdirk4_is_stable_and_accurate_on_a_stiff_linear_system() {
        // λ = 1e6: an explicit method needs h < 3.3e-6 (≈ 3e5 steps over [0, 1]).
        let mut s = Sdirk4::new(2);
        let mut x = [1.0, 0.0];
        let mut h = 0.0;
        let st = s
            .integrate(
                &mut StiffLinear { lambda: 1e6 },
                0.0,
                1.0,
                &mut x,
                &mut h,
                &opts(1e-8),
            )
            .unwrap();
        let ex = stiff_exact(1.0);
        let err = (x[0] - ex[0]).abs() + (x[1] - ex[1]).abs();
        eprintln!(
            "SDIRK4 stiff linear λ = 1e6, tol 1e-8: error {err:e}, {} accepted, {} rejected, \
             {} evaluations",
            st.accepted, st.rejected, st.evaluations
        );
        assert!(err < 1e-6, "error {err}");
        assert!(st.accepted < 2000, "{st:?}");
    }

    /// Van der Pol, μ = 1000 (Hairer's stiff test): x'' − μ(1 − x²)x' + x = 0.
    struct VanDerPol(f64);
    impl Rhs for VanDerPol {
        fn eval(&mut self, _t: f64, x: &[f64], dx: &mut [f64]) -> Result<(), String> {
            dx[0] = x[1];
            dx[1] = self.0 * (1.0 - x[0] * x[0]) * x[1] - x[0];
            Ok(())
        }
    }

    #[test]
    fn sdirk4_van_der_pol_mu_1000() {
        // Reference x(3000) from x(0) = (2, 0): scipy 1.17 solve_ivp Radau with the exact
        // Jacobian at rtol = atol = 1e-12 (1e-10 agrees to 2e-11). About 1.9 relaxation
        // periods ((3 − 2 ln 2) μ ≈ 1614).
        const X_REF: [f64; 2] = [-1.5106069367599528, 0.0011783800006902542];
        for (tol, bound) in [(1e-6, 1e-3), (1e-8, 1e-4)] {
            let mut s = Sdirk4::new(2);
            let mut x = [2.0, 0.0];
            let mut h = 0.0;
            let st = s
                .integrate(
                    &mut VanDerPol(1000.0),
                    0.0,
                    3000.0,
                    &mut x,
                    &mut h,
                    &opts(tol),
                )
                .unwrap();
            let err = (x[0] - X_REF[0]).abs();
            eprintln!(
                "SDIRK4 Van der Pol μ = 1000, tol {tol:e}: x1(3000) = {} (error {err:.2e}); \
                 {} accepted, {} rejected, {} evaluations",
                x[0], st.accepted, st.rejected, st.evaluations
            );
            assert!(err < bound, "tol {tol}: error {err}");
            assert!((x[1] - X_REF[1]).abs() < bound * 1e-2, "{x:?}");
            assert!(st.accepted < 20_000, "{st:?}");
        }
    }
}
