//! Cross-section properties of a straight link: area, second moments, torsion constant and
//! Cowper's shear correction factor (G. R. Cowper, "The shear coefficient in Timoshenko's beam
//! theory", J. Appl. Mech. 33, 1966, Table 1).
//!
//! Link frame convention (Korayem & Shafei): x along the link, y and z transverse. `iy = ∫ z² dA`
//! governs bending with deflection along z, `iz = ∫ y² dA` bending with deflection along y.

use super::{require_positive, FlexError};
use std::f64::consts::PI;

/// Shape of a uniform cross-section.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SectionShape {
    /// Solid circle of the given radius (m).
    SolidCircle { radius: f64 },
    /// Hollow circular tube, outer and inner radius (m), inner < outer.
    HollowTube {
        outer_radius: f64,
        inner_radius: f64,
    },
    /// Solid rectangle: `width` along the link's y axis, `height` along z (m).
    Rectangle { width: f64, height: f64 },
}

/// Geometric section properties (SI).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SectionProperties {
    /// Area A (m²).
    pub area: f64,
    /// ∫ z² dA (m⁴): bending about y (deflection along z).
    pub iy: f64,
    /// ∫ y² dA (m⁴): bending about z (deflection along y).
    pub iz: f64,
    /// Polar second moment I_p = I_y + I_z (m⁴): the rotary inertia about the axis is ρ I_p.
    pub polar: f64,
    /// Saint-Venant torsion constant J (m⁴): torsional stiffness is G J.
    pub torsion_constant: f64,
    /// Cowper's shear correction factor κ (same for both transverse directions for these
    /// shapes).
    pub shear_factor: f64,
}

impl SectionShape {
    /// Properties for Poisson ratio `nu` (needed by Cowper's κ).
    pub fn properties(&self, nu: f64) -> Result<SectionProperties, FlexError> {
        if !(nu.is_finite() && nu > -1.0 && nu < 0.5) {
            return Err(FlexError::InvalidParameter(format!(
                "poisson ratio nu = {nu} must lie in (-1, 0.5)"
            )));
        }
        match *self {
            SectionShape::SolidCircle { radius } => {
                require_positive("section.radius", radius)?;
                let r2 = radius * radius;
                let i = PI * r2 * r2 / 4.0;
                Ok(SectionProperties {
                    area: PI * r2,
                    iy: i,
                    iz: i,
                    polar: 2.0 * i,
                    torsion_constant: 2.0 * i,
                    // Cowper, solid circle.
                    shear_factor: 6.0 * (1.0 + nu) / (7.0 + 6.0 * nu),
                })
            }
            SectionShape::HollowTube {
                outer_radius,
                inner_radius,
            } => {
                require_positive("section.outer_radius", outer_radius)?;
                require_positive("section.inner_radius", inner_radius)?;
                if inner_radius >= outer_radius {
                    return Err(FlexError::InvalidParameter(format!(
                        "section.inner_radius = {inner_radius} must be < section.outer_radius = {outer_radius}"
                    )));
                }
                let (ro2, ri2) = (outer_radius * outer_radius, inner_radius * inner_radius);
                let i = PI * (ro2 * ro2 - ri2 * ri2) / 4.0;
                let m2 = ri2 / ro2;
                let q = (1.0 + m2) * (1.0 + m2);
                Ok(SectionProperties {
                    area: PI * (ro2 - ri2),
                    iy: i,
                    iz: i,
                    polar: 2.0 * i,
                    torsion_constant: 2.0 * i,
                    // Cowper, hollow circle, m = r_i / r_o.
                    shear_factor: 6.0 * (1.0 + nu) * q
                        / ((7.0 + 6.0 * nu) * q + (20.0 + 12.0 * nu) * m2),
                })
            }
            SectionShape::Rectangle { width, height } => {
                require_positive("section.width", width)?;
                require_positive("section.height", height)?;
                let iy = width * height.powi(3) / 12.0;
                let iz = height * width.powi(3) / 12.0;
                Ok(SectionProperties {
                    area: width * height,
                    iy,
                    iz,
                    polar: iy + iz,
                    torsion_constant: rectangle_torsion_constant(width, height),
                    // Cowper, rectangle (independent of the aspect ratio).
                    shear_factor: 10.0 * (1.0 + nu) / (12.0 + 11.0 * nu),
                })
            }
        }
    }
}

/// Saint-Venant torsion constant of a solid rectangle from the exact series
/// J = a c³/3 [1 − (192/π⁵)(c/a) Σ_{n odd} tanh(nπa/(2c))/n⁵], a ≥ c.
fn rectangle_torsion_constant(width: f64, height: f64) -> f64 {
    let (a, c) = if width >= height {
        (width, height)
    } else {
        (height, width)
    };
    let mut sum = 0.0;
    let mut n = 1.0_f64;
    while n < 200.0 {
        sum += (n * PI * a / (2.0 * c)).tanh() / n.powi(5);
        n += 2.0;
    }
    a * c.powi(3) / 3.0 * (1.0 - 192.0 / PI.powi(5) * (c / a) * sum)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn circle_matches_closed_forms() {
        let p = SectionShape::SolidCircle { radius: 0.01 }
            .properties(0.33)
            .unwrap();
        assert!((p.area - PI * 1e-4).abs() < 1e-18);
        assert!((p.iy - PI * 1e-8 / 4.0).abs() < 1e-22);
        assert!((p.shear_factor - 6.0 * 1.33 / (7.0 + 1.98)).abs() < 1e-15);
    }

    #[test]
    fn thin_tube_tends_to_cowper_thin_wall_limit() {
        // Cowper: thin-walled tube (m → 1) gives κ = 2(1+ν)/(4+3ν).
        let nu = 0.3;
        let p = SectionShape::HollowTube {
            outer_radius: 1.0,
            inner_radius: 0.99999,
        }
        .properties(nu)
        .unwrap();
        assert!((p.shear_factor - 2.0 * (1.0 + nu) / (4.0 + 3.0 * nu)).abs() < 1e-6);
        // m → 0 gives the solid circle.
        let p0 = SectionShape::HollowTube {
            outer_radius: 1.0,
            inner_radius: 1e-6,
        }
        .properties(nu)
        .unwrap();
        assert!((p0.shear_factor - 6.0 * (1.0 + nu) / (7.0 + 6.0 * nu)).abs() < 1e-10);
    }

    #[test]
    fn square_torsion_constant_matches_known_coefficient() {
        // Square: J = 0.140577 a⁴ (Timoshenko & Goodier); thin strip: J → a c³/3.
        let j = rectangle_torsion_constant(1.0, 1.0);
        assert!((j - 0.140577).abs() < 1e-6, "J = {j}");
        let thin = rectangle_torsion_constant(1.0, 0.001);
        let lim = 1.0 * 1e-9 / 3.0 * (1.0 - 0.630 * 0.001);
        assert!((thin - lim).abs() / lim < 1e-4);
    }

    #[test]
    fn rejects_bad_values() {
        assert!(SectionShape::SolidCircle { radius: -1.0 }
            .properties(0.3)
            .is_err());
        assert!(SectionShape::SolidCircle { radius: 1.0 }
            .properties(0.6)
            .is_err());
        let e = SectionShape::HollowTube {
            outer_radius: 1.0,
            inner_radius: 2.0,
        }
        .properties(0.3)
        .unwrap_err();
        assert!(format!("{e}").contains("inner_radius"));
    }
}
