//! Clamped-free Timoshenko beam eigenfunctions, deflection W and bending rotation Ψ
//! independent (Korayem & Shafei, eqs. 1–5, 103–104), from EI, κGA, ρA, ρI and L.
//!
//! Free vibration: κGA (W'' − Ψ') + ρAω² W = 0, EI Ψ'' + κGA (W' − Ψ) + ρIω² Ψ = 0.
//! With W ∝ e^{λη}, s = λ² solves s² + B s + C = 0, B = a + ρIω²/EI, C = a(ρIω² − κGA)/EI,
//! a = ρAω²/κGA. Below the cut-off ω_c = √(κGA/ρI) one root is positive (cosh/sinh) and one
//! negative (cos/sin, Korayem & Shafei, eq. 103); above it both are negative. Instead of switching bases we
//! use the entire functions c(s,η) = cosh(√s η) and S(s,η) = sinh(√s η)/√s (cos and sin/k for
//! s < 0), so that one formula covers both regimes and the cut-off itself. For each root s_r
//! the two solutions are
//!   φ₁ = (W, Ψ) = (c, (s+a) S),   φ₂ = (s S, (s+a) c),
//! independent for every ω > 0 (φ₂ stays non-zero at s = 0). Clamped at η = 0 (W = Ψ = 0) and
//! free at η = L (EIΨ' = 0, κGA(W' − Ψ) = 0) give a 4×4 determinant, reduced to 2×2 by the
//! clamped conditions; its roots are bracketed by a scan whose step keeps every wavenumber
//! change below 0.05/L, then bisected to machine precision.
//!
//! [`TimoshenkoBeam::loaded_modes`] solves the same beam with other ends ([`BeamEnds`]): a
//! root pinned against a rotary inertia (or clamped) and a rigid tip body; the four boundary
//! conditions then give a 4×4 determinant (columns scaled to unit norm), bracketed and bisected
//! the same way. A pinned root's rigid rotation Ψ(0) is taken out of each mode (W − Ψ(0)η,
//! Ψ − Ψ(0): same strains), so that every mode is clamped in the joint's frame.
//!
//! Normalisation: unit tip deflection, W(L) = 1, so a modal coordinate is the tip deflection
//! that mode contributes (m). The Gibbs–Appell code is independent of the normalisation (it
//! uses the mode integrals), but the outputs `delta[i,j]` carry this meaning.
//!
//! Accuracy: the hyperbolic basis grows like cosh(√s₁ L), so the shapes lose about
//! log10(cosh √s₁L) digits; the number of modes per direction is capped at
//! [`MAX_BENDING_MODES`] (√s₁L ≈ 17, about 7 digits lost, shapes still good to ~1e-9).

use super::{require_positive, FlexError};
use nalgebra::Matrix4;
use std::f64::consts::PI;

/// Largest number of bending modes per transverse direction that is computed.
pub const MAX_BENDING_MODES: usize = 6;

/// A uniform beam for bending in one plane.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TimoshenkoBeam {
    /// E I (N·m²).
    pub bending_stiffness: f64,
    /// κ G A (N).
    pub shear_stiffness: f64,
    /// ρ A (kg/m).
    pub mass_per_length: f64,
    /// ρ I (kg·m), rotary inertia per unit length; 0 is allowed (no rotary inertia).
    pub rotary_inertia_per_length: f64,
    /// L (m).
    pub length: f64,
}

/// Frequency-dependent coefficients of the Timoshenko solution at one ω.
#[derive(Clone, Copy, Debug)]
struct Roots {
    s: [f64; 2],
    p: [f64; 2], // s + a
}

/// One clamped-free mode: W(η) = A c₁ + B s₁S₁ + C c₂ + D s₂S₂, Ψ correspondingly.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TimoshenkoMode {
    omega: f64,
    s: [f64; 2],
    p: [f64; 2],
    coeff: [f64; 4],
    length: f64,
    above_cutoff: bool,
    /// Rigid rotation Ψ(0) taken out of a mode whose root turns (W − Ψ(0)η, Ψ − Ψ(0)), so
    /// that every mode is clamped in the joint's frame; 0 for clamped roots.
    rigid: f64,
}

/// What holds the root (η = 0) of a bending beam.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum RootSupport {
    /// W = Ψ = 0.
    Clamped,
    /// W = 0, the section turns against a rotary inertia J_r (kg·m²): EIΨ'(0) = −ω²J_r Ψ(0)
    /// (J_r = 0: a free pin).
    Pinned { rotary_inertia: f64 },
}

