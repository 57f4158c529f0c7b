//! Dynamics: each leg by Kane's method with vector generalized speeds (the parallel-manipulator paper,
//! eqs. 18–26), gathered on the platform by Khalil's balance (eq. 1), arranged as
//! `A(X) [v̇; ω̇] + b(X, τ) = J_invᵀ f`.
//!
//! # Leg model
//! Lower body: mass m_b, centre `A + l_b u` (eq. 2); upper body: mass m_h, centre
//! `A + (q − l_h) u` (eq. 3); both turn with `ω_i = u × u̇` (eqs. 8–9) and have transverse
//! inertias I_b, I_h and no spin inertia. With the attachment point `B = A + q u` as the
//! leg's vector generalized speed (`Ḃ = q̇ u + q u̇`, equivalent to the parallel-manipulator paper's `{q̇, u̇}`),
//! the partial velocities (21) become `∂Ṡ_b/∂Ḃ = (l_b/q) P`,
//! `∂Ṡ_h/∂Ḃ = u uᵀ + ((q − l_h)/q) P`, `∂ω_i/∂Ḃ = [u]× / q` with `P = I − u uᵀ`.
//! Projecting the forces (23)–(26) on them (eqs. 19–20) gives the force that leg i
//! applies to the platform at B_i:
//!
//! `F_i = f_i u_i + Q_g,i − M_i B̈_i − c_i`, where
//! - `M_i = (I_eq/q²) P + m_h u uᵀ`, `I_eq = m_b l_b² + I_b + I_h + m_h (q − l_h)²`
//!   (leg inertia about A_i),
//! - `c_i = 2 q̇ (m_h (q − l_h)/q − I_eq/q²) u̇ + m_h l_h |u̇|² u` (Coriolis, centripetal),
//! - `Q_g,i = ((m_b l_b + m_h (q − l_h))/q) P g + m_h (uᵀ g) u` (weights),
//!
//! using `q̈ = uᵀB̈ + q|u̇|²` and `P ü = (P B̈ − 2 q̇ u̇)/q` from differentiating eq. (13).
//! The passive universal joint carries no torque (`γ⊥ = 0`) and the actuator's reaction on
//! the lower body is workless.
//!
//! # Platform (Khalil, eq. 1)
//! `m v̇ = m g + Σ F_i`, `I_w ω̇ + ω × I_w ω = Σ R B_i × F_i` (centre of mass at the frame
//! origin), `B̈_i = J_Bi τ̇ + ω × (ω × R B_i)`. Hence
//! `A = diag(m I₃, I_w) + Σ J_Biᵀ M_i J_Bi` and
//! `b = (−m g, ω × I_w ω) + Σ J_Biᵀ (M_i ω × (ω × R B_i) + c_i − Q_g,i)`.
//! `A` is the Hessian of the kinetic energy w.r.t. the twist, hence symmetric positive
//! definite for a platform with positive mass and inertia.
//!
//! # Actuator friction
//! Each prismatic actuator loses `φ_i = viscous_i q̇_i + coulomb_i tanh(q̇_i / v_eps)` of
//! its force (the parallel-manipulator paper notes after eq. 26 that friction is easy to add to the active
//! forces), so the platform equation reads `A τ̇ + b = J_invᵀ (f − φ(q̇))`. The passive
//! universal and spherical joints stay frictionless: their relative rates are not state
//! variables of this Cartesian model and the parallel-manipulator paper gives no data for them.
//!
//! # Mechanical stops
//! With `stop_stiffness > 0` each leg meets a stop at both ends of its stroke: a force
//! `s_i(q_i, q̇_i)` along the leg ([`crate::dynamics::end_stop::EndStops`]), so the platform
//! equation becomes `A τ̇ + b = J_invᵀ (f − φ(q̇) + s(q, q̇))`; the stops' springs add
//! `½ k δ_i²` to the potential energy and their dampers dissipate.
//!
//! The passive joints have a range too: with `joint_stop_stiffness > 0`, when the angle
//! `α_i = acos(n_i·u_i)` between leg i and its home direction n_i exceeds `joint_angle_max`
//! the joint meets a stop, a generalized force `τ_α(α, α̇)` on α. Its partial velocity with
//! respect to the leg's speed Ḃ_i is `∂α/∂B = −P n / (q sin α)` (from `u̇ = P Ḃ / q`), so it
//! adds `τ_α ∂α/∂B` to the force F_i the leg applies to the platform (Kane's generalized
//! active force, like the weights in eq. 20) and lives in `b`. Without it a platform left
//! alone under its holding forces turns about z until legs cross each other's paths: the
//! stroke alone does not stop that motion.

