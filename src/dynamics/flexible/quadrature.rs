//! Gauss–Legendre quadrature, nodes and weights computed by Newton's method on the Legendre
//! polynomial P_n (three-term recurrence), from Chebyshev-like initial guesses; no tables.

use super::FlexError;
use std::f64::consts::PI;

/// An n-point Gauss–Legendre rule on [−1, 1]; exact for polynomials of degree 2n − 1.
#[derive(Clone, Debug)]
pub struct GaussLegendre {
    nodes: Vec<f64>,
    weights: Vec<f64>,
}

/// P_n(x) and P_n'(x) by the recurrence (k+1)P_{k+1} = (2k+1) x P_k − k P_{k−1}.
fn legendre_and_derivative(n: usize, x: f64) -> (f64, f64) {
    let (mut p0, mut p1) = (1.0, x);
    for k in 1..n {
        let kf = k as f64;
        let p2 = ((2.0 * kf + 1.0) * x * p1 - kf * p0) / (kf + 1.0);
        p0 = p1;
        p1 = p2;
    }
    let nf = n as f64;
    // P_n'(x) = n (x P_n − P_{n−1}) / (x² − 1); nodes are interior so x² ≠ 1.
    let dp = nf * (x * p1 - p0) / (x * x - 1.0);
    (p1, dp)
}

impl GaussLegendre {
    /// Rule with `n` points, 1 ≤ n ≤ 200.
    pub fn new(n: usize) -> Result<Self, FlexError> {
        if n == 0 || n > 200 {
            return Err(FlexError::InvalidParameter(format!(
                "quadrature points n = {n} must be in 1..=200"
            )));
        }
        if n == 1 {
            return Ok(Self {
                nodes: vec![0.0],
                weights: vec![2.0],
            });
        }
        let mut nodes = vec![0.0; n];
        let mut weights = vec![0.0; n];
        let nf = n as f64;
        for i in 0..n.div_ceil(2) {
            // Tricomi's initial guess for the i-th largest root.
            let mut x = ((i as f64 + 0.75) / (nf + 0.5) * PI).cos();
            for _ in 0..100 {
                let (p, dp) = legendre_and_derivative(n, x);
                let dx = p / dp;
                x -= dx;
                if dx.abs() < 1e-16 {
                    break;
                }
            }
            let (_, dp) = legendre_and_derivative(n, x);
            let w = 2.0 / ((1.0 - x * x) * dp * dp);
            nodes[i] = x;
            nodes[n - 1 - i] = -x;
            weights[i] = w;
            weights[n - 1 - i] = w;
        }
        if n % 2 == 1 {
            nodes[n / 2] = 0.0;
        }
        Ok(Self { nodes, weights })
    }

    /// Number of points.
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// Always false (a rule has at least one point).
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    /// Nodes on [−1, 1] (descending).
    pub fn nodes(&self) -> &[f64] {
        &self.nodes
    }

    /// Weights on [−1, 1].
    pub fn weights(&self) -> &[f64] {
        &self.weights
    }

    /// Composite rule on [a, b] with `panels` equal panels: (node, weight) pairs.
    pub fn composite(&self, a: f64, b: f64, panels: usize) -> Vec<(f64, f64)> {
        let panels = panels.max(1);
        let h = (b - a) / panels as f64;
        let mut out = Vec::with_capacity(panels * self.len());
        for p in 0..panels {
            let lo = a + h * p as f64;
            for (x, w) in self.nodes.iter().zip(&self.weights) {
                out.push((lo + 0.5 * h * (x + 1.0), 0.5 * h * w));
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn three_point_rule_matches_closed_form() {
        // Roots of P_3 = (5x³ − 3x)/2: 0, ±√(3/5); weights 8/9, 5/9.
        let g = GaussLegendre::new(3).unwrap();
        assert!((g.nodes()[0] - (0.6f64).sqrt()).abs() < 1e-15);
        assert!(g.nodes()[1].abs() < 1e-15);
        assert!((g.weights()[0] - 5.0 / 9.0).abs() < 1e-15);
        assert!((g.weights()[1] - 8.0 / 9.0).abs() < 1e-15);
    }

    #[test]
    fn exact_for_degree_2n_minus_1() {
        for n in [1usize, 2, 5, 12, 31, 64] {
            let g = GaussLegendre::new(n).unwrap();
            for deg in 0..(2 * n) {
                let num: f64 = g
                    .nodes()
                    .iter()
                    .zip(g.weights())
                    .map(|(x, w)| w * x.powi(deg as i32))
                    .sum();
                let exact = if deg % 2 == 1 {
                    0.0
                } else {
                    2.0 / (deg as f64 + 1.0)
                };
                assert!(
                    (num - exact).abs() < 1e-13,
                    "n={n} deg={deg}: {num} vs {exact}"
                );
            }
        }
    }

    #[test]
    fn composite_integrates_exponential() {
        let g = GaussLegendre::new(10).unwrap();
        let s: f64 = g
            .composite(0.0, 2.0, 3)
            .iter()
            .map(|(x, w)| w * (3.0 * x).exp())
            .sum();
        let exact = ((6.0f64).exp() - 1.0) / 3.0;
        assert!((s - exact).abs() / exact < 1e-14);
    }

    #[test]
    fn rejects_zero_points() {
        assert!(GaussLegendre::new(0).is_err());
    }
}
