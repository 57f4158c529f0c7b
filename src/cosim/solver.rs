//! ODE integrators used inside `fmi2DoStep`: adaptive Dormand–Prince 5(4) and fixed-step RK4.
//!
//! Written here rather than taken from a crate because the FMU contract needs three things the
//! crates we looked at (differential-equations 0.7, diffsol 0.19) do not give together: no heap
//! allocation per communication step (workspace allocated once at initialisation), the
//! integration state (t, x, step-size estimate) fully owned by the FMU so that
//! fmi2GetFMUstate/SetFMUstate continue bit for bit, and a hook on every accepted step that can
//! project the state (unit quaternions) or refuse it (leaving a parallel robot's workspace).
//! `benches/fmu_step.rs` measures one communication step against the dynamics it contains.
// The kernels index several arrays with one loop variable; iterator chains would hide that.
#![allow(clippy::needless_range_loop)]

use nalgebra::DMatrix;

/// Tolerances and bounds of one integration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Options {
    pub rel_tol: f64,
    pub abs_tol: f64,
    /// Upper bound on solver step attempts (accepted + rejected) in one call.
    pub max_steps: usize,
    /// Largest internal step, 0 for none.
    pub max_step: f64,
}

/// Why an integration stopped before the end; the state is left at `t_reached`.
#[derive(Debug, Clone, PartialEq)]
pub struct Failure {
    pub t_reached: f64,
    pub reason: String,
}

/// The restore of a solver that keeps no memory between steps: only an empty one is its own.
pub(crate) fn restore_no_memory(memory: &[f64]) -> Result<(), String> {
    if memory.is_empty() {
        Ok(())
    } else {
        Err(format!(
            "the FMU state holds {} numbers of solver memory; this solver keeps none",
            memory.len()
        ))
    }
}

/// Counters of one integration (for benchmarks and diagnostics).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Stats {
    pub accepted: usize,
    pub rejected: usize,
    pub evaluations: usize,
    /// Jacobian estimates the equations gave ([`Rhs::jacobian_estimate`]).
    pub jacobian_estimates: usize,
}

/// Workspace of the adaptive Dormand–Prince 5(4) method with FSAL and standard step control
/// (Hairer, Nørsett & Wanner, Solving ODEs I, §II.4–5).
pub struct DormandPrince {
    k: [Vec<f64>; 7],
    y_new: Vec<f64>,
    y_stage: Vec<f64>,
}

// Butcher tableau of DOPRI5.
/// The embedded error estimate of Dormand–Prince 5(4) is of order 4.
const CONTROL: StepControl = StepControl::for_estimate_order(4);
const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const A71: f64 = 35.0 / 384.0;
const A73: f64 = 500.0 / 1113.0;
const A74: f64 = 125.0 / 192.0;
const A75: f64 = -2187.0 / 6784.0;
const A76: f64 = 11.0 / 84.0;
// Error coefficients b5 − b4.
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;

/// `f(t, x, dx)`: the right-hand side; an error rejects the trial step.
pub trait Rhs {
    fn eval(&mut self, t: f64, x: &[f64], dx: &mut [f64]) -> Result<(), String>;
    /// Called with a candidate accepted state; may project it (then returns `Ok(true)`), or
    /// refuse it.
    fn accept(&mut self, _t: f64, _x: &mut [f64]) -> Result<bool, String> {
        Ok(false)
    }
    /// An approximation W ≈ ∂f/∂x from the equations' structure, written into `w` (n × n),
    /// for the W-methods, which keep their order with any W; `Ok(false)` when the equations
    /// give none (the solver then differentiates f numerically, one evaluation per state).
    fn jacobian_estimate(
        &mut self,
        _t: f64,
        _x: &[f64],
        _w: &mut DMatrix<f64>,
    ) -> Result<bool, String> {
        Ok(false)
    }
    /// Columns of W that [`Self::jacobian_estimate`] leaves to the solver's forward
    /// differences, one evaluation each: the coupling the estimate does not model, where it
    /// matters for accuracy.
    fn differenced_columns(&self) -> &[usize] {
        &[]
    }
    /// Columns where `rosw4`'s W is the estimate plus a lagged forward-difference correction
    /// (the columns the estimate leaves out or holds in part), differenced one per call in turn
    /// with [`Self::differenced_columns`], which come every other call
    /// (`cosim/lagged_correction.rs`).
    fn corrected_columns(&self) -> &[usize] {
        &[]
    }
    /// Pairs (i, j) of states with f_i(t, x) = x_j exactly (a position and its rate), whatever
    /// t and x: the implicit solvers eliminate x_i from their linear systems.
    fn rate_pairs(&self) -> &[(usize, usize)] {
        &[]
    }
}

