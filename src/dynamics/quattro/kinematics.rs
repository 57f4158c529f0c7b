//! Quattro kinematics: closed-form IK per leg (the parallel-manipulator paper, eqs. 27–40), velocities,
//! the inverse kinematic Jacobian and Newton forward kinematics.

use super::{
    check_finite, check_finite3, re, ElbowBranch, Pose, Quattro, QuattroError, Twist, EPSILON,
};
use crate::dynamics::spatial::{cst, Real};
use nalgebra::{Matrix3x4, Matrix4, Vector3, Vector4};
use std::f64::consts::PI;

/// Per-leg kinematic quantities, filled by the kinematic calls of [`Quattro`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LegState<T: Real = f64> {
    /// Actuator angle q_i (rad) and rate (rad/s).
    pub q: T,
    pub qd: T,
    /// Arm direction `x_pi`, its derivative `y_pi = ∂x_pi/∂q_i = z_pi × x_pi`.
    pub arm_dir: Vector3<T>,
    pub arm_dir_dq: Vector3<T>,
    /// Forearm direction `x_ai` (unit, arm tip → `B_i`).
    pub forearm_dir: Vector3<T>,
    /// `ẋ_pi = q̇_i y_pi` and `ẋ_ai` (1/s), the parallel-manipulator paper, eq. (39).
    pub arm_dir_rate: Vector3<T>,
    pub forearm_dir_rate: Vector3<T>,
    /// Nacelle joint `B_i` (m).
    pub nacelle_joint: Vector3<T>,
    /// Singularity measure of the parallel-manipulator paper, eq. (38): `y_pi·x_ai` (dimensionless).
    pub singularity_measure: T,
    /// Row i of the inverse kinematic Jacobian, `q̇_i = jac_row·(v, ω_z)`, the parallel-manipulator paper, eq. (40):
    /// `x_aᵀ J_vi / (ℓ y_p·x_a)` with `J_vi = [I₃, −ε_i (h/2) y_e]`.
    pub jac_row: Vector4<T>,
    /// `ẋ_ai = forearm_rate_jac·(v, ω_z)`, the parallel-manipulator paper, eq. (39): `(J_vi − ℓ y_p jac_row) / L`.
    pub forearm_rate_jac: Matrix3x4<T>,
}

/// Mutable data reused by every call (no allocation on the hot path).
#[derive(Debug, Clone)]
pub struct QuattroWorkspace<T: Real = f64> {
    pub(super) legs: [LegState<T>; 4],
    /// Nacelle directions `x_e`, `y_e`.
    pub(super) x_e: Vector3<T>,
    pub(super) y_e: Vector3<T>,
    /// Inverse kinematic Jacobian J: `q̇ = J (v, ω_z)`.
    pub(super) jac: Matrix4<T>,
    /// det of the dimensionless leg direction matrix (parallel singularity measure).
    pub(super) parallel_measure: T,
    /// Cartesian mass matrix A(X), bias b(X, Ẋ) (with gravity), gravity part of b,
    /// actuator friction torques: `A Ẍ + b = Jᵀ (τ − τ_f)`.
    pub(super) mass: Matrix4<T>,
    pub(super) bias: Vector4<T>,
    pub(super) gravity: Vector4<T>,
    pub(super) friction: Vector4<T>,
    /// Torques of the arms' mechanical stops `τ_s(q, q̇)`: `A Ẍ + b = Jᵀ (τ − τ_f + τ_s)`.
    pub(super) stop: Vector4<T>,
}

impl<T: Real> Default for LegState<T> {
    fn default() -> Self {
        let z = T::zero();
        LegState {
            q: z,
            qd: z,
            arm_dir: Vector3::zeros(),
            arm_dir_dq: Vector3::zeros(),
            forearm_dir: Vector3::zeros(),
            arm_dir_rate: Vector3::zeros(),
            forearm_dir_rate: Vector3::zeros(),
            nacelle_joint: Vector3::zeros(),
            singularity_measure: z,
            jac_row: Vector4::zeros(),
            forearm_rate_jac: Matrix3x4::zeros(),
        }
    }
}

impl<T: Real> Default for QuattroWorkspace<T> {
    fn default() -> Self {
        QuattroWorkspace {
            legs: [LegState::default(); 4],
            x_e: Vector3::zeros(),
            y_e: Vector3::zeros(),
            jac: Matrix4::zeros(),
            parallel_measure: T::zero(),
            mass: Matrix4::zeros(),
            bias: Vector4::zeros(),
            gravity: Vector4::zeros(),
            friction: Vector4::zeros(),
            stop: Vector4::zeros(),
        }
    }
}

