//! Clamped-free rod (axial) and shaft (torsional) modes: sin((2k−1)πη/(2L)), k = 1, 2, …
//! Exact eigenfunctions of the uniform rod u_tt = c² u_ηη with u(0) = 0, u_η(L) = 0.
//! Amplitude: the formula as written, so |value at the tip| = 1 (sign (−1)^{k+1}).

use super::{require_positive, FlexError};
use std::f64::consts::PI;

/// One clamped-free rod/shaft mode.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RodMode {
    wavenumber: f64,
    omega: f64,
}

impl RodMode {
    /// Mode `k` (1-based) of a rod of length `length` whose wave speed is
    /// √(stiffness / inertia): (EA, ρA) axially, (GJ, ρI_p) in torsion.
    pub fn new(k: usize, length: f64, stiffness: f64, inertia: f64) -> Result<Self, FlexError> {
        if k == 0 {
            return Err(FlexError::InvalidParameter(
                "rod mode index k = 0 must be >= 1".into(),
            ));
        }
        require_positive("link.length", length)?;
        require_positive("rod stiffness", stiffness)?;
        require_positive("rod inertia", inertia)?;
        let wavenumber = (2.0 * k as f64 - 1.0) * PI / (2.0 * length);
        Ok(Self {
            wavenumber,
            omega: wavenumber * (stiffness / inertia).sqrt(),
        })
    }

    /// Natural angular frequency (rad/s).
    pub fn omega(&self) -> f64 {
        self.omega
    }

    /// Natural frequency (Hz).
    pub fn frequency_hz(&self) -> f64 {
        self.omega / (2.0 * PI)
    }

    /// (value, first derivative, second derivative) at η.
    pub fn eval(&self, eta: f64) -> (f64, f64, f64) {
        let k = self.wavenumber;
        let (s, c) = (k * eta).sin_cos();
        (s, k * c, -k * k * s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn satisfies_boundary_conditions_and_equation() {
        let m = RodMode::new(3, 0.7, 2.0e6, 5.0).unwrap();
        let (v0, _, _) = m.eval(0.0);
        let (_, dl, _) = m.eval(0.7);
        assert!(v0.abs() < 1e-15 && dl.abs() < 1e-10);
        // c² u'' + ω² u = 0
        let (v, _, d2) = m.eval(0.3);
        assert!((2.0e6 / 5.0 * d2 + m.omega().powi(2) * v).abs() < 1e-6 * m.omega().powi(2));
    }
}
