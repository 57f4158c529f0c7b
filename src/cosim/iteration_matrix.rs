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
            column: vec![0.0; n],
            shifted: vec![0.0; n],
            solved: vec![0.0; n],
        }
    }

    pub(super) fn len(&self) -> usize {
        self.perm.len()
    }

    /// Forward-difference Jacobian at (t, x) with `f0 = f(t, x)`, one evaluation per column
    /// (Hairer's increment sqrt(ε·max(1e-5, |x_j|)), as in RADAU5). Invalidates the factors.
    pub(super) fn jacobian<F: Rhs>(
        &mut self,
        f: &mut F,
        t: f64,
        x: &[f64],
        f0: &[f64],
        st: &mut Stats,
    ) -> Result<(), String> {
        let n = self.len();
        self.factored_for = 0.0;
        self.shifted.copy_from_slice(x);
        for j in 0..n {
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

    /// Factors `I − c·J` in place (partial pivoting); `Err(())` when a pivot is zero or not
    /// finite.
    pub(super) fn factor(&mut self, c: f64) -> Result<(), ()> {
        let n = self.len();
        for i in 0..n {
            for j in 0..n {
                self.lu[(i, j)] = -c * self.jac[(i, j)];
            }
            self.lu[(i, i)] += 1.0;
            self.perm[i] = i;
        }
        for col in 0..n {
            let mut p = col;
            for r in col + 1..n {
                if self.lu[(r, col)].abs() > self.lu[(p, col)].abs() {
                    p = r;
                }
            }
            let piv = self.lu[(p, col)];
            if piv == 0.0 || !piv.is_finite() {
                self.factored_for = 0.0;
                return Err(());
            }
            if p != col {
                self.lu.swap_rows(p, col);
                self.perm.swap(p, col);
            }
            for r in col + 1..n {
                let m = self.lu[(r, col)] / piv;
                self.lu[(r, col)] = m;
                if m != 0.0 {
                    for k in col + 1..n {
                        self.lu[(r, k)] -= m * self.lu[(col, k)];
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
        let (lu, tmp) = (&self.lu, &mut self.solved);
        for i in 0..n {
            tmp[i] = v[self.perm[i]];
        }
        for i in 0..n {
            let mut s = tmp[i];
            for k in 0..i {
                s -= lu[(i, k)] * tmp[k];
            }
            tmp[i] = s;
        }
        for i in (0..n).rev() {
            let mut s = tmp[i];
            for k in i + 1..n {
                s -= lu[(i, k)] * tmp[k];
            }
            tmp[i] = s / lu[(i, i)];
        }
        v.copy_from_slice(tmp);
    }

    /// `out = J·v`.
    pub(super) fn jac_times(&self, v: &[f64], out: &mut [f64]) {
        let n = self.len();
        for i in 0..n {
            let mut s = 0.0;
            for j in 0..n {
                s += self.jac[(i, j)] * v[j];
            }
            out[i] = s;
        }
    }
}