impl<T: Real> QuattroWorkspace<T> {
    /// Kinematics of leg `i` (0..4) from the last call.
    pub fn leg(&self, i: usize) -> &LegState<T> {
        &self.legs[i]
    }
    /// Inverse kinematic Jacobian from the last call (`q̇ = J (v, ω_z)`).
    pub fn jacobian(&self) -> &Matrix4<T> {
        &self.jac
    }
    /// Parallel singularity measure from the last call.
    pub fn parallel_measure(&self) -> T {
        self.parallel_measure
    }
    /// Cartesian mass matrix A(X) from the last dynamics call.
    pub fn mass_matrix(&self) -> &Matrix4<T> {
        &self.mass
    }
    /// Bias b(X, Ẋ) (Coriolis/centrifugal + gravity) from the last dynamics call.
    pub fn bias(&self) -> &Vector4<T> {
        &self.bias
    }
    /// Gravity part of the bias, `∂V/∂X`, from the last dynamics call.
    pub fn gravity(&self) -> &Vector4<T> {
        &self.gravity
    }
    /// Actuator friction torques `τ_f(q̇)` from the last dynamics call.
    pub fn friction(&self) -> &Vector4<T> {
        &self.friction
    }
    /// Torques of the arms' mechanical stops from the last dynamics call.
    pub fn stop(&self) -> &Vector4<T> {
        &self.stop
    }
}

const FK_MAX_ITERATIONS: usize = 60;
/// Forward kinematics stops when the actuator residual is below this (rad).
const FK_RESIDUAL_TOL: f64 = 1e-14;

pub(super) fn wrap_angle(a: f64) -> f64 {
    let mut x = a % (2.0 * PI);
    if x > PI {
        x -= 2.0 * PI;
    } else if x <= -PI {
        x += 2.0 * PI;
    }
    x
}

pub(super) fn check_pose<T: Real>(pose: &Pose<T>) -> Result<(), QuattroError> {
    check_finite3(&pose.t, "pose.p")?;
    check_finite(pose.theta, "pose.theta")
}

pub(super) fn check_twist<T: Real>(tw: &Twist<T>, what: &'static str) -> Result<(), QuattroError> {
    check_finite3(&tw.v, what)?;
    check_finite(tw.wz, what)
}

pub(super) fn twist_vec<T: Real>(tw: &Twist<T>) -> Vector4<T> {
    Vector4::new(tw.v.x, tw.v.y, tw.v.z, tw.wz)
}

pub(super) fn vec_twist<T: Real>(x: &Vector4<T>) -> Twist<T> {
    Twist {
        v: Vector3::new(x[0], x[1], x[2]),
        wz: x[3],
    }
}

impl Quattro {
    /// Closed-form IK of one leg (the parallel-manipulator paper, eq. 35 solved for q_i):
    /// `|B_i − P_i − ℓ x_p(q)| = L`  ⇔  `d·x_p(q) = K`, `K = (|d|² + ℓ² − L²)/(2ℓ)`,
    /// `d = B_i − P_i`. With `d·x_p = a cos q + b sin q = r cos(q − φ)`,
    /// `a = d·u_i`, `b = −d_z`: `q = φ ∓ acos(K/r)` (branch).
    fn leg_position<T: Real>(
        &self,
        i: usize,
        pose: &Pose<T>,
        leg: &mut LegState<T>,
    ) -> Result<(), QuattroError> {
        let l = self.p.arm_length;
        let big_l = self.p.forearm_length;
        let b = self.nacelle_joint(i, pose);
        let d = b - self.pivot[i].map(cst::<T>);
        let radial = self.radial[i].map(cst::<T>);
        let a = d.dot(&radial);
        let bz = -d.z;
        let r = a.hypot(bz);
        let k = (d.norm_squared() + cst::<T>(l * l) - cst::<T>(big_l * big_l)) / cst::<T>(2.0 * l);
        // r = 0: B_i on the actuator axis, where d·x_p does not depend on q.
        let ratio = if re(r) > 1e-12 * (l + big_l) {
            k / r
        } else {
            cst(f64::INFINITY)
        };
        if re(ratio).is_nan() || re(ratio).abs() > 1.0 {
            let ratio = re(ratio);
            return Err(QuattroError::Unreachable { leg: i + 1, ratio });
        }
        // q = φ ∓ β with cos φ = a/r, sin φ = b/r, cos β = K/r, sin β = σ ≥ 0:
        // cos q and sin q by the angle-sum formulas (no acos, one atan2).
        let sigma = (T::one() - ratio * ratio).max(T::zero()).sqrt();
        let sb = match self.p.branch[i] {
            ElbowBranch::Out => sigma,
            ElbowBranch::In => -sigma,
        };
        let cq = (a * ratio + bz * sb) / r;
        let sq = (bz * ratio - a * sb) / r;
        let q = sq.atan2(cq);
        let x_p = radial * cq - Vector3::z() * sq;
        let y_p = radial * (-sq) - Vector3::z() * cq;
        let x_a = (d - x_p * cst::<T>(l)) / cst::<T>(big_l);
        let measure = y_p.dot(&x_a);
        // the parallel-manipulator paper, eq. (38): the leg Jacobian carries 1/(y_p·x_a).
        if re(measure).abs() < self.p.serial_singularity_tol {
            return Err(QuattroError::SerialSingularity {
                leg: i + 1,
                measure: re(measure),
                tol: self.p.serial_singularity_tol,
            });
        }
        leg.q = q;
        leg.arm_dir = x_p;
        leg.arm_dir_dq = y_p;
        leg.forearm_dir = x_a;
        leg.nacelle_joint = b;
        leg.singularity_measure = measure;
        Ok(())
    }

