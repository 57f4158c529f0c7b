//! Gough–Stewart 6-UPS platform: kinematics, dynamics and leg sensing
//! (the parallel-manipulator paper, §3.1 and §4; defaults and names from doc/models.md §3).
//!
//! # Conventions
//! - World (base) frame: z up, gravity `(0, 0, −g)`. Base attachment points
//!   `A_i = Rb (cos a_i, sin a_i, 0)`; platform attachment points in the platform frame
//!   `B_i = Rp (cos b_i, sin b_i, 0)`. Leg index `i` is 0-based in code, 1-based (`leg[i]`)
//!   in error messages, as in the FMI names.
//! - Pose: `t` = position of the platform frame origin (also its centre of mass, the parallel-manipulator paper)
//!   in the world frame; `R` = rotation platform → world, stored as a unit quaternion
//!   (w, x, y, z).
//! - Twist: `v` = velocity of the platform frame origin, `w` = angular velocity, both in the
//!   world frame. Twist rates are `(v̇, ω̇)`, same frame. Stacked as `[v; ω]` wherever a
//!   6-vector is used (`J_inv`, `A`, `b`).
//! - Legs: `q_i = |R B_i + t − A_i|` (m), `u_i` the unit vector from `A_i` to `B_i`; a positive
//!   leg force `f_i` (N) extends the leg, i.e. pushes the platform along `+u_i`.
//!
//! # Flat ODE state (13 numbers)
//! `x = [t(3), quat(4: w, x, y, z), v(3), ω(3)]`, see [`GoughStewart::derivatives`],
//! [`pose_derivative`], [`renormalise`], [`pack_state`], [`unpack_state`].
//!
//! # Model / workspace
//! [`GoughStewart`] is immutable (geometry, inertias, precomputed estimator matrices);
//! [`GsWorkspace`] is the mutable scratch reused at every call. Nothing on the evaluation
//! path allocates: every quantity is a fixed-size nalgebra type.
//!
//! # Scalar
//! The evaluation path (inverse kinematics, dynamics, energies: everything an FMU's `f` and
//! `g` use) is generic in the scalar `T` ([`Real`]): f64 to simulate, a dual number for exact
//! directional derivatives. The model's parameters stay f64 (constants of the derivative);
//! errors report the real part. Forward kinematics, the estimators and the controllers'
//! solves are f64 only.

use crate::dynamics::end_stop::EndStops;
use crate::dynamics::spatial::{cst, Real};
use nalgebra::{Matrix2, Matrix3, Matrix6, UnitQuaternion, Vector3, Vector6};
use std::fmt;

mod control;
mod dynamics;
mod kinematics;
mod leg_sensing;
#[cfg(test)]
mod tests;

pub use control::{cartesian_pd_command, rpy_motion, PdGains};
pub use dynamics::Energies;
pub use kinematics::{pack_state, pose_derivative, renormalise, unpack_state};

/// Number of legs.
pub const LEGS: usize = 6;
/// Length of the flat ODE state `[t, quat(w,x,y,z), v, ω]`.
pub const STATE_LEN: usize = 13;
/// A quaternion in a flat state is normalised silently when `|‖q‖ − 1| ≤` this; beyond it
/// the state is rejected (an integrator that drifts that far has a bug, or the input is bad).
pub const QUAT_NORM_TOLERANCE: f64 = 0.1;

