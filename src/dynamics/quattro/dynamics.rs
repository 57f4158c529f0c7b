//! Quattro dynamics (the parallel-manipulator paper, eqs. 41–49) in the Cartesian coordinates of the nacelle.
//!
//! Bodies and how they are modelled:
//! - arm i: rigid body turning about the fixed actuator axis `z_pi` (`ω_p = q̇ z_p`,
//!   the parallel-manipulator paper, eq. 32), mass `m_p` at ℓ/2 (eq. 27), inertia `I_p` about its centre along
//!   `z_p`, plus rotor armature; together the inertia `I_ax = I_p + m_p ℓ²/4 + J_rot`
//!   about the actuator axis.
//! - forearm i (the parallelogram): its two bars keep the direction `x_a` and are
//!   offset by a constant vector along `z_p`, so they share one velocity field and act
//!   as one slender body: mass `m_a` at `P + ℓ x_p + (L/2) x_a` (eq. 28) and
//!   transverse inertia `I_a`, `Ī_a = I_a (I₃ − x_a x_aᵀ)`, with `ω_a = x_a × ẋ_a`
//!   (eq. 32). The bars' spin about their own axis (free at the ball joints) carries
//!   no inertia, so it is not a degree of freedom of the model.
//! - nacelle: the parallel-manipulator paper's eqs. (29)–(30), (49) carry four nacelle bodies `S_ni`, two
//!   translating (δ = 0) and two rotating parts offset by `δ (h/2) x_e`, δ = ∓1. For
//!   equal rotating parts the cross terms in δ cancel pairwise and what remains is a
//!   translating mass at `t_e` plus a rotating inertia about z; doc/models.md §4 gives that
//!   lumped equivalent directly: `m_n + m_payload` at `t_e`, `I_n` about z.
//!
//! Assembly (Khalil's scheme, the parallel-manipulator paper, eq. 1, with Kane's partial velocities, eqs. 41–43,
//! written as Jacobians of each body with respect to `Ẋ = (v, ω_z)`): each leg's body
//! velocities are linear in Ẋ through `q̇ = J_i Ẋ` and `ẋ_a = K_ai Ẋ` (eqs. 38–40), so
//! the legs' inertia and weight forces map onto the nacelle through the transposed
//! Jacobians and the nacelle equation reads
//!     `A(X) Ẍ + b(X, Ẋ) = Jᵀ (τ − τ_f(q̇))`,
//!     `A = diag(M, M, M, I_n) + Σ_i [I_ax J_iᵀJ_i + m_a J_Saᵀ J_Sa + I_a K_aᵀ K_a]`,
//!     `b = (0, 0, M g, 0) + Σ_i [J_iᵀ (I_ax q̈_i⁰ + m_p g (ℓ/2) y_p,z)
//!          + m_a J_Saᵀ (S̈_a⁰ + g e_z) + I_a K_aᵀ ẍ_a⁰]`,
//! where `⁰` marks the velocity-product part of an acceleration (its value at Ẍ = 0)
//! and `Jᵀ τ = Σ_i J_iᵀ τ_i` is the actuators' generalized force (eq. 44, `T_p = γ z_p`).
//! `A` is symmetric positive definite for every regular pose (M, I_n > 0), so forward
//! dynamics needs no invertible J; inverse dynamics solves with Jᵀ and fails at a
//! parallel singularity.
//!
//! Mechanical stops: with `stop_stiffness > 0` every arm meets a stop beyond
//! `[stop_lower, stop_upper]`, a torque `τ_s(q, q̇)` on its joint
//! ([`crate::dynamics::end_stop::EndStops`]); the equation becomes
//! `A Ẍ + b = Jᵀ (τ − τ_f + τ_s)`, the stops' springs add `½ k δ²` to the potential energy and
//! their dampers dissipate.

use super::kinematics::{check_pose, check_twist, twist_vec, vec_twist, QuattroWorkspace};
use super::{re, sum, Pose, Quattro, QuattroError, Twist, EPSILON};
use crate::dynamics::spatial::{cst, Real};
use nalgebra::{Matrix3x4, Matrix4, Vector3, Vector4};

/// Energies (J) body by body; potential energies relative to z = 0 (base plane).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Energies<T: Real = f64> {
    /// Arm i (with its rotor): `½ m_p |Ṡ_p|² + ½ (I_p + J_rot) q̇²`.
    pub arm_kinetic: [T; 4],
    /// Forearm i: `½ m_a |Ṡ_a|² + ½ I_a |ẋ_a|²`.
    pub forearm_kinetic: [T; 4],
    /// Nacelle + payload: `½ M |v|² + ½ I_n ω_z²`.
    pub nacelle_kinetic: T,
    pub arm_potential: [T; 4],
    pub forearm_potential: [T; 4],
    pub nacelle_potential: T,
    /// Energy in the spring of each arm's stop, `½ k δ²`.
    pub stop_potential: [T; 4],
}

