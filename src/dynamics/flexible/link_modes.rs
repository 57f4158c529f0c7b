//! The assumed modes of one link as 3D fields (Korayem & Shafei, eqs. 2 and 5): for mode j the
//! displacement field r_ij(η) = (x_ij, y_ij, z_ij) and the section-rotation field
//! θ_ij(η) = (θx_ij, θy_ij, θz_ij), in the link frame (x along the undeformed link).
//!
//! Mode order inside a link: bending along y (in the plane the link's own joint drives),
//! bending along z, axial, torsional. Bending along y: y = W, θz = Ψ (Korayem & Shafei, eq. 4,
//! ∂v/∂η = θz + φz). Bending along z: z = W, θy = −Ψ (Korayem & Shafei, eq. 3, −∂w/∂η = θy + φy).
//! Axial: x = sin((2k−1)πη/2L). Torsion: θx = sin((2k−1)πη/2L).

use super::mobile_manipulator::{joint_twist, MobileManipulatorParams};
use super::rod::RodMode;
use super::section::SectionProperties;
use super::timoshenko::{BeamEnds, RootSupport, TimoshenkoBeam, TimoshenkoMode, TipBody};
use super::FlexError;
use nalgebra::{Matrix2, Vector3};

/// Numbers of assumed modes of one link, per kind (structural).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct ModeCounts {
    /// Bending modes with deflection along the link's y axis (the joint's own plane).
    pub bending_y: usize,
    /// Bending modes with deflection along the link's z axis (out of the joint's plane).
    pub bending_z: usize,
    /// Axial (tension–compression) modes.
    pub axial: usize,
    /// Torsional modes.
    pub torsion: usize,
}

impl ModeCounts {
    /// Total number of modes m_i of the link.
    pub fn total(&self) -> usize {
        self.bending_y + self.bending_z + self.axial + self.torsion
    }

    /// A rigid link (no modes).
    pub fn rigid() -> Self {
        Self::default()
    }
}

/// The bending mode shapes of the links.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum BendingBasis {
    /// Clamped-free modes of each link alone (Korayem & Shafei, eqs. 103–104): the paper's
    /// basis and the default.
    #[default]
    Paper,
    /// Modes of each link with the joints' and the outer links' inertia attached
    /// ([`loaded_ends`]): in the plane where the link's joint turns the root is a pin with
    /// the joint's armature, elsewhere a clamp; the tip carries everything outboard, as a
    /// rigid body (straight arm), condensed through the next joint where that joint turns.
    Loaded,
}

impl BendingBasis {
    /// Name in `robofmu flex` specs.
    pub fn name(self) -> &'static str {
        match self {
            BendingBasis::Paper => "paper",
            BendingBasis::Loaded => "loaded",
        }
    }

    /// Parses [`Self::name`].
    pub fn parse(s: &str) -> Result<Self, String> {
        match s.trim() {
            "paper" => Ok(BendingBasis::Paper),
            "loaded" => Ok(BendingBasis::Loaded),
            o => Err(format!("unknown bending basis '{o}' (paper, loaded)")),
        }
    }
}

/// The ends of link `i` (0-based) of `params` for its bending along y and along z, for
/// [`BendingBasis::Loaded`], in the straight arm (q = 0). The outboard (links i+1.. and the
/// tip mass, along the link's x axis) is a rigid body with mass M, first moment S and
/// rotary inertia J about link i's tip. Joint i+1 turns in link i's x-z plane when its
/// twist is non-zero (joint 2), else in the x-y plane. In the plane where it turns the
/// outboard is pinned through the armature J_a of joint i+1 (kinetic energy
/// ½(Mẇ² + 2Sẇα̇ + Jα̇²) + ½J_a(α̇ − Ψ̇)², α the outboard's rotation): eliminating α gives
/// the tip body [[M − S²/(J+J_a), SJ_a/(J+J_a)], [SJ_a/(J+J_a), JJ_a/(J+J_a)]]; elsewhere
/// it is [[M, S], [S, J]]. The root is a pin with joint i's armature along y (the joint's
/// own plane), a clamp along z.
pub fn loaded_ends(params: &MobileManipulatorParams, i: usize) -> Result<[BeamEnds; 2], FlexError> {
    let links = &params.links;
    let (mut m, mut s, mut j) = (params.tip_mass, 0.0, 0.0);
    // Walk inward from the tip mass: x is the distance from link i's tip.
    let mut x = links[i + 1..].iter().map(|l| l.length).sum::<f64>();
    s += m * x;
    j += m * x * x;
    for lp in links[i + 1..].iter().rev() {
        let mass_per_length = lp.density * lp.section.properties(lp.poisson_ratio)?.area;
        let (a, b) = (x - lp.length, x);
        m += mass_per_length * lp.length;
        s += mass_per_length * (b * b - a * a) / 2.0;
        j += mass_per_length * (b * b * b - a * a * a) / 3.0;
        x = a;
    }
    let locked = TipBody {
        mass: m,
        first_moment: s,
        rotary_inertia: j,
    };
    let pinned = match links.get(i + 1) {
        None => locked,
        Some(next) => {
            let ja = next.armature;
            let d = j + ja;
            TipBody {
                mass: m - s * s / d,
                first_moment: s * ja / d,
                rotary_inertia: j * ja / d,
            }
        }
    };
    let next_turns_in_z = joint_twist(i + 2) != 0.0;
    let (tip_y, tip_z) = if next_turns_in_z {
        (locked, pinned)
    } else {
        (pinned, locked)
    };
    // Rounding may leave S² a hair above M J in the condensed body.
    let clean = |t: TipBody| {
        let k = Matrix2::new(t.mass, t.first_moment, t.first_moment, t.rotary_inertia);
        if k.determinant() < 0.0 {
            TipBody {
                first_moment: t.first_moment.signum() * (t.mass * t.rotary_inertia).sqrt(),
                ..t
            }
        } else {
            t
        }
    };
    Ok([
        BeamEnds {
            root: RootSupport::Pinned {
                rotary_inertia: links[i].armature,
            },
            tip: clean(tip_y),
        },
        BeamEnds {
            root: RootSupport::Clamped,
            tip: clean(tip_z),
        },
    ])
}