/// Everything that can go wrong. Evaluation-path variants carry only numbers (no heap).
#[derive(Clone, Debug, PartialEq)]
pub enum GsError {
    /// A constructor parameter breaks its rule.
    InvalidParameter {
        name: String,
        value: f64,
        rule: &'static str,
    },
    /// An input holds NaN or ±Inf (`what[index]`).
    NonFinite { what: &'static str, index: usize },
    /// A quaternion of zero, non-finite or far-from-unit norm.
    DegenerateQuaternion { norm: f64 },
    /// Leg `leg` (0-based) has a length outside `[q_min, q_max]`.
    LegOutOfStroke {
        leg: usize,
        length: f64,
        q_min: f64,
        q_max: f64,
    },
    /// The Frobenius-norm condition number of `J_inv` exceeds the model's limit (near a
    /// singularity).
    IllConditioned { condition: f64, limit: f64 },
    /// The Cartesian mass matrix `A(X)` is not positive definite.
    SingularMassMatrix,
    /// `J_invᵀ` could not be inverted (inverse dynamics, static forces).
    SingularJacobian,
    /// Newton on leg lengths did not converge.
    ForwardKinematicsNotConverged { iterations: usize, residual: f64 },
    /// Leg measurements do not determine the pose (zero directions, collinear data ...).
    DegenerateMeasurement { what: &'static str },
}

impl fmt::Display for GsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            GsError::InvalidParameter { name, value, rule } => {
                write!(f, "{name} = {value} {rule}")
            }
            GsError::NonFinite { what, index } => {
                write!(f, "{what}[{}] is not finite (NaN or Inf)", index + 1)
            }
            GsError::DegenerateQuaternion { norm } => write!(
                f,
                "quaternion norm = {norm} must be finite and within {QUAT_NORM_TOLERANCE} of 1"
            ),
            GsError::LegOutOfStroke {
                leg,
                length,
                q_min,
                q_max,
            } => write!(
                f,
                "leg[{}].q = {length} m must lie in the stroke [{q_min}, {q_max}] m",
                leg + 1
            ),
            GsError::IllConditioned { condition, limit } => write!(
                f,
                "Frobenius condition number of the inverse kinematic Jacobian = {condition:.3e} \
                 must be <= {limit:.3e} (singular pose)"
            ),
            GsError::SingularMassMatrix => {
                write!(f, "Cartesian mass matrix A(X) is not positive definite")
            }
            GsError::SingularJacobian => {
                write!(
                    f,
                    "inverse kinematic Jacobian is singular (cannot map wrench to legs)"
                )
            }
            GsError::ForwardKinematicsNotConverged {
                iterations,
                residual,
            } => write!(
                f,
                "forward kinematics: Newton did not converge in {iterations} iterations \
                 (leg length residual {residual:.3e} m)"
            ),
            GsError::DegenerateMeasurement { what } => {
                write!(f, "leg measurements are degenerate: {what}")
            }
        }
    }
}

impl std::error::Error for GsError {}

/// Platform pose: position of the platform frame origin and orientation (platform → world).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose<T: Real = f64> {
    pub position: Vector3<T>,
    pub orientation: UnitQuaternion<T>,
}

impl<T: Real> Pose<T> {
    pub fn new(position: Vector3<T>, orientation: UnitQuaternion<T>) -> Self {
        Pose {
            position,
            orientation,
        }
    }

    /// Roll–pitch–yaw of the orientation, inverse of [`Pose::from_rpy`].
    pub fn rpy(&self) -> Vector3<T> {
        let (r, p, y) = self.orientation.euler_angles();
        Vector3::new(r, p, y)
    }
}

impl Pose {
    /// Roll–pitch–yaw `(φ, θ, ψ)` (rad): `R = Rz(ψ) Ry(θ) Rx(φ)` (doc/models.md `pose0.rpy`).
    pub fn from_rpy(position: Vector3<f64>, rpy: Vector3<f64>) -> Self {
        Pose::new(
            position,
            UnitQuaternion::from_euler_angles(rpy.x, rpy.y, rpy.z),
        )
    }
}

/// Twist of the platform (or its rate): `v` linear, `w` angular, both in the world frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Twist<T: Real = f64> {
    pub v: Vector3<T>,
    pub w: Vector3<T>,
}

impl<T: Real> Default for Twist<T> {
    fn default() -> Self {
        Twist::new(Vector3::zeros(), Vector3::zeros())
    }
}

impl<T: Real> Twist<T> {
    pub fn new(v: Vector3<T>, w: Vector3<T>) -> Self {
        Twist { v, w }
    }

    pub fn zero() -> Self {
        Twist::default()
    }

    /// `[v; ω]`.
    pub fn to_vector(&self) -> Vector6<T> {
        Vector6::new(self.v.x, self.v.y, self.v.z, self.w.x, self.w.y, self.w.z)
    }

