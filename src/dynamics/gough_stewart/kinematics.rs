//! Inverse kinematics in vector form (the parallel-manipulator paper, eqs. 13–17), the inverse kinematic
//! Jacobian and its condition number, forward kinematics by Newton on leg lengths, and the
//! flat-state helpers (quaternion derivative, renormalisation).

use super::{
    check_finite_slice, check_pose, check_twist, re, GoughStewart, GsError, GsWorkspace, LegState,
    Pose, Twist, LEGS, QUAT_NORM_TOLERANCE, STATE_LEN,
};
use crate::dynamics::spatial::{cst, Real};
use nalgebra::{Matrix3, Matrix6, Quaternion, UnitQuaternion, Vector3, Vector6, SVD};

/// Newton iterations allowed in forward kinematics.
const FK_MAX_ITERATIONS: usize = 50;
/// Forward kinematics stops when every leg length matches to this (m).
const FK_TOLERANCE: f64 = 1e-14;
/// Largest Newton step accepted in forward kinematics: translation (m), rotation (rad).
const FK_MAX_STEP_T: f64 = 0.1;
const FK_MAX_STEP_R: f64 = 0.3;

/// Normalised rotation of a pose (a `UnitQuaternion` built unchecked may be off unit).
fn rotation_of<T: Real>(pose: &Pose<T>) -> Matrix3<T> {
    UnitQuaternion::new_normalize(*pose.orientation.quaternion())
        .to_rotation_matrix()
        .into_inner()
}

/// Frobenius-norm condition number `‖J‖_F ‖J⁻¹‖_F` (∞ if singular or not finite).
/// It bounds the 2-norm one, `κ₂ ≤ κ_F ≤ 6 κ₂`, and costs one 6×6 LU inversion: measured
/// (release, 2-core dev machine) inverse kinematics takes 0.28 µs with it, while the SVD
/// for κ₂ alone takes 2.2 µs and would triple the cost of a forward-dynamics call.
pub(super) fn condition_number_frobenius<T: Real>(j: &Matrix6<T>) -> T {
    match j.try_inverse() {
        Some(inv) => {
            let k = j.norm() * inv.norm();
            if k.is_finite() {
                k
            } else {
                cst(f64::INFINITY)
            }
        }
        None => cst(f64::INFINITY),
    }
}

/// An f64 vector of the model's geometry as a constant of the scalar `T`.
pub(super) fn constant<T: Real>(v: &Vector3<f64>) -> Vector3<T> {
    v.map(cst)
}

/// 2-norm condition number σ_max / σ_min by SVD (∞ if singular or not finite).
pub(super) fn condition_number_2(j: &Matrix6<f64>) -> f64 {
    let sv = SVD::new(*j, false, false).singular_values;
    let (lo, hi) = (sv.min(), sv.max());
    if lo > 0.0 && hi.is_finite() {
        hi / lo
    } else {
        f64::INFINITY
    }
}

impl GoughStewart {
    /// Leg lengths and directions for a pose, the parallel-manipulator paper, eq. (13): `q_i u_i = R B_i + t − A_i`.
    /// No stroke check (used inside Newton, where iterates may wander).
    fn leg_geometry<T: Real>(
        &self,
        rot: &Matrix3<T>,
        t: &Vector3<T>,
        legs: &mut [LegState<T>; LEGS],
    ) {
        for (i, leg) in legs.iter_mut().enumerate() {
            let r = rot * constant::<T>(&self.platform_points[i]);
            let l = r + t - constant::<T>(&self.base_points[i]);
            let q = l.norm();
            leg.q = q;
            leg.u = l / q;
            leg.r = r;
        }
    }

    /// Rows `(u_iᵀ, (R B_i × u_i)ᵀ)` = `u_iᵀ J_Bi` with `J_Bi = (I₃, −[R B_i]×)`, eqs. (14), (16).
    fn jacobian_rows<T: Real>(legs: &[LegState<T>; LEGS], j: &mut Matrix6<T>) {
        for (i, leg) in legs.iter().enumerate() {
            let m = leg.r.cross(&leg.u);
            for k in 0..3 {
                j[(i, k)] = leg.u[k];
                j[(i, k + 3)] = m[k];
            }
        }
    }

    /// Without stops every leg must lie within its stroke; with stops a moving leg may press
    /// into them, and only a non-finite length is refused.
    fn check_stroke<T: Real>(&self, legs: &[LegState<T>; LEGS]) -> Result<(), GsError> {
        if self.params.stop_stiffness > 0.0 {
            return match legs.iter().position(|s| !s.q.is_finite()) {
                Some(index) => Err(GsError::NonFinite {
                    what: "leg.q",
                    index,
                }),
                None => Ok(()),
            };
        }
        self.check_within_stroke(legs)
    }