/// Kind of one assumed mode.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ModeKind {
    BendingY,
    BendingZ,
    Axial,
    Torsion,
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Shape {
    Bending(TimoshenkoMode),
    Rod(RodMode),
}

/// One mode of a link.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LinkMode {
    kind: ModeKind,
    shape: Shape,
}

/// Fields of one mode at η (all in the link frame).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ModeSample {
    /// r_ij(η).
    pub r: Vector3<f64>,
    /// ∂r_ij/∂η.
    pub dr: Vector3<f64>,
    /// ∂²r_ij/∂η² (enters the Kelvin–Voigt term, Korayem & Shafei, eq. 46).
    pub d2r: Vector3<f64>,
    /// θ_ij(η).
    pub theta: Vector3<f64>,
    /// ∂θ_ij/∂η.
    pub dtheta: Vector3<f64>,
}

impl LinkMode {
    /// Kind of the mode.
    pub fn kind(&self) -> ModeKind {
        self.kind
    }

    /// Natural angular frequency of the mode (rad/s) for the link held as its basis assumes
    /// (clamped-free alone, or with the ends of [`loaded_ends`]).
    pub fn omega(&self) -> f64 {
        match self.shape {
            Shape::Bending(m) => m.omega(),
            Shape::Rod(m) => m.omega(),
        }
    }

    /// Natural frequency (Hz).
    pub fn frequency_hz(&self) -> f64 {
        self.omega() / (2.0 * std::f64::consts::PI)
    }

    /// The fields at η.
    pub fn sample(&self, eta: f64) -> ModeSample {
        let z = Vector3::zeros();
        match (self.kind, self.shape) {
            (ModeKind::BendingY, Shape::Bending(m)) => {
                let v = m.eval(eta);
                ModeSample {
                    r: Vector3::new(0.0, v.w, 0.0),
                    dr: Vector3::new(0.0, v.dw, 0.0),
                    d2r: Vector3::new(0.0, v.d2w, 0.0),
                    theta: Vector3::new(0.0, 0.0, v.psi),
                    dtheta: Vector3::new(0.0, 0.0, v.dpsi),
                }
            }
            (ModeKind::BendingZ, Shape::Bending(m)) => {
                let v = m.eval(eta);
                ModeSample {
                    r: Vector3::new(0.0, 0.0, v.w),
                    dr: Vector3::new(0.0, 0.0, v.dw),
                    d2r: Vector3::new(0.0, 0.0, v.d2w),
                    theta: Vector3::new(0.0, -v.psi, 0.0),
                    dtheta: Vector3::new(0.0, -v.dpsi, 0.0),
                }
            }
            (ModeKind::Axial, Shape::Rod(m)) => {
                let (u, du, d2u) = m.eval(eta);
                ModeSample {
                    r: Vector3::new(u, 0.0, 0.0),
                    dr: Vector3::new(du, 0.0, 0.0),
                    d2r: Vector3::new(d2u, 0.0, 0.0),
                    theta: z,
                    dtheta: z,
                }
            }
            (ModeKind::Torsion, Shape::Rod(m)) => {
                let (t, dt, _) = m.eval(eta);
                ModeSample {
                    r: z,
                    dr: z,
                    d2r: z,
                    theta: Vector3::new(t, 0.0, 0.0),
                    dtheta: Vector3::new(dt, 0.0, 0.0),
                }
            }
            // Constructed only in the pairs above.
            _ => ModeSample {
                r: z,
                dr: z,
                d2r: z,
                theta: z,
                dtheta: z,
            },
        }
    }
}