    pub fn from_vector(x: &Vector6<T>) -> Self {
        Twist::new(
            Vector3::new(x[0], x[1], x[2]),
            Vector3::new(x[3], x[4], x[5]),
        )
    }
}

/// Parameters (SI units, angles in rad). `Default` = doc/models.md §3; FMI names in comments.
#[derive(Clone, Debug, PartialEq)]
pub struct GoughStewartParams {
    /// `base.radius` Rb (m).
    pub base_radius: f64,
    /// `platform.radius` Rp (m).
    pub platform_radius: f64,
    /// `base.angle[1..6]` a_i (rad).
    pub base_angles: [f64; LEGS],
    /// `platform.angle[1..6]` b_i (rad).
    pub platform_angles: [f64; LEGS],
    /// `platform.mass` (kg); its centre of mass is the platform frame origin (the parallel-manipulator paper).
    pub platform_mass: f64,
    /// `platform.inertia[1..6]` = (xx, yy, zz, xy, xz, yz) about the centre of mass, platform
    /// frame (kg·m²).
    pub platform_inertia: [f64; 6],
    /// `leg.lower.mass` m_b (kg).
    pub lower_mass: f64,
    /// `leg.lower.com` l_b: centre of the lower body at `A_i + l_b u_i` (m).
    pub lower_com: f64,
    /// `leg.lower.inertia`: transverse inertia about its centre (kg·m²), no spin inertia.
    pub lower_inertia: f64,
    /// `leg.upper.mass` m_h (kg).
    pub upper_mass: f64,
    /// `leg.upper.com` l_h: centre of the upper body at `B_i − l_h u_i` (m).
    pub upper_com: f64,
    /// `leg.upper.inertia`: transverse inertia about its centre (kg·m²), no spin inertia.
    pub upper_inertia: f64,
    /// `leg.q_min` (m).
    pub q_min: f64,
    /// `leg.q_max` (m).
    pub q_max: f64,
    /// `stop.stiffness` (N/m): spring of the mechanical stops at both ends of every leg's
    /// stroke `[q_min, q_max]` (see [`crate::dynamics::end_stop`]). 0 = no stops: a leg
    /// outside its stroke is then an error ([`GsError::LegOutOfStroke`]); with stops a leg
    /// may press into them and only a singular or non-finite pose is refused.
    pub stop_stiffness: f64,
    /// `stop.damping` (N·s/m²): Hunt–Crossley damper of the stops, force `d δ δ̇`.
    pub stop_damping: f64,
    /// `stop.joint_angle` (rad): range of every leg's passive joints, the largest angle between
    /// the leg and its direction at home (the neutral axis of its universal joint); beyond it
    /// the joint meets a stop (a torque about the joint, see `dynamics`).
    pub joint_angle_max: f64,
    /// `stop.joint_stiffness` (N·m/rad), 0 = no joint stops.
    pub joint_stop_stiffness: f64,
    /// `stop.joint_damping` (N·m·s/rad²), Hunt–Crossley like `stop.damping`.
    pub joint_stop_damping: f64,
    /// `g` (m/s²), gravity along −z.
    pub g: f64,
    /// `joint[i].viscous` (N·s/m): viscous friction of prismatic actuator i, a force
    /// `−viscous·q̇_i` along the leg (the parallel-manipulator paper after eq. 26: "easy to include the friction").
    pub viscous: [f64; LEGS],
    /// `joint[i].coulomb` (N): Coulomb friction of prismatic actuator i, applied as
    /// `coulomb·tanh(q̇_i / friction_velocity)` (regularised like the serial chain's
    /// `JointDrive::friction`, so that adaptive solvers do not chatter at q̇ = 0).
    pub coulomb: [f64; LEGS],
    /// Regularisation velocity v_eps of the Coulomb term (m/s).
    pub friction_velocity: f64,
    /// Largest accepted Frobenius-norm condition number `‖J_inv‖_F ‖J_inv⁻¹‖_F` (not in
    /// doc/models.md; ours). At home it is 13.9 (2-norm: 8.0);
    /// over ±8 cm, ±10° about home it stays below 16.
    pub condition_limit: f64,
}