/// A rigid body fixed to the section at η = L: mass M, first moment S = ∫x dm and rotary
/// inertia J = ∫x² dm + J_c about the tip (x along the beam beyond the tip), so that its
/// kinetic energy is ½[Ẇ Ψ̇][[M, S], [S, J]][Ẇ Ψ̇]ᵀ and the tip conditions read
/// κGA(W' − Ψ) = ω²(M W + S Ψ), EIΨ' = ω²(S W + J Ψ).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TipBody {
    pub mass: f64,
    pub first_moment: f64,
    pub rotary_inertia: f64,
}

/// The end conditions of a bending beam in place: its root support and its tip body.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BeamEnds {
    pub root: RootSupport,
    pub tip: TipBody,
}

/// Values of one mode at η.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ModeValue {
    /// W, W', W''.
    pub w: f64,
    pub dw: f64,
    pub d2w: f64,
    /// Ψ, Ψ'.
    pub psi: f64,
    pub dpsi: f64,
}

/// Bisects `f` on [lo, hi] where f(lo) has the sign of `f_lo` and f(hi) the other.
fn bisect(f: &impl Fn(f64) -> f64, mut lo: f64, mut hi: f64, f_lo: f64) -> f64 {
    let s_lo = f_lo.signum();
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        let fm = f(mid);
        if fm == 0.0 {
            return mid;
        }
        if fm.signum() == s_lo {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// (c(s,x), S(s,x)).
fn cs(s: f64, x: f64) -> (f64, f64) {
    let z = s * x * x;
    if z.abs() < 1e-8 {
        (
            1.0 + z / 2.0 + z * z / 24.0,
            x * (1.0 + z / 6.0 + z * z / 120.0),
        )
    } else if s > 0.0 {
        let k = s.sqrt();
        ((k * x).cosh(), (k * x).sinh() / k)
    } else {
        let k = (-s).sqrt();
        ((k * x).cos(), (k * x).sin() / k)
    }
}

impl TimoshenkoBeam {
    /// Validates and builds the beam.
    pub fn new(
        bending_stiffness: f64,
        shear_stiffness: f64,
        mass_per_length: f64,
        rotary_inertia_per_length: f64,
        length: f64,
    ) -> Result<Self, FlexError> {
        require_positive("beam.EI", bending_stiffness)?;
        require_positive("beam.kappaGA", shear_stiffness)?;
        require_positive("beam.rhoA", mass_per_length)?;
        super::require_non_negative("beam.rhoI", rotary_inertia_per_length)?;
        require_positive("beam.length", length)?;
        Ok(Self {
            bending_stiffness,
            shear_stiffness,
            mass_per_length,
            rotary_inertia_per_length,
            length,
        })
    }

    /// Cut-off angular frequency √(κGA/ρI) (rad/s); infinite without rotary inertia.
    pub fn cutoff_omega(&self) -> f64 {
        if self.rotary_inertia_per_length > 0.0 {
            (self.shear_stiffness / self.rotary_inertia_per_length).sqrt()
        } else {
            f64::INFINITY
        }
    }

    fn roots(&self, omega: f64) -> Roots {
        let w2 = omega * omega;
        let a = self.mass_per_length * w2 / self.shear_stiffness;
        let b = a + self.rotary_inertia_per_length * w2 / self.bending_stiffness;
        let c = (self.mass_per_length * w2 / self.bending_stiffness)
            * (self.rotary_inertia_per_length * w2 / self.shear_stiffness - 1.0);
        // b² − 4c = (ρω²)²(1/E − 1/κG)²-like + 4ρAω²/EI > 0: two distinct real roots.
        let disc = (b * b - 4.0 * c).max(0.0).sqrt();
        let s2 = -0.5 * (b + disc);
        let s1 = if s2 != 0.0 { c / s2 } else { 0.0 };
        Roots {
            s: [s1, s2],
            p: [s1 + a, s2 + a],
        }
    }

    /// Rows of the reduced 2×2 boundary matrix in (A, B) after C = −A, D = −B p₁/p₂:
    /// Ψ'(L) = 0 and (W'(L) − Ψ(L))/(−a) = 0.
    fn reduced_rows(&self, r: &Roots) -> [[f64; 2]; 2] {
        let l = self.length;
        let (c1, s1f) = cs(r.s[0], l);
        let (c2, s2f) = cs(r.s[1], l);
        let (p1, p2) = (r.p[0], r.p[1]);
        [
            [p1 * c1 - p2 * c2, p1 * (r.s[0] * s1f - r.s[1] * s2f)],
            [s1f - s2f, c1 - p1 / p2 * c2],
        ]
    }

    /// Scaled frequency function: zero exactly at the clamped-free natural frequencies.
    fn frequency_function(&self, omega: f64) -> f64 {
        let r = self.roots(omega);
        let m = self.reduced_rows(&r);
        // det × p₂ (p₂ never vanishes and keeps its sign), divided by a positive scale.
        let det = (m[0][0] * m[1][1] - m[0][1] * m[1][0]) * r.p[1];
        let (c1, _) = cs(r.s[0], self.length);
        let (c2, _) = cs(r.s[1], self.length);
        let scale = (r.p[0] * r.p[0] + r.p[1] * r.p[1]) * (1.0 + c1.abs() + c2.abs());
        det / scale
    }

    fn wavenumbers(&self, omega: f64) -> (f64, f64) {
        let r = self.roots(omega);
        (r.s[0].abs().sqrt(), r.s[1].abs().sqrt())
    }

    /// The first `count` clamped-free modes, in increasing frequency, W(L) = 1.
    pub fn clamped_free_modes(&self, count: usize) -> Result<Vec<TimoshenkoMode>, FlexError> {
        // Start where the Euler–Bernoulli wavenumber is 0.05/L.
        self.scan_modes(
            count,
            0.05,
            "clamped-free",
            |w| self.frequency_function(w),
            |w| self.mode_at(w),
        )
    }

    /// The first `count` modes of the beam held by `ends` (root support, tip body), in
    /// increasing frequency (the rigid rotation of a pinned root at ω = 0 left out), each
    /// with its rigid rotation at the root taken out (clamped in the joint's frame) and
    /// W(L) = 1. With a clamped root and no tip body these are [`Self::clamped_free_modes`].
    pub fn loaded_modes(
        &self,
        count: usize,
        ends: &BeamEnds,
    ) -> Result<Vec<TimoshenkoMode>, FlexError> {
        let t = ends.tip;
        for (name, v) in [
            ("tip.mass", t.mass),
            ("tip.rotary_inertia", t.rotary_inertia),
        ] {
            super::require_non_negative(name, v)?;
        }
        if let RootSupport::Pinned { rotary_inertia } = ends.root {
            super::require_non_negative("root.rotary_inertia", rotary_inertia)?;
        }
        if !(t.first_moment.is_finite()
            && t.first_moment.powi(2) <= t.mass * t.rotary_inertia * (1.0 + 1e-12))
        {
            return Err(FlexError::InvalidParameter(format!(
                "tip body: first moment {} with mass {} and rotary inertia {} is not a rigid body (S² ≤ M J)",
                t.first_moment, t.mass, t.rotary_inertia
            )));
        }
        // A heavy tip body lowers the first root far below the free one (βL⁴ ≈ 3 m_beam / M):
        // start at βL = 1e-3, below it for any tip up to 1e12 beam masses.
        self.scan_modes(
            count,
            1e-3,
            "loaded",
            |w| self.loaded_function(w, ends),
            |w| self.loaded_mode_at(w, ends),
        )
    }

    /// Brackets the roots of `f` by a scan from the Euler–Bernoulli wavenumber `start`/L,
    /// each step moving no wavenumber by more than 0.05/L, and bisects them.
    fn scan_modes(
        &self,
        count: usize,
        start: f64,
        what: &str,
        f: impl Fn(f64) -> f64,
        mode_at: impl Fn(f64) -> Result<TimoshenkoMode, FlexError>,
    ) -> Result<Vec<TimoshenkoMode>, FlexError> {
        if count > MAX_BENDING_MODES {
            return Err(FlexError::InvalidParameter(format!(
                "bending mode count = {count} must be <= {MAX_BENDING_MODES}"
            )));
        }
        let mut modes = Vec::with_capacity(count);
        if count == 0 {
            return Ok(modes);
        }
        let l = self.length;
        let eb = (self.bending_stiffness / self.mass_per_length).sqrt();
        let mut w_lo = (start / l).powi(2) * eb;
        let mut f_lo = f(w_lo);
        let mut h = w_lo;
        let max_steps = 2_000_000;
        let mut steps = 0;
        while modes.len() < count {
            steps += 1;
            if steps > max_steps {
                return Err(FlexError::ModeSolve(format!(
                    "only {} of {count} {what} roots found below omega = {w_lo}",
                    modes.len()
                )));
            }
            // Step so that no wavenumber moves by more than 0.05/L.
            let (k1, k2) = self.wavenumbers(w_lo);
            let w_hi = loop {
                let cand = w_lo + h;
                let (n1, n2) = self.wavenumbers(cand);
                let dk = ((n1 - k1).abs()).max((n2 - k2).abs()) * l;
                if dk <= 0.05 {
                    if dk < 0.0125 {
                        h *= 2.0;
                    }
                    break cand;
                }
                h *= 0.5;
            };
            let f_hi = f(w_hi);
            if !f_hi.is_finite() {
                return Err(FlexError::ModeSolve(format!(
                    "{what} frequency function not finite at omega = {w_hi}"
                )));
            }
            if f_lo == 0.0 || f_lo.signum() != f_hi.signum() {
                let root = if f_lo == 0.0 {
                    w_lo
                } else {
                    bisect(&f, w_lo, w_hi, f_lo)
                };
                modes.push(mode_at(root)?);
            }
            w_lo = w_hi;
            f_lo = f_hi;
        }
        Ok(modes)
    }

    /// The 4×4 boundary matrix of the beam held by `ends` on the coefficients of
    /// (φ₁(s₁), φ₂(s₁), φ₁(s₂), φ₂(s₂)): W(0); Ψ(0) or Ψ'(0) + ω²J_rΨ(0)/EI;
    /// [W'(L) − Ψ(L) − ω²(MW + SΨ)/κGA]/(−a), with W' − Ψ = −aS (φ₁), −ac (φ₂) exactly (the
    /// difference of two large hyperbolic terms would lose digits); Ψ'(L) − ω²(SW + JΨ)/EI.
    /// Returns the matrix with unit columns and the norms divided out.
    fn loaded_matrix(&self, omega: f64, ends: &BeamEnds) -> (Matrix4<f64>, [f64; 4]) {
        let r = self.roots(omega);
        let w2 = omega * omega;
        let (ei, rho_a, l) = (self.bending_stiffness, self.mass_per_length, self.length);
        let t = ends.tip;
        let mut m = Matrix4::zeros();
        for k in 0..2 {
            let (s, p) = (r.s[k], r.p[k]);
            let (c, sf) = cs(s, l);
            // (W, W', Ψ, Ψ') at 0 and (W, Ψ, Ψ') at L of φ₁ = (c, pS) and φ₂ = (sS, pc).
            let at0 = [[1.0, 0.0, 0.0, p], [0.0, s, p, 0.0]];
            let at_l = [[c, p * sf, p * c], [s * sf, p * c, p * s * sf]];
            for b in 0..2 {
                let col = 2 * k + b;
                let [w0, _, psi0, dpsi0] = at0[b];
                let [wl, psil, dpsil] = at_l[b];
                m[(0, col)] = w0 / l;
                m[(1, col)] = match ends.root {
                    RootSupport::Clamped => psi0,
                    RootSupport::Pinned { rotary_inertia } => {
                        l * dpsi0 + w2 * rotary_inertia * l / ei * psi0
                    }
                };
                let shear = if b == 0 { sf } else { c };
                m[(2, col)] = (shear + (t.mass * wl + t.first_moment * psil) / rho_a) / l;
                m[(3, col)] =
                    l * dpsil - w2 * l * (t.first_moment * wl + t.rotary_inertia * psil) / ei;
            }
        }
        // Unit columns: the hyperbolic ones grow like cosh(√s₁L); scaling them keeps the
        // determinant's and the null vector's rounding at the size of the largest entry.
        let mut norms = [1.0; 4];
        for (k, mut c) in m.column_iter_mut().enumerate() {
            let n = c.norm();
            if n > 0.0 {
                c /= n;
                norms[k] = n;
            }
        }
        (m, norms)
    }

    /// Zero exactly at the natural frequencies of the beam held by `ends`: the determinant
    /// of the column-scaled boundary matrix (the scales are positive and continuous in ω).
    fn loaded_function(&self, omega: f64, ends: &BeamEnds) -> f64 {
        self.loaded_matrix(omega, ends).0.determinant()
    }

    fn loaded_mode_at(&self, omega: f64, ends: &BeamEnds) -> Result<TimoshenkoMode, FlexError> {
        let r = self.roots(omega);
        let (m, norms) = self.loaded_matrix(omega, ends);
        let svd = m.svd(false, true);
        let v_t = svd
            .v_t
            .ok_or_else(|| FlexError::ModeSolve(format!("no SVD at omega = {omega}")))?;
        let k = svd.singular_values.imin();
        let coeff = [0, 1, 2, 3].map(|c| v_t[(k, c)] / norms[c]);
        let mut mode = TimoshenkoMode {
            omega,
            s: r.s,
            p: r.p,
            coeff,
            length: self.length,
            above_cutoff: omega > self.cutoff_omega(),
            rigid: 0.0,
        };
        mode.rigid = mode.eval(0.0).psi;
        self.normalise(mode)
    }

    fn mode_at(&self, omega: f64) -> Result<TimoshenkoMode, FlexError> {
        let r = self.roots(omega);
        let m = self.reduced_rows(&r);
        // Null vector of the (numerically rank-1) 2×2: orthogonal to the row of larger norm.
        let n0 = m[0][0].hypot(m[0][1]);
        let n1 = m[1][0].hypot(m[1][1]);
        let (a, b) = if n0 >= n1 {
            (m[0][1], -m[0][0])
        } else {
            (m[1][1], -m[1][0])
        };
        let coeff = [a, b, -a, -b * r.p[0] / r.p[1]];
        let mode = TimoshenkoMode {
            omega,
            s: r.s,
            p: r.p,
            coeff,
            length: self.length,
            above_cutoff: omega > self.cutoff_omega(),
            rigid: 0.0,
        };
        self.normalise(mode)
    }

    /// Scales a mode to unit tip deflection.
    fn normalise(&self, mut mode: TimoshenkoMode) -> Result<TimoshenkoMode, FlexError> {
        let omega = mode.omega;
        let tip = mode.eval(self.length).w;
        let peak = (0..=64)
            .map(|k| mode.eval(self.length * k as f64 / 64.0).w.abs())
            .fold(0.0, f64::max);
        if !(tip.is_finite() && peak.is_finite() && tip.abs() > 1e-6 * peak) {
            return Err(FlexError::ModeSolve(format!(
                "mode at omega = {omega} rad/s has (almost) zero tip deflection; \
                 unit-tip normalisation impossible"
            )));
        }
        for c in mode.coeff.iter_mut() {
            *c /= tip;
        }
        mode.rigid /= tip;
        Ok(mode)
    }
}

impl TimoshenkoMode {
    /// Natural angular frequency (rad/s).
    pub fn omega(&self) -> f64 {
        self.omega
    }

    /// Natural frequency (Hz).
    pub fn frequency_hz(&self) -> f64 {
        self.omega / (2.0 * PI)
    }

    /// True when the mode lies above the cut-off frequency √(κGA/ρI).
    pub fn above_cutoff(&self) -> bool {
        self.above_cutoff
    }

    /// Beam length (m).
    pub fn length(&self) -> f64 {
        self.length
    }

    /// W, W', W'', Ψ, Ψ' at η.
    pub fn eval(&self, eta: f64) -> ModeValue {
        let mut v = ModeValue {
            w: 0.0,
            dw: 0.0,
            d2w: 0.0,
            psi: 0.0,
            dpsi: 0.0,
        };
        for r in 0..2 {
            let (s, p) = (self.s[r], self.p[r]);
            let (c, sf) = cs(s, eta);
            let (ka, kb) = (self.coeff[2 * r], self.coeff[2 * r + 1]);
            // φ₁ = (c, pS): W' = sS, W'' = sc, Ψ' = pc.
            v.w += ka * c;
            v.dw += ka * s * sf;
            v.d2w += ka * s * c;
            v.psi += ka * p * sf;
            v.dpsi += ka * p * c;
            // φ₂ = (sS, pc): W' = sc, W'' = s²S, Ψ' = psS.
            v.w += kb * s * sf;
            v.dw += kb * s * c;
            v.d2w += kb * s * s * sf;
            v.psi += kb * p * c;
            v.dpsi += kb * p * s * sf;
        }
        v.w -= self.rigid * eta;
        v.dw -= self.rigid;
        v.psi -= self.rigid;
        v
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::flexible::quadrature::GaussLegendre;
    use crate::dynamics::flexible::section::SectionShape;
    use nalgebra::DMatrix;

    fn aluminium_rod(radius: f64, length: f64) -> TimoshenkoBeam {
        let (e, nu, rho) = (70e9, 0.33, 2700.0);
        let p = SectionShape::SolidCircle { radius }.properties(nu).unwrap();
        let g = e / (2.0 * (1.0 + nu));
        TimoshenkoBeam::new(
            e * p.iz,
            p.shear_factor * g * p.area,
            rho * p.area,
            rho * p.iz,
            length,
        )
        .unwrap()
    }

    #[test]
    fn euler_bernoulli_limit_gives_cantilever_roots() {
        let (ei, rho_a, l) = (549.5, 0.848, 0.5);
        // κGA → ∞ and ρI → 0.
        let beam = TimoshenkoBeam::new(ei, 1e12 * ei / (l * l), rho_a, 0.0, l).unwrap();
        let modes = beam.clamped_free_modes(3).unwrap();
        let expect = [1.87510, 4.69409, 7.85476];
        for (m, bl) in modes.iter().zip(expect) {
            let beta_l = (rho_a * m.omega().powi(2) / ei).powf(0.25) * l;
            assert!((beta_l - bl).abs() < 1e-5, "βL = {beta_l} vs {bl}");
        }
        // Also with a tiny but non-zero rotary inertia.
        let beam = TimoshenkoBeam::new(ei, 1e12 * ei / (l * l), rho_a, 1e-14 * rho_a, l).unwrap();
        let m = beam.clamped_free_modes(3).unwrap();
        let beta_l = (rho_a * m[2].omega().powi(2) / ei).powf(0.25) * l;
        assert!((beta_l - 7.85476).abs() < 1e-5);
    }

    #[test]
    fn mode_shapes_satisfy_boundary_conditions_and_unit_tip() {
        let beam = aluminium_rod(0.01, 0.05);
        for m in beam.clamped_free_modes(4).unwrap() {
            let v0 = m.eval(0.0);
            let vl = m.eval(beam.length);
            let sc = m.eval(0.5 * beam.length).dw.abs() + 1.0 / beam.length;
            assert!(v0.w.abs() < 1e-12 && v0.psi.abs() < 1e-10 * sc);
            assert!((vl.w - 1.0).abs() < 1e-12);
            assert!(
                vl.dpsi.abs() < 1e-8 * sc / beam.length,
                "Ψ'(L) = {}",
                vl.dpsi
            );
            assert!((vl.dw - vl.psi).abs() < 1e-8 * sc, "shear at tip");
        }
    }

    /// Timoshenko FE model: 2-node elements, linear w and ψ, consistent mass with rotary
    /// inertia, one-point (reduced) shear integration. Returns the lowest ω (rad/s).
    fn fem_frequencies(beam: &TimoshenkoBeam, elements: usize, count: usize) -> Vec<f64> {
        let ends = BeamEnds {
            root: RootSupport::Clamped,
            tip: TipBody::default(),
        };
        fem_frequencies_with(beam, &ends, elements, count)
    }

    /// The same FE model held by `ends`: w₀ = 0, ψ₀ = 0 (clamped) or the root rotary inertia
    /// on ψ₀ (pinned, its rigid rotation at ω = 0 left out); the tip body's [[M, S], [S, J]]
    /// on (w_N, ψ_N).
    fn fem_frequencies_with(
        beam: &TimoshenkoBeam,
        ends: &BeamEnds,
        elements: usize,
        count: usize,
    ) -> Vec<f64> {
        let h = beam.length / elements as f64;
        let ndof = 2 * (elements + 1);
        let mut k = DMatrix::<f64>::zeros(ndof, ndof);
        let mut m = DMatrix::<f64>::zeros(ndof, ndof);
        for e in 0..elements {
            let d = [2 * e, 2 * e + 1, 2 * e + 2, 2 * e + 3]; // w1 ψ1 w2 ψ2
            let g = [-1.0 / h, -0.5, 1.0 / h, -0.5]; // w' − ψ at the midpoint
            for a in 0..4 {
                for b in 0..4 {
                    k[(d[a], d[b])] += beam.shear_stiffness * h * g[a] * g[b];
                }
            }
            let kb = beam.bending_stiffness / h;
            k[(d[1], d[1])] += kb;
            k[(d[3], d[3])] += kb;
            k[(d[1], d[3])] -= kb;
            k[(d[3], d[1])] -= kb;
            for (i, j, c) in [(0, 0, 2.0), (0, 2, 1.0), (2, 0, 1.0), (2, 2, 2.0)] {
                m[(d[i], d[j])] += beam.mass_per_length * h / 6.0 * c;
                m[(d[i + 1], d[j + 1])] += beam.rotary_inertia_per_length * h / 6.0 * c;
            }
        }
        let t = ends.tip;
        let (wn, pn) = (ndof - 2, ndof - 1);
        m[(wn, wn)] += t.mass;
        m[(wn, pn)] += t.first_moment;
        m[(pn, wn)] += t.first_moment;
        m[(pn, pn)] += t.rotary_inertia;
        // Clamp node 0, or pin it (w₀ = 0) with the root's rotary inertia on ψ₀.
        let (first, rigid) = match ends.root {
            RootSupport::Clamped => (2, 0),
            RootSupport::Pinned { rotary_inertia } => {
                m[(1, 1)] += rotary_inertia;
                (1, 1)
            }
        };
        let k = k
            .view((first, first), (ndof - first, ndof - first))
            .into_owned();
        let m = m
            .view((first, first), (ndof - first, ndof - first))
            .into_owned();
        let l = m.cholesky().unwrap().l();
        let li = l.clone().try_inverse().unwrap();
        let a = &li * k * li.transpose();
        let a = (&a + a.transpose()) * 0.5;
        let mut ev: Vec<f64> = a.symmetric_eigenvalues().iter().copied().collect();
        ev.sort_by(|x, y| x.partial_cmp(y).unwrap());
        ev.iter()
            .skip(rigid)
            .take(count)
            .map(|l| l.max(0.0).sqrt())
            .collect()
    }

    /// The ends of link 1 of MobileFlex2 in the plane of joint 1 (a free pin, or one with a
    /// rotor) carrying link 2 (ρAL = 0.424 kg, 0.5 m) and the 0.2 kg tip mass rigidly: about
    /// the tip, M = 0.624, S = 0.424·0.25 + 0.2·0.5, J = 0.424·0.5²/3 + 0.2·0.5².
    fn outboard_ends(root: RootSupport) -> BeamEnds {
        let (m2, l2, mt) = (0.848 * 0.5, 0.5, 0.2);
        BeamEnds {
            root,
            tip: TipBody {
                mass: m2 + mt,
                first_moment: m2 * l2 / 2.0 + mt * l2,
                rotary_inertia: m2 * l2 * l2 / 3.0 + mt * l2 * l2,
            },
        }
    }

    #[test]
    fn loaded_modes_without_loads_are_the_clamped_free_modes() {
        let beam = aluminium_rod(0.01, 0.5);
        let ends = BeamEnds {
            root: RootSupport::Clamped,
            tip: TipBody::default(),
        };
        let a = beam.clamped_free_modes(4).unwrap();
        let b = beam.loaded_modes(4, &ends).unwrap();
        for (x, y) in a.iter().zip(&b) {
            assert!((x.omega() / y.omega() - 1.0).abs() < 1e-12);
            for k in 0..=8 {
                let eta = beam.length * k as f64 / 8.0;
                let (u, v) = (x.eval(eta), y.eval(eta));
                assert!((u.w - v.w).abs() < 1e-9 && (u.psi - v.psi).abs() < 1e-8);
            }
        }
    }

    #[test]
    fn loaded_modes_match_timoshenko_finite_elements() {
        // A clamped root with the outer link as tip body, a pinned root with and without a
        // rotary inertia (rigid rotation removed), and a stubby beam whose shear matters.
        let cases = [
            (
                aluminium_rod(0.01, 0.5),
                outboard_ends(RootSupport::Clamped),
            ),
            (
                aluminium_rod(0.01, 0.5),
                outboard_ends(RootSupport::Pinned {
                    rotary_inertia: 0.0,
                }),
            ),
            (
                aluminium_rod(0.01, 0.5),
                outboard_ends(RootSupport::Pinned {
                    rotary_inertia: 0.01,
                }),
            ),
            (
                aluminium_rod(0.01, 0.05),
                BeamEnds {
                    root: RootSupport::Pinned {
                        rotary_inertia: 1e-5,
                    },
                    tip: TipBody {
                        mass: 0.05,
                        first_moment: 5e-4,
                        rotary_inertia: 1e-5,
                    },
                },
            ),
        ];
        for (beam, ends) in cases {
            let modes = beam.loaded_modes(3, &ends).unwrap();
            let coarse = fem_frequencies_with(&beam, &ends, 150, 3);
            let fine = fem_frequencies_with(&beam, &ends, 300, 3);
            for i in 0..3 {
                let w = modes[i].omega();
                // Richardson extrapolation of the O(h²) element.
                let extrap = (4.0 * fine[i] - coarse[i]) / 3.0;
                let rel = (extrap - w).abs() / w;
                eprintln!(
                    "{ends:?} mode {}: {:.3} Hz, FE(300) {:.3} Hz, extrapolated rel {rel:.1e}",
                    i + 1,
                    modes[i].frequency_hz(),
                    fine[i] / (2.0 * PI)
                );
                assert!(rel < 1e-7, "mode {i}: rel {rel}");
                // In the joint's frame: clamped at the root, unit tip deflection. W(0) comes
                // from the 4×4 null vector, whose rounding carries the hyperbolic terms'
                // growth cosh(√s₁L) (≈ 1e3 at mode 3): 1e-10 of the tip.
                let (v0, vl) = (modes[i].eval(0.0), modes[i].eval(beam.length));
                assert!(v0.w.abs() < 1e-9 && v0.psi.abs() < 1e-12 / beam.length);
                assert!((vl.w - 1.0).abs() < 1e-9, "W(L) = {}", vl.w);
            }
        }
        // The tip body lowers the first mode far below the free end's.
        let beam = aluminium_rod(0.01, 0.5);
        let free = beam.clamped_free_modes(1).unwrap()[0].omega();
        let loaded = beam
            .loaded_modes(1, &outboard_ends(RootSupport::Clamped))
            .unwrap()[0]
            .omega();
        assert!(loaded < 0.5 * free, "{loaded} vs {free}");
    }

    #[test]
    fn loaded_modes_reject_a_tip_that_is_no_rigid_body() {
        let beam = aluminium_rod(0.01, 0.5);
        let mut ends = outboard_ends(RootSupport::Clamped);
        ends.tip.first_moment = 10.0;
        assert!(beam.loaded_modes(1, &ends).is_err());
        ends.tip.first_moment = 0.0;
        ends.tip.mass = -1.0;
        assert!(beam.loaded_modes(1, &ends).is_err());
    }

    #[test]
    fn stubby_beam_matches_timoshenko_finite_elements() {
        // L/r = 5: shear and rotary inertia lower the frequencies markedly.
        let beam = aluminium_rod(0.01, 0.05);
        let modes = beam.clamped_free_modes(3).unwrap();
        let coarse = fem_frequencies(&beam, 150, 3);
        let fine = fem_frequencies(&beam, 300, 3);
        for i in 0..3 {
            let w = modes[i].omega();
            let rel = (fine[i] - w).abs() / w;
            // Richardson extrapolation of the O(h²) element.
            let extrap = (4.0 * fine[i] - coarse[i]) / 3.0;
            let rel_x = (extrap - w).abs() / w;
            eprintln!(
                "stubby mode {}: analytic {:.3} Hz, FEM(300) {:.3} Hz, rel {rel:.2e}, \
                 extrapolated rel {rel_x:.2e}, above cutoff {}",
                i + 1,
                modes[i].frequency_hz(),
                fine[i] / (2.0 * PI),
                modes[i].above_cutoff()
            );
            assert!(rel < 1e-3, "mode {i}: rel {rel}");
            assert!(rel_x < 1e-8, "mode {i}: extrapolated rel {rel_x}");
        }
        // Shear matters here: the first frequency is well below Euler–Bernoulli's.
        let eb = (1.87510 / beam.length).powi(2)
            * (beam.bending_stiffness / beam.mass_per_length).sqrt();
        assert!(modes[0].omega() < 0.99 * eb);
    }

    #[test]
    fn modes_above_cutoff_match_finite_elements() {
        // A very short beam (L/r = 1.5) puts its higher modes above √(κGA/ρI).
        let beam = aluminium_rod(0.01, 0.015);
        let modes = beam.clamped_free_modes(4).unwrap();
        assert!(
            modes.iter().any(|m| m.above_cutoff()),
            "no mode above cutoff"
        );
        let coarse = fem_frequencies(&beam, 150, 4);
        let fine = fem_frequencies(&beam, 300, 4);
        for i in 0..4 {
            let extrap = (4.0 * fine[i] - coarse[i]) / 3.0;
            let rel = (extrap - modes[i].omega()).abs() / modes[i].omega();
            eprintln!(
                "very short beam mode {}: {:.1} Hz, above cutoff {}, rel {rel:.2e}",
                i + 1,
                modes[i].frequency_hz(),
                modes[i].above_cutoff()
            );
            assert!(rel < 1e-8, "mode {i}: rel {rel}");
        }
    }

    #[test]
    fn modes_are_mass_orthogonal() {
        let g = GaussLegendre::new(40).unwrap();
        for beam in [aluminium_rod(0.01, 0.05), aluminium_rod(0.01, 0.5)] {
            let modes = beam.clamped_free_modes(5).unwrap();
            let pts = g.composite(0.0, beam.length, 8);
            let inner = |a: &TimoshenkoMode, b: &TimoshenkoMode| -> f64 {
                pts.iter()
                    .map(|&(x, w)| {
                        let (va, vb) = (a.eval(x), b.eval(x));
                        w * (beam.mass_per_length * va.w * vb.w
                            + beam.rotary_inertia_per_length * va.psi * vb.psi)
                    })
                    .sum()
            };
            let stiff = |a: &TimoshenkoMode, b: &TimoshenkoMode| -> f64 {
                pts.iter()
                    .map(|&(x, w)| {
                        let (va, vb) = (a.eval(x), b.eval(x));
                        w * (beam.shear_stiffness * (va.dw - va.psi) * (vb.dw - vb.psi)
                            + beam.bending_stiffness * va.dpsi * vb.dpsi)
                    })
                    .sum()
            };
            for i in 0..5 {
                let mii = inner(&modes[i], &modes[i]);
                // Rayleigh quotient gives back ω².
                let rq = stiff(&modes[i], &modes[i]) / mii;
                assert!((rq.sqrt() - modes[i].omega()).abs() / modes[i].omega() < 1e-9);
                for j in 0..i {
                    let mjj = inner(&modes[j], &modes[j]);
                    let o = inner(&modes[i], &modes[j]) / (mii * mjj).sqrt();
                    assert!(o.abs() < 1e-8, "modes {i},{j}: {o:e}");
                }
            }
        }
    }

    #[test]
    fn rejects_bad_parameters_and_too_many_modes() {
        assert!(TimoshenkoBeam::new(-1.0, 1.0, 1.0, 0.0, 1.0).is_err());
        let b = aluminium_rod(0.01, 0.5);
        assert!(b.clamped_free_modes(MAX_BENDING_MODES + 1).is_err());
        assert!(b.clamped_free_modes(MAX_BENDING_MODES).is_ok());
    }
}