impl Options {
    /// The error norm every adaptive method tests against 1: the RMS over the states of
    /// `err(i)` scaled by `abs_tol + rel_tol·max(|x_i|, |y_i|)` (Hairer, Nørsett & Wanner I,
    /// eq. II.4.11), `x` the state before the step and `y` after it.
    pub(super) fn error_norm(&self, x: &[f64], y: &[f64], err: impl Fn(usize) -> f64) -> f64 {
        let mut sum = 0.0;
        for i in 0..x.len() {
            let sc = self.abs_tol + self.rel_tol * x[i].abs().max(y[i].abs());
            let e = err(i) / sc;
            sum += e * e;
        }
        (sum / x.len().max(1) as f64).sqrt()
    }
}

/// Step-size control shared by the adaptive methods (Hairer, Nørsett & Wanner I, §II.4) for an
/// embedded pair whose error estimate is of order `q`: the next step is h·0.9·err^(−1/(q+1)).
pub(super) struct StepControl {
    exponent: f64,
}

impl StepControl {
    pub(super) const fn for_estimate_order(q: u32) -> Self {
        StepControl {
            exponent: -1.0 / (q as f64 + 1.0),
        }
    }

    /// Factor after an accepted step: within [0.2, 5], and no growth right after a rejection.
    pub(super) fn after_accept(&self, err: f64, last_rejected: bool) -> f64 {
        let fac = 0.9 * err.max(1e-10).powf(self.exponent);
        fac.clamp(0.2, if last_rejected { 1.0 } else { 5.0 })
    }

    /// Factor after a rejected step: within [0.1, 0.9], 0.25 when the error is not finite.
    pub(super) fn after_reject(&self, err: f64) -> f64 {
        if err.is_finite() {
            (0.9 * err.powf(self.exponent)).clamp(0.1, 0.9)
        } else {
            0.25
        }
    }
}

/// The next trial step from (t, h) towards `t1`: (trial step, remaining time, smallest step
/// still resolvable at t). `h` is capped at `max_step`; a step within 1 % of the rest takes it.
pub(super) fn trial_step(h: &mut f64, t: f64, t1: f64, o: &Options) -> (f64, f64, f64) {
    if o.max_step > 0.0 {
        *h = h.min(o.max_step);
    }
    let remaining = t1 - t;
    let hs = if *h * 1.01 >= remaining {
        remaining
    } else {
        *h
    };
    (hs, remaining, 16.0 * f64::EPSILON * t.abs().max(1e-300))
}

/// The failure message when `max_steps` attempts did not reach `t1`.
pub(super) fn budget_exhausted(o: &Options, t: f64, t1: f64) -> String {
    format!(
        "{} solver steps did not reach t = {t1} (stopped at t = {t}); raise \
         solver.max_steps or loosen the tolerance",
        o.max_steps
    )
}

/// The failure message when the step fell below the resolvable size after rejections.
pub(super) fn underflow(h: f64, t: f64, last_reason: &str) -> String {
    let why = if last_reason.is_empty() {
        "error test failed repeatedly"
    } else {
        last_reason
    };
    format!("step size underflow (h = {h:e}) at t = {t}: {why}")
}

fn all_finite(x: &[f64]) -> bool {
    x.iter().all(|v| v.is_finite())
}

impl DormandPrince {
    pub fn new(n: usize) -> Self {
        DormandPrince {
            k: std::array::from_fn(|_| vec![0.0; n]),
            y_new: vec![0.0; n],
            y_stage: vec![0.0; n],
        }
    }

    pub fn len(&self) -> usize {
        self.y_new.len()
    }

    pub fn is_empty(&self) -> bool {
        self.y_new.is_empty()
    }