impl Default for GoughStewartParams {
    fn default() -> Self {
        let deg = |a: [f64; LEGS]| a.map(f64::to_radians);
        GoughStewartParams {
            base_radius: 0.5,
            platform_radius: 0.3,
            base_angles: deg([-15.0, 15.0, 105.0, 135.0, 225.0, 255.0]),
            platform_angles: deg([-45.0, 45.0, 75.0, 165.0, 195.0, 285.0]),
            platform_mass: 10.0,
            platform_inertia: [0.225, 0.225, 0.45, 0.0, 0.0, 0.0],
            lower_mass: 1.5,
            lower_com: 0.25,
            lower_inertia: 0.02,
            upper_mass: 1.0,
            upper_com: 0.20,
            upper_inertia: 0.01,
            q_min: 0.45,
            q_max: 0.95,
            stop_stiffness: 0.0,
            stop_damping: 0.0,
            joint_angle_max: std::f64::consts::FRAC_PI_6,
            joint_stop_stiffness: 0.0,
            joint_stop_damping: 0.0,
            g: 9.80665,
            viscous: [0.0; LEGS],
            coulomb: [0.0; LEGS],
            friction_velocity: 1e-3,
            condition_limit: 1.0e3,
        }
    }
}

/// Home height of the platform (m), doc/models.md §3 (`pose0.p` default `(0, 0, 0.6)`).
pub const HOME_HEIGHT: f64 = 0.6;

/// Home pose `t = (0, 0, 0.6)`, `R = I`.
pub fn home_pose() -> Pose {
    Pose::new(
        Vector3::new(0.0, 0.0, HOME_HEIGHT),
        UnitQuaternion::identity(),
    )
}

/// Kinematics of one leg at the current state (filled by
/// [`GoughStewart::inverse_kinematics`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LegState<T: Real = f64> {
    /// Length q_i (m).
    pub q: T,
    /// Unit direction u_i from A_i to B_i.
    pub u: Vector3<T>,
    /// `R B_i` (m), platform attachment point relative to the platform origin, world frame.
    pub r: Vector3<T>,
    /// Rate q̇_i (m/s), the parallel-manipulator paper, eq. (16).
    pub qd: T,
    /// Rate u̇_i (1/s), the parallel-manipulator paper, eq. (17).
    pub ud: Vector3<T>,
}

impl<T: Real> Default for LegState<T> {
    fn default() -> Self {
        LegState {
            q: T::zero(),
            u: Vector3::zeros(),
            r: Vector3::zeros(),
            qd: T::zero(),
            ud: Vector3::zeros(),
        }
    }
}

/// Mutable scratch reused by every evaluation (no heap).
#[derive(Clone, Debug)]
pub struct GsWorkspace<T: Real = f64> {
    pub(crate) rot: Matrix3<T>,
    pub(crate) legs: [LegState<T>; LEGS],
    pub(crate) j_inv: Matrix6<T>,
    pub(crate) condition: T,
    pub(crate) mass: Matrix6<T>,
    pub(crate) bias: Vector6<T>,
}

impl<T: Real> Default for GsWorkspace<T> {
    fn default() -> Self {
        GsWorkspace {
            rot: Matrix3::identity(),
            legs: [LegState::default(); LEGS],
            j_inv: Matrix6::zeros(),
            condition: cst(f64::NAN),
            mass: Matrix6::zeros(),
            bias: Vector6::zeros(),
        }
    }
}

impl GsWorkspace {
    pub fn new() -> Self {
        Self::default()
    }
    /// 2-norm condition number σ_max/σ_min of [`Self::jacobian_inverse`], by SVD on
    /// demand (diagnostics, outputs; not used on the hot path).
    pub fn condition_number_2norm(&self) -> f64 {
        kinematics::condition_number_2(&self.j_inv)
    }
}

