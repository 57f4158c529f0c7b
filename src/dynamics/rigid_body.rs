//! Rigid transforms (`Frame`) and rigid-body mass properties (`RigidBody`): the building
//! blocks of the serial-chain dynamics in `crate::dynamics::serial_chain`.
//!
//! Conventions: a `Frame` is the pose of a child frame in a parent frame, i.e. the
//! homogeneous transform `[rot pos; 0 1]` that maps child coordinates to parent
//! coordinates (`p_parent = rot · p_child + pos`).

use crate::dynamics::spatial::{cst, Real};
use nalgebra::{Matrix3, Matrix4, SymmetricEigen, Vector3};
use std::fmt;
use std::ops::Mul;

/// Convention of a Denavit–Hartenberg table.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DhConvention {
    /// Standard (distal) DH: `A_i = Rot_z(θ_i)·Trans_z(d_i)·Trans_x(a_i)·Rot_x(α_i)`;
    /// joint i moves frame i about the axis `z_{i−1}` of the previous frame.
    Standard,
    /// Modified (proximal, Craig) DH: `T_i = Rot_x(α_{i−1})·Trans_x(a_{i−1})·Rot_z(θ_i)·Trans_z(d_i)`;
    /// joint i moves frame i about its own axis `z_i`. Row i of such a table stores
    /// `α_{i−1}` and `a_{i−1}` together with `d_i` and `θ_i`.
    Modified,
}

/// Cross-product matrix: `skew(v) · w = v × w`.
#[inline]
pub fn skew(v: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -v.z, v.y, v.z, 0.0, -v.x, -v.y, v.x, 0.0)
}

/// Inverse of `skew`: the vector of the skew-symmetric part of `m`.
#[inline]
pub fn vee(m: &Matrix3<f64>) -> Vector3<f64> {
    Vector3::new(
        0.5 * (m[(2, 1)] - m[(1, 2)]),
        0.5 * (m[(0, 2)] - m[(2, 0)]),
        0.5 * (m[(1, 0)] - m[(0, 1)]),
    )
}

/// Rotation about x by `angle` (rad).
#[inline]
pub fn rot_x(angle: f64) -> Matrix3<f64> {
    let (s, c) = angle.sin_cos();
    Matrix3::new(1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c)
}

/// Rotation about z by `angle` (rad).
#[inline]
pub fn rot_z(angle: f64) -> Matrix3<f64> {
    let (s, c) = angle.sin_cos();
    Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0)
}

/// A rigid (homogeneous) transform: pose of a child frame in a parent frame.
/// Generic in the scalar so that poses can carry dual numbers (exact derivatives).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Frame<T: Real = f64> {
    /// Rotation: columns are the child axes in parent coordinates.
    pub rot: Matrix3<T>,
    /// Position of the child origin in parent coordinates (m).
    pub pos: Vector3<T>,
}

impl<T: Real> Default for Frame<T> {
    fn default() -> Self {
        Self::identity()
    }
}

impl<T: Real> Frame<T> {
    /// The identity transform.
    #[inline]
    pub fn identity() -> Self {
        Self {
            rot: Matrix3::identity(),
            pos: Vector3::zeros(),
        }
    }

    /// A transform from its parts (not validated; see `rotation_error`).
    #[inline]
    pub fn new(rot: Matrix3<T>, pos: Vector3<T>) -> Self {
        Self { rot, pos }
    }

    /// Child coordinates of a point → parent coordinates.
    #[inline]
    pub fn transform_point(&self, p: &Vector3<T>) -> Vector3<T> {
        self.rot * p + self.pos
    }
}

impl Frame {
    /// The same transform over the scalar `T` (a constant for dual numbers).
    #[inline]
    pub fn cast<T: Real>(&self) -> Frame<T> {
        Frame {
            rot: self.rot.map(cst::<T>),
            pos: self.pos.map(cst::<T>),
        }
    }

    /// A pure translation.
    #[inline]
    pub fn translation(pos: Vector3<f64>) -> Self {
        Self {
            rot: Matrix3::identity(),
            pos,
        }
    }

    /// A pure rotation.
    #[inline]
    pub fn rotation(rot: Matrix3<f64>) -> Self {
        Self {
            rot,
            pos: Vector3::zeros(),
        }
    }