    /// Every leg of the kinematics in `ws` within its stroke `[q_min, q_max]`, stops or not
    /// (an initial pose cannot start pressed into a stop).
    pub fn check_within_stroke_of<T: Real>(&self, ws: &GsWorkspace<T>) -> Result<(), GsError> {
        self.check_within_stroke(&ws.legs)
    }

    fn check_within_stroke<T: Real>(&self, legs: &[LegState<T>; LEGS]) -> Result<(), GsError> {
        let (q_min, q_max) = (self.params.q_min, self.params.q_max);
        for (leg, s) in legs.iter().enumerate() {
            let q = re(s.q);
            // Written so that NaN fails too.
            if !(q >= q_min && q <= q_max) {
                return Err(GsError::LegOutOfStroke {
                    leg,
                    length: q,
                    q_min,
                    q_max,
                });
            }
        }
        Ok(())
    }

    /// Inverse kinematics at (pose, twist), the parallel-manipulator paper, eqs. (13)–(17). Fills `ws` with, per leg,
    /// `q_i`, `u_i`, `R B_i`, `q̇_i = u_iᵀ J_Bi τ`, `u̇_i = (I − u_i u_iᵀ) J_Bi τ / q_i`, and
    /// `J_inv` with its Frobenius-norm condition number.
    ///
    /// Errors: non-finite input, leg outside `[q_min, q_max]`, Frobenius condition number
    /// of `J_inv` above `condition_limit` (see [`Self::check_domain`]).
    pub fn inverse_kinematics<T: Real>(
        &self,
        ws: &mut GsWorkspace<T>,
        pose: &Pose<T>,
        twist: &Twist<T>,
    ) -> Result<(), GsError> {
        self.inverse_kinematics_unchecked(ws, pose, twist)?;
        self.check_domain(ws)
    }

    /// [`Self::inverse_kinematics`] without the stroke and condition checks and without
    /// the condition number (left NaN): for integrators that evaluate trial stages
    /// slightly outside the domain and check it on accepted steps only. Still refuses
    /// non-finite input and a degenerate quaternion.
    pub fn inverse_kinematics_unchecked<T: Real>(
        &self,
        ws: &mut GsWorkspace<T>,
        pose: &Pose<T>,
        twist: &Twist<T>,
    ) -> Result<(), GsError> {
        check_pose(pose)?;
        check_twist(twist, "twist.v", "twist.w")?;
        ws.rot = rotation_of(pose);
        self.leg_geometry(&ws.rot, &pose.position, &mut ws.legs);
        for leg in ws.legs.iter_mut() {
            // the parallel-manipulator paper, eq. (14): velocity of B_i = J_Bi τ = v + ω × R B_i
            let b_dot = twist.v + twist.w.cross(&leg.r);
            leg.qd = leg.u.dot(&b_dot); // eq. (16)
            leg.ud = (b_dot - leg.u * leg.qd) / leg.q; // eq. (17)
        }
        Self::jacobian_rows(&ws.legs, &mut ws.j_inv);
        ws.condition = cst(f64::NAN);
        Ok(())
    }

    /// The workspace checks of the kinematics in `ws`: every leg within its stroke, and the
    /// Frobenius condition number of `J_inv` (computed here) at most `condition_limit`.
    pub fn check_domain<T: Real>(&self, ws: &mut GsWorkspace<T>) -> Result<(), GsError> {
        self.check_stroke(&ws.legs)?;
        ws.condition = condition_number_frobenius(&ws.j_inv);
        let condition = re(ws.condition);
        if condition.is_nan() || condition > self.params.condition_limit {
            return Err(GsError::IllConditioned {
                condition,
                limit: self.params.condition_limit,
            });
        }
        Ok(())
    }

    /// Leg lengths of a pose (eq. 13), with the same checks as [`Self::inverse_kinematics`].
    pub fn leg_lengths(&self, ws: &mut GsWorkspace, pose: &Pose) -> Result<[f64; LEGS], GsError> {
        self.inverse_kinematics(ws, pose, &Twist::zero())?;
        Ok(ws.legs.map(|l| l.q))
    }

