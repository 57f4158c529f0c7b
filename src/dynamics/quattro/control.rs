//! Sensor-based control helpers for the Quattro (the parallel-manipulator paper, §4, eqs. 50–56).
//!
//! State estimation from the legs' "redundant variables": measured forearm directions
//! `x_ai`, `ẋ_ai` (e.g. by vision) and the actuator encoders `q_i`, `q̇_i`. The closure
//! of each leg (eq. 35, whose pairwise differences are eq. 56) is linear in the pose
//! unknowns once `x_a` and `x_p(q)` are known:
//!     `t_e − ε_i (h/2) x_e = P_i + ℓ x_p(q_i) + L x_ai + c_i =: m_i`,
//! 12 equations in 5 unknowns `(t_e, cos θ, sin θ)`, solved by linear least squares;
//! its time derivative
//!     `v − ε_i (h/2) ω_z y_e = ℓ q̇_i y_p(q_i) + L ẋ_ai`
//! gives 12 equations in the 4 unknowns `(v, ω_z)`. (From `x_a` alone, without the
//! encoders, eq. 56 has 13 linear unknowns — `(cos q_i, sin q_i)` per arm, `x_e`, `t_e`
//! — for 12 equations, so the encoders are what keeps the problem linear.)
//!
//! Computed torque (eqs. 51, 53–54): `Γ = Â u + ĥ` with, in the Cartesian form,
//! `Â = J⁻ᵀ A(X)` and `ĥ = J⁻ᵀ b(X, Ẋ) + τ_f`; the sensor-based form (eq. 54) uses the
//! pose and twist reconstructed linearly from the sensor signal.

use super::kinematics::{check_pose, check_twist, twist_vec, wrap_angle, QuattroWorkspace};
use super::{check_finite, check_finite3, re, Pose, Quattro, QuattroError, Twist, EPSILON};
use crate::dynamics::spatial::{cst, Real};
use nalgebra::{Matrix4, SMatrix, SVector, Vector3, Vector4};

/// One sample of the leg sensors.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LegMeasurements<T: Real = f64> {
    /// Actuator angles (rad) and rates (rad/s).
    pub q: [T; 4],
    pub qd: [T; 4],
    /// Forearm directions `x_ai` (unit, world frame) and their rates (1/s).
    pub forearm_dir: [Vector3<T>; 4],
    pub forearm_dir_rate: [Vector3<T>; 4],
}

/// Result of [`Quattro::estimate_state`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StateEstimate<T: Real = f64> {
    pub pose: Pose<T>,
    pub twist: Twist<T>,
    /// RMS of the 12 position residuals (m): a consistency check of the measurements.
    pub pose_residual_rms: T,
    /// RMS of the 12 velocity residuals (m/s).
    pub twist_residual_rms: T,
    /// `|(cos θ, sin θ)|` as estimated before normalisation (1 for exact data).
    pub direction_norm: T,
}

/// Desired trajectory sample: pose, twist and twist derivative.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reference {
    pub pose: Pose,
    pub twist: Twist,
    pub accel: Twist,
}

/// Cartesian PD gains on `(t_x, t_y, t_z, θ)`: `u = Ẍ_d + K_d (Ẋ_d − Ẋ) + K_p (X_d − X)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PdGains {
    pub kp: [f64; 4],
    pub kd: [f64; 4],
}

impl PdGains {
    /// Critically damped gains for the natural frequency `omega` (rad/s).
    pub fn critically_damped(omega: f64) -> Self {
        PdGains {
            kp: [omega * omega; 4],
            kd: [2.0 * omega; 4],
        }
    }

    /// Auxiliary control `u` (a Cartesian acceleration) for the estimate
    /// `(pose, twist)`; the yaw error is wrapped to (−π, π].
    pub fn acceleration(&self, reference: &Reference, pose: &Pose, tw: &Twist) -> Twist {
        let ep = reference.pose.t - pose.t;
        let eth = wrap_angle(reference.pose.theta - pose.theta);
        let ev = reference.twist.v - tw.v;
        let ew = reference.twist.wz - tw.wz;
        Twist {
            v: reference.accel.v
                + Vector3::new(
                    self.kd[0] * ev.x + self.kp[0] * ep.x,
                    self.kd[1] * ev.y + self.kp[1] * ep.y,
                    self.kd[2] * ev.z + self.kp[2] * ep.z,
                ),
            wz: reference.accel.wz + self.kd[3] * ew + self.kp[3] * eth,
        }
    }
}