    /// The DH transform of one table row, closed form of
    /// standard `Rot_z(θ)·Trans_z(d)·Trans_x(a)·Rot_x(α)` or
    /// modified `Rot_x(α)·Trans_x(a)·Rot_z(θ)·Trans_z(d)` (there α, a are α_{i−1}, a_{i−1}).
    /// Angles in rad, lengths in m.
    pub fn dh(convention: DhConvention, alpha: f64, a: f64, d: f64, theta: f64) -> Self {
        let (sa, ca) = alpha.sin_cos();
        let (st, ct) = theta.sin_cos();
        match convention {
            DhConvention::Standard => Self {
                rot: Matrix3::new(ct, -st * ca, st * sa, st, ct * ca, -ct * sa, 0.0, sa, ca),
                pos: Vector3::new(a * ct, a * st, d),
            },
            DhConvention::Modified => Self {
                rot: Matrix3::new(ct, -st, 0.0, st * ca, ct * ca, -sa, st * sa, ct * sa, ca),
                pos: Vector3::new(a, -sa * d, ca * d),
            },
        }
    }

    /// The inverse transform (parent in child).
    #[inline]
    pub fn inverse(&self) -> Self {
        let rt = self.rot.transpose();
        Self {
            pos: -(rt * self.pos),
            rot: rt,
        }
    }

    /// Child coordinates of a free vector → parent coordinates (rotation only).
    #[inline]
    pub fn transform_vector(&self, v: &Vector3<f64>) -> Vector3<f64> {
        self.rot * v
    }

    /// The 4×4 homogeneous matrix `[rot pos; 0 0 0 1]`.
    pub fn to_homogeneous(&self) -> Matrix4<f64> {
        let mut m = Matrix4::identity();
        m.fixed_view_mut::<3, 3>(0, 0).copy_from(&self.rot);
        m.fixed_view_mut::<3, 1>(0, 3).copy_from(&self.pos);
        m
    }

    /// How far `rot` is from a proper rotation: max |(rotᵀ·rot − I)_jk| + |det(rot) − 1|
    /// (infinite when an entry is not finite). Zero for an exact rotation.
    pub fn rotation_error(&self) -> f64 {
        if !self
            .rot
            .iter()
            .chain(self.pos.iter())
            .all(|x| x.is_finite())
        {
            return f64::INFINITY;
        }
        let orth = (self.rot.transpose() * self.rot - Matrix3::identity()).amax();
        orth + (self.rot.determinant() - 1.0).abs()
    }
}

impl<T: Real> Mul<Frame<T>> for Frame<T> {
    type Output = Frame<T>;
    /// Composition: `(a * b)` is the pose of b's child in a's parent.
    #[inline]
    fn mul(self, rhs: Frame<T>) -> Frame<T> {
        &self * &rhs
    }
}

impl<T: Real> Mul<&Frame<T>> for &Frame<T> {
    type Output = Frame<T>;
    #[inline]
    fn mul(self, rhs: &Frame<T>) -> Frame<T> {
        Frame {
            rot: self.rot * rhs.rot,
            pos: self.rot * rhs.pos + self.pos,
        }
    }
}

/// Why a set of mass properties is not physical.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum BodyError {
    /// An entry of `field` ("mass", "com" or "inertia") is NaN or infinite.
    NonFinite { field: &'static str },
    /// The mass is negative.
    NegativeMass { mass: f64 },
    /// The inertia matrix is not symmetric; `asymmetry` = max |I − Iᵀ| (kg·m²).
    AsymmetricInertia { asymmetry: f64 },
    /// The inertia matrix has a negative principal moment (kg·m²).
    NotPositiveSemidefinite { min_moment: f64 },
    /// The principal moments (ascending, kg·m²) violate `I1 + I2 >= I3`.
    TriangleInequality { moments: [f64; 3] },
}

impl fmt::Display for BodyError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            BodyError::NonFinite { field } => {
                write!(
                    f,
                    "{field} has a non-finite entry; every entry must be finite"
                )
            }
            BodyError::NegativeMass { mass } => write!(f, "mass = {mass} must be >= 0"),
            BodyError::AsymmetricInertia { asymmetry } => write!(
                f,
                "inertia is not symmetric (max |I - I^T| = {asymmetry:e}); it must be symmetric"
            ),
            BodyError::NotPositiveSemidefinite { min_moment } => write!(
                f,
                "inertia has principal moment {min_moment:e} < 0; it must be positive semidefinite"
            ),
            BodyError::TriangleInequality { moments } => write!(
                f,
                "inertia principal moments ({:e}, {:e}, {:e}) violate the triangle inequality \
                 I1 + I2 >= I3 that every real body satisfies",
                moments[0], moments[1], moments[2]
            ),
        }
    }
}

impl std::error::Error for BodyError {}