impl<T: Real> Default for Energies<T> {
    fn default() -> Self {
        let z = T::zero();
        Energies {
            arm_kinetic: [z; 4],
            forearm_kinetic: [z; 4],
            nacelle_kinetic: z,
            arm_potential: [z; 4],
            forearm_potential: [z; 4],
            nacelle_potential: z,
            stop_potential: [z; 4],
        }
    }
}

impl<T: Real> Energies<T> {
    pub fn kinetic(&self) -> T {
        sum(self.arm_kinetic) + sum(self.forearm_kinetic) + self.nacelle_kinetic
    }
    pub fn potential(&self) -> T {
        sum(self.arm_potential)
            + sum(self.forearm_potential)
            + self.nacelle_potential
            + sum(self.stop_potential)
    }
    pub fn total(&self) -> T {
        self.kinetic() + self.potential()
    }
}

impl Quattro {
    /// Fills the workspace with the kinematics at `(pose, twist)` and the dynamic
    /// terms `A(X)`, `b(X, Ẋ)`, the gravity part of b and the friction torques.
    pub fn dynamics_terms<T: Real>(
        &self,
        ws: &mut QuattroWorkspace<T>,
        pose: &Pose<T>,
        tw: &Twist<T>,
    ) -> Result<(), QuattroError> {
        self.velocity_kinematics(ws, pose, tw)?;
        let l = self.p.arm_length;
        let big_l = self.p.forearm_length;
        let hh = 0.5 * self.p.nacelle_h;
        let g = self.p.g;
        let m_p = self.p.arm_mass;
        let m_a = self.p.forearm_mass;
        let i_a = self.p.forearm_inertia;
        let m = self.nacelle_total_mass;

        let mut a = Matrix4::from_diagonal(&Vector4::new(m, m, m, self.p.nacelle_inertia).map(cst));
        let mut grav: Vector4<T> = Vector4::new(0.0, 0.0, m * g, 0.0).map(cst);
        let mut vel = Vector4::zeros();
        let x_e = ws.x_e;
        for i in 0..4 {
            let leg = &ws.legs[i];
            let j = leg.jac_row;
            let ka = &leg.forearm_rate_jac;
            let (x_p, y_p, x_a) = (leg.arm_dir, leg.arm_dir_dq, leg.forearm_dir);
            let qd = leg.qd;
            // Centripetal part of B̈_i: B̈ = v̇ − ε(h/2)(ω̇ y_e − ω_z² x_e).
            let b_dd0 = x_e * (cst::<T>(EPSILON[i] * hh) * tw.wz * tw.wz);
            // Velocity-product part of q̈ from x_a·(ℓ ẍ_p + L ẍ_a) = x_a·B̈ with
            // ẍ_p = q̈ y_p − q̇² x_p and x_a·ẍ_a = −|ẋ_a|² (second derivative of eq. 35).
            let (l_, big_l_) = (cst::<T>(l), cst::<T>(big_l));
            let qdd0 = (x_a.dot(&b_dd0)
                + l_ * qd * qd * x_p.dot(&x_a)
                + big_l_ * leg.forearm_dir_rate.norm_squared())
                / (l_ * leg.singularity_measure);
            let xpdd0 = y_p * qdd0 - x_p * (qd * qd);
            let xadd0 = (b_dd0 - xpdd0 * l_) / big_l_;
            // Forearm centre S_a = P + ℓ x_p + (L/2) x_a (eq. 28): Jacobian and bias.
            let j_sa: Matrix3x4<T> = (y_p * l_) * j.transpose() + ka * cst::<T>(0.5 * big_l);
            let sadd0 = xpdd0 * l_ + xadd0 * cst::<T>(0.5 * big_l);

            let i_ax = cst::<T>(self.arm_axis_inertia[i]);
            // Arm (eqs. 41, 44–45): rotation about z_p, mass centre at ℓ/2.
            a += (j * i_ax) * j.transpose();
            vel += j * (i_ax * qdd0);
            grav += j * (cst::<T>(m_p * g * 0.5 * l) * y_p.z);
            // Forearm (eqs. 42, 46–47): translation of S_a and rotation x_a × ẋ_a.
            let (m_a_, i_a_) = (cst::<T>(m_a), cst::<T>(i_a));
            a += (j_sa.transpose() * m_a_) * j_sa + (ka.transpose() * i_a_) * ka;
            vel += (j_sa.transpose() * m_a_) * sadd0 + (ka.transpose() * i_a_) * xadd0;
            grav += (j_sa.transpose() * cst::<T>(m_a * g)) * Vector3::z();
        }
        ws.mass = a;
        ws.gravity = grav;
        ws.bias = vel + grav;
        for i in 0..4 {
            let qd = ws.legs[i].qd;
            let mut f = cst::<T>(self.p.viscous[i]) * qd;
            // tanh costs ~20 ns; skip it for the common frictionless joint.
            if self.p.coulomb[i] != 0.0 {
                f += cst::<T>(self.p.coulomb[i]) * (qd / cst(self.p.friction_velocity)).tanh();
            }
            ws.friction[i] = f;
        }
        let stops = self.stops();
        for i in 0..4 {
            ws.stop[i] = stops.force(ws.legs[i].q, ws.legs[i].qd);
        }
        Ok(())
    }