    fn stage(&mut self, x: &[f64], h: f64, coeffs: &[f64]) {
        for i in 0..x.len() {
            let mut acc = 0.0;
            for (j, c) in coeffs.iter().enumerate() {
                acc += c * self.k[j][i];
            }
            self.y_stage[i] = x[i] + h * acc;
        }
    }

    fn error_norm(&self, x: &[f64], h: f64, o: &Options) -> f64 {
        let k = &self.k;
        o.error_norm(x, &self.y_new, |i| {
            h * (E1 * k[0][i]
                + E3 * k[2][i]
                + E4 * k[3][i]
                + E5 * k[4][i]
                + E6 * k[5][i]
                + E7 * k[6][i])
        })
    }

    /// Hairer's starting step heuristic (Solving ODEs I, §II.4), from `f0 = k[0]`.
    fn initial_step<F: Rhs>(&mut self, f: &mut F, t: f64, x: &[f64], o: &Options) -> f64 {
        let n = x.len().max(1) as f64;
        let (mut d0, mut d1) = (0.0, 0.0);
        for (xi, fi) in x.iter().zip(&self.k[0]) {
            let sc = o.abs_tol + o.rel_tol * xi.abs();
            d0 += (xi / sc).powi(2);
            d1 += (fi / sc).powi(2);
        }
        let (d0, d1) = ((d0 / n).sqrt(), (d1 / n).sqrt());
        let h0 = if d0 < 1e-5 || d1 < 1e-5 {
            1e-6
        } else {
            0.01 * d0 / d1
        };
        for i in 0..x.len() {
            self.y_stage[i] = x[i] + h0 * self.k[0][i];
        }
        let (k0, k1) = self.k.split_at_mut(1);
        if f.eval(t + h0, &self.y_stage, &mut k1[0]).is_err() {
            return h0;
        }
        let mut d2 = 0.0;
        for i in 0..x.len() {
            let sc = o.abs_tol + o.rel_tol * x[i].abs();
            d2 += ((k1[0][i] - k0[0][i]) / sc).powi(2);
        }
        let d2 = (d2 / n).sqrt() / h0;
        let h1 = if d1.max(d2) <= 1e-15 {
            (h0 * 1e-3).max(1e-6)
        } else {
            (0.01 / d1.max(d2)).powf(0.2)
        };
        (100.0 * h0).min(h1)
    }