impl Quattro {
    /// The sensor signals of the exact state `(pose, twist)`: encoders and forearm
    /// directions (what a vision system would observe).
    pub fn sensor_signals(
        &self,
        ws: &mut QuattroWorkspace,
        pose: &Pose,
        tw: &Twist,
    ) -> Result<LegMeasurements, QuattroError> {
        self.velocity_kinematics(ws, pose, tw)?;
        let l = &ws.legs;
        Ok(LegMeasurements {
            q: [l[0].q, l[1].q, l[2].q, l[3].q],
            qd: [l[0].qd, l[1].qd, l[2].qd, l[3].qd],
            forearm_dir: [
                l[0].forearm_dir,
                l[1].forearm_dir,
                l[2].forearm_dir,
                l[3].forearm_dir,
            ],
            forearm_dir_rate: [
                l[0].forearm_dir_rate,
                l[1].forearm_dir_rate,
                l[2].forearm_dir_rate,
                l[3].forearm_dir_rate,
            ],
        })
    }

    /// Pose and twist from the leg sensors by linear least squares (the Quattro
    /// counterpart of the parallel-manipulator paper, eq. 56 and its time derivative; see the module comment).
    /// Generic in the scalar (dual numbers: the sensor-based controller's derivatives).
    pub fn estimate_state<T: Real>(
        &self,
        meas: &LegMeasurements<T>,
    ) -> Result<StateEstimate<T>, QuattroError> {
        for i in 0..4 {
            check_finite(meas.q[i], "measured q")?;
            check_finite(meas.qd[i], "measured qd")?;
            check_finite3(&meas.forearm_dir[i], "measured forearm direction")?;
            check_finite3(&meas.forearm_dir_rate[i], "measured forearm direction rate")?;
        }
        let l = self.p.arm_length;
        let big_l = self.p.forearm_length;
        let hh = 0.5 * self.p.nacelle_h;

        // Position: rows k of leg i: y_k − ε_i (h/2) e_k = m_i,k, y = (t, cos θ, sin θ).
        // The rows are constants (f64); the right-hand side carries the measurements.
        let mut n5 = SMatrix::<T, 5, 5>::zeros();
        let mut r5 = SVector::<T, 5>::zeros();
        let mut m = [Vector3::zeros(); 4];
        for i in 0..4 {
            m[i] = self.pivot[i].map(cst::<T>)
                + self.arm_direction(i, meas.q[i]) * cst::<T>(l)
                + meas.forearm_dir[i] * cst::<T>(big_l)
                + self.offset[i].map(cst::<T>);
            for k in 0..3 {
                let mut row = SVector::<f64, 5>::zeros();
                row[k] = 1.0;
                if k < 2 {
                    row[3 + k] = -EPSILON[i] * hh;
                }
                n5 += (row * row.transpose()).map(cst::<T>);
                r5 += row.map(cst::<T>) * m[i][k];
            }
        }
        let y = n5
            .cholesky()
            .ok_or(QuattroError::IllPosed {
                what: "pose normal equations",
            })?
            .solve(&r5);
        let t = Vector3::new(y[0], y[1], y[2]);
        let direction_norm = y[3].hypot(y[4]);
        if !re(direction_norm).is_finite() || re(direction_norm) <= 0.0 {
            return Err(QuattroError::IllPosed {
                what: "estimated nacelle direction is zero",
            });
        }
        let theta = y[4].atan2(y[3]);
        let x_e = Vector3::new(y[3], y[4], T::zero());
        let mut pos_res = T::zero();
        for i in 0..4 {
            pos_res += (t - x_e * cst::<T>(EPSILON[i] * hh) - m[i]).norm_squared();
        }

        // Velocity: v − ε_i (h/2) ω_z y_e = ℓ q̇_i y_p(q_i) + L ẋ_ai.
        let (s, c) = theta.sin_cos();
        let y_e = Vector3::new(-s, c, T::zero());
        let mut n4 = Matrix4::<T>::zeros();
        let mut r4 = Vector4::<T>::zeros();
        let mut n = [Vector3::zeros(); 4];
        for i in 0..4 {
            let (sq, cq) = meas.q[i].sin_cos();
            let y_p = self.radial[i].map(cst::<T>) * (-sq) - Vector3::<T>::z() * cq;
            n[i] = y_p * (cst::<T>(l) * meas.qd[i]) + meas.forearm_dir_rate[i] * cst::<T>(big_l);
            for k in 0..3 {
                let mut row = Vector4::<T>::zeros();
                row[k] = T::one();
                row[3] = cst::<T>(-EPSILON[i] * hh) * y_e[k];
                n4 += row * row.transpose();
                r4 += row * n[i][k];
            }
        }
        let z = n4
            .cholesky()
            .ok_or(QuattroError::IllPosed {
                what: "twist normal equations",
            })?
            .solve(&r4);
        let v = Vector3::new(z[0], z[1], z[2]);
        let mut vel_res = T::zero();
        for i in 0..4 {
            vel_res += (v - y_e * (cst::<T>(EPSILON[i] * hh) * z[3]) - n[i]).norm_squared();
        }
        Ok(StateEstimate {
            pose: Pose { t, theta },
            twist: Twist { v, wz: z[3] },
            pose_residual_rms: (pos_res / cst::<T>(12.0)).sqrt(),
            twist_residual_rms: (vel_res / cst::<T>(12.0)).sqrt(),
            direction_norm,
        })
    }

