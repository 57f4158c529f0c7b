//! A Jacobian for real time that is nearly exact at the cost of one extra evaluation per
//! step: the equations' own estimate W₀(x) (`Rhs::jacobian_estimate`: the stiff part, taken
//! fresh at every step) plus a correction C = J − W₀ that is forward-differenced one column
//! per call, in turn, and kept between calls: W = W₀(x) + C.
//!
//! Why: a W-method keeps its order with any W, but its error constant does not. On the
//! flexible mobile manipulator the elastic estimate leaves out the change of I(Θ) with the
//! deflection, gravity's and the velocity terms; a fourth-order W-method (ROS34PW3) at
//! 0.5 ms substeps misses the PID motion's end effector by 1.5e-6 m with W₀ alone and by
//! 2.7e-7 m with this correction, against 7.2e-7 m with the whole Jacobian differenced at
//! every step (51 evaluations more). The correction is slow: it holds no stiffness, and what
//! it holds (the rigid-body coupling) changes with the motion over tens of milliseconds.
//!
//! The schedule interleaves the equations' `differenced_columns` (the few that change
//! fastest: the flexible arm's joint angles, which turn gravity and the coupling through the
//! arm) with their `corrected_columns` (the rest), so that the first are refreshed every
//! other call. Each call costs the same (one evaluation), so the fixed-cost mode stays fixed.
//! C starts at zero (W = W₀ for the first calls) and belongs to the integrator's state: it is
//! saved in and restored from the FMU state ([`LaggedCorrection::memory`]).
// The kernels index several arrays with one loop variable.
#![allow(clippy::needless_range_loop)]

use super::iteration_matrix::difference_column;
use super::solver::{Rhs, Stats};
use nalgebra::DMatrix;

/// The correction C, the column schedule and the place in it.
pub struct LaggedCorrection {
    correction: DMatrix<f64>,
    /// The equations' lists the schedule was built from.
    often: Vec<usize>,
    rest: Vec<usize>,
    schedule: Vec<usize>,
    /// Index into `schedule` of the next column to difference.
    cursor: usize,
    /// Columns in the schedule (each once).
    in_schedule: Vec<bool>,
    shifted: Vec<f64>,
    column: Vec<f64>,
}

impl LaggedCorrection {
    pub(super) fn new(n: usize) -> Self {
        LaggedCorrection {
            correction: DMatrix::zeros(n, n),
            often: Vec::new(),
            rest: Vec::new(),
            schedule: Vec::new(),
            cursor: 0,
            in_schedule: vec![false; n],
            shifted: vec![0.0; n],
            column: vec![0.0; n],
        }
    }

    /// Columns differenced per call.
    pub const PER_CALL: usize = 1;

    /// Differences the next column of the schedule into C (the difference less `jac`, which
    /// holds W₀ at x on entry) and adds C to `jac` on every scheduled column. `f0` = f(t, x).
    pub(super) fn apply<F: Rhs>(
        &mut self,
        f: &mut F,
        t: f64,
        x: &[f64],
        f0: &[f64],
        jac: &mut DMatrix<f64>,
        st: &mut Stats,
    ) -> Result<(), String> {
        self.schedule_for(f.differenced_columns(), f.corrected_columns())?;
        if self.schedule.is_empty() {
            return Ok(());
        }
        let n = x.len();
        let j = self.schedule[self.cursor];
        self.cursor = (self.cursor + 1) % self.schedule.len();
        self.shifted.copy_from_slice(x);
        difference_column(f, t, x, f0, j, &mut self.shifted, &mut self.column, st)?;
        for i in 0..n {
            self.correction[(i, j)] = self.column[i] - jac[(i, j)];
        }
        for j in 0..n {
            if self.in_schedule[j] {
                for i in 0..n {
                    jac[(i, j)] += self.correction[(i, j)];
                }
            }
        }
        Ok(())
    }

    /// (Re)builds the schedule when the equations' lists change: `often[k mod len]` before
    /// every `rest[k]`, or either list alone.
    fn schedule_for(&mut self, often: &[usize], rest: &[usize]) -> Result<(), String> {
        if often == self.often.as_slice() && rest == self.rest.as_slice() {
            return Ok(());
        }
        let n = self.in_schedule.len();
        if let Some(&j) = often.iter().chain(rest).find(|&&j| j >= n) {
            return Err(format!(
                "corrected column {j} is not a state (there are {n})"
            ));
        }
        // Other lists after a first schedule: the equations changed shape, C starts afresh.
        // The first schedule keeps C and the cursor (zero, or restored from an FMU state).
        if !self.schedule.is_empty() {
            self.correction.fill(0.0);
            self.cursor = 0;
        }
        self.often = often.to_vec();
        self.rest = rest.to_vec();
        self.schedule.clear();
        if rest.is_empty() {
            self.schedule.extend_from_slice(often);
        } else {
            for (k, &c) in rest.iter().enumerate() {
                if !often.is_empty() {
                    self.schedule.push(often[k % often.len()]);
                }
                self.schedule.push(c);
            }
        }
        self.in_schedule.fill(false);
        for &j in &self.schedule {
            self.in_schedule[j] = true;
        }
        if self.cursor >= self.schedule.len() {
            self.cursor = 0;
        }
        Ok(())
    }

    /// What the correction carries to the next call, for the FMU state: the cursor, then C
    /// column by column.
    pub(super) fn memory(&self) -> Vec<f64> {
        std::iter::once(self.cursor as f64)
            .chain(self.correction.iter().copied())
            .collect()
    }