use super::kinematics::{constant, pose_derivative, unpack_state};
use super::{
    check_finite_slice, check_twist, re, GoughStewart, GsError, GsWorkspace, LegState, Pose, Twist,
    LEGS, STATE_LEN,
};
use crate::dynamics::end_stop::EndStops;
use crate::dynamics::spatial::{cst, Real};
use nalgebra::{Matrix3, Vector3, Vector6};

/// Kinetic and potential energy, body by body (J). Potential: gravity, zero at z = 0.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Energies<T: Real = f64> {
    pub platform_kinetic: T,
    pub platform_potential: T,
    pub lower_kinetic: [T; LEGS],
    pub lower_potential: [T; LEGS],
    pub upper_kinetic: [T; LEGS],
    pub upper_potential: [T; LEGS],
    /// Energy in the spring of each leg's mechanical stop, `½ k δ²`.
    pub stop_potential: [T; LEGS],
}

impl<T: Real> Default for Energies<T> {
    fn default() -> Self {
        let z = T::zero();
        Energies {
            platform_kinetic: z,
            platform_potential: z,
            lower_kinetic: [z; LEGS],
            lower_potential: [z; LEGS],
            upper_kinetic: [z; LEGS],
            upper_potential: [z; LEGS],
            stop_potential: [z; LEGS],
        }
    }
}

/// `Σ x` as f64's `Iterator::sum` adds (from −0), for any scalar.
pub(crate) fn sum<T: Real>(x: impl IntoIterator<Item = T>) -> T {
    x.into_iter().fold(-T::zero(), |a, b| a + b)
}

impl<T: Real> Energies<T> {
    pub fn kinetic(&self) -> T {
        self.platform_kinetic + sum(self.lower_kinetic) + sum(self.upper_kinetic)
    }
    pub fn potential(&self) -> T {
        self.platform_potential
            + sum(self.lower_potential)
            + sum(self.upper_potential)
            + sum(self.stop_potential)
    }
    pub fn total(&self) -> T {
        self.kinetic() + self.potential()
    }
}

fn skew<T: Real>(r: &Vector3<T>) -> Matrix3<T> {
    r.cross_matrix()
}

/// Angle α between a leg and its home direction n, and its rate `α̇ = −(n·u̇) / sin α`
/// (0 at α = 0, where the stop never acts).
fn joint_angle<T: Real>(leg: &LegState<T>, n: &Vector3<f64>) -> (T, T) {
    let n = constant::<T>(n);
    let c = n.dot(&leg.u).clamp(cst(-1.0), cst(1.0));
    let alpha = c.acos();
    let s = alpha.sin();
    let rate = if s > T::zero() {
        -n.dot(&leg.ud) / s
    } else {
        T::zero()
    };
    (alpha, rate)
}

/// Force on the platform at B of the joint stop on the leg's angle to `n`: `τ_α ∂α/∂B`.
fn joint_stop_force<T: Real>(stops: &EndStops, leg: &LegState<T>, n: &Vector3<f64>) -> Vector3<T> {
    if stops.stiffness == 0.0 {
        return Vector3::zeros();
    }
    let (alpha, rate) = joint_angle(leg, n);
    let tau = stops.force(alpha, rate);
    if re(tau) == 0.0 {
        return Vector3::zeros();
    }
    let n = constant::<T>(n);
    let pn = n - leg.u * leg.u.dot(&n);
    pn * (-tau / (leg.q * alpha.sin()))
}