impl<T: Real> GsWorkspace<T> {
    /// Per-leg kinematics of the last evaluated state.
    pub fn legs(&self) -> &[LegState<T>; LEGS] {
        &self.legs
    }
    /// Inverse kinematic Jacobian, row i = `(u_iᵀ, (R B_i × u_i)ᵀ)`, so `q̇ = J_inv [v; ω]`.
    pub fn jacobian_inverse(&self) -> &Matrix6<T> {
        &self.j_inv
    }
    /// Frobenius-norm condition number `‖J_inv‖_F ‖J_inv⁻¹‖_F` of the last evaluated
    /// state: the quantity checked against `condition_limit` (∞ when singular).
    pub fn condition_number(&self) -> T {
        self.condition
    }
    /// Rotation matrix of the last evaluated pose.
    pub fn rotation(&self) -> &Matrix3<T> {
        &self.rot
    }
    /// `A(X)` of `A(X) [v̇; ω̇] + b = J_invᵀ f` (after a dynamics call).
    pub fn mass_matrix(&self) -> &Matrix6<T> {
        &self.mass
    }
    /// `b(X, twist)` of `A(X) [v̇; ω̇] + b = J_invᵀ f` (after a dynamics call).
    pub fn bias(&self) -> &Vector6<T> {
        &self.bias
    }
}

/// The immutable model.
#[derive(Clone, Debug)]
pub struct GoughStewart {
    params: GoughStewartParams,
    /// A_i, world frame.
    base_points: [Vector3<f64>; LEGS],
    /// B_i, platform frame.
    platform_points: [Vector3<f64>; LEGS],
    /// Platform inertia about its centre of mass, platform frame.
    platform_inertia: Matrix3<f64>,
    /// `(0, 0, −g)`.
    gravity: Vector3<f64>,
    /// `m_b l_b² + I_b + I_h`: the length-independent part of a leg's transverse inertia
    /// about A_i (the full one adds `m_h (q − l_h)²`).
    leg_inertia_about_base: f64,
    /// Mean of the B_i (platform frame).
    platform_centroid: Vector3<f64>,
    /// Leg directions at the home pose: the neutral axes of the joint stops.
    neutral_directions: [Vector3<f64>; LEGS],
    /// Inverse of `Σ d_i d_iᵀ` over the in-plane parts of `d_i = B_i − B̄` (pose estimator).
    planar_gram_inv: Matrix2<f64>,
    /// Inverse of `Σ (|d_i|² I − d_i d_iᵀ)` (twist estimator), platform frame.
    rotational_gram_inv: Matrix3<f64>,
}

fn invalid(name: impl Into<String>, value: f64, rule: &'static str) -> GsError {
    GsError::InvalidParameter {
        name: name.into(),
        value,
        rule,
    }
}

fn require(ok: bool, name: &str, value: f64, rule: &'static str) -> Result<(), GsError> {
    if ok {
        Ok(())
    } else {
        Err(invalid(name, value, rule))
    }
}

impl Default for GoughStewart {
    fn default() -> Self {
        // The defaults are valid by construction (checked by a test); build without checks
        // so that `Default` cannot fail.
        Self::build(GoughStewartParams::default())
    }
}