    /// Integrates from `t0` to `t1`, leaving the result in `x`. `h` carries the step-size
    /// estimate between calls (0 = unknown). On failure `x` holds the last accepted state.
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
        if let Err(e) = f.eval(t, x, &mut self.k[0]) {
            return Err(fail(t, format!("right-hand side failed at t = {t}: {e}")));
        }
        st.evaluations += 1;
        if !all_finite(&self.k[0]) {
            return Err(fail(t, format!("non-finite derivative at t = {t}")));
        }
        if !(h.is_finite() && *h > 0.0) {
            *h = self.initial_step(f, t, x, o);
            st.evaluations += 1;
        }
        let mut last_rejected = false;
        let mut last_reason = String::new();
        while t < t1 {
            if st.accepted + st.rejected >= o.max_steps {
                return Err(fail(t, budget_exhausted(o, t, t1)));
            }
            let (hs, remaining, h_min) = trial_step(h, t, t1, o);
            if hs < h_min && remaining > h_min {
                // t + h would round to t: the solution is not resolvable in floating point.
                return Err(fail(
                    t,
                    format!("step size underflow (h = {hs:e}) at t = {t}: the solution varies faster than the solver can resolve"),
                ));
            }
            let err = self.attempt(f, t, hs, x, o, &mut st);
            let err = match err {
                Ok(e) => e,
                Err(reason) => {
                    last_reason = reason;
                    f64::INFINITY
                }
            };
            if err <= 1.0 {
                let t_new = if hs == remaining { t1 } else { t + hs };
                let projected = match f.accept(t_new, &mut self.y_new) {
                    Ok(p) => p,
                    Err(e) => return Err(fail(t, e)),
                };
                x.copy_from_slice(&self.y_new);
                // FSAL: the last stage is f at the new point, unless `accept` projected the state.
                self.k.swap(0, 6);
                if projected {
                    if let Err(e) = f.eval(t_new, x, &mut self.k[0]) {
                        return Err(fail(t_new, e));
                    }
                    st.evaluations += 1;
                }
                t = t_new;
                st.accepted += 1;
                *h = hs * CONTROL.after_accept(err, last_rejected);
                last_rejected = false;
            } else {
                st.rejected += 1;
                *h = hs * CONTROL.after_reject(err);
                last_rejected = true;
                if *h < h_min {
                    return Err(fail(t, underflow(*h, t, &last_reason)));
                }
            }
        }
        Ok(st)
    }

    /// One trial step of size `h` from (t, x) with `k[0] = f(t, x)`; returns the error norm.
    fn attempt<F: Rhs>(
        &mut self,
        f: &mut F,
        t: f64,
        h: f64,
        x: &[f64],
        o: &Options,
        st: &mut Stats,
    ) -> Result<f64, String> {
        let stages: [(f64, &[f64]); 5] = [
            (C2, &[A21]),
            (C3, &[A31, A32]),
            (C4, &[A41, A42, A43]),
            (C5, &[A51, A52, A53, A54]),
            (1.0, &[A61, A62, A63, A64, A65]),
        ];
        for (s, (c, a)) in stages.iter().enumerate() {
            self.stage(x, h, a);
            let (_, rest) = self.k.split_at_mut(s + 1);
            st.evaluations += 1;
            f.eval(t + c * h, &self.y_stage, &mut rest[0])?;
        }
        self.stage(x, h, &[A71, 0.0, A73, A74, A75, A76]);
        std::mem::swap(&mut self.y_new, &mut self.y_stage);
        if !all_finite(&self.y_new) {
            return Err(format!("non-finite state in a trial step at t = {t}"));
        }
        st.evaluations += 1;
        let (_, rest) = self.k.split_at_mut(6);
        f.eval(t + h, &self.y_new, &mut rest[0])?;
        Ok(self.error_norm(x, h, o))
    }
}

/// Workspace of the classical fixed-step Runge–Kutta method of order 4.
pub struct RungeKutta4 {
    k: [Vec<f64>; 4],
    y: Vec<f64>,
}

impl RungeKutta4 {
    pub fn new(n: usize) -> Self {
        RungeKutta4 {
            k: std::array::from_fn(|_| vec![0.0; n]),
            y: vec![0.0; n],
        }
    }

    /// Integrates from `t0` to `t1` in equal steps no larger than `h_max`.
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
        let n = (span / h_max - 1e-9).ceil().max(1.0);
        if n > max_steps as f64 {
            return Err(Failure {
                t_reached: t0,
                reason: format!(
                    "a step of {span} s needs {n} fixed steps of at most {h_max} s, more than \
                     solver.max_steps = {max_steps}"
                ),
            });
        }
        let n = n as usize;
        let h = span / n as f64;
        let mut st = Stats::default();
        for i in 0..n {
            let t = t0 + i as f64 * h;
            let fail = |reason: String| Failure {
                t_reached: t,
                reason,
            };
            let r = (|| -> Result<(), String> {
                f.eval(t, x, &mut self.k[0])?;
                for s in 1..4 {
                    let c = if s == 3 { 1.0 } else { 0.5 };
                    for j in 0..x.len() {
                        self.y[j] = x[j] + c * h * self.k[s - 1][j];
                    }
                    let (_, rest) = self.k.split_at_mut(s);
                    f.eval(t + c * h, &self.y, &mut rest[0])?;
                }
                for j in 0..x.len() {
                    let k = &self.k;
                    self.y[j] =
                        x[j] + h / 6.0 * (k[0][j] + 2.0 * k[1][j] + 2.0 * k[2][j] + k[3][j]);
                }
                if !all_finite(&self.y) {
                    return Err(format!("non-finite state after the fixed step at t = {t}"));
                }
                let t_next = if i + 1 == n { t1 } else { t + h };
                f.accept(t_next, &mut self.y).map(|_| ())
            })();
            r.map_err(fail)?;
            x.copy_from_slice(&self.y);
            st.accepted += 1;
            st.evaluations += 4;
        }
        Ok(st)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Harmonic oscillator x'' = −ω² x: exact solution known.
    struct Oscillator(f64);
    impl Rhs for Oscillator {
        fn eval(&mut self, _t: f64, x: &[f64], dx: &mut [f64]) -> Result<(), String> {
            dx[0] = x[1];
            dx[1] = -self.0 * self.0 * x[0];
            Ok(())
        }
    }