impl GoughStewart {
    /// Fills `ws.mass` = A(X) and `ws.bias` = b(X, τ) from the kinematics already in `ws`.
    fn assemble<T: Real>(&self, ws: &mut GsWorkspace<T>, twist: &Twist<T>) {
        let p = &self.params;
        let (mb, lb, mh, lh) = (p.lower_mass, p.lower_com, p.upper_mass, p.upper_com);
        let g = constant::<T>(&self.gravity);
        let w = twist.w;
        let inertia_world = ws.rot * self.platform_inertia.map(cst::<T>) * ws.rot.transpose();

        // Platform Newton–Euler (centre of mass at the frame origin).
        ws.mass.fill(T::zero());
        ws.bias.fill(T::zero());
        for k in 0..3 {
            ws.mass[(k, k)] = cst(p.platform_mass);
        }
        ws.mass
            .fixed_view_mut::<3, 3>(3, 3)
            .copy_from(&inertia_world);
        let gyro = w.cross(&(inertia_world * w));
        for k in 0..3 {
            ws.bias[k] = cst::<T>(-p.platform_mass) * g[k];
            ws.bias[k + 3] = gyro[k];
        }

        let joint_stop = self.joint_stops();
        for (leg, n) in ws.legs.iter().zip(&self.neutral_directions) {
            let (q, u, ud, qd, r) = (leg.q, leg.u, leg.ud, leg.qd, leg.r);
            let arm_h = q - cst::<T>(lh); // distance A → upper centre
            let i_eq = cst::<T>(self.leg_inertia_about_base) + cst::<T>(mh) * arm_h * arm_h;
            let uut = u * u.transpose();
            let proj = Matrix3::identity() - uut;
            // Effective mass of the leg at B_i (Kane, eqs. 21–26).
            let m_leg: Matrix3<T> = proj * (i_eq / (q * q)) + uut * cst::<T>(mh);
            // Coriolis and centripetal terms.
            let c = ud * (cst::<T>(2.0) * qd * (cst::<T>(mh) * arm_h / q - i_eq / (q * q)))
                + u * (cst::<T>(mh * lh) * ud.norm_squared());
            // Weights projected on the partial velocities, eq. (20).
            let q_g = proj * g * ((cst::<T>(mb * lb) + cst::<T>(mh) * arm_h) / q)
                + u * (cst::<T>(mh) * u.dot(&g));
            let a_centripetal = w.cross(&w.cross(&r));
            let f_leg = m_leg * a_centripetal + c - q_g - joint_stop_force(&joint_stop, leg, n);

            // J_Biᵀ M J_Bi with J_Bi = (I, −[r]×): Khalil's J_vᵀ (eq. 1).
            let rx = skew(&r);
            let m_rx = m_leg * rx;
            let rx_m = rx * m_leg;
            let mut blk = ws.mass.fixed_view_mut::<3, 3>(0, 0);
            blk += m_leg;
            let mut blk = ws.mass.fixed_view_mut::<3, 3>(0, 3);
            blk -= m_rx;
            let mut blk = ws.mass.fixed_view_mut::<3, 3>(3, 0);
            blk += rx_m;
            let mut blk = ws.mass.fixed_view_mut::<3, 3>(3, 3);
            blk -= rx * m_rx;
            let moment = r.cross(&f_leg);
            for k in 0..3 {
                ws.bias[k] += f_leg[k];
                ws.bias[k + 3] += moment[k];
            }
        }
        // Remove rounding asymmetry so that A is exactly symmetric.
        for i in 0..6 {
            for j in 0..i {
                let s = cst::<T>(0.5) * (ws.mass[(i, j)] + ws.mass[(j, i)]);
                ws.mass[(i, j)] = s;
                ws.mass[(j, i)] = s;
            }
        }
    }

