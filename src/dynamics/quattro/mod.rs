//! Quattro 4-RPa parallel robot (the parallel-manipulator paper, §3.2 and §4; doc/models.md §4).
//!
//! Four legs, each an actuated revolute joint at a base pivot `P_i` followed by a
//! passive spatial parallelogram, join on an articulated nacelle that translates
//! (`t_e`) and turns about the vertical axis (`θ`). The nacelle stays horizontal
//! (the parallel-manipulator paper, eq. 37), so the pose is `X = (t_e, θ)` and the twist `Ẋ = (v, ω_z)`.
//!
//! Frames and conventions (world frame, z up, gravity along −z, SI units):
//! - base pivots `P_i = Rb (cos ψ_i, sin ψ_i, 0)`, actuator axes
//!   `z_pi = (−sin ψ_i, cos ψ_i, 0)`;
//! - arm direction `x_pi = cos q_i (cos ψ_i, sin ψ_i, 0) − sin q_i e_z`: `q_i = 0`
//!   horizontal outwards, positive downwards; `y_pi = ∂x_pi/∂q_i = z_pi × x_pi`;
//! - nacelle direction `x_e = (cos θ, sin θ, 0)`, `y_e = (−sin θ, cos θ, 0)`;
//! - leg `i` ends at `B_i = t_e − (c_i + ε_i (h/2) x_e)`, `c_i = (0, s_i w, 0)`,
//!   `ε = (−1, −1, +1, +1)`, `s = (+1, −1, −1, +1)` (structural);
//! - forearm direction `x_ai = (B_i − P_i − ℓ x_pi) / L` (unit, arm tip → `B_i`).
//!
//! Flat state layout (for `derivatives`): `[t_x, t_y, t_z, θ, v_x, v_y, v_z, ω_z]`.
//! Legs are indexed 0..4 in code and named 1..4 in messages (FMI names).
//!
//! Model/data split: [`Quattro`] is immutable; [`QuattroWorkspace`] is reused by every
//! call and holds the per-leg kinematics and the dynamic terms; no call allocates.

// Leg loops index several per-leg arrays (pivots, axes, ε, parameters) at once.
#![allow(clippy::needless_range_loop)]

mod control;
mod dynamics;
mod kinematics;
#[cfg(test)]
mod tests;

pub use control::{LegMeasurements, PdGains, Reference, StateEstimate};
pub use dynamics::{pose_twist_to_state, state_to_pose_twist, Energies};
pub use kinematics::{LegState, QuattroWorkspace};

use crate::dynamics::end_stop::EndStops;
use crate::dynamics::spatial::{cst, Real};
use nalgebra::Vector3;
use std::fmt;

/// Nacelle side of each leg, the parallel-manipulator paper, eq. (35): legs 1, 2 on +x, legs 3, 4 on −x.
pub const EPSILON: [f64; 4] = [-1.0, -1.0, 1.0, 1.0];
/// Sign of the lateral offset `c_i = (0, s_i w, 0)` of each leg's nacelle joint.
pub const LATERAL_SIGN: [f64; 4] = [1.0, -1.0, -1.0, 1.0];
/// Arm angle that defines the home pose (doc/models.md §4: every arm at q ≈ 30°).
pub const HOME_ARM_ANGLE: f64 = std::f64::consts::FRAC_PI_6;
/// Standard gravity (doc/models.md preamble).
pub const STANDARD_GRAVITY: f64 = 9.80665;

/// End-effector pose: point `t` (m, world) and nacelle yaw `theta` (rad about +z).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pose<T: Real = f64> {
    pub t: Vector3<T>,
    pub theta: T,
}

/// End-effector twist `(v, ω_z)` (m/s, rad/s); also used for its time derivative
/// `(v̇, ω̇_z)` (m/s², rad/s²).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Twist<T: Real = f64> {
    pub v: Vector3<T>,
    pub wz: T,
}

impl Twist {
    pub const ZERO: Twist = Twist {
        v: Vector3::new(0.0, 0.0, 0.0),
        wz: 0.0,
    };
}

/// Which of the two closed-form solutions of a leg's inverse kinematics is used.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ElbowBranch {
    /// Elbow (arm tip) outside: `q = φ − acos(K/r)`, `y_p·x_a > 0`. Gives the home
    /// configuration of doc/models.md (q = 30°).
    #[default]
    Out,
    /// Elbow folded inwards: `q = φ + acos(K/r)`, `y_p·x_a < 0`.
    In,
}