    /// Takes back [`Self::memory`] into a fresh correction (no schedule yet): the schedule is
    /// built from the equations at the next call, keeping what was restored.
    pub(super) fn restore(&mut self, memory: &[f64]) -> Result<(), String> {
        let n = self.in_schedule.len();
        if memory.len() != 1 + n * n {
            return Err(format!(
                "the solver memory holds {} numbers; the Jacobian correction of {n} states needs {}",
                memory.len(),
                1 + n * n
            ));
        }
        // The schedule is built at the next call; it is at most 2n long (`often` before each
        // of the ≤ n `rest` columns).
        let cursor = memory[0];
        if !(cursor >= 0.0 && cursor.fract() == 0.0 && cursor < (2 * n) as f64)
            || memory[1..].iter().any(|v| !v.is_finite())
        {
            return Err("the solver memory is corrupt (cursor or correction)".into());
        }
        self.correction.as_mut_slice().copy_from_slice(&memory[1..]);
        self.cursor = cursor as usize;
        self.schedule.clear();
        self.often.clear();
        self.rest.clear();
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// f = A x with the estimate W₀ = diag(A) (what a model knows of its stiff part), column
    /// 0 differenced often and 1..4 the rest.
    struct Linear {
        a: DMatrix<f64>,
        evaluated: Vec<usize>,
    }
    impl Linear {
        fn new() -> Self {
            let a = DMatrix::from_fn(4, 4, |i, j| {
                if i == j {
                    -1e4 * (i + 1) as f64
                } else {
                    (i as f64 - 2.0 * j as f64) / 3.0
                }
            });
            Linear {
                a,
                evaluated: Vec::new(),
            }
        }
        fn estimate(&self) -> DMatrix<f64> {
            DMatrix::from_diagonal(&self.a.diagonal())
        }
    }
    impl Rhs for Linear {
        fn eval(&mut self, _t: f64, x: &[f64], dx: &mut [f64]) -> Result<(), String> {
            // The column differenced: the one entry shifted away from the base point 1.
            if let Some(j) = x.iter().position(|v| *v != 1.0) {
                self.evaluated.push(j);
            }
            let y = &self.a * nalgebra::DVector::from_column_slice(x);
            dx.copy_from_slice(y.as_slice());
            Ok(())
        }
        fn differenced_columns(&self) -> &[usize] {
            &[0]
        }
        fn corrected_columns(&self) -> &[usize] {
            &[1, 2, 3]
        }
    }

    /// One call at the base point x = 1: W₀ into `jac`, then the correction.
    fn call(c: &mut LaggedCorrection, f: &mut Linear, jac: &mut DMatrix<f64>) -> usize {
        let x = [1.0; 4];
        let mut f0 = [0.0; 4];
        f.eval(0.0, &x, &mut f0).unwrap();
        jac.copy_from(&f.estimate());
        let mut st = Stats::default();
        c.apply(f, 0.0, &x, &f0, jac, &mut st).unwrap();
        st.evaluations
    }

    #[test]
    fn the_correction_makes_w_the_jacobian_one_column_per_call_often_ones_every_other() {
        let mut f = Linear::new();
        let mut c = LaggedCorrection::new(4);
        let mut jac = DMatrix::zeros(4, 4);
        let mut evaluations = Vec::new();
        for _ in 0..6 {
            evaluations.push(call(&mut c, &mut f, &mut jac));
        }
        assert_eq!(evaluations, [1; 6], "one evaluation per call");
        assert_eq!(f.evaluated, [0, 1, 0, 2, 0, 3], "the schedule");
        // After the whole schedule W is A, to the forward differences' rounding (increment
        // 1.5e-8 at x = 1, f up to 4e4: 2.2e-16·4e4/1.5e-8 ≈ 6e-4; a linear f has no
        // truncation error).
        let err = (&jac - &f.a).abs().max();
        eprintln!("W after one schedule: largest error {err:.1e} (entries up to 4e4)");
        assert!(err < 5e-3, "{err}");
        // A column not yet differenced is the estimate's: C starts at zero.
        let mut fresh = LaggedCorrection::new(4);
        call(&mut fresh, &mut f, &mut jac);
        assert_eq!(jac.column(3), f.estimate().column(3));
        assert!((jac.column(0) - f.a.column(0)).abs().max() < 5e-3);
    }

    #[test]
    fn a_restored_memory_continues_bit_for_bit() {
        let mut f = Linear::new();
        let (mut a, mut ja) = (LaggedCorrection::new(4), DMatrix::zeros(4, 4));
        for _ in 0..3 {
            call(&mut a, &mut f, &mut ja);
        }
        let mut b = LaggedCorrection::new(4);
        b.restore(&a.memory()).unwrap();
        let mut jb = DMatrix::zeros(4, 4);
        for _ in 0..5 {
            call(&mut a, &mut f, &mut ja);
            call(&mut b, &mut f, &mut jb);
            let bits = |m: &DMatrix<f64>| m.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&ja), bits(&jb));
        }
    }

    #[test]
    fn a_memory_of_another_size_or_corrupt_is_refused() {
        let mut c = LaggedCorrection::new(4);
        let e = c.restore(&[0.0; 5]).unwrap_err();
        assert!(e.contains("17"), "{e}");
        let mut m = vec![0.0; 17];
        for cursor in [0.5, -1.0, 8.0] {
            m[0] = cursor;
            assert!(c.restore(&m).unwrap_err().contains("corrupt"), "{cursor}");
        }
        m[0] = 7.0;
        c.restore(&m).unwrap();
        m[0] = 1.0;
        m[3] = f64::NAN;
        assert!(c.restore(&m).unwrap_err().contains("corrupt"));
    }
}