    /// Forward kinematics: the pose whose leg lengths are `q`, by Newton's method from
    /// `guess` (the assembly mode found is the one Newton reaches from there; the
    /// forward problem has several solutions). Each step solves `J_inv δ = q − q(X)` and
    /// updates `t += δ_t`, `R ← exp([δ_φ]×) R` (the rows of `J_inv` are exactly the
    /// derivatives of `q_i` for that perturbation). Converges when every leg matches to
    /// 1e-14 m; the result then passes [`Self::inverse_kinematics`] (stroke, condition),
    /// whose results are left in `ws`.
    pub fn forward_kinematics(
        &self,
        ws: &mut GsWorkspace,
        q: &[f64; LEGS],
        guess: &Pose,
    ) -> Result<Pose, GsError> {
        check_finite_slice(q, "leg.q")?;
        check_pose(guess)?;
        let mut t = guess.position;
        let mut quat = UnitQuaternion::new_normalize(*guess.orientation.quaternion());
        let mut residual = f64::INFINITY;
        let mut iterations = 0;
        while iterations < FK_MAX_ITERATIONS {
            let rot = quat.to_rotation_matrix().into_inner();
            self.leg_geometry(&rot, &t, &mut ws.legs);
            let mut e = Vector6::zeros();
            for i in 0..LEGS {
                e[i] = q[i] - ws.legs[i].q;
            }
            residual = e.amax();
            if !residual.is_finite() {
                break;
            }
            if residual <= FK_TOLERANCE {
                let pose = Pose::new(t, quat);
                self.inverse_kinematics(ws, &pose, &Twist::zero())?;
                return Ok(pose);
            }
            Self::jacobian_rows(&ws.legs, &mut ws.j_inv);
            // A singular Jacobian along the way means Newton cannot go on: no pose found.
            let Some(mut step) = ws.j_inv.lu().solve(&e) else {
                break;
            };
            // Clamp far jumps (≤ FK_MAX_STEP_T m, ≤ FK_MAX_STEP_R rad) so that a poor guess
            // does not throw the iterate out of the workspace; near convergence steps are
            // tiny and the quadratic rate is untouched.
            let dt = Vector3::new(step[0], step[1], step[2]).norm();
            let dr = Vector3::new(step[3], step[4], step[5]).norm();
            let shrink = (dt / FK_MAX_STEP_T).max(dr / FK_MAX_STEP_R).max(1.0);
            step /= shrink;
            t += Vector3::new(step[0], step[1], step[2]);
            quat = UnitQuaternion::from_scaled_axis(Vector3::new(step[3], step[4], step[5])) * quat;
            iterations += 1;
        }
        Err(GsError::ForwardKinematicsNotConverged {
            iterations,
            residual,
        })
    }
}

/// Packs a pose and twist into the flat ODE state `[t, quat(w,x,y,z), v, ω]`.
pub fn pack_state(pose: &Pose, twist: &Twist) -> [f64; STATE_LEN] {
    let q = pose.orientation.quaternion();
    [
        pose.position.x,
        pose.position.y,
        pose.position.z,
        q.w,
        q.i,
        q.j,
        q.k,
        twist.v.x,
        twist.v.y,
        twist.v.z,
        twist.w.x,
        twist.w.y,
        twist.w.z,
    ]
}

/// Unpacks the flat state; the quaternion is normalised (it must be finite and within
/// [`QUAT_NORM_TOLERANCE`] of unit norm).
pub fn unpack_state<T: Real>(x: &[T; STATE_LEN]) -> Result<(Pose<T>, Twist<T>), GsError> {
    check_finite_slice(x, "state")?;
    let quat = Quaternion::new(x[3], x[4], x[5], x[6]);
    let n = re(quat.norm());
    if (n - 1.0).abs() > QUAT_NORM_TOLERANCE {
        return Err(GsError::DegenerateQuaternion { norm: n });
    }
    let pose = Pose::new(
        Vector3::new(x[0], x[1], x[2]),
        UnitQuaternion::new_normalize(quat),
    );
    let twist = Twist::new(
        Vector3::new(x[7], x[8], x[9]),
        Vector3::new(x[10], x[11], x[12]),
    );
    Ok((pose, twist))
}

/// Kinematic part of the flat-state derivative: writes `dx[0..3] = v` and
/// `dx[3..7] = ½ (0, ω) ⊗ quat` (ω in the world frame, so it multiplies on the left; this
/// keeps `‖quat‖` constant along the exact flow). `dx[7..13]` is left untouched. Uses the
/// quaternion as stored, without normalising.
pub fn pose_derivative<T: Real>(x: &[T; STATE_LEN], dx: &mut [T; STATE_LEN]) {
    let (w, p) = (x[3], Vector3::new(x[4], x[5], x[6]));
    let omega = Vector3::new(x[10], x[11], x[12]);
    dx[0] = x[7];
    dx[1] = x[8];
    dx[2] = x[9];
    // (0, ω) ⊗ (w, p) = (−ω·p, w ω + ω × p)
    let vec = (omega * w + omega.cross(&p)) * cst::<T>(0.5);
    dx[3] = cst::<T>(-0.5) * omega.dot(&p);
    dx[4] = vec.x;
    dx[5] = vec.y;
    dx[6] = vec.z;
}

/// Normalises the quaternion of a flat state in place (call after each accepted step of
/// an integrator that does not preserve the norm). Errors on a zero or non-finite norm.
pub fn renormalise(x: &mut [f64; STATE_LEN]) -> Result<(), GsError> {
    let n = (x[3] * x[3] + x[4] * x[4] + x[5] * x[5] + x[6] * x[6]).sqrt();
    if !(n.is_finite() && n > 0.0) {
        return Err(GsError::DegenerateQuaternion { norm: n });
    }
    for c in &mut x[3..7] {
        *c /= n;
    }
    Ok(())
}