/// Tunable parameters; `Default` gives the doc/models.md §4 values.
#[derive(Debug, Clone, PartialEq)]
pub struct QuattroParams {
    /// `base.radius` Rb (m).
    pub base_radius: f64,
    /// `base.angle[1..4]` ψ_i (rad).
    pub base_angle: [f64; 4],
    /// `arm.length` ℓ (m).
    pub arm_length: f64,
    /// `forearm.length` L (m).
    pub forearm_length: f64,
    /// `nacelle.h` (m): distance between the rotating joints along `x_e`.
    pub nacelle_h: f64,
    /// `nacelle.w` (m): lateral half-offset of the nacelle joints.
    pub nacelle_w: f64,
    /// `arm.mass` (kg), centre of mass at ℓ/2.
    pub arm_mass: f64,
    /// `arm.inertia` (kg·m²): inertia of the arm about its centre of mass, about the
    /// axis parallel to the actuator axis (transverse to the arm). The inertia about
    /// the actuator axis is `arm.inertia + arm.mass ℓ²/4` (+ armature).
    pub arm_inertia: f64,
    /// `forearm.mass` (kg): both parallelogram bars, centre at L/2.
    pub forearm_mass: f64,
    /// `forearm.inertia` (kg·m²): transverse inertia about the centre of mass.
    pub forearm_inertia: f64,
    /// `nacelle.mass` (kg): translating mass at `t_e`.
    pub nacelle_mass: f64,
    /// `nacelle.inertia` (kg·m²): lumped inertia of the rotating parts about z.
    pub nacelle_inertia: f64,
    /// `payload.mass` (kg), a point mass at `t_e`.
    pub payload_mass: f64,
    /// `g` (m/s²), gravity along −z.
    pub g: f64,
    /// `joint[i].armature` (kg·m²): rotor inertia reflected on actuator i.
    pub armature: [f64; 4],
    /// `joint[i].viscous` (N·m·s/rad).
    pub viscous: [f64; 4],
    /// `joint[i].coulomb` (N·m), applied as `coulomb·tanh(q̇ / friction_velocity)`:
    /// regularised like the serial chain's `JointDrive::friction`, because a sign(q̇)
    /// discontinuity makes adaptive solvers chatter (reject steps) wherever q̇ crosses 0.
    pub coulomb: [f64; 4],
    /// Regularisation velocity v_eps of the Coulomb term (rad/s).
    pub friction_velocity: f64,
    /// `stop.q_min`, `stop.q_max` (rad): the range of every arm angle; beyond it the arm
    /// meets a mechanical stop ([`crate::dynamics::end_stop`]).
    pub stop_lower: f64,
    pub stop_upper: f64,
    /// `stop.stiffness` (N·m/rad), 0 = no stops.
    pub stop_stiffness: f64,
    /// `stop.damping` (N·m·s/rad²): Hunt–Crossley damper of the stops, torque `d δ δ̇`.
    pub stop_damping: f64,
    /// IK branch of each leg.
    pub branch: [ElbowBranch; 4],
    /// A leg is singular (the parallel-manipulator paper, eq. 38) when `|y_p·x_a|` is below this (dimensionless).
    pub serial_singularity_tol: f64,
    /// The mechanism is singular (forward-kinematic / type 2) when the determinant of
    /// the dimensionless direction matrix with rows `(x_aᵀ, −ε x_a·y_e)` is below this.
    pub parallel_singularity_tol: f64,
}

impl Default for QuattroParams {
    fn default() -> Self {
        let d = std::f64::consts::PI / 180.0;
        QuattroParams {
            base_radius: 0.275,
            base_angle: [315.0 * d, 45.0 * d, 135.0 * d, 225.0 * d],
            arm_length: 0.375,
            forearm_length: 0.825,
            nacelle_h: 0.10,
            nacelle_w: 0.05,
            arm_mass: 1.2,
            arm_inertia: 0.015,
            forearm_mass: 0.4,
            forearm_inertia: 0.023,
            nacelle_mass: 1.0,
            nacelle_inertia: 0.002,
            payload_mass: 0.5,
            g: STANDARD_GRAVITY,
            armature: [0.0; 4],
            viscous: [0.0; 4],
            coulomb: [0.0; 4],
            friction_velocity: 1e-3,
            stop_lower: -40.0 * d,
            stop_upper: 80.0 * d,
            stop_stiffness: 0.0,
            stop_damping: 0.0,
            branch: [ElbowBranch::Out; 4],
            serial_singularity_tol: 1e-3,
            parallel_singularity_tol: 1e-3,
        }
    }
}