    /// Cartesian mass matrix A(X) (kinetic energy `T = ½ Ẋᵀ A Ẋ`).
    pub fn mass_matrix(
        &self,
        ws: &mut QuattroWorkspace,
        pose: &Pose,
    ) -> Result<Matrix4<f64>, QuattroError> {
        self.dynamics_terms(ws, pose, &Twist::ZERO)?;
        Ok(ws.mass)
    }

    /// Inverse dynamics: actuator torques τ (N·m) that produce the twist derivative
    /// `accel = (v̇, ω̇_z)` at `(pose, twist)`: `τ = J⁻ᵀ (A Ẍ + b) + τ_f`.
    /// Generic in the scalar: dual numbers give the controllers' exact derivatives.
    pub fn inverse_dynamics<T: Real>(
        &self,
        ws: &mut QuattroWorkspace<T>,
        pose: &Pose<T>,
        tw: &Twist<T>,
        accel: &Twist<T>,
    ) -> Result<[T; 4], QuattroError> {
        check_twist(accel, "twist derivative")?;
        self.dynamics_terms(ws, pose, tw)?;
        let wrench = ws.mass * twist_vec(accel) + ws.bias;
        self.actuator_torques_for(ws, &wrench)
    }

    /// τ with `Jᵀ (τ − τ_f + τ_s) = wrench`, using the workspace's current terms.
    pub(super) fn actuator_torques_for<T: Real>(
        &self,
        ws: &QuattroWorkspace<T>,
        wrench: &Vector4<T>,
    ) -> Result<[T; 4], QuattroError> {
        self.check_parallel(ws)?;
        let t = ws
            .jac
            .transpose()
            .lu()
            .solve(wrench)
            .ok_or(QuattroError::ParallelSingularity {
                measure: re(ws.parallel_measure),
                tol: self.p.parallel_singularity_tol,
            })?;
        let tau = t + ws.friction - ws.stop;
        Ok([tau[0], tau[1], tau[2], tau[3]])
    }

    /// Forward dynamics: twist derivative `(v̇, ω̇_z)` under actuator torques τ (N·m):
    /// `Ẍ = A⁻¹ (Jᵀ (τ − τ_f + τ_s) − b)` (Cholesky of the SPD A).
    pub fn forward_dynamics<T: Real>(
        &self,
        ws: &mut QuattroWorkspace<T>,
        pose: &Pose<T>,
        tw: &Twist<T>,
        tau: &[T; 4],
    ) -> Result<Twist<T>, QuattroError> {
        for &t in tau {
            super::check_finite(t, "tau")?;
        }
        self.dynamics_terms(ws, pose, tw)?;
        let tau_net = Vector4::from_column_slice(tau) - ws.friction + ws.stop;
        let rhs = ws.jac.transpose() * tau_net - ws.bias;
        let chol = ws.mass.cholesky().ok_or(QuattroError::IllPosed {
            what: "Cartesian mass matrix is not positive definite",
        })?;
        Ok(vec_twist(&chol.solve(&rhs)))
    }

    /// State derivative for `x = [t(3), θ, v(3), ω_z]`: `dx = [v, ω_z, v̇, ω̇_z]`.
    pub fn derivatives<T: Real>(
        &self,
        ws: &mut QuattroWorkspace<T>,
        x: &[T; 8],
        tau: &[T; 4],
        dx: &mut [T; 8],
    ) -> Result<(), QuattroError> {
        let (pose, tw) = state_to_pose_twist(x);
        let acc = self.forward_dynamics(ws, &pose, &tw, tau)?;
        dx[..3].copy_from_slice(tw.v.as_slice());
        dx[3] = tw.wz;
        dx[4..7].copy_from_slice(acc.v.as_slice());
        dx[7] = acc.wz;
        Ok(())
    }