/// Mass properties of a rigid body, expressed in the body's own frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RigidBody {
    /// Mass (kg), >= 0.
    pub mass: f64,
    /// Centre of mass in the body frame (m).
    pub com: Vector3<f64>,
    /// Inertia tensor about the centre of mass, axes of the body frame (kg·m²):
    /// `[[Ixx, Ixy, Ixz], [Ixy, Iyy, Iyz], [Ixz, Iyz, Izz]]` with tensor entries
    /// (`Ixy = −∫xy dm`).
    pub inertia_com: Matrix3<f64>,
}

impl RigidBody {
    /// Validated mass properties (see `validate`); the inertia is stored symmetrised.
    pub fn new(mass: f64, com: Vector3<f64>, inertia_com: Matrix3<f64>) -> Result<Self, BodyError> {
        let body = Self {
            mass,
            com,
            inertia_com: 0.5 * (inertia_com + inertia_com.transpose()),
        };
        // Symmetry is checked on the matrix as given, before symmetrising.
        Self {
            inertia_com,
            ..body
        }
        .validate()?;
        Ok(body)
    }

    /// A body without mass or inertia.
    pub fn massless() -> Self {
        Self {
            mass: 0.0,
            com: Vector3::zeros(),
            inertia_com: Matrix3::zeros(),
        }
    }

    /// A point mass `mass` (kg) at `position` (m, body frame).
    pub fn point_mass(mass: f64, position: Vector3<f64>) -> Result<Self, BodyError> {
        Self::new(mass, position, Matrix3::zeros())
    }

    /// Checks the rules: every entry finite; mass >= 0; inertia symmetric, positive
    /// semidefinite, principal moments satisfying the triangle inequality. The
    /// tolerances are relative, 1e-9 of the largest inertia entry (trace for the moments).
    pub fn validate(&self) -> Result<(), BodyError> {
        if !self.mass.is_finite() {
            return Err(BodyError::NonFinite { field: "mass" });
        }
        if !self.com.iter().all(|x| x.is_finite()) {
            return Err(BodyError::NonFinite { field: "com" });
        }
        if !self.inertia_com.iter().all(|x| x.is_finite()) {
            return Err(BodyError::NonFinite { field: "inertia" });
        }
        if self.mass < 0.0 {
            return Err(BodyError::NegativeMass { mass: self.mass });
        }
        let scale = self.inertia_com.amax();
        let asymmetry = (self.inertia_com - self.inertia_com.transpose()).amax();
        if asymmetry > 1e-9 * scale {
            return Err(BodyError::AsymmetricInertia { asymmetry });
        }
        let sym = 0.5 * (self.inertia_com + self.inertia_com.transpose());
        let mut m = SymmetricEigen::new(sym).eigenvalues;
        m.as_mut_slice().sort_by(f64::total_cmp);
        let tol = 1e-9 * sym.trace().abs();
        if m[0] < -tol {
            return Err(BodyError::NotPositiveSemidefinite { min_moment: m[0] });
        }
        if m[0] + m[1] < m[2] - tol {
            return Err(BodyError::TriangleInequality {
                moments: [m[0], m[1], m[2]],
            });
        }
        Ok(())
    }

    /// First moment of mass `m·c` (kg·m).
    #[inline]
    pub fn first_moment(&self) -> Vector3<f64> {
        self.mass * self.com
    }

    /// Inertia about the body-frame origin (parallel-axis theorem), kg·m².
    pub fn inertia_about_origin(&self) -> Matrix3<f64> {
        self.inertia_com + point_inertia(self.mass, &self.com)
    }

    /// The union of two bodies whose data are given in the same frame.
    /// If both masses are zero the centre of mass (then arbitrary) is `self.com`.
    pub fn combined(&self, other: &RigidBody) -> RigidBody {
        let mass = self.mass + other.mass;
        let com = if mass > 0.0 {
            (self.first_moment() + other.first_moment()) / mass
        } else {
            self.com
        };
        let inertia_com = self.inertia_com
            + point_inertia(self.mass, &(self.com - com))
            + other.inertia_com
            + point_inertia(other.mass, &(other.com - com));
        RigidBody {
            mass,
            com,
            inertia_com,
        }
    }

    /// The same body expressed in another frame, where `frame` is the pose of the body's
    /// current frame in the new one (new coordinates = `frame.rot · old + frame.pos`).
    pub fn transformed(&self, frame: &Frame) -> RigidBody {
        RigidBody {
            mass: self.mass,
            com: frame.transform_point(&self.com),
            inertia_com: frame.rot * self.inertia_com * frame.rot.transpose(),
        }
    }
}