/// Everything that can go wrong; every variant names what, which value and why.
#[derive(Debug, Clone, PartialEq)]
pub enum QuattroError {
    /// A parameter breaks its rule (constructor only).
    InvalidParameter {
        name: String,
        value: f64,
        rule: String,
    },
    /// An input (pose, twist, torque, measurement) is NaN or infinite.
    NonFinite { what: &'static str },
    /// Leg `leg` (1-based) cannot reach its nacelle joint: `|K/r| > 1` in the
    /// closed-form IK (`ratio` = K/r), or the joint lies on the actuator axis.
    Unreachable { leg: usize, ratio: f64 },
    /// Leg `leg` (1-based) is near the singularity of the parallel-manipulator paper, eq. (38): `|y_p·x_a| < tol`.
    SerialSingularity { leg: usize, measure: f64, tol: f64 },
    /// The 4×4 inverse kinematic Jacobian is (nearly) rank deficient.
    ParallelSingularity { measure: f64, tol: f64 },
    /// Numerical forward kinematics did not converge.
    NoConvergence { iterations: usize, residual: f64 },
    /// A linear solve that should be well posed was not (e.g. inconsistent data).
    IllPosed { what: &'static str },
}

impl fmt::Display for QuattroError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            QuattroError::InvalidParameter { name, value, rule } => {
                write!(f, "{name} = {value} {rule}")
            }
            QuattroError::NonFinite { what } => write!(f, "{what} is not finite (NaN or Inf)"),
            QuattroError::Unreachable { leg, ratio } => write!(
                f,
                "leg {leg} cannot reach its nacelle joint: IK cosine K/r = {ratio} must lie in [-1, 1] (pose out of workspace)"
            ),
            QuattroError::SerialSingularity { leg, measure, tol } => write!(
                f,
                "leg {leg} near singularity: |y_p·x_a| = {measure} must be >= {tol} (the parallel-manipulator paper, eq. 38)"
            ),
            QuattroError::ParallelSingularity { measure, tol } => write!(
                f,
                "parallel singularity: |det| of the leg direction matrix = {measure} must be >= {tol}"
            ),
            QuattroError::NoConvergence {
                iterations,
                residual,
            } => write!(
                f,
                "forward kinematics did not converge in {iterations} iterations (residual {residual} rad)"
            ),
            QuattroError::IllPosed { what } => write!(f, "ill-posed linear solve: {what}"),
        }
    }
}

impl std::error::Error for QuattroError {}

/// The immutable Quattro model: parameters plus precomputed geometry.
#[derive(Debug, Clone)]
pub struct Quattro {
    p: QuattroParams,
    /// Base pivots `P_i`.
    pivot: [Vector3<f64>; 4],
    /// Horizontal outward directions `u_i = (cos ψ_i, sin ψ_i, 0)`.
    radial: [Vector3<f64>; 4],
    /// Actuator axes `z_pi`.
    axis: [Vector3<f64>; 4],
    /// Constant nacelle offsets `c_i = (0, s_i w, 0)`.
    offset: [Vector3<f64>; 4],
    /// Inertia of arm + rotor about the actuator axis: `I_p + m_p ℓ²/4 + armature`.
    arm_axis_inertia: [f64; 4],
    /// Translating nacelle mass plus payload.
    nacelle_total_mass: f64,
    home_height: f64,
}

fn check(name: &str, value: f64, ok: bool, rule: &str) -> Result<(), QuattroError> {
    if value.is_finite() && ok {
        Ok(())
    } else {
        Err(QuattroError::InvalidParameter {
            name: name.to_string(),
            value,
            rule: rule.to_string(),
        })
    }
}

