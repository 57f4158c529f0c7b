//! Mode integrals of one link (Korayem & Shafei, eqs. 12, 23–33, 41, 46), by composite
//! Gauss–Legendre quadrature, computed once at construction.
//!
//! Mass distribution μ(η) = ρA plus, on the last link, the tip point mass m_tip δ(η − L):
//! every μ-weighted integral gets m_tip f(L). Section rotary inertia per unit length
//! J = ρ diag(I_p, I_y, I_z) (link frame). Beyond Korayem & Shafei (who keep only C7, the relative
//! rotary inertia) we also integrate J0 = ∫J dη and Jθ_j = ∫J θ_j dη, so that the kinetic
//! energy of a section is ½(ω_i + θ̇)ᵀ J (ω_i + θ̇) (see mobile_manipulator.rs).

// Numeric kernels index several parallel arrays with the same mode index.
#![allow(clippy::needless_range_loop)]

use super::link_modes::{LinkMode, ModeSample};
use super::quadrature::GaussLegendre;
use super::section::SectionProperties;
use super::FlexError;
use nalgebra::{DMatrix, Matrix3, Vector3};

/// Skew-symmetric matrix ã with ã b = a × b.
pub fn skew(a: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -a.z, a.y, a.z, 0.0, -a.x, -a.y, a.x, 0.0)
}

/// Material, section, damping and mass data needed for the integrals of one link.
#[derive(Clone, Copy, Debug)]
pub struct LinkIntegralInput<'a> {
    pub modes: &'a [LinkMode],
    pub section: &'a SectionProperties,
    pub youngs_modulus: f64,
    pub shear_modulus: f64,
    pub density: f64,
    pub length: f64,
    /// Point mass at η = L (0 except on the last link).
    pub tip_mass: f64,
    /// Air damping γ (N·s/m²), Korayem & Shafei, eq. (44).
    pub air_damping: f64,
    /// Kelvin–Voigt coefficient K_v (Pa·s), Korayem & Shafei, eq. (44).
    pub kelvin_voigt: f64,
}

/// The integrals of one link. Indices j, k run over the link's modes; pair arrays are stored
/// row-major at `j * m + k`.
#[derive(Clone, Debug)]
pub struct LinkIntegrals {
    /// Number of modes m_i.
    pub m: usize,
    /// B0 = ∫μ dη (eq. 12), kg.
    pub mass: f64,
    /// ∫μ η dη (so that C2 = skew((this, 0, 0)), eq. 24), kg·m.
    pub first_moment: f64,
    /// C1_j = ∫μ r_j (eq. 23).
    pub c1: Vec<Vector3<f64>>,
    /// C3_jk = ∫μ r_j·r_k (eq. 25).
    pub c3: DMatrix<f64>,
    /// C4_jk = ∫μ r_j × r_k (eq. 26).
    pub c4: Vec<Vector3<f64>>,
    /// C5 = ∫μ η̃ᵀη̃ (eq. 27).
    pub c5: Matrix3<f64>,
    /// C6_j = ∫μ η̃ᵀ r̃_j (eq. 28).
    pub c6: Vec<Matrix3<f64>>,
    /// C7_jk = ∫θ_jᵀ J θ_k (eq. 29).
    pub c7: DMatrix<f64>,
    /// C8_j = ∫μ η × r_j (eq. 30).
    pub c8: Vec<Vector3<f64>>,
    /// C9_jk = ∫μ r̃_jᵀ r̃_k (eq. 31).
    pub c9: Vec<Matrix3<f64>>,
    /// J0 = ∫J dη (rigid rotary inertia of the sections).
    pub j0: Matrix3<f64>,
    /// Jθ_j = ∫J θ_j dη.
    pub j_theta: Vec<Vector3<f64>>,
    /// K_jk (eq. 41), strain energy ½ δᵀKδ.
    pub stiffness: DMatrix<f64>,
    /// D_jk (eq. 46), dissipation function ½ δ̇ᵀDδ̇.
    pub damping: DMatrix<f64>,
    /// r_j(L).
    pub tip_r: Vec<Vector3<f64>>,
    /// θ_j(L).
    pub tip_theta: Vec<Vector3<f64>>,
}

/// Default quadrature: 4 panels of 24 Gauss points (exact to round-off for the modes
/// allowed, see the convergence test).
pub const DEFAULT_PANELS: usize = 4;
pub const DEFAULT_POINTS: usize = 24;

impl LinkIntegrals {
    /// Computes all integrals with the default quadrature.
    pub fn new(input: &LinkIntegralInput) -> Result<Self, FlexError> {
        Self::with_quadrature(input, DEFAULT_POINTS, DEFAULT_PANELS)
    }