    /// Energies body by body at `(pose, twist)`.
    pub fn energies<T: Real>(
        &self,
        ws: &mut QuattroWorkspace<T>,
        pose: &Pose<T>,
        tw: &Twist<T>,
    ) -> Result<Energies<T>, QuattroError> {
        self.velocity_kinematics(ws, pose, tw)?;
        let l = self.p.arm_length;
        let big_l = self.p.forearm_length;
        let g = self.p.g;
        let mut e = Energies::default();
        for i in 0..4 {
            let leg = &ws.legs[i];
            let pivot = self.pivot[i].map(cst::<T>);
            let s_p = pivot + leg.arm_dir * cst::<T>(0.5 * l);
            let s_a = pivot + leg.arm_dir * cst::<T>(l) + leg.forearm_dir * cst::<T>(0.5 * big_l);
            let v_p = leg.arm_dir_rate * cst::<T>(0.5 * l);
            let v_a = leg.arm_dir_rate * cst::<T>(l) + leg.forearm_dir_rate * cst::<T>(0.5 * big_l);
            e.arm_kinetic[i] = cst::<T>(0.5 * self.p.arm_mass) * v_p.norm_squared()
                + cst::<T>(0.5 * (self.p.arm_inertia + self.p.armature[i])) * leg.qd * leg.qd;
            e.forearm_kinetic[i] = cst::<T>(0.5 * self.p.forearm_mass) * v_a.norm_squared()
                + cst::<T>(0.5 * self.p.forearm_inertia) * leg.forearm_dir_rate.norm_squared();
            e.arm_potential[i] = cst::<T>(self.p.arm_mass * g) * s_p.z;
            e.forearm_potential[i] = cst::<T>(self.p.forearm_mass * g) * s_a.z;
        }
        e.nacelle_kinetic = cst::<T>(0.5 * self.nacelle_total_mass) * tw.v.norm_squared()
            + cst::<T>(0.5 * self.p.nacelle_inertia) * tw.wz * tw.wz;
        e.nacelle_potential = cst::<T>(self.nacelle_total_mass * g) * pose.t.z;
        let stops = self.stops();
        for i in 0..4 {
            e.stop_potential[i] = stops.potential(ws.legs[i].q);
        }
        Ok(e)
    }

    /// Actuator torques that hold `pose` at rest: `Jᵀ τ = ∂V/∂X` (weight wrench).
    pub fn static_torques(
        &self,
        ws: &mut QuattroWorkspace,
        pose: &Pose,
    ) -> Result<[f64; 4], QuattroError> {
        check_pose(pose)?;
        self.dynamics_terms(ws, pose, &Twist::ZERO)?;
        let grav = ws.gravity;
        self.actuator_torques_for(ws, &grav)
    }

    /// Power dissipated by the stops' dampers (W, ≥ 0) at the workspace's kinematics.
    pub fn stop_dissipation<T: Real>(&self, ws: &QuattroWorkspace<T>) -> T {
        let stops = self.stops();
        sum((0..4).map(|i| stops.dissipation(ws.legs[i].q, ws.legs[i].qd)))
    }

    /// Mechanical power of the actuators `Σ τ_i q̇_i` (W) at the workspace's rates.
    pub fn actuator_power<T: Real>(&self, ws: &QuattroWorkspace<T>, tau: &[T; 4]) -> T {
        sum((0..4).map(|i| tau[i] * ws.legs[i].qd))
    }
}

/// Splits the flat state `[t(3), θ, v(3), ω_z]`.
pub fn state_to_pose_twist<T: Real>(x: &[T; 8]) -> (Pose<T>, Twist<T>) {
    (
        Pose {
            t: Vector3::new(x[0], x[1], x[2]),
            theta: x[3],
        },
        Twist {
            v: Vector3::new(x[4], x[5], x[6]),
            wz: x[7],
        },
    )
}

/// Builds the flat state `[t(3), θ, v(3), ω_z]`.
pub fn pose_twist_to_state(pose: &Pose, tw: &Twist) -> [f64; 8] {
    [
        pose.t.x, pose.t.y, pose.t.z, pose.theta, tw.v.x, tw.v.y, tw.v.z, tw.wz,
    ]
}
