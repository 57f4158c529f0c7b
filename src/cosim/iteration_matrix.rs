//! The linear algebra the implicit integrators share: a forward-difference Jacobian of the
//! right-hand side and the in-place LU factors of the iteration matrix `I − c·J`.
//!
//! Where the equations declare rate pairs ([`Rhs::rate_pairs`]: f_i = x_j exactly, a
//! position whose derivative is a velocity state), row i of `I − c·J` reads z_i − c·z_j =
//! v_i: z_i is eliminated (block Gaussian elimination on the kinematic rows) and only the
//! Schur complement over the other states is factored, (I − cJ)_RR − c²·J_R,i in column j. On
//! the flexible mobile manipulator that halves the matrix (MobileFlex3: 29 instead of 51,
//! a sixth of the LU's work).
//!
//! Dense nalgebra matrices allocated once in [`IterationMatrix::new`]; the factorisation is
//! done in place (nalgebra's `LU` takes its matrix by value and allocates its permutation), so
//! that a solver step allocates nothing.
// The kernels index several arrays with one loop variable.
#![allow(clippy::needless_range_loop)]

use super::lagged_correction::LaggedCorrection;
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
    /// The equations' rate pairs (i, j), checked: J's row i is e_j.
    pairs: Vec<(usize, usize)>,
    /// The states the factors are over (all but the pairs' positions), and each state's place
    /// among them (`usize::MAX` for an eliminated position).
    kept: Vec<usize>,
    place: Vec<usize>,
    reduced: Vec<f64>,
    /// With an estimate: W = estimate + a lagged forward-difference correction (else the
    /// estimate with its differenced columns fresh).
    pub(super) lagged: Option<LaggedCorrection>,
}