    /// Inverse kinematics: actuator angles q (rad) at `pose`. Fills the position part
    /// of the workspace's legs, the Jacobian rows and the parallel singularity measure.
    pub fn inverse_kinematics<T: Real>(
        &self,
        ws: &mut QuattroWorkspace<T>,
        pose: &Pose<T>,
    ) -> Result<[T; 4], QuattroError> {
        check_pose(pose)?;
        let (s, c) = pose.theta.sin_cos();
        ws.x_e = Vector3::new(c, s, T::zero());
        ws.y_e = Vector3::new(-s, c, T::zero());
        let l = self.p.arm_length;
        let big_l = self.p.forearm_length;
        let hh = 0.5 * self.p.nacelle_h;
        let mut dirs = Matrix4::zeros();
        let mut q = [T::zero(); 4];
        for i in 0..4 {
            let mut leg = ws.legs[i];
            self.leg_position(i, pose, &mut leg)?;
            let x_a = leg.forearm_dir;
            let xa_ye = x_a.dot(&ws.y_e);
            // the parallel-manipulator paper, eq. (38)/(40): J_vi = [I₃, −ε_i (h/2) y_e] (from eqs. 36–37).
            let row = Vector4::new(x_a.x, x_a.y, x_a.z, cst::<T>(-EPSILON[i] * hh) * xa_ye);
            leg.jac_row = row / (cst::<T>(l) * leg.singularity_measure);
            let mut jv = Matrix3x4::zeros();
            jv.fixed_view_mut::<3, 3>(0, 0).fill_with_identity();
            jv.set_column(3, &(ws.y_e * cst::<T>(-EPSILON[i] * hh)));
            // the parallel-manipulator paper, eq. (39): ẋ_a = (J_v − ℓ y_p D_e^inv) τ_r / L.
            leg.forearm_rate_jac =
                (jv - (leg.arm_dir_dq * cst::<T>(l)) * leg.jac_row.transpose()) / cst::<T>(big_l);
            ws.jac.set_row(i, &leg.jac_row.transpose());
            dirs.set_row(
                i,
                &Vector4::new(x_a.x, x_a.y, x_a.z, cst::<T>(-EPSILON[i]) * xa_ye).transpose(),
            );
            ws.legs[i] = leg;
            q[i] = leg.q;
        }
        ws.parallel_measure = dirs.determinant();
        Ok(q)
    }

    /// Inverse kinematic Jacobian J at `pose`: `q̇ = J (v, ω_z)` (rows: the parallel-manipulator paper, eq. 40).
    pub fn inverse_jacobian(
        &self,
        ws: &mut QuattroWorkspace,
        pose: &Pose,
    ) -> Result<Matrix4<f64>, QuattroError> {
        self.inverse_kinematics(ws, pose)?;
        Ok(ws.jac)
    }

    /// Fills the rates of the legs for the twist `tw`, assuming the workspace holds
    /// the positions of the same pose.
    pub(super) fn leg_rates<T: Real>(&self, ws: &mut QuattroWorkspace<T>, tw: &Twist<T>) {
        let l = self.p.arm_length;
        let big_l = self.p.forearm_length;
        let hh = 0.5 * self.p.nacelle_h;
        let xd = twist_vec(tw);
        for i in 0..4 {
            let leg = &mut ws.legs[i];
            leg.qd = leg.jac_row.dot(&xd);
            leg.arm_dir_rate = leg.arm_dir_dq * leg.qd;
            // the parallel-manipulator paper, eq. (36)–(37): ℓ ẋ_p + L ẋ_a = v − ε (h/2) ω_z y_e.
            let b_dot = tw.v - ws.y_e * (cst::<T>(EPSILON[i] * hh) * tw.wz);
            leg.forearm_dir_rate = (b_dot - leg.arm_dir_rate * cst::<T>(l)) / cst::<T>(big_l);
        }
    }