    /// Computes all integrals with `points` Gauss points on each of `panels` panels.
    pub fn with_quadrature(
        input: &LinkIntegralInput,
        points: usize,
        panels: usize,
    ) -> Result<Self, FlexError> {
        let m = input.modes.len();
        let rule = GaussLegendre::new(points)?;
        let nodes = rule.composite(0.0, input.length, panels);
        let sec = input.section;
        let rho_a = input.density * sec.area;
        let jdiag = Vector3::new(sec.polar, sec.iy, sec.iz) * input.density;
        let kga = sec.shear_factor * input.shear_modulus * sec.area;
        let (ei_y, ei_z) = (input.youngs_modulus * sec.iy, input.youngs_modulus * sec.iz);
        let ea = input.youngs_modulus * sec.area;
        let gj = input.shear_modulus * sec.torsion_constant;
        let retardation = input.kelvin_voigt / input.youngs_modulus;

        let mut out = Self {
            m,
            mass: 0.0,
            first_moment: 0.0,
            c1: vec![Vector3::zeros(); m],
            c3: DMatrix::zeros(m, m),
            c4: vec![Vector3::zeros(); m * m],
            c5: Matrix3::zeros(),
            c6: vec![Matrix3::zeros(); m],
            c7: DMatrix::zeros(m, m),
            c8: vec![Vector3::zeros(); m],
            c9: vec![Matrix3::zeros(); m * m],
            j0: Matrix3::from_diagonal(&(jdiag * input.length)),
            j_theta: vec![Vector3::zeros(); m],
            stiffness: DMatrix::zeros(m, m),
            damping: DMatrix::zeros(m, m),
            tip_r: Vec::with_capacity(m),
            tip_theta: Vec::with_capacity(m),
        };
        let mut samples: Vec<ModeSample> = Vec::with_capacity(m);

        // μ-weighted part, shared by the distributed mass and the tip point mass.
        let add_mass_terms = |out: &mut Self, eta: f64, wmu: f64, s: &[ModeSample]| {
            let ev = Vector3::new(eta, 0.0, 0.0);
            let et = skew(&ev);
            out.mass += wmu;
            out.first_moment += wmu * eta;
            out.c5 += et.transpose() * et * wmu;
            for j in 0..m {
                let rj = s[j].r;
                let rt = skew(&rj);
                out.c1[j] += rj * wmu;
                out.c6[j] += et.transpose() * rt * wmu;
                out.c8[j] += ev.cross(&rj) * wmu;
                for k in 0..m {
                    let rk = s[k].r;
                    out.c3[(j, k)] += wmu * rj.dot(&rk);
                    out.c4[j * m + k] += rj.cross(&rk) * wmu;
                    out.c9[j * m + k] += rt.transpose() * skew(&rk) * wmu;
                }
            }
        };

        for &(eta, w) in &nodes {
            samples.clear();
            samples.extend(input.modes.iter().map(|md| md.sample(eta)));
            add_mass_terms(&mut out, eta, w * rho_a, &samples);
            for j in 0..m {
                let sj = &samples[j];
                out.j_theta[j] += jdiag.component_mul(&sj.theta) * w;
                // Shear angles: φz = y' − θz (eq. 4), φy = −z' − θy (eq. 3).
                let (phz_j, phy_j) = (sj.dr.y - sj.theta.z, -sj.dr.z - sj.theta.y);
                for k in 0..m {
                    let sk = &samples[k];
                    let (phz_k, phy_k) = (sk.dr.y - sk.theta.z, -sk.dr.z - sk.theta.y);
                    out.c7[(j, k)] += w * sj.theta.dot(&jdiag.component_mul(&sk.theta));
                    // Axial strain u′ and twist rate θx′ (strain energy EA u′² + GJ θx′²).
                    let axial_twist = ea * sj.dr.x * sk.dr.x + gj * sj.dtheta.x * sk.dtheta.x;
                    // eq. (41)
                    out.stiffness[(j, k)] += w
                        * (kga * (phy_j * phy_k + phz_j * phz_k)
                            + ei_y * sj.dtheta.y * sk.dtheta.y
                            + ei_z * sj.dtheta.z * sk.dtheta.z
                            + axial_twist);
                    // eq. (46), bending; the same Kelvin–Voigt law σ = Eε + K_v ε̇ on the
                    // axial strain and (with the same retardation time K_v/E) on the twist,
                    // which Korayem & Shafei have no modes for: D = (K_v/E)·K on those modes.
                    out.damping[(j, k)] += w
                        * (input.air_damping * (sj.r.y * sk.r.y + sj.r.z * sk.r.z)
                            + input.kelvin_voigt
                                * (sec.iz * sj.d2r.y * sk.d2r.y + sec.iy * sj.d2r.z * sk.d2r.z)
                            + retardation * axial_twist);
                }
            }
        }
        samples.clear();
        samples.extend(input.modes.iter().map(|md| md.sample(input.length)));
        if input.tip_mass > 0.0 {
            add_mass_terms(&mut out, input.length, input.tip_mass, &samples);
        }
        for s in &samples {
            out.tip_r.push(s.r);
            out.tip_theta.push(s.theta);
        }
        // Symmetrise what is symmetric by construction (removes round-off asymmetry).
        out.c3 = (&out.c3 + out.c3.transpose()) * 0.5;
        out.c7 = (&out.c7 + out.c7.transpose()) * 0.5;
        out.stiffness = (&out.stiffness + out.stiffness.transpose()) * 0.5;
        out.damping = (&out.damping + out.damping.transpose()) * 0.5;
        let finite = out.c3.iter().all(|v| v.is_finite())
            && out.stiffness.iter().all(|v| v.is_finite())
            && out.damping.iter().all(|v| v.is_finite());
        if !finite {
            return Err(FlexError::NonFinite(
                "mode integrals are not finite (mode shapes overflowed)".into(),
            ));
        }
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::flexible::link_modes::{link_modes, ModeCounts, ModeKind};
    use crate::dynamics::flexible::section::SectionShape;
    use std::f64::consts::PI;

    fn setup(counts: ModeCounts, tip: f64) -> (Vec<LinkMode>, SectionProperties) {
        let sec = SectionShape::SolidCircle { radius: 0.01 }
            .properties(0.33)
            .unwrap();
        let e = 70e9;
        let modes = link_modes(counts, e, e / 2.66, 2700.0, &sec, 0.5).unwrap();
        let _ = tip;
        (modes, sec)
    }

    fn input<'a>(
        modes: &'a [LinkMode],
        sec: &'a SectionProperties,
        tip: f64,
    ) -> LinkIntegralInput<'a> {
        LinkIntegralInput {
            modes,
            section: sec,
            youngs_modulus: 70e9,
            shear_modulus: 70e9 / 2.66,
            density: 2700.0,
            length: 0.5,
            tip_mass: tip,
            air_damping: 0.025,
            kelvin_voigt: 125.0,
        }
    }

    const ALL: ModeCounts = ModeCounts {
        bending_y: 3,
        bending_z: 2,
        axial: 2,
        torsion: 2,
    };

    #[test]
    fn analytic_values_and_modal_stiffness() {
        let (modes, sec) = setup(ALL, 0.0);
        let li = LinkIntegrals::new(&input(&modes, &sec, 0.0)).unwrap();
        let rho_a = 2700.0 * sec.area;
        let l = 0.5;
        assert!((li.mass - rho_a * l).abs() < 1e-14);
        assert!((li.first_moment - rho_a * l * l / 2.0).abs() < 1e-14);
        assert!((li.c5[(1, 1)] - rho_a * l.powi(3) / 3.0).abs() < 1e-14);
        assert!(li.c5[(0, 0)].abs() < 1e-15);
        // Axial mode 1: ∫ρA sin(πη/2L) = ρA 2L/π.
        assert!((li.c1[5].x - rho_a * 2.0 * l / PI).abs() < 1e-14);
        // For exact modes of the free link, K_jj = ω_j² (C3_jj + C7_jj) and the cross terms
        // of the same kind vanish (orthogonality), mass and stiffness alike.
        for j in 0..li.m {
            let mjj = li.c3[(j, j)] + li.c7[(j, j)];
            let w2 = modes[j].omega().powi(2);
            assert!(
                (li.stiffness[(j, j)] - w2 * mjj).abs() < 1e-9 * w2 * mjj,
                "mode {j}"
            );
            for k in 0..li.m {
                if k != j && modes[k].kind() == modes[j].kind() {
                    let mkk = li.c3[(k, k)] + li.c7[(k, k)];
                    let o = (li.c3[(j, k)] + li.c7[(j, k)]) / (mjj * mkk).sqrt();
                    assert!(o.abs() < 1e-9, "mass orthogonality {j},{k}: {o:e}");
                    let kk =
                        li.stiffness[(j, k)] / (li.stiffness[(j, j)] * li.stiffness[(k, k)]).sqrt();
                    assert!(kk.abs() < 1e-9, "stiffness orthogonality {j},{k}");
                }
            }
        }
    }

    #[test]
    fn axial_and_torsional_modes_get_the_kelvin_voigt_law_of_the_material() {
        // σ = Eε + K_v ε̇ on u′ and (with τ = K_v/E) on θx′: D = (K_v/E)·K exactly on those
        // modes (no air damping: they do not move the section sideways), and no coupling
        // to the bending modes.
        let (modes, sec) = setup(ALL, 0.0);
        let inp = input(&modes, &sec, 0.0);
        let li = LinkIntegrals::new(&inp).unwrap();
        let tau = inp.kelvin_voigt / inp.youngs_modulus;
        let slow = |k: ModeKind| matches!(k, ModeKind::Axial | ModeKind::Torsion);
        let mut checked = 0;
        for j in (0..li.m).filter(|&j| slow(modes[j].kind())) {
            for k in 0..li.m {
                let expect = if slow(modes[k].kind()) {
                    tau * li.stiffness[(j, k)]
                } else {
                    0.0
                };
                let scale = tau * li.stiffness[(j, j)];
                assert!(
                    (li.damping[(j, k)] - expect).abs() <= 1e-12 * scale,
                    "D[{j},{k}] = {:e}, expected {expect:e}",
                    li.damping[(j, k)]
                );
                checked += 1;
            }
        }
        assert_eq!(checked, 4 * li.m);
        // ζ = τω/2 of the first axial mode, for the record.
        let ax = (0..li.m)
            .find(|&j| modes[j].kind() == ModeKind::Axial)
            .unwrap();
        eprintln!(
            "first axial mode {:.0} Hz: Kelvin-Voigt damping ratio {:.2e} at K_v = {}",
            modes[ax].omega() / (2.0 * PI),
            tau * modes[ax].omega() / 2.0,
            inp.kelvin_voigt
        );
    }

    #[test]
    fn default_quadrature_is_converged() {
        let (modes, sec) = setup(
            ModeCounts {
                bending_y: 6,
                bending_z: 1,
                axial: 1,
                torsion: 1,
            },
            0.2,
        );
        let inp = input(&modes, &sec, 0.2);
        let a = LinkIntegrals::new(&inp).unwrap();
        let b = LinkIntegrals::with_quadrature(&inp, 48, 8).unwrap();
        let rel = |x: &DMatrix<f64>, y: &DMatrix<f64>| (x - y).norm() / y.norm();
        eprintln!(
            "quadrature convergence: c3 {:e} K {:e} D {:e}",
            rel(&a.c3, &b.c3),
            rel(&a.stiffness, &b.stiffness),
            rel(&a.damping, &b.damping)
        );
        assert!(rel(&a.c3, &b.c3) < 2e-11);
        assert!(rel(&a.stiffness, &b.stiffness) < 2e-11);
        assert!(rel(&a.damping, &b.damping) < 2e-11);
        let scale = b.c8.iter().map(|v| v.norm()).fold(0.0, f64::max);
        for j in 0..a.m {
            assert!((a.c8[j] - b.c8[j]).norm() <= 2e-11 * scale);
        }
    }

    #[test]
    fn tip_mass_adds_point_terms() {
        let (modes, sec) = setup(ALL, 0.2);
        let a = LinkIntegrals::new(&input(&modes, &sec, 0.0)).unwrap();
        let b = LinkIntegrals::new(&input(&modes, &sec, 0.2)).unwrap();
        assert!((b.mass - a.mass - 0.2).abs() < 1e-14);
        assert!((b.c5[(2, 2)] - a.c5[(2, 2)] - 0.2 * 0.25).abs() < 1e-14);
        // Unit tip deflection of bending mode 0: C3_00 gains m_tip·1².
        assert!((b.c3[(0, 0)] - a.c3[(0, 0)] - 0.2).abs() < 1e-12);
        // Stiffness and damping do not depend on the tip mass.
        assert_eq!(a.stiffness, b.stiffness);
    }

    #[test]
    fn vector_integrals_are_consistent_with_each_other() {
        // η̃ᵀ r̃ = (η·r) I − r ηᵀ, whose antisymmetric part is −½ skew(η × r).
        let (modes, sec) = setup(ALL, 0.2);
        let li = LinkIntegrals::new(&input(&modes, &sec, 0.2)).unwrap();
        for j in 0..li.m {
            let c6 = li.c6[j];
            let anti = (c6 - c6.transpose()) * 0.5;
            let v = Vector3::new(anti[(2, 1)], anti[(0, 2)], anti[(1, 0)]);
            assert!((v + li.c8[j] * 0.5).norm() <= 1e-12 * (1.0 + li.c8[j].norm()));
            // C4_jj = 0, C4_jk = −C4_kj.
            assert!(li.c4[j * li.m + j].norm() < 1e-15);
            for k in 0..li.m {
                assert!((li.c4[j * li.m + k] + li.c4[k * li.m + j]).norm() < 1e-15);
                assert!((li.c9[j * li.m + k] - li.c9[k * li.m + j].transpose()).norm() < 1e-14);
            }
        }
    }
}