    fn opts(tol: f64) -> Options {
        Options {
            rel_tol: tol,
            abs_tol: tol,
            max_steps: 100_000,
            max_step: 0.0,
        }
    }

    #[test]
    fn dopri_error_scales_with_tolerance() {
        let w = 3.0;
        let mut prev = f64::INFINITY;
        for tol in [1e-4, 1e-6, 1e-8, 1e-10] {
            let mut s = DormandPrince::new(2);
            let mut x = [1.0, 0.0];
            let mut h = 0.0;
            s.integrate(&mut Oscillator(w), 0.0, 5.0, &mut x, &mut h, &opts(tol))
                .unwrap();
            let err = (x[0] - (w * 5.0).cos()).abs() + (x[1] + w * (w * 5.0).sin()).abs();
            assert!(err < 200.0 * tol, "tol {tol}: err {err}");
            assert!(err < prev);
            prev = err;
        }
    }

    #[test]
    fn dopri_splits_are_consistent() {
        // Many short calls reach the same point as one long call, within tolerance.
        let mut s = DormandPrince::new(2);
        let (mut x1, mut h1) = ([1.0, 0.0], 0.0);
        s.integrate(
            &mut Oscillator(2.0),
            0.0,
            2.0,
            &mut x1,
            &mut h1,
            &opts(1e-10),
        )
        .unwrap();
        let (mut x2, mut h2) = ([1.0, 0.0], 0.0);
        for i in 0..2000 {
            let t = i as f64 * 1e-3;
            s.integrate(
                &mut Oscillator(2.0),
                t,
                t + 1e-3,
                &mut x2,
                &mut h2,
                &opts(1e-10),
            )
            .unwrap();
        }
        assert!((x1[0] - x2[0]).abs() < 1e-8 && (x1[1] - x2[1]).abs() < 1e-8);
    }

    #[test]
    fn rk4_converges_at_fourth_order() {
        let run = |h: f64| {
            let mut s = RungeKutta4::new(2);
            let mut x = [1.0, 0.0];
            s.integrate(&mut Oscillator(1.0), 0.0, 1.0, &mut x, h, 1_000_000)
                .unwrap();
            (x[0] - 1f64.cos()).abs()
        };
        let ratio = run(0.02) / run(0.01);
        assert!((ratio - 16.0).abs() < 1.0, "ratio {ratio}");
    }

    struct Blowup;
    impl Rhs for Blowup {
        fn eval(&mut self, _t: f64, x: &[f64], dx: &mut [f64]) -> Result<(), String> {
            dx[0] = x[0] * x[0]; // x = 1/(1 − t): singular at t = 1
            Ok(())
        }
    }

    #[test]
    fn finite_time_blowup_is_a_failure_at_the_last_good_point() {
        let mut s = DormandPrince::new(1);
        let mut x = [1.0];
        let mut h = 0.0;
        let e = s
            .integrate(&mut Blowup, 0.0, 2.0, &mut x, &mut h, &opts(1e-8))
            .unwrap_err();
        // The numerical solution reaches the singularity within the tolerance, not exactly.
        assert!((e.t_reached - 1.0).abs() < 1e-6, "{e:?}");
        assert!(x[0].is_finite() && x[0] > 1e6, "{}", x[0]);
        assert!(e.reason.contains("underflow"), "{}", e.reason);
    }

    #[test]
    fn step_budget_is_enforced() {
        let mut s = DormandPrince::new(2);
        let mut x = [1.0, 0.0];
        let mut h = 0.0;
        let o = Options {
            max_steps: 10,
            ..opts(1e-12)
        };
        let e = s
            .integrate(&mut Oscillator(50.0), 0.0, 10.0, &mut x, &mut h, &o)
            .unwrap_err();
        assert!(e.reason.contains("max_steps"), "{}", e.reason);
        assert!(e.t_reached > 0.0 && e.t_reached < 10.0);
    }
}