    /// Inverse velocity kinematics: actuator rates q̇ (rad/s) for `(pose, twist)`;
    /// also fills `arm_dir_rate` and `forearm_dir_rate` of every leg.
    pub fn velocity_kinematics<T: Real>(
        &self,
        ws: &mut QuattroWorkspace<T>,
        pose: &Pose<T>,
        tw: &Twist<T>,
    ) -> Result<[T; 4], QuattroError> {
        check_twist(tw, "twist")?;
        self.inverse_kinematics(ws, pose)?;
        self.leg_rates(ws, tw);
        Ok([ws.legs[0].qd, ws.legs[1].qd, ws.legs[2].qd, ws.legs[3].qd])
    }

    /// Refuses a workspace whose parallel (type 2) singularity measure is below
    /// `parallel_singularity_tol`.
    pub fn check_parallel<T: Real>(&self, ws: &QuattroWorkspace<T>) -> Result<(), QuattroError> {
        let tol = self.p.parallel_singularity_tol;
        let measure = re(ws.parallel_measure);
        if measure.abs() < tol {
            Err(QuattroError::ParallelSingularity { measure, tol })
        } else {
            Ok(())
        }
    }

    /// Forward velocity kinematics: twist from actuator rates, `Ẋ = J⁻¹ q̇`.
    pub fn forward_velocity(
        &self,
        ws: &mut QuattroWorkspace,
        pose: &Pose,
        qd: &[f64; 4],
    ) -> Result<Twist, QuattroError> {
        for &x in qd {
            check_finite(x, "qd")?;
        }
        self.inverse_kinematics(ws, pose)?;
        self.check_parallel(ws)?;
        let x = ws.jac.lu().solve(&Vector4::from_column_slice(qd)).ok_or(
            QuattroError::ParallelSingularity {
                measure: ws.parallel_measure,
                tol: self.p.parallel_singularity_tol,
            },
        )?;
        let tw = vec_twist(&x);
        self.leg_rates(ws, &tw);
        Ok(tw)
    }

    /// Numerical forward kinematics: the pose whose IK (with the model's branches)
    /// gives the actuator angles `q`, by Newton's method on the four angles from
    /// `guess` (`∂q/∂X = J` since `θ̇ = ω_z`), with step halving when a step leaves
    /// the workspace. Converges to |q(X) − q| < 1e-14 rad (near roundoff).
    pub fn forward_kinematics(
        &self,
        ws: &mut QuattroWorkspace,
        q: &[f64; 4],
        guess: &Pose,
    ) -> Result<Pose, QuattroError> {
        for &x in q {
            check_finite(x, "q")?;
        }
        let mut x = *guess;
        let mut qx = self.inverse_kinematics(ws, &x)?;
        let mut last_residual = f64::INFINITY;
        for _ in 0..FK_MAX_ITERATIONS {
            let r = Vector4::from_fn(|i, _| wrap_angle(qx[i] - q[i]));
            let residual = r.amax();
            // At a parallel singularity the solution is not isolated: an error even
            // when the guess already matches q.
            self.check_parallel(ws)?;
            if residual <= FK_RESIDUAL_TOL {
                return Ok(x);
            }
            let dx = ws
                .jac
                .lu()
                .solve(&r)
                .ok_or(QuattroError::ParallelSingularity {
                    measure: ws.parallel_measure,
                    tol: self.p.parallel_singularity_tol,
                })?;
            // A step that no longer reduces the residual is the roundoff floor.
            if residual >= last_residual && residual < 1e-12 {
                self.inverse_kinematics(ws, &x)?;
                return Ok(x);
            }
            last_residual = residual;
            let mut step = 1.0;
            let mut accepted = false;
            for _ in 0..30 {
                let trial = Pose {
                    t: x.t - step * Vector3::new(dx[0], dx[1], dx[2]),
                    theta: x.theta - step * dx[3],
                };
                if let Ok(qt) = self.inverse_kinematics(ws, &trial) {
                    x = trial;
                    qx = qt;
                    accepted = true;
                    break;
                }
                step *= 0.5;
            }
            if !accepted {
                break;
            }
        }
        let r = Vector4::from_fn(|i, _| wrap_angle(qx[i] - q[i]));
        Err(QuattroError::NoConvergence {
            iterations: FK_MAX_ITERATIONS,
            residual: r.amax(),
        })
    }
}