impl GoughStewart {
    /// Validates `params` and builds the model.
    pub fn new(params: GoughStewartParams) -> Result<Self, GsError> {
        let p = &params;
        let positive = [
            ("base.radius", p.base_radius),
            ("platform.radius", p.platform_radius),
            ("platform.mass", p.platform_mass),
            ("leg.lower.mass", p.lower_mass),
            ("leg.upper.mass", p.upper_mass),
            ("leg.q_min", p.q_min),
        ];
        for (name, v) in positive {
            require(v.is_finite() && v > 0.0, name, v, "must be finite and > 0")?;
        }
        let non_negative = [
            ("leg.lower.com", p.lower_com),
            ("leg.lower.inertia", p.lower_inertia),
            ("leg.upper.com", p.upper_com),
            ("leg.upper.inertia", p.upper_inertia),
            ("g", p.g),
            ("stop.stiffness", p.stop_stiffness),
            ("stop.damping", p.stop_damping),
            ("stop.joint_stiffness", p.joint_stop_stiffness),
            ("stop.joint_damping", p.joint_stop_damping),
        ];
        for (name, v) in non_negative {
            require(
                v.is_finite() && v >= 0.0,
                name,
                v,
                "must be finite and >= 0",
            )?;
        }
        require(
            p.q_max.is_finite() && p.q_max > p.q_min,
            "leg.q_max",
            p.q_max,
            "must be finite and > leg.q_min",
        )?;
        require(
            p.joint_angle_max > 0.0 && p.joint_angle_max < std::f64::consts::FRAC_PI_2,
            "stop.joint_angle",
            p.joint_angle_max,
            "must lie in (0, pi/2)",
        )?;
        require(
            p.condition_limit > 1.0 && !p.condition_limit.is_nan(),
            "condition_limit",
            p.condition_limit,
            "must be > 1",
        )?;
        for (i, &a) in p.base_angles.iter().enumerate() {
            require(
                a.is_finite(),
                &format!("base.angle[{}]", i + 1),
                a,
                "must be finite",
            )?;
        }
        for (i, &b) in p.platform_angles.iter().enumerate() {
            require(
                b.is_finite(),
                &format!("platform.angle[{}]", i + 1),
                b,
                "must be finite",
            )?;
        }
        for i in 0..LEGS {
            require(
                p.viscous[i].is_finite() && p.viscous[i] >= 0.0,
                &format!("joint[{}].viscous", i + 1),
                p.viscous[i],
                "must be finite and >= 0",
            )?;
            require(
                p.coulomb[i].is_finite() && p.coulomb[i] >= 0.0,
                &format!("joint[{}].coulomb", i + 1),
                p.coulomb[i],
                "must be finite and >= 0",
            )?;
        }
        require(
            p.friction_velocity.is_finite() && p.friction_velocity > 0.0,
            "friction_velocity",
            p.friction_velocity,
            "must be finite and > 0",
        )?;
        for (k, &c) in p.platform_inertia.iter().enumerate() {
            require(
                c.is_finite(),
                &format!("platform.inertia[{}]", k + 1),
                c,
                "must be finite",
            )?;
        }
        let inertia = inertia_matrix(&p.platform_inertia);
        let eig = inertia.symmetric_eigenvalues();
        let min_eig = eig.min();
        let scale = eig.abs().max().max(f64::MIN_POSITIVE);
        require(
            min_eig >= -1e-12 * scale,
            "platform.inertia (smallest eigenvalue)",
            min_eig,
            "must be >= 0 (inertia positive semi-definite)",
        )?;
        let model = Self::build(params);
        // Distinct attachment points (else two legs coincide and J_inv is singular).
        for i in 0..LEGS {
            for j in 0..i {
                let da = (model.base_points[i] - model.base_points[j]).norm();
                require(
                    da > 1e-9 * model.params.base_radius,
                    &format!("base.angle[{}]", i + 1),
                    model.params.base_angles[i],
                    "must give a base point distinct from every other",
                )?;
                let db = (model.platform_points[i] - model.platform_points[j]).norm();
                require(
                    db > 1e-9 * model.params.platform_radius,
                    &format!("platform.angle[{}]", i + 1),
                    model.params.platform_angles[i],
                    "must give a platform point distinct from every other",
                )?;
            }
        }
        // Six distinct points on a circle are never collinear, so the estimator Gram
        // matrices are invertible; a NaN here would still be caught.
        require(
            model.planar_gram_inv.iter().all(|x| x.is_finite())
                && model.rotational_gram_inv.iter().all(|x| x.is_finite()),
            "platform.angle",
            f64::NAN,
            "must give non-collinear platform points",
        )?;
        Ok(model)
    }