/// Inertia of a point mass `m` at `r` about the origin: `m (|r|² 1 − r rᵀ)`.
#[inline]
fn point_inertia(m: f64, r: &Vector3<f64>) -> Matrix3<f64> {
    m * (Matrix3::identity() * r.norm_squared() - r * r.transpose())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// SplitMix64: a tiny deterministic generator for test inputs.
    struct Rng(u64);
    impl Rng {
        fn next(&mut self) -> f64 {
            self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = self.0;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            z ^= z >> 31;
            (z >> 11) as f64 / (1u64 << 53) as f64
        }
        fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
            lo + (hi - lo) * self.next()
        }
        fn vec3(&mut self, r: f64) -> Vector3<f64> {
            Vector3::new(
                self.uniform(-r, r),
                self.uniform(-r, r),
                self.uniform(-r, r),
            )
        }
        fn frame(&mut self) -> Frame {
            let rot = rot_z(self.uniform(-3.0, 3.0))
                * rot_x(self.uniform(-3.0, 3.0))
                * rot_z(self.uniform(-3.0, 3.0));
            Frame::new(rot, self.vec3(1.0))
        }
    }

    /// Oracle: a cloud of point masses, whose mass properties follow from the definitions.
    struct Cloud(Vec<(f64, Vector3<f64>)>);
    impl Cloud {
        fn random(rng: &mut Rng, n: usize) -> Self {
            Cloud(
                (0..n)
                    .map(|_| (rng.uniform(0.1, 2.0), rng.vec3(0.5)))
                    .collect(),
            )
        }
        fn mass(&self) -> f64 {
            self.0.iter().map(|p| p.0).sum()
        }
        fn com(&self) -> Vector3<f64> {
            self.0.iter().map(|p| p.0 * p.1).sum::<Vector3<f64>>() / self.mass()
        }
        /// Σ m (|r−o|² 1 − (r−o)(r−o)ᵀ) about the point o.
        fn inertia_about(&self, o: &Vector3<f64>) -> Matrix3<f64> {
            self.0
                .iter()
                .map(|(m, r)| {
                    let d = r - o;
                    *m * (Matrix3::identity() * d.dot(&d) - d * d.transpose())
                })
                .sum()
        }
        fn body(&self) -> RigidBody {
            let c = self.com();
            RigidBody::new(self.mass(), c, self.inertia_about(&c)).unwrap()
        }
        fn moved(&self, f: &Frame) -> Cloud {
            Cloud(
                self.0
                    .iter()
                    .map(|(m, r)| (*m, f.transform_point(r)))
                    .collect(),
            )
        }
    }

    fn elementary(rot: Matrix3<f64>, pos: Vector3<f64>) -> Matrix4<f64> {
        Frame::new(rot, pos).to_homogeneous()
    }

    #[test]
    fn dh_closed_form_equals_product_of_elementary_transforms() {
        let mut rng = Rng(1);
        for _ in 0..50 {
            let (al, a, d, th) = (
                rng.uniform(-4.0, 4.0),
                rng.uniform(-1.0, 1.0),
                rng.uniform(-1.0, 1.0),
                rng.uniform(-4.0, 4.0),
            );
            let rz = elementary(rot_z(th), Vector3::zeros());
            let rx = elementary(rot_x(al), Vector3::zeros());
            let tz = elementary(Matrix3::identity(), Vector3::new(0.0, 0.0, d));
            let tx = elementary(Matrix3::identity(), Vector3::new(a, 0.0, 0.0));
            let std = rz * tz * tx * rx;
            let modi = rx * tx * rz * tz;
            let e1 =
                (Frame::dh(DhConvention::Standard, al, a, d, th).to_homogeneous() - std).amax();
            let e2 =
                (Frame::dh(DhConvention::Modified, al, a, d, th).to_homogeneous() - modi).amax();
            assert!(e1 < 1e-15 && e2 < 1e-15, "{e1} {e2}");
        }
    }

    #[test]
    fn frame_algebra_matches_homogeneous_matrices() {
        let mut rng = Rng(2);
        for _ in 0..20 {
            let (a, b) = (rng.frame(), rng.frame());
            let p = rng.vec3(2.0);
            let ab = (a * b).to_homogeneous();
            assert!((ab - a.to_homogeneous() * b.to_homogeneous()).amax() < 1e-14);
            let inv = a.inverse().to_homogeneous();
            assert!((inv * a.to_homogeneous() - Matrix4::identity()).amax() < 1e-14);
            let ph = a.to_homogeneous() * p.push(1.0);
            assert!((a.transform_point(&p) - ph.xyz()).amax() < 1e-14);
            assert!(a.rotation_error() < 1e-14);
            let v = rng.vec3(1.0);
            assert!((skew(&p) * v - p.cross(&v)).amax() < 1e-15);
            assert!((vee(&skew(&p)) - p).amax() < 1e-15);
        }
        let mut bad = Frame::identity();
        bad.rot[(0, 0)] = 2.0;
        assert!(bad.rotation_error() > 0.5);
        bad.rot[(0, 0)] = f64::NAN;
        assert_eq!(bad.rotation_error(), f64::INFINITY);
    }

    #[test]
    fn combined_and_transformed_match_point_cloud_oracle() {
        let mut rng = Rng(3);
        for _ in 0..20 {
            let (c1, c2) = (Cloud::random(&mut rng, 5), Cloud::random(&mut rng, 3));
            let union = Cloud(c1.0.iter().chain(c2.0.iter()).copied().collect());
            let b = c1.body().combined(&c2.body());
            let o = union.body();
            assert!((b.mass - o.mass).abs() < 1e-14);
            assert!((b.com - o.com).amax() < 1e-14);
            assert!((b.inertia_com - o.inertia_com).amax() < 1e-13);
            assert!(
                (b.inertia_about_origin() - union.inertia_about(&Vector3::zeros())).amax() < 1e-13
            );

            let f = rng.frame();
            let t = c1.body().transformed(&f);
            let moved = c1.moved(&f).body();
            assert!((t.com - moved.com).amax() < 1e-14);
            assert!((t.inertia_com - moved.inertia_com).amax() < 1e-13);
        }
        // Two unit point masses 1 m apart: reduced mass 0.5 × distance² 1 = 0.5 about the
        // perpendicular axes through their com, 0 about the line joining them.
        let p = RigidBody::point_mass(1.0, Vector3::new(0.5, 0.0, 0.0)).unwrap();
        let q = RigidBody::point_mass(1.0, Vector3::new(-0.5, 0.0, 0.0)).unwrap();
        let pq = p.combined(&q);
        assert!(
            (pq.inertia_com - Matrix3::from_diagonal(&Vector3::new(0.0, 0.5, 0.5))).amax() < 1e-15
        );
        let none = RigidBody::massless().combined(&RigidBody::massless());
        assert_eq!(none.mass, 0.0);
        assert!(none.validate().is_ok());
    }

    #[test]
    fn validation_names_each_rule() {
        let ok = Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, 1.5));
        let z = Vector3::zeros();
        assert!(RigidBody::new(1.0, z, ok).is_ok());
        assert!(RigidBody::new(0.0, z, Matrix3::zeros()).is_ok());
        let e = RigidBody::new(-1.0, z, ok).unwrap_err();
        assert_eq!(e, BodyError::NegativeMass { mass: -1.0 });
        assert!(e.to_string().contains("mass = -1 must be >= 0"));
        assert_eq!(
            RigidBody::new(f64::NAN, z, ok).unwrap_err(),
            BodyError::NonFinite { field: "mass" }
        );
        assert_eq!(
            RigidBody::new(1.0, Vector3::new(0.0, f64::INFINITY, 0.0), ok).unwrap_err(),
            BodyError::NonFinite { field: "com" }
        );
        let mut asym = ok;
        asym[(0, 1)] = 0.1;
        let e = RigidBody::new(1.0, z, asym).unwrap_err();
        assert!(matches!(e, BodyError::AsymmetricInertia { .. }), "{e}");
        assert!(e.to_string().contains("symmetric"));
        let e = RigidBody::new(
            1.0,
            z,
            Matrix3::from_diagonal(&Vector3::new(-0.1, 1.0, 1.0)),
        )
        .unwrap_err();
        assert!(
            matches!(e, BodyError::NotPositiveSemidefinite { .. }),
            "{e}"
        );
        assert!(e.to_string().contains("positive semidefinite"));
        let e = RigidBody::new(1.0, z, Matrix3::from_diagonal(&Vector3::new(0.1, 0.1, 1.0)))
            .unwrap_err();
        assert!(matches!(e, BodyError::TriangleInequality { .. }), "{e}");
        assert!(e.to_string().contains("triangle inequality"));
        // A thin rod (I1 + I2 = I3 exactly for a flat body, here a rod: 0 + I = I) is fine.
        assert!(
            RigidBody::new(1.0, z, Matrix3::from_diagonal(&Vector3::new(0.0, 1.0, 1.0))).is_ok()
        );
        // Symmetrised on construction.
        let mut nearly = ok;
        nearly[(0, 1)] = 1e-13;
        let b = RigidBody::new(1.0, z, nearly).unwrap();
        assert_eq!(b.inertia_com, b.inertia_com.transpose());
    }
}