    /// Inverse kinematics then A(X) and b(X, τ) (read them with `ws.mass_matrix()`,
    /// `ws.bias()`).
    pub fn mass_matrix_and_bias<T: Real>(
        &self,
        ws: &mut GsWorkspace<T>,
        pose: &Pose<T>,
        twist: &Twist<T>,
    ) -> Result<(), GsError> {
        self.inverse_kinematics(ws, pose, twist)?;
        self.assemble(ws, twist);
        Ok(())
    }

    /// Actuator friction forces `φ_i(q̇_i)` (N) at the leg rates in `ws` (see the module
    /// comment).
    pub fn friction_forces<T: Real>(&self, ws: &GsWorkspace<T>) -> [T; LEGS] {
        let p = &self.params;
        std::array::from_fn(|i| {
            let qd = ws.legs[i].qd;
            let mut f = cst::<T>(p.viscous[i]) * qd;
            // tanh costs ~20 ns; skip it for the common frictionless actuator.
            if p.coulomb[i] != 0.0 {
                f += cst::<T>(p.coulomb[i]) * (qd / cst(p.friction_velocity)).tanh();
            }
            f
        })
    }

    /// Power dissipated by actuator friction `Σ φ_i q̇_i` (W, ≥ 0) at the rates in `ws`.
    pub fn friction_power<T: Real>(&self, ws: &GsWorkspace<T>) -> T {
        let phi = self.friction_forces(ws);
        sum(ws.legs.iter().zip(&phi).map(|(l, &f)| f * l.qd))
    }

    /// Forces of the mechanical stops along each leg `s_i(q_i, q̇_i)` (N, positive extends)
    /// at the kinematics in `ws`; all zero inside the stroke or without stops.
    pub fn stop_forces<T: Real>(&self, ws: &GsWorkspace<T>) -> [T; LEGS] {
        let stops = self.stops();
        std::array::from_fn(|i| stops.force(ws.legs[i].q, ws.legs[i].qd))
    }

    /// Power dissipated by the dampers of the leg and joint stops (W, ≥ 0) at the kinematics
    /// in `ws`.
    pub fn stop_dissipation<T: Real>(&self, ws: &GsWorkspace<T>) -> T {
        let (stops, joint) = (self.stops(), self.joint_stops());
        sum(ws.legs.iter().zip(&self.neutral_directions).map(|(l, n)| {
            let (alpha, rate) = joint_angle(l, n);
            stops.dissipation(l.q, l.qd) + joint.dissipation(alpha, rate)
        }))
    }

    /// Forward dynamics: `(v̇, ω̇)` from leg forces `f` (N, positive extends), solving
    /// `A(X) τ̇ = J_invᵀ (f − φ(q̇) + s(q, q̇)) − b` by Cholesky.
    pub fn forward_dynamics<T: Real>(
        &self,
        ws: &mut GsWorkspace<T>,
        pose: &Pose<T>,
        twist: &Twist<T>,
        f: &[T; LEGS],
    ) -> Result<Twist<T>, GsError> {
        check_finite_slice(f, "f")?;
        self.inverse_kinematics(ws, pose, twist)?;
        self.accelerations(ws, twist, f)
    }

    /// [`Self::forward_dynamics`] without the stroke and condition checks (see
    /// [`Self::inverse_kinematics_unchecked`]); the mass matrix must still be positive
    /// definite.
    pub fn forward_dynamics_unchecked<T: Real>(
        &self,
        ws: &mut GsWorkspace<T>,
        pose: &Pose<T>,
        twist: &Twist<T>,
        f: &[T; LEGS],
    ) -> Result<Twist<T>, GsError> {
        check_finite_slice(f, "f")?;
        self.inverse_kinematics_unchecked(ws, pose, twist)?;
        self.accelerations(ws, twist, f)
    }