impl Quattro {
    /// Validates `p` and builds the model; computes the home height.
    pub fn new(p: QuattroParams) -> Result<Self, QuattroError> {
        check(
            "base.radius",
            p.base_radius,
            p.base_radius > 0.0,
            "must be > 0",
        )?;
        for (i, &a) in p.base_angle.iter().enumerate() {
            check(&format!("base.angle[{}]", i + 1), a, true, "must be finite")?;
        }
        check(
            "arm.length",
            p.arm_length,
            p.arm_length > 0.0,
            "must be > 0",
        )?;
        check(
            "forearm.length",
            p.forearm_length,
            p.forearm_length > 0.0,
            "must be > 0",
        )?;
        check(
            "nacelle.h",
            p.nacelle_h,
            p.nacelle_h > 0.0,
            "must be > 0 (h = 0 leaves the nacelle rotation uncontrollable)",
        )?;
        check("nacelle.w", p.nacelle_w, p.nacelle_w >= 0.0, "must be >= 0")?;
        check("arm.mass", p.arm_mass, p.arm_mass > 0.0, "must be > 0")?;
        check(
            "arm.inertia",
            p.arm_inertia,
            p.arm_inertia >= 0.0,
            "must be >= 0",
        )?;
        check(
            "forearm.mass",
            p.forearm_mass,
            p.forearm_mass > 0.0,
            "must be > 0",
        )?;
        check(
            "forearm.inertia",
            p.forearm_inertia,
            p.forearm_inertia >= 0.0,
            "must be >= 0",
        )?;
        check(
            "nacelle.mass",
            p.nacelle_mass,
            p.nacelle_mass > 0.0,
            "must be > 0",
        )?;
        check(
            "nacelle.inertia",
            p.nacelle_inertia,
            p.nacelle_inertia > 0.0,
            "must be > 0",
        )?;
        check(
            "payload.mass",
            p.payload_mass,
            p.payload_mass >= 0.0,
            "must be >= 0",
        )?;
        check("g", p.g, p.g >= 0.0, "must be >= 0")?;
        for i in 0..4 {
            let n = i + 1;
            check(
                &format!("joint[{n}].armature"),
                p.armature[i],
                p.armature[i] >= 0.0,
                "must be >= 0",
            )?;
            check(
                &format!("joint[{n}].viscous"),
                p.viscous[i],
                p.viscous[i] >= 0.0,
                "must be >= 0",
            )?;
            check(
                &format!("joint[{n}].coulomb"),
                p.coulomb[i],
                p.coulomb[i] >= 0.0,
                "must be >= 0",
            )?;
        }
        check(
            "friction_velocity",
            p.friction_velocity,
            p.friction_velocity > 0.0,
            "must be > 0",
        )?;
        for (name, v) in [
            ("stop.stiffness", p.stop_stiffness),
            ("stop.damping", p.stop_damping),
        ] {
            check(name, v, v >= 0.0, "must be >= 0")?;
        }
        check("stop.q_min", p.stop_lower, true, "must be finite")?;
        check(
            "stop.q_max",
            p.stop_upper,
            p.stop_upper > p.stop_lower,
            "must be > stop.q_min",
        )?;
        for (name, v) in [
            ("serial_singularity_tol", p.serial_singularity_tol),
            ("parallel_singularity_tol", p.parallel_singularity_tol),
        ] {
            check(name, v, v > 0.0 && v < 1.0, "must lie in (0, 1)")?;
        }

        let mut pivot = [Vector3::zeros(); 4];
        let mut radial = [Vector3::zeros(); 4];
        let mut axis = [Vector3::zeros(); 4];
        let mut offset = [Vector3::zeros(); 4];
        let mut arm_axis_inertia = [0.0; 4];
        for i in 0..4 {
            let (s, c) = p.base_angle[i].sin_cos();
            radial[i] = Vector3::new(c, s, 0.0);
            pivot[i] = p.base_radius * radial[i];
            axis[i] = Vector3::new(-s, c, 0.0);
            offset[i] = Vector3::new(0.0, LATERAL_SIGN[i] * p.nacelle_w, 0.0);
            arm_axis_inertia[i] =
                p.arm_inertia + 0.25 * p.arm_mass * p.arm_length * p.arm_length + p.armature[i];
        }

        // Home height (doc/models.md §4). With θ = 0 and t_e = (0, 0, z), leg i's arm tip
        // at q = 30° is A_i = P_i + ℓ x_p(30°) and its nacelle joint B_i has a fixed
        // horizontal position; |B_i − A_i| = L gives
        //   z_i = A_i,z − sqrt(L² − D_i²),  D_i = |(B_i − A_i)_xy|,
        // the root with the nacelle below the arm tips. z_h is the mean of the four
        // z_i. For the default geometry (ψ_i = 45° + k·90°, h/2 = w) every B_i lies on
        // its own pivot's radial line at the same distance, so all z_i coincide and
        // every arm sits exactly at 30°: z_h = −0.8205342140136693 m.
        let (sq, cq) = HOME_ARM_ANGLE.sin_cos();
        let mut z_sum = 0.0;
        for i in 0..4 {
            let tip = pivot[i] + p.arm_length * (cq * radial[i] - sq * Vector3::z());
            let b_xy = -(offset[i] + EPSILON[i] * 0.5 * p.nacelle_h * Vector3::x());
            let dx = b_xy.x - tip.x;
            let dy = b_xy.y - tip.y;
            let d2 = dx * dx + dy * dy;
            let rem = p.forearm_length * p.forearm_length - d2;
            if rem <= 0.0 {
                return Err(QuattroError::InvalidParameter {
                    name: "forearm.length".to_string(),
                    value: p.forearm_length,
                    rule: format!(
                        "must exceed the horizontal distance {} m from arm tip {} (q = 30°) to its nacelle joint, or no home pose exists",
                        d2.sqrt(),
                        i + 1
                    ),
                });
            }
            z_sum += tip.z - rem.sqrt();
        }
        let home_height = 0.25 * z_sum;

        let model = Quattro {
            nacelle_total_mass: p.nacelle_mass + p.payload_mass,
            p,
            pivot,
            radial,
            axis,
            offset,
            arm_axis_inertia,
            home_height,
        };
        // The home pose must be a regular configuration of the chosen branches.
        let mut ws = model.workspace();
        let home = model.home_pose();
        match model.inverse_jacobian(&mut ws, &home) {
            Ok(_) => Ok(model),
            Err(e) => Err(QuattroError::InvalidParameter {
                name: "branch".to_string(),
                value: f64::NAN,
                rule: format!("must make the home pose a regular configuration: {e}"),
            }),
        }
    }