    /// Actuator-space terms of the Cartesian computed torque (eq. 53):
    /// `Â = J⁻ᵀ A(X)` and `ĥ = J⁻ᵀ b(X, Ẋ) + τ_f`, so that `Γ = Â u + ĥ`.
    pub fn computed_torque_terms(
        &self,
        ws: &mut QuattroWorkspace,
        pose: &Pose,
        tw: &Twist,
    ) -> Result<(Matrix4<f64>, Vector4<f64>), QuattroError> {
        self.dynamics_terms(ws, pose, tw)?;
        self.check_parallel(ws)?;
        let lu = ws.jac.transpose().lu();
        let sing = QuattroError::ParallelSingularity {
            measure: ws.parallel_measure,
            tol: self.p.parallel_singularity_tol,
        };
        let a_hat = lu.solve(&ws.mass).ok_or(sing.clone())?;
        let h_hat = lu.solve(&ws.bias).ok_or(sing)? + ws.friction;
        Ok((a_hat, h_hat))
    }

    /// Cartesian computed torque `Γ = Â u + ĥ` (eqs. 51, 53) for the auxiliary
    /// acceleration `u = (v̇, ω̇_z)` at the state `(pose, twist)`.
    pub fn computed_torque(
        &self,
        ws: &mut QuattroWorkspace,
        pose: &Pose,
        tw: &Twist,
        u: &Twist,
    ) -> Result<[f64; 4], QuattroError> {
        check_pose(pose)?;
        check_twist(u, "auxiliary control u")?;
        let (a_hat, h_hat) = self.computed_torque_terms(ws, pose, tw)?;
        let g = a_hat * twist_vec(u) + h_hat;
        Ok([g[0], g[1], g[2], g[3]])
    }

    /// Sensor-based computed torque (eq. 54): estimate `(X, Ẋ)` linearly from the leg
    /// sensors, form `u` with the PD law and return `Γ = Â u + ĥ` and the estimate.
    pub fn sensor_computed_torque(
        &self,
        ws: &mut QuattroWorkspace,
        meas: &LegMeasurements,
        reference: &Reference,
        gains: &PdGains,
    ) -> Result<([f64; 4], StateEstimate), QuattroError> {
        check_pose(&reference.pose)?;
        check_twist(&reference.twist, "reference twist")?;
        check_twist(&reference.accel, "reference twist derivative")?;
        let est = self.estimate_state(meas)?;
        let u = gains.acceleration(reference, &est.pose, &est.twist);
        let tau = self.computed_torque(ws, &est.pose, &est.twist, &u)?;
        Ok((tau, est))
    }
}