/// Computes the modes of a uniform link: Timoshenko clamped-free bending modes in each
/// transverse direction and rod/shaft modes, from E, G = E/(2(1+ν)), κ, ρ, section, L.
pub fn link_modes(
    counts: ModeCounts,
    youngs_modulus: f64,
    shear_modulus: f64,
    density: f64,
    section: &SectionProperties,
    length: f64,
) -> Result<Vec<LinkMode>, FlexError> {
    link_modes_held(
        counts,
        youngs_modulus,
        shear_modulus,
        density,
        section,
        length,
        None,
    )
}

/// [`link_modes`] with the bending modes along y and z of the beam held by `ends`
/// ([`TimoshenkoBeam::loaded_modes`]); `None`: clamped-free.
pub fn link_modes_held(
    counts: ModeCounts,
    youngs_modulus: f64,
    shear_modulus: f64,
    density: f64,
    section: &SectionProperties,
    length: f64,
    ends: Option<&[BeamEnds; 2]>,
) -> Result<Vec<LinkMode>, FlexError> {
    let bending = |beam: &TimoshenkoBeam, count: usize, dir: usize| match ends {
        None => beam.clamped_free_modes(count),
        Some(e) => beam.loaded_modes(count, &e[dir]),
    };
    let mut out = Vec::with_capacity(counts.total());
    let kga = section.shear_factor * shear_modulus * section.area;
    let rho_a = density * section.area;
    if counts.bending_y > 0 {
        // Deflection along y bends about z: EI_z, rotary inertia ρI_z.
        let beam = TimoshenkoBeam::new(
            youngs_modulus * section.iz,
            kga,
            rho_a,
            density * section.iz,
            length,
        )?;
        for m in bending(&beam, counts.bending_y, 0)? {
            out.push(LinkMode {
                kind: ModeKind::BendingY,
                shape: Shape::Bending(m),
            });
        }
    }
    if counts.bending_z > 0 {
        let beam = TimoshenkoBeam::new(
            youngs_modulus * section.iy,
            kga,
            rho_a,
            density * section.iy,
            length,
        )?;
        for m in bending(&beam, counts.bending_z, 1)? {
            out.push(LinkMode {
                kind: ModeKind::BendingZ,
                shape: Shape::Bending(m),
            });
        }
    }
    for k in 1..=counts.axial {
        out.push(LinkMode {
            kind: ModeKind::Axial,
            shape: Shape::Rod(RodMode::new(
                k,
                length,
                youngs_modulus * section.area,
                rho_a,
            )?),
        });
    }
    for k in 1..=counts.torsion {
        out.push(LinkMode {
            kind: ModeKind::Torsion,
            shape: Shape::Rod(RodMode::new(
                k,
                length,
                shear_modulus * section.torsion_constant,
                density * section.polar,
            )?),
        });
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::flexible::section::SectionShape;

    #[test]
    fn fields_follow_the_seed_sign_conventions() {
        let sec = SectionShape::Rectangle {
            width: 0.02,
            height: 0.01,
        }
        .properties(0.3)
        .unwrap();
        let counts = ModeCounts {
            bending_y: 1,
            bending_z: 1,
            axial: 1,
            torsion: 1,
        };
        let modes = link_modes(counts, 70e9, 70e9 / 2.6, 2700.0, &sec, 0.5).unwrap();
        assert_eq!(modes.len(), 4);
        let eta = 0.3;
        let (y, z) = (modes[0].sample(eta), modes[1].sample(eta));
        // L/h = 25..50: the rotation follows the slope up to the shear angle, θz ≈ ∂y/∂η and
        // θy ≈ −∂z/∂η (1.2e-3 and 3e-4 relative here).
        assert!((y.theta.z - y.dr.y).abs() < 3e-3 * y.dr.y.abs());
        assert!((z.theta.y + z.dr.z).abs() < 1e-3 * z.dr.z.abs());
        assert!((z.theta.y + z.dr.z).abs() < (y.theta.z - y.dr.y).abs());
        // The stiffer direction (width along y) vibrates faster in y.
        assert!(modes[0].omega() > 1.9 * modes[1].omega());
        let a = modes[2].sample(0.5);
        assert!((a.r.x - 1.0).abs() < 1e-15 && a.theta.norm() == 0.0);
        let t = modes[3].sample(0.5);
        assert!((t.theta.x - 1.0).abs() < 1e-15 && t.r.norm() == 0.0);
    }
}