    pub fn params(&self) -> &QuattroParams {
        &self.p
    }

    /// The mechanical stops of every arm.
    pub fn stops(&self) -> EndStops {
        EndStops {
            lower: self.p.stop_lower,
            upper: self.p.stop_upper,
            stiffness: self.p.stop_stiffness,
            damping: self.p.stop_damping,
        }
    }

    /// A fresh workspace for this model.
    pub fn workspace(&self) -> QuattroWorkspace {
        QuattroWorkspace::default()
    }

    /// Home height z_h (m): the nacelle height at which the arms sit at q ≈ 30°
    /// (exactly 30° for the default geometry, z_h = −0.8205342140136693 m; in general
    /// the mean of the four per-leg heights that put each arm at 30°, see `new`).
    pub fn home_height(&self) -> f64 {
        self.home_height
    }

    /// Home pose: `t_e = (0, 0, z_h)`, `θ = 0`.
    pub fn home_pose(&self) -> Pose {
        Pose {
            t: Vector3::new(0.0, 0.0, self.home_height),
            theta: 0.0,
        }
    }

    /// Base pivot `P_i` (leg index 0..4).
    pub fn base_pivot(&self, leg: usize) -> Vector3<f64> {
        self.pivot[leg]
    }

    /// Actuator axis `z_pi` (leg index 0..4).
    pub fn actuator_axis(&self, leg: usize) -> Vector3<f64> {
        self.axis[leg]
    }

    /// Nacelle joint `B_i = t_e − (c_i + ε_i (h/2) x_e)` of leg `leg` at `pose`.
    pub fn nacelle_joint<T: Real>(&self, leg: usize, pose: &Pose<T>) -> Vector3<T> {
        let (s, c) = pose.theta.sin_cos();
        let x_e = Vector3::new(c, s, T::zero());
        pose.t
            - (self.offset[leg].map(cst::<T>)
                + x_e * cst::<T>(EPSILON[leg] * 0.5 * self.p.nacelle_h))
    }

    /// Arm direction `x_p(q)` of leg `leg`.
    pub fn arm_direction<T: Real>(&self, leg: usize, q: T) -> Vector3<T> {
        let (s, c) = q.sin_cos();
        self.radial[leg].map(cst::<T>) * c - Vector3::<T>::z() * s
    }
}

pub(crate) fn check_finite3<T: Real>(
    v: &Vector3<T>,
    what: &'static str,
) -> Result<(), QuattroError> {
    if v.iter().all(|x| x.is_finite()) {
        Ok(())
    } else {
        Err(QuattroError::NonFinite { what })
    }
}

pub(crate) fn check_finite<T: Real>(x: T, what: &'static str) -> Result<(), QuattroError> {
    if x.is_finite() {
        Ok(())
    } else {
        Err(QuattroError::NonFinite { what })
    }
}

/// The real part of a scalar (itself for f64): what error messages report.
pub(crate) fn re<T: Real>(x: T) -> f64 {
    nalgebra::convert_unchecked(x)
}

/// `Σ x` as f64's `Iterator::sum` adds (from −0), for any scalar.
pub(crate) fn sum<T: Real>(x: impl IntoIterator<Item = T>) -> T {
    x.into_iter().fold(-T::zero(), |a, b| a + b)
}
