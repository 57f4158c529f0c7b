//! Computed-torque control support (the parallel-manipulator paper, §4.1, eqs. 50–54), in Cartesian space
//! (eq. 53) and sensor-based on the leg variables (eq. 54).

use super::{GoughStewart, GsError, GsWorkspace, Pose, Twist, LEGS};
use crate::dynamics::spatial::Real;
use nalgebra::Vector3;

/// Gains of [`cartesian_pd_command`] (1/s², 1/s), the same on every axis.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PdGains {
    pub kp: f64,
    pub kd: f64,
}

/// Auxiliary control `u` of eq. (51) as a PD + feed-forward in Cartesian space:
/// `u = τ̇_d + k_d (τ_d − τ) + k_p e`, with `e = (t_d − t, log(R_d Rᵀ))` (rotation vector
/// of the orientation error, world frame).
pub fn cartesian_pd_command(
    pose: &Pose,
    twist: &Twist,
    desired: &Pose,
    desired_twist: &Twist,
    desired_acc: &Twist,
    gains: &PdGains,
) -> Twist {
    let e_t = desired.position - pose.position;
    let e_r: Vector3<f64> = (desired.orientation * pose.orientation.inverse()).scaled_axis();
    Twist::new(
        desired_acc.v + (desired_twist.v - twist.v) * gains.kd + e_t * gains.kp,
        desired_acc.w + (desired_twist.w - twist.w) * gains.kd + e_r * gains.kp,
    )
}

impl GoughStewart {
    /// Cartesian computed-torque control, eq. (53): `f = J_inv⁻ᵀ (Â(X) u + ĥ(X, τ))` with
    /// `u` = `acc_cmd`, the auxiliary control (a commanded twist rate). `Â`, `ĥ` are this
    /// model's: build a model from estimated parameters to get estimates. With an exact
    /// model the closed loop is `τ̇ = u` (eq. 52). Numerically the inverse dynamics.
    pub fn computed_torque(
        &self,
        ws: &mut GsWorkspace,
        pose: &Pose,
        twist: &Twist,
        acc_cmd: &Twist,
    ) -> Result<[f64; LEGS], GsError> {
        self.inverse_dynamics(ws, pose, twist, acc_cmd)
    }

    /// Sensor-based computed torque, eq. (54), with the leg variables as the sensor signal:
    /// pose and twist come linearly from `(u, q, u̇, q̇)` (eq. 56, see
    /// [`Self::estimate_pose_from_legs`], [`Self::estimate_twist`]), then eq. (53).
    /// Returns the forces and the estimated state.
    #[allow(clippy::too_many_arguments)]
    pub fn computed_torque_from_legs(
        &self,
        ws: &mut GsWorkspace,
        u: &[Vector3<f64>; LEGS],
        q: &[f64; LEGS],
        u_dot: &[Vector3<f64>; LEGS],
        q_dot: &[f64; LEGS],
        acc_cmd: &Twist,
    ) -> Result<([f64; LEGS], Pose, Twist), GsError> {
        let pose = self.estimate_pose_from_legs(u, q)?;
        let twist = self.estimate_twist(&pose, u, q, u_dot, q_dot)?;
        let f = self.computed_torque(ws, &pose, &twist, acc_cmd)?;
        Ok((f, pose, twist))
    }
}

/// A desired platform motion from roll–pitch–yaw coordinates and their first two time
/// derivatives (what a Cartesian trajectory generator gives): the orientation
/// `R = Rz(ψ) Ry(θ) Rx(φ)`, the world-frame angular velocity
/// `ω = φ̇ a + θ̇ b + ψ̇ e_z` with `a = Rz Ry e_x`, `b = Rz e_y`, and its derivative
/// `ω̇ = φ̈ a + θ̈ b + ψ̈ e_z + φ̇ (ψ̇ e_z + θ̇ b) × a + θ̇ ψ̇ e_z × b`.
/// Returns `(R as a quaternion, ω, ω̇)`.
/// Generic in the scalar (dual numbers: the computed-torque controller's derivatives).
pub fn rpy_motion<T: Real>(
    rpy: &Vector3<T>,
    rpy_d: &Vector3<T>,
    rpy_dd: &Vector3<T>,
) -> (nalgebra::UnitQuaternion<T>, Vector3<T>, Vector3<T>) {
    let (sy, cy) = rpy.z.sin_cos();
    let (sp, cp) = rpy.y.sin_cos();
    let a = Vector3::new(cy * cp, sy * cp, -sp);
    let b = Vector3::new(-sy, cy, T::zero());
    let c = Vector3::<T>::z();
    let w = a * rpy_d.x + b * rpy_d.y + c * rpy_d.z;
    let w_zy = c * rpy_d.z + b * rpy_d.y;
    let w_dot = a * rpy_dd.x
        + b * rpy_dd.y
        + c * rpy_dd.z
        + w_zy.cross(&a) * rpy_d.x
        + c.cross(&b) * (rpy_d.y * rpy_d.z);
    let q = nalgebra::UnitQuaternion::from_euler_angles(rpy.x, rpy.y, rpy.z);
    (q, w, w_dot)
}
