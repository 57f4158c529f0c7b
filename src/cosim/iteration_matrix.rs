//! The linear algebra the implicit integrators share: a forward-difference Jacobian of the
//! right-hand side and the in-place LU factors of the iteration matrix `I − c·J`.
//!
//! Dense nalgebra matrices allocated once in [`IterationMatrix::new`]; the factorisation is
//! done in place (nalgebra's `LU` takes its matrix by value and allocates its permutation), so
//! that a solver step allocates nothing.
// The kernels index several arrays with one loop variable.
#![allow(clippy::needless_range_loop)]

use super::solver::{Rhs, Stats};
use nalgebra::DMatrix;

/// `J ≈ ∂f/∂x` and the LU factors of `I − c·J` (row permutation `perm`).
pub(super) struct IterationMatrix {
    pub(super) jac: DMatrix<f64>,
    lu: DMatrix<f64>,
    perm: Vec<usize>,
    /// `c` for which `lu` holds the factors (0: none).
    pub(super) factored_for: f64,
    /// The columns a difference pass takes (all, or the equations' choice).
    columns: Vec<usize>,
    column: Vec<f64>,
    shifted: Vec<f64>,
    solved: Vec<f64>,
}

impl IterationMatrix {
    pub(super) fn new(n: usize) -> Self {
        IterationMatrix {
            jac: DMatrix::zeros(n, n),
            lu: DMatrix::zeros(n, n),
            perm: vec![0; n],
            factored_for: 0.0,
            columns: Vec::with_capacity(n),
            column: vec![0.0; n],
            shifted: vec![0.0; n],
            solved: vec![0.0; n],
        }
    }

    pub(super) fn len(&self) -> usize {
        self.perm.len()
    }

    /// J at (t, x) with `f0 = f(t, x)`: the equations' own estimate
    /// ([`Rhs::jacobian_estimate`]) with its [`Rhs::differenced_columns`] when they give one
    /// (returns true), else the whole forward-difference Jacobian. Invalidates the factors.
    pub(super) fn linearise<F: Rhs>(
        &mut self,
        f: &mut F,
        t: f64,
        x: &[f64],
        f0: &[f64],
        st: &mut Stats,
    ) -> Result<bool, String> {
        self.factored_for = 0.0;
        let estimated = f
            .jacobian_estimate(t, x, &mut self.jac)
            .map_err(|e| format!("Jacobian estimate failed: {e}"))?;
        self.columns.clear();
        if estimated {
            st.jacobian_estimates += 1;
            self.columns.extend_from_slice(f.differenced_columns());
            if let Some(&j) = self.columns.iter().find(|&&j| j >= self.len()) {
                return Err(format!(
                    "differenced column {j} is not a state (there are {})",
                    self.len()
                ));
            }
        } else {
            self.columns.extend(0..self.len());
        }
        self.difference(f, t, x, f0, st)?;
        Ok(estimated)
    }

    /// Forward differences of the columns in `self.columns`, one evaluation each (Hairer's
    /// increment sqrt(ε·max(1e-5, |x_j|)), as in RADAU5).
    fn difference<F: Rhs>(
        &mut self,
        f: &mut F,
        t: f64,
        x: &[f64],
        f0: &[f64],
        st: &mut Stats,
    ) -> Result<(), String> {
        let n = self.len();
        self.shifted.copy_from_slice(x);
        for c in 0..self.columns.len() {
            let j = self.columns[c];
            let d = (f64::EPSILON * x[j].abs().max(1e-5)).sqrt();
            self.shifted[j] = x[j] + d;
            st.evaluations += 1;
            f.eval(t, &self.shifted, &mut self.column)?;
            for i in 0..n {
                self.jac[(i, j)] = (self.column[i] - f0[i]) / d;
            }
            self.shifted[j] = x[j];
        }
        Ok(())
    }

    /// Factors `I − c·J` in place (partial pivoting, column by column on the column-major
    /// storage: every inner loop runs down a contiguous column); `Err(())` when a pivot is
    /// zero or not finite.
    pub(super) fn factor(&mut self, c: f64) -> Result<(), ()> {
        let n = self.len();
        let a = self.lu.as_mut_slice();
        for (l, j) in a.iter_mut().zip(self.jac.as_slice()) {
            *l = -c * j;
        }
        for i in 0..n {
            a[i * n + i] += 1.0;
            self.perm[i] = i;
        }
        for col in 0..n {
            let cs = col * n;
            let mut p = col;
            for r in col + 1..n {
                if a[cs + r].abs() > a[cs + p].abs() {
                    p = r;
                }
            }
            let piv = a[cs + p];
            if piv == 0.0 || !piv.is_finite() {
                self.factored_for = 0.0;
                return Err(());
            }
            if p != col {
                for k in 0..n {
                    a.swap(k * n + p, k * n + col);
                }
                self.perm.swap(p, col);
            }
            for r in col + 1..n {
                a[cs + r] /= piv;
            }
            let (left, right) = a.split_at_mut((col + 1) * n);
            let multipliers = &left[cs + col + 1..cs + n];
            for k in 0..n - col - 1 {
                let column = &mut right[k * n..(k + 1) * n];
                let u = column[col];
                if u != 0.0 {
                    for (x, m) in column[col + 1..].iter_mut().zip(multipliers) {
                        *x -= m * u;
                    }
                }
            }
        }
        self.factored_for = c;
        Ok(())
    }

    /// Solves `(I − c·J) z = v` in place with the factors of [`Self::factor`].
    pub(super) fn solve(&mut self, v: &mut [f64]) {
        let n = self.len();
        let (lu, tmp) = (self.lu.as_slice(), &mut self.solved);
        for i in 0..n {
            tmp[i] = v[self.perm[i]];
        }
        for k in 0..n {
            let t = tmp[k];
            if t != 0.0 {
                for (x, l) in tmp[k + 1..].iter_mut().zip(&lu[k * n + k + 1..(k + 1) * n]) {
                    *x -= l * t;
                }
            }
        }
        for k in (0..n).rev() {
            tmp[k] /= lu[k * n + k];
            let t = tmp[k];
            if t != 0.0 {
                for (x, u) in tmp[..k].iter_mut().zip(&lu[k * n..k * n + k]) {
                    *x -= u * t;
                }
            }
        }
        v.copy_from_slice(tmp);
    }

    /// `out = J·v`.
    pub(super) fn jac_times(&self, v: &[f64], out: &mut [f64]) {
        let n = self.len();
        out.iter_mut().for_each(|o| *o = 0.0);
        for (j, &vj) in v.iter().enumerate() {
            if vj != 0.0 {
                for (o, a) in out.iter_mut().zip(&self.jac.as_slice()[j * n..(j + 1) * n]) {
                    *o += a * vj;
                }
            }
        }
    }
}