    fn build(params: GoughStewartParams) -> Self {
        let on_circle = |r: f64, a: f64| Vector3::new(r * a.cos(), r * a.sin(), 0.0);
        let base_points = params.base_angles.map(|a| on_circle(params.base_radius, a));
        let platform_points = params
            .platform_angles
            .map(|b| on_circle(params.platform_radius, b));
        let centroid = platform_points.iter().sum::<Vector3<f64>>() / LEGS as f64;
        let mut planar = Matrix2::zeros();
        let mut rotational = Matrix3::zeros();
        for b in &platform_points {
            let d = b - centroid;
            let dxy = nalgebra::Vector2::new(d.x, d.y);
            planar += dxy * dxy.transpose();
            rotational += Matrix3::identity() * d.norm_squared() - d * d.transpose();
        }
        let nan2 = Matrix2::from_element(f64::NAN);
        let nan3 = Matrix3::from_element(f64::NAN);
        let home = Vector3::new(0.0, 0.0, HOME_HEIGHT);
        let neutral_directions =
            std::array::from_fn(|i| (home + platform_points[i] - base_points[i]).normalize());
        GoughStewart {
            neutral_directions,
            platform_inertia: inertia_matrix(&params.platform_inertia),
            gravity: Vector3::new(0.0, 0.0, -params.g),
            leg_inertia_about_base: params.lower_mass * params.lower_com.powi(2)
                + params.lower_inertia
                + params.upper_inertia,
            base_points,
            platform_points,
            platform_centroid: centroid,
            planar_gram_inv: planar.try_inverse().unwrap_or(nan2),
            rotational_gram_inv: rotational.try_inverse().unwrap_or(nan3),
            params,
        }
    }

    pub fn params(&self) -> &GoughStewartParams {
        &self.params
    }
    /// The mechanical stops of every leg (stroke `[q_min, q_max]`).
    pub fn stops(&self) -> EndStops {
        let p = &self.params;
        EndStops {
            lower: p.q_min,
            upper: p.q_max,
            stiffness: p.stop_stiffness,
            damping: p.stop_damping,
        }
    }
    /// The range stops of every leg's passive joints, on the angle between the leg and its
    /// home direction (`lower` is never reached: the angle is ≥ 0).
    pub fn joint_stops(&self) -> EndStops {
        let p = &self.params;
        EndStops {
            lower: -1.0,
            upper: p.joint_angle_max,
            stiffness: p.joint_stop_stiffness,
            damping: p.joint_stop_damping,
        }
    }
    /// A_i (world frame, m).
    pub fn base_points(&self) -> &[Vector3<f64>; LEGS] {
        &self.base_points
    }
    /// B_i (platform frame, m).
    pub fn platform_points(&self) -> &[Vector3<f64>; LEGS] {
        &self.platform_points
    }
}

/// (xx, yy, zz, xy, xz, yz) → symmetric 3×3.
fn inertia_matrix(c: &[f64; 6]) -> Matrix3<f64> {
    Matrix3::new(c[0], c[3], c[4], c[3], c[1], c[5], c[4], c[5], c[2])
}

/// The real part of a scalar (itself for f64): what error messages report.
pub(crate) fn re<T: Real>(x: T) -> f64 {
    nalgebra::convert_unchecked(x)
}

fn check_finite3<T: Real>(v: &Vector3<T>, what: &'static str) -> Result<(), GsError> {
    match v.iter().position(|x| !x.is_finite()) {
        Some(index) => Err(GsError::NonFinite { what, index }),
        None => Ok(()),
    }
}

fn check_finite_slice<T: Real>(v: &[T], what: &'static str) -> Result<(), GsError> {
    match v.iter().position(|x| !x.is_finite()) {
        Some(index) => Err(GsError::NonFinite { what, index }),
        None => Ok(()),
    }
}

fn check_pose<T: Real>(pose: &Pose<T>) -> Result<(), GsError> {
    check_finite3(&pose.position, "pose.p")?;
    let n = re(pose.orientation.quaternion().norm());
    if !n.is_finite() || (n - 1.0).abs() > QUAT_NORM_TOLERANCE {
        return Err(GsError::DegenerateQuaternion { norm: n });
    }
    Ok(())
}

fn check_twist<T: Real>(
    twist: &Twist<T>,
    what_v: &'static str,
    what_w: &'static str,
) -> Result<(), GsError> {
    check_finite3(&twist.v, what_v)?;
    check_finite3(&twist.w, what_w)
}