    /// `A⁻¹ (J_invᵀ (f − φ + s) − b)` from the kinematics in `ws`.
    fn accelerations<T: Real>(
        &self,
        ws: &mut GsWorkspace<T>,
        twist: &Twist<T>,
        f: &[T; LEGS],
    ) -> Result<Twist<T>, GsError> {
        self.assemble(ws, twist);
        let phi = self.friction_forces(ws);
        let stop = self.stop_forces(ws);
        let net: [T; LEGS] = std::array::from_fn(|i| f[i] - phi[i] + stop[i]);
        let rhs = ws.j_inv.tr_mul(&Vector6::from(net)) - ws.bias;
        let chol = ws.mass.cholesky().ok_or(GsError::SingularMassMatrix)?;
        let acc = chol.solve(&rhs);
        Ok(Twist::from_vector(&acc))
    }

    /// Inverse dynamics: leg forces `f` (N) that produce the twist rate `twist_dot`
    /// (`(v̇, ω̇)`, world frame), solving `J_invᵀ (f − φ + s) = A(X) τ̇ + b` by LU.
    /// Generic in the scalar: dual numbers give the controllers' exact derivatives (the LU
    /// solve differentiates exactly).
    pub fn inverse_dynamics<T: Real>(
        &self,
        ws: &mut GsWorkspace<T>,
        pose: &Pose<T>,
        twist: &Twist<T>,
        twist_dot: &Twist<T>,
    ) -> Result<[T; LEGS], GsError> {
        check_twist(twist_dot, "twist_dot.v", "twist_dot.w")?;
        self.mass_matrix_and_bias(ws, pose, twist)?;
        let wrench = ws.mass * twist_dot.to_vector() + ws.bias;
        let mut f = self.forces_for_wrench(ws, &wrench)?;
        let phi = self.friction_forces(ws);
        let stop = self.stop_forces(ws);
        for ((fi, p), s) in f.iter_mut().zip(phi).zip(stop) {
            *fi += p - s;
        }
        Ok(f)
    }

    /// Solves `J_invᵀ f = wrench` with the Jacobian in `ws`.
    fn forces_for_wrench<T: Real>(
        &self,
        ws: &GsWorkspace<T>,
        wrench: &Vector6<T>,
    ) -> Result<[T; LEGS], GsError> {
        let f = ws
            .j_inv
            .transpose()
            .lu()
            .solve(wrench)
            .ok_or(GsError::SingularJacobian)?;
        if f.iter().any(|x| !x.is_finite()) {
            return Err(GsError::SingularJacobian);
        }
        Ok([f[0], f[1], f[2], f[3], f[4], f[5]])
    }

    /// Static leg forces holding `pose` at rest: `J_invᵀ (f + s) = b(X, 0)`, the weight
    /// wrench of platform and legs reduced to the platform, less what the stops carry.
    pub fn static_forces(&self, ws: &mut GsWorkspace, pose: &Pose) -> Result<[f64; LEGS], GsError> {
        let rest = Twist::zero();
        self.mass_matrix_and_bias(ws, pose, &rest)?;
        let wrench = ws.bias;
        let mut f = self.forces_for_wrench(ws, &wrench)?;
        for (fi, s) in f.iter_mut().zip(self.stop_forces(ws)) {
            *fi -= s;
        }
        Ok(f)
    }

    /// Flat-state ODE right-hand side, `x = [t(3), quat(4: w,x,y,z), v(3), ω(3)]`:
    /// `ṫ = v`, `q̇uat = ½ (0, ω) ⊗ quat`, `(v̇, ω̇)` = forward dynamics with leg forces `f`.
    /// The quaternion is normalised for the dynamics (see [`unpack_state`]).
    pub fn derivatives<T: Real>(
        &self,
        ws: &mut GsWorkspace<T>,
        x: &[T; STATE_LEN],
        f: &[T; LEGS],
        dx: &mut [T; STATE_LEN],
    ) -> Result<(), GsError> {
        self.derivatives_impl(ws, x, f, dx, true)
    }