/// Column j of ∂f/∂x at (t, x) by a forward difference, one evaluation, into `out`, with
/// `f0` = f(t, x) and Hairer's increment sqrt(ε·max(1e-5, |x_j|)), as in RADAU5. `shifted`
/// holds x on entry and again on return.
#[allow(clippy::too_many_arguments)]
pub(super) fn difference_column<F: Rhs>(
    f: &mut F,
    t: f64,
    x: &[f64],
    f0: &[f64],
    j: usize,
    shifted: &mut [f64],
    out: &mut [f64],
    st: &mut Stats,
) -> Result<(), String> {
    let d = (f64::EPSILON * x[j].abs().max(1e-5)).sqrt();
    shifted[j] = x[j] + d;
    st.evaluations += 1;
    let evaluated = f.eval(t, shifted, out);
    shifted[j] = x[j];
    evaluated?;
    for (o, f0) in out.iter_mut().zip(f0) {
        *o = (*o - f0) / d;
    }
    Ok(())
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
            pairs: Vec::with_capacity(n),
            kept: (0..n).collect(),
            place: (0..n).collect(),
            reduced: vec![0.0; n],
            lagged: None,
        }
    }

    pub(super) fn len(&self) -> usize {
        self.perm.len()
    }

    /// J at (t, x) with `f0 = f(t, x)`: the equations' own estimate
    /// ([`Rhs::jacobian_estimate`]) when they give one (returns true), with its
    /// [`Rhs::differenced_columns`] fresh or, with a [`LaggedCorrection`], plus that
    /// correction; else the whole forward-difference Jacobian. Invalidates the factors.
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
            // With a lagged correction the differenced columns are in its schedule instead.
            if self.lagged.is_none() {
                self.columns.extend_from_slice(f.differenced_columns());
            }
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
        if let (true, Some(c)) = (estimated, self.lagged.as_mut()) {
            c.apply(f, t, x, f0, &mut self.jac, st)?;
        }
        self.eliminate(f.rate_pairs())?;
        Ok(estimated)
    }

    /// Takes the equations' rate pairs (checked and numbered when they change) and writes their
    /// rows of J exactly (e_j: the matrix the factors stand for, which `jac_times` multiplies
    /// by).
    fn eliminate(&mut self, pairs: &[(usize, usize)]) -> Result<(), String> {
        if pairs != self.pairs.as_slice() {
            if let Err(e) = self.number(pairs) {
                // Refused: back to every state kept, so that nothing stale stays numbered.
                self.number(&[]).expect("no pairs are always valid");
                return Err(e);
            }
        }
        for &(i, j) in &self.pairs {
            for k in 0..self.perm.len() {
                self.jac[(i, k)] = if k == j { 1.0 } else { 0.0 };
            }
        }
        Ok(())
    }

    /// Checks new rate pairs and numbers the states they leave (`kept`, `place`).
    fn number(&mut self, pairs: &[(usize, usize)]) -> Result<(), String> {
        // `place` marks the pairs' positions first, then numbers the states kept.
        const POSITION: usize = usize::MAX;
        let n = self.len();
        self.pairs.clear();
        self.place.fill(0);
        for &(i, j) in pairs {
            if i >= n || j >= n || i == j || self.place[i] == POSITION {
                return Err(format!(
                    "rate pair ({i}, {j}) is not a distinct position and velocity of the {n} states"
                ));
            }
            self.place[i] = POSITION;
        }
        if let Some(&(i, j)) = pairs.iter().find(|&&(_, j)| self.place[j] == POSITION) {
            return Err(format!(
                "rate pair ({i}, {j}): state {j} is itself a position of a pair"
            ));
        }
        self.kept.clear();
        for k in 0..n {
            if self.place[k] != POSITION {
                self.place[k] = self.kept.len();
                self.kept.push(k);
            }
        }
        self.pairs.extend_from_slice(pairs);
        Ok(())
    }

    /// Forward differences of the columns in `self.columns`, one evaluation each
    /// ([`difference_column`]).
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
            difference_column(f, t, x, f0, j, &mut self.shifted, &mut self.column, st)?;
            for i in 0..n {
                self.jac[(i, j)] = self.column[i];
            }
        }
        Ok(())
    }

    /// Factors `I − c·J` in place ([`lu_in_place`]), over the states the rate pairs leave
    /// (their Schur complement); `Err(())` when a pivot is zero or not finite.
    pub(super) fn factor(&mut self, c: f64) -> Result<(), ()> {
        let m = self.kept.len();
        let a = &mut self.lu.as_mut_slice()[..m * m];
        for (b, &k) in self.kept.iter().enumerate() {
            let column = &self.jac.as_slice()[k * self.perm.len()..];
            for (x, &r) in a[b * m..(b + 1) * m].iter_mut().zip(&self.kept) {
                *x = -c * column[r];
            }
            a[b * m + b] += 1.0;
        }
        // Row i, z_i = v_i + c·z_j, substituted into the others: −c·J_ri·c in column j.
        let c2 = c * c;
        for &(i, j) in &self.pairs {
            let column = &self.jac.as_slice()[i * self.perm.len()..];
            let b = self.place[j];
            for (x, &r) in a[b * m..(b + 1) * m].iter_mut().zip(&self.kept) {
                *x -= c2 * column[r];
            }
        }
        let perm = &mut self.perm[..m];
        for (i, p) in perm.iter_mut().enumerate() {
            *p = i;
        }
        if lu_in_place(a, m, perm).is_err() {
            self.factored_for = 0.0;
            return Err(());
        }
        self.factored_for = c;
        Ok(())
    }

    /// Solves `(I − c·J) z = v` in place with the factors of [`Self::factor`].
    pub(super) fn solve(&mut self, v: &mut [f64]) {
        let (n, m, c) = (self.len(), self.kept.len(), self.factored_for);
        let rhs = &mut self.reduced[..m];
        for (x, &r) in rhs.iter_mut().zip(&self.kept) {
            *x = v[r];
        }
        for &(i, _) in &self.pairs {
            let vi = c * v[i];
            if vi != 0.0 {
                let column = &self.jac.as_slice()[i * n..(i + 1) * n];
                for (x, &r) in rhs.iter_mut().zip(&self.kept) {
                    *x += column[r] * vi;
                }
            }
        }
        let lu = &self.lu.as_slice()[..m * m];
        lu_solve(lu, m, &self.perm[..m], rhs, &mut self.solved[..m]);
        for &(i, j) in &self.pairs {
            v[i] += c * rhs[self.place[j]];
        }
        for (&r, &x) in self.kept.iter().zip(rhs.iter()) {
            v[r] = x;
        }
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

/// LU factors of the m×m column-major `a` in place, partial pivoting, column by column (every
/// inner loop runs down a contiguous column); `perm` starts as the identity and ends as the row
/// permutation. `Err(())` when a pivot is zero or not finite.
fn lu_in_place(a: &mut [f64], n: usize, perm: &mut [usize]) -> Result<(), ()> {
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
            return Err(());
        }
        if p != col {
            for k in 0..n {
                a.swap(k * n + p, k * n + col);
            }
            perm.swap(p, col);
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
    Ok(())
}

/// Solves with the factors of [`lu_in_place`] in place of `v` (`tmp`: scratch of length n).
fn lu_solve(lu: &[f64], n: usize, perm: &[usize], v: &mut [f64], tmp: &mut [f64]) {
    for i in 0..n {
        tmp[i] = v[perm[i]];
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

#[cfg(test)]
mod tests {
    use super::IterationMatrix;

    /// A J with rate pairs: rows 0..3 are e_(3+k), row 5 is e_8 (a pose-like position whose
    /// column couples into other rows), the rest dense.
    fn matrices() -> (IterationMatrix, IterationMatrix, Vec<(usize, usize)>) {
        let n = 10;
        let pairs = vec![(0, 3), (1, 4), (2, 6), (5, 8)];
        let mut seed = 7u64;
        let mut next = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((seed >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
        };
        let mut dense = IterationMatrix::new(n);
        for j in 0..n {
            for i in 0..n {
                dense.jac[(i, j)] = 50.0 * next();
            }
        }
        for &(i, j) in &pairs {
            for k in 0..n {
                dense.jac[(i, k)] = if k == j { 1.0 } else { 0.0 };
            }
        }
        let mut reduced = IterationMatrix::new(n);
        reduced.jac.copy_from(&dense.jac);
        reduced.eliminate(&pairs).unwrap();
        (dense, reduced, pairs)
    }

    /// The Schur complement over the states the pairs leave solves the same system as the
    /// dense LU, to rounding (the matrix is well conditioned: 1e-12).
    #[test]
    fn eliminating_the_rate_pairs_solves_the_same_system() {
        let (mut dense, mut reduced, _) = matrices();
        assert_eq!(reduced.kept, vec![3, 4, 6, 7, 8, 9]);
        for c in [1e-3, 0.05, 0.4] {
            dense.factor(c).unwrap();
            reduced.factor(c).unwrap();
            let v: Vec<f64> = (0..10).map(|k| (k as f64 * 0.7).sin() + 0.1).collect();
            let (mut a, mut b) = (v.clone(), v.clone());
            dense.solve(&mut a);
            reduced.solve(&mut b);
            for (x, y) in a.iter().zip(&b) {
                assert!(
                    (x - y).abs() <= 1e-12 * x.abs().max(1.0),
                    "c = {c}: {x} against {y}"
                );
            }
            // And it is the solution: (I − cJ) z = v.
            for i in 0..10 {
                let row: f64 = (0..10)
                    .map(|k| ((i == k) as u8 as f64 - c * dense.jac[(i, k)]) * b[k])
                    .sum();
                assert!(
                    (row - v[i]).abs() < 1e-11,
                    "row {i}: {row} against {}",
                    v[i]
                );
            }
        }
    }

    /// Pairs that are not distinct positions and velocities are refused with their indices.
    #[test]
    fn inconsistent_rate_pairs_are_refused() {
        let (_, mut m, _) = matrices();
        for (pairs, says) in [
            (vec![(0, 3), (0, 4)], "rate pair (0, 4)"),
            (vec![(0, 3), (3, 4)], "state 3 is itself a position"),
            (vec![(2, 2)], "rate pair (2, 2)"),
            (vec![(1, 10)], "rate pair (1, 10)"),
        ] {
            let e = m.eliminate(&pairs).unwrap_err();
            assert!(e.contains(says), "{e}");
            assert_eq!(m.kept, (0..10).collect::<Vec<_>>(), "after {pairs:?}");
        }
    }
}
