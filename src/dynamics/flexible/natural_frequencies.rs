//! Natural frequencies of the flexible arm linearised about a rest state, and an estimate of
//! how far a mode count leaves the first one from the converged beam, from the model alone.
//!
//! At rest (u = 0) without gravity, Gibbs–Appell's equations linearise to M(Θ₀) u̇ + K Θ = 0
//! with M the inertia matrix of eq. (54) and K the modal stiffness of eqs. (40–41) (zero on
//! the joints, free to turn, and on the platform's v_A, φ̇): ω² are the eigenvalues of
//! K v = ω² M v. The assumed-mode model is a Rayleigh–Ritz model on nested bases, so every
//! frequency falls monotonically with the mode count; tests/python/test_flex_exudyn.py shows
//! against Exudyn's geometrically exact beams that the first coupled frequency falls
//! algebraically, f(N) ≈ f∞ + C N^-p (p ≈ 1.2 on a turning hub carrying an outer link),
//! so its limit is extrapolated from N = 4, 5, 6.

use super::link_modes::ModeCounts;
use super::mobile_manipulator::{MobileManipulator, MobileManipulatorParams};
use super::timoshenko::MAX_BENDING_MODES;
use super::FlexError;
use nalgebra::DMatrix;

/// The natural frequencies (Hz, ascending) of `mm` at rest in configuration `theta`,
/// without gravity, the rigid motions (joints, platform) left out.
pub fn natural_frequencies(mm: &MobileManipulator, theta: &[f64]) -> Result<Vec<f64>, FlexError> {
    let mut ws = mm.workspace();
    let m = mm.inertia_matrix(&mut ws, theta)?.clone();
    let n = m.nrows();
    let mut k = DMatrix::<f64>::zeros(n, n);
    for link in mm.links() {
        let o = link.offset() + 1;
        let s = &link.integrals().stiffness;
        k.view_mut((o, o), s.shape()).copy_from(s);
    }
    let l = m
        .cholesky()
        .ok_or_else(|| FlexError::SingularInertia("at the linearisation state".into()))?
        .l();
    let li = l
        .try_inverse()
        .ok_or_else(|| FlexError::SingularInertia("Cholesky factor".into()))?;
    let a = &li * k * li.transpose();
    let a = (&a + a.transpose()) * 0.5;
    let mut w2: Vec<f64> = a.symmetric_eigenvalues().iter().copied().collect();
    w2.sort_by(f64::total_cmp);
    let rigid = n - mm.links().iter().map(|l| l.modes().len()).sum::<usize>();
    Ok(w2[rigid..]
        .iter()
        .map(|v| v.max(0.0).sqrt() / (2.0 * std::f64::consts::PI))
        .collect())
}

/// The first coupled frequency with the chosen modes and its estimated converged value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TruncationEstimate {
    /// First natural frequency (Hz) with the chosen modes.
    pub chosen: f64,
    /// Its limit (Hz) for every chosen mode kind refined to infinitely many modes.
    pub converged: f64,
}

impl TruncationEstimate {
    /// Relative error of the chosen modes' first frequency (positive: too stiff).
    pub fn error(&self) -> f64 {
        self.chosen / self.converged - 1.0
    }
}

/// The first coupled frequency of `params` at rest (q = 0, g = 0) and its limit when every
/// mode kind a link has is refined (the kinds left at 0 stay rigid: that is a modelling
/// choice, not a truncation): f(N) for N = 4, 5, 6 modes per refined kind, fitted with
/// f∞ + C N^-p (three values, three unknowns). The platform keeps its default parameters:
/// against a held base it moves the first frequency by 0.1 % (MobileFlex2).
pub fn truncation_estimate(
    params: &MobileManipulatorParams,
) -> Result<TruncationEstimate, FlexError> {
    let first = |p: &MobileManipulatorParams| -> Result<f64, FlexError> {
        let mm = MobileManipulator::new(p.clone())?;
        let theta = vec![0.0; mm.layout().theta];
        natural_frequencies(&mm, &theta)?
            .first()
            .copied()
            .ok_or_else(|| FlexError::InvalidParameter("the arm has no modes".into()))
    };
    let refined = |n: usize| {
        let mut p = params.clone();
        for l in &mut p.links {
            // A kind chosen beyond n (axial, torsion: up to 20) keeps its count.
            let r = |c: usize| if c > 0 { c.max(n) } else { 0 };
            l.modes = ModeCounts {
                bending_y: r(l.modes.bending_y),
                bending_z: r(l.modes.bending_z),
                axial: r(l.modes.axial),
                torsion: r(l.modes.torsion),
            };
        }
        p
    };
    let chosen = first(params)?;
    let big = MAX_BENDING_MODES;
    let f: Vec<f64> = (big - 2..=big)
        .map(|n| first(&refined(n)))
        .collect::<Result<_, _>>()?;
    let converged = extrapolate(
        [(big - 2) as f64, (big - 1) as f64, big as f64],
        [f[0], f[1], f[2]],
    );
    Ok(TruncationEstimate { chosen, converged })
}

/// The limit f∞ of f(N) = f∞ + C N^-p through three points (N ascending, f decreasing):
/// p solves (f0 - f1)/(f1 - f2) = (N0^-p - N1^-p)/(N1^-p - N2^-p) (bisection on p in
/// (0, 20]); without a monotone, shrinking sequence the last value is returned.
fn extrapolate(n: [f64; 3], f: [f64; 3]) -> f64 {
    let (d1, d2) = (f[0] - f[1], f[1] - f[2]);
    if !(d1 > 0.0 && d2 > 0.0 && d2 < d1) {
        return f[2];
    }
    let target = d1 / d2;
    let ratio = |p: f64| (n[0].powf(-p) - n[1].powf(-p)) / (n[1].powf(-p) - n[2].powf(-p));
    let (mut lo, mut hi) = (1e-6, 20.0);
    if ratio(lo) > target || ratio(hi) < target {
        return f[2];
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if ratio(mid) < target {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let p = 0.5 * (lo + hi);
    let c = d2 / (n[1].powf(-p) - n[2].powf(-p));
    f[2] - c * n[2].powf(-p)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn extrapolation_recovers_a_power_law() {
        let g = |n: f64| 50.0 + 13.0 * n.powf(-1.2);
        let f = extrapolate([4.0, 5.0, 6.0], [g(4.0), g(5.0), g(6.0)]);
        assert!((f - 50.0).abs() < 1e-9, "{f}");
    }

    #[test]
    fn frequencies_fall_with_the_mode_count() {
        let mut p = MobileManipulatorParams::mobile_flex2();
        let mut last = f64::INFINITY;
        for n in 1..=MAX_BENDING_MODES {
            for l in &mut p.links {
                l.modes.bending_y = n;
            }
            let mm = MobileManipulator::new(p.clone()).unwrap();
            let f = natural_frequencies(&mm, &vec![0.0; mm.layout().theta]).unwrap()[0];
            assert!(f < last, "{n} modes: {f} Hz after {last} Hz");
            last = f;
        }
    }
}