    /// [`Self::derivatives`] without the stroke and condition checks: the integrator's
    /// trial stages may leave the domain; check accepted states with
    /// [`Self::check_domain`] after [`Self::inverse_kinematics_unchecked`].
    pub fn derivatives_unchecked<T: Real>(
        &self,
        ws: &mut GsWorkspace<T>,
        x: &[T; STATE_LEN],
        f: &[T; LEGS],
        dx: &mut [T; STATE_LEN],
    ) -> Result<(), GsError> {
        self.derivatives_impl(ws, x, f, dx, false)
    }

    fn derivatives_impl<T: Real>(
        &self,
        ws: &mut GsWorkspace<T>,
        x: &[T; STATE_LEN],
        f: &[T; LEGS],
        dx: &mut [T; STATE_LEN],
        checked: bool,
    ) -> Result<(), GsError> {
        let (pose, twist) = unpack_state(x)?;
        let acc = if checked {
            self.forward_dynamics(ws, &pose, &twist, f)?
        } else {
            self.forward_dynamics_unchecked(ws, &pose, &twist, f)?
        };
        pose_derivative(x, dx);
        for k in 0..3 {
            dx[7 + k] = acc.v[k];
            dx[10 + k] = acc.w[k];
        }
        Ok(())
    }

    /// Actuator power `Σ f_i q̇_i` (W) at the kinematics in `ws`.
    pub fn actuator_power<T: Real>(ws: &GsWorkspace<T>, f: &[T; LEGS]) -> T {
        sum(ws.legs.iter().zip(f).map(|(l, &fi)| fi * l.qd))
    }

    /// Kinetic and potential energy body by body (platform, each lower and upper leg body).
    /// Runs inverse kinematics (same errors).
    pub fn energies<T: Real>(
        &self,
        ws: &mut GsWorkspace<T>,
        pose: &Pose<T>,
        twist: &Twist<T>,
    ) -> Result<Energies<T>, GsError> {
        self.inverse_kinematics(ws, pose, twist)?;
        let p = &self.params;
        let g = constant::<T>(&self.gravity);
        let inertia_world = ws.rot * self.platform_inertia.map(cst::<T>) * ws.rot.transpose();
        let mut e = Energies {
            platform_kinetic: cst::<T>(0.5 * p.platform_mass) * twist.v.norm_squared()
                + cst::<T>(0.5) * twist.w.dot(&(inertia_world * twist.w)),
            platform_potential: cst::<T>(-p.platform_mass) * g.dot(&pose.position),
            ..Energies::default()
        };
        let (stops, joint) = (self.stops(), self.joint_stops());
        for (i, leg) in ws.legs.iter().enumerate() {
            let (alpha, _) = joint_angle(leg, &self.neutral_directions[i]);
            e.stop_potential[i] = stops.potential(leg.q) + joint.potential(alpha);
            let a = constant::<T>(&self.base_points[i]);
            let omega_leg = leg.u.cross(&leg.ud); // eq. (9)
            let w2 = omega_leg.norm_squared();
            // Lower body, eqs. (2), (6).
            let s_b = a + leg.u * cst::<T>(p.lower_com);
            let v_b = leg.ud * cst::<T>(p.lower_com);
            e.lower_kinetic[i] = cst::<T>(0.5 * p.lower_mass) * v_b.norm_squared()
                + cst::<T>(0.5 * p.lower_inertia) * w2;
            e.lower_potential[i] = cst::<T>(-p.lower_mass) * g.dot(&s_b);
            // Upper body, eqs. (3), (7).
            let arm = leg.q - cst(p.upper_com);
            let s_h = a + leg.u * arm;
            let v_h = leg.u * leg.qd + leg.ud * arm;
            e.upper_kinetic[i] = cst::<T>(0.5 * p.upper_mass) * v_h.norm_squared()
                + cst::<T>(0.5 * p.upper_inertia) * w2;
            e.upper_potential[i] = cst::<T>(-p.upper_mass) * g.dot(&s_h);
        }
        Ok(e)
    }
}
