//! Rigid serial chains from DH tables (standard or modified): forward kinematics, geometric
//! Jacobian, inverse dynamics (RNEA), joint-space inertia (CRBA), forward dynamics (ABA) and
//! energies, for a fixed joint count `N`, with no heap use on any evaluation path.
//!
//! Model/data split as in Pinocchio: `SerialChain<N>` is the immutable model (DH table,
//! bodies, drives, constants precomputed at construction), `ChainData<N>` the workspace that
//! every evaluation writes into and that is reused from call to call.
//!
//! Frames and units: frame 0 is the base (= world); gravity is a vector in frame 0 (m/s²);
//! angles rad, lengths m, torques N·m (N for prismatic joints). Joint i is numbered 1..N in
//! names and messages (as in the DH table and the FMI variable names) and stored at index
//! i − 1 in arrays and vectors.
//!
//! Dynamics, joint by joint: `tau = M(q) qdd + h(q, qd) + armature·qdd + friction(qd)`, where
//! `friction_i = viscous_i·qd_i + coulomb_i·tanh(qd_i / v_eps)` (see `JointDrive`).
//!
//! Internal representation (why it is not the DH frames themselves): all recursions run on
//! *joint frames* whose z axis is the joint axis, so the motion subspace of every joint is
//! the constant `S = (e_z, 0)` (revolute) or `(0, e_z)` (prismatic) and every projection
//! `Sᵀ·X` is the selection of one component, not a product. Joint frame i is the frame that
//! joint i moves, taken right after the joint motion:
//! - modified DH: joint i turns/slides about z_i of DH frame i, so joint frame i *is* DH
//!   frame i and body data (given in DH frame i) are used as they are;
//! - standard DH: joint i moves about z_{i−1}, so joint frame i = T_{i−1}·Rot_z(q_i) (or
//!   Trans_z) and DH frame i = joint frame i · B_i with the constant
//!   `B_i = Rot_z(θ_offset)·Trans_z(d)·Trans_x(a)·Rot_x(α)` of row i. Body i, rigid with DH
//!   frame i, is re-expressed in joint frame i through B_i once, at construction.
//!
//! In both cases joint frame i = joint frame (i−1) · F_i · J_i(q_i), with a constant F_i and
//! `J_i = Rot_z(q_i)` or `Trans_z(q_i)`. Spatial quantities are kept as pairs of 3-vectors
//! (angular, linear) and spatial inertias as three 3×3 blocks, in the local joint frame:
//! the 6×6 algebra of Featherstone's algorithms written out in 3×3 pieces.
//!
//! Two ways of applying F_i · J_i, on purpose: kinematics, RNEA and CRBA use the 3×3
//! rotation and offset; the ABA (the hot path of simulation) applies them as the DH row's
//! elementary steps (rotations about x/z, translations along x/z, ±90° twists as index
//! swaps), which needs about a third of the arithmetic. The tests compare the two, so each
//! checks the other.
//!
//! Speed (ZORO-1, 6 DOF, this 2-core shared Xeon, release build, default target):
//! `aba` ≈ 430 ns, `rnea` ≈ 220 ns, `mass_matrix` ≈ 400 ns per call (minimum of 30 rounds
//! of 100k calls on 64 random states); `aba` ≈ 60 ns of it is the six sin_cos.

use crate::dynamics::rigid_body::{BodyError, Frame, RigidBody};
use crate::dynamics::spatial::{
    cst, force_to_parent, inertia_to_parent, motion_to_child, rot_mat, rot_sym, rot_vec, rot_vec_t,
    shift_inertia_along, sym_rank1_sub, BodyInertia, Inertia6, Real,
};
use nalgebra::{Matrix3, SMatrix, SVector, Vector3};
use std::fmt;

pub use crate::dynamics::rigid_body::DhConvention;

/// Kind of joint of one DH row.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum JointType {
    /// θ = q + theta_offset, d fixed.
    Revolute,
    /// d = q + d, θ = theta_offset.
    Prismatic,
}

/// One row of a DH table. For `DhConvention::Modified`, `alpha` and `a` of row i are
/// α_{i−1} and a_{i−1} (Craig's table layout); for `Standard` they are α_i and a_i.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DhJoint {
    pub kind: JointType,
    /// Twist α (rad).
    pub alpha: f64,
    /// Length a (m).
    pub a: f64,
    /// Offset d (m); for a prismatic joint the value of d at q = 0.
    pub d: f64,
    /// Joint angle θ at q = 0 (rad).
    pub theta_offset: f64,
}

impl DhJoint {
    /// A revolute row: θ = q + theta_offset.
    pub fn revolute(alpha: f64, a: f64, d: f64, theta_offset: f64) -> Self {
        Self {
            kind: JointType::Revolute,
            alpha,
            a,
            d,
            theta_offset,
        }
    }

    /// A prismatic row: d = q + d.
    pub fn prismatic(alpha: f64, a: f64, d: f64, theta_offset: f64) -> Self {
        Self {
            kind: JointType::Prismatic,
            alpha,
            a,
            d,
            theta_offset,
        }
    }

    /// The DH transform of this row for the joint value `q`.
    pub fn transform(&self, convention: DhConvention, q: f64) -> Frame {
        match self.kind {
            JointType::Revolute => Frame::dh(
                convention,
                self.alpha,
                self.a,
                self.d,
                q + self.theta_offset,
            ),
            JointType::Prismatic => Frame::dh(
                convention,
                self.alpha,
                self.a,
                q + self.d,
                self.theta_offset,
            ),
        }
    }
}

/// Actuator/transmission model of one joint, in joint units (revolute: N·m·s/rad, N·m,
/// kg·m²; prismatic: N·s/m, N, kg).
///
/// Friction torque `viscous·qd + coulomb·tanh(qd / v_eps)`. The Coulomb term is regularised
/// with tanh (v_eps = `SerialChain::friction_velocity`, default 1e-3 rad/s) because a
/// discontinuous sign(qd) makes adaptive ODE solvers chatter around qd = 0 (step rejection
/// after step rejection). tanh reaches 99.5 % of `coulomb` at |qd| = 3 v_eps; its slope
/// coulomb / v_eps at rest is a stiff damping, so a joint that sticks forces small explicit
/// steps (or an implicit solver). Armature (rotor inertia reflected through the gear)
/// adds `armature·qdd` to the joint torque and ½·armature·qd² to the kinetic energy.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct JointDrive {
    pub viscous: f64,
    pub coulomb: f64,
    pub armature: f64,
}

impl JointDrive {
    /// Friction torque at joint rate `qd` with regularisation velocity `v_eps`.
    #[inline]
    pub fn friction<T: Real>(&self, qd: T, v_eps: f64) -> T {
        let mut t = qd * cst::<T>(self.viscous);
        // tanh costs ~20 ns; skip it for the common frictionless joint.
        if self.coulomb != 0.0 {
            // tanh is ±1 in double precision beyond |z| = 19.1, so clamping at 20 changes no
            // f64 result; it keeps dual numbers finite, whose tanh (num-dual: sinh/cosh)
            // overflows beyond |z| ≈ 710, and drops a slope below 2e-17 of coulomb/v_eps.
            let limit = cst::<T>(20.0);
            let z = qd / cst::<T>(v_eps);
            let z = if z > limit {
                limit
            } else if z < -limit {
                -limit
            } else {
                z
            };
            t += z.tanh() * cst::<T>(self.coulomb);
        }
        t
    }
}

/// Why a chain cannot be built or evaluated.
#[derive(Clone, Debug, PartialEq)]
pub enum ChainError {
    /// A chain needs at least one joint.
    NoJoints,
    /// A parameter breaks its rule; `name` is the FMI-style name (`dh[2].alpha`,
    /// `joint[3].viscous`, `tool.rot`, `gravity[1]`, …).
    InvalidParameter {
        name: String,
        value: f64,
        rule: &'static str,
    },
    /// Body `link` (1-based) has unphysical mass properties.
    InvalidBody { link: usize, source: BodyError },
    /// Forward dynamics met a joint (1-based) whose articulated inertia about its axis,
    /// armature included, is zero (a joint that moves no mass): M(q) is singular.
    SingularInertia { joint: usize, pivot: f64 },
    /// Forward dynamics produced a non-finite acceleration at `joint` (1-based): an input
    /// (q, qd or tau) was not finite.
    NonFiniteAcceleration { joint: usize },
}

impl fmt::Display for ChainError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ChainError::NoJoints => write!(f, "a serial chain needs at least one joint (N = 0)"),
            ChainError::InvalidParameter { name, value, rule } => {
                write!(f, "{name} = {value} {rule}")
            }
            ChainError::InvalidBody { link, source } => write!(f, "link[{link}]: {source}"),
            ChainError::SingularInertia { joint, pivot } => write!(
                f,
                "joint[{joint}]: articulated inertia about the joint axis is {pivot:e}, so the \
                 mass matrix is singular; the joint must move some mass or have armature > 0"
            ),
            ChainError::NonFiniteAcceleration { joint } => write!(
                f,
                "joint[{joint}]: acceleration is not finite; q, qd and tau must be finite"
            ),
        }
    }
}

impl std::error::Error for ChainError {}

fn invalid(name: String, value: f64, rule: &'static str) -> ChainError {
    ChainError::InvalidParameter { name, value, rule }
}

/// Relative size below which an articulated pivot `D_i` counts as zero (see `aba`).
const SINGULAR_PIVOT: f64 = 1e-12;

/// One elementary rigid transform of a DH row, child frame in parent: a rotation about x
/// or z (sin, cos) or a translation along x or z (m). The ABA applies a joint's transform as
/// its 2–5 elementary steps instead of a full rotation matrix: a rotation about a
/// coordinate axis touches two rows/columns only, a translation along one is a sparse
/// cross product, so carrying a spatial inertia to the parent costs ~60 multiplications
/// per step instead of ~290 for the general 3×3 congruence and shift.
///
/// Rotations by ±90° (the usual DH twists) are `QuarterX`/`QuarterZ` with `s` = ±1: pure
/// index swaps and sign changes. An angle within 1e-15 rad of ±90° is taken as exact
/// (cos(π/2) evaluates to 6e-17, not 0); the difference is below double precision of
/// any result.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Step<T: Real = f64> {
    RotX { s: T, c: T },
    RotZ { s: T, c: T },
    QuarterX { s: T },
    QuarterZ { s: T },
    TransX(T),
    TransZ(T),
}

// Below, (I, J) is the plane of a step and K its axis, with e_I × e_J = e_K:
// x ↔ (I, J) = (1, 2), z ↔ (0, 1). The rotation R maps e_I → c e_I + s e_J, e_J → −s e_I + c e_J.

/// x ← Rᵀ x for a quarter turn (c = 0, s = ±1).
#[inline(always)]
fn quarter_vec_t<const I: usize, const J: usize, T: Real>(x: &mut Vector3<T>, s: T) {
    let (xi, xj) = (x[I], x[J]);
    x[I] = s * xj;
    x[J] = -s * xi;
}

/// x ← R x for a quarter turn.
#[inline(always)]
fn quarter_vec<const I: usize, const J: usize, T: Real>(x: &mut Vector3<T>, s: T) {
    let (xi, xj) = (x[I], x[J]);
    x[I] = -s * xj;
    x[J] = s * xi;
}

/// m ← R m Rᵀ for a quarter turn: rows I, J then columns I, J swap with signs.
#[inline(always)]
fn quarter_mat<const I: usize, const J: usize, T: Real>(m: &mut Matrix3<T>, s: T) {
    m.swap_rows(I, J);
    for k in 0..3 {
        m[(I, k)] *= -s;
        m[(J, k)] *= s;
    }
    m.swap_columns(I, J);
    for k in 0..3 {
        m[(k, I)] *= -s;
        m[(k, J)] *= s;
    }
}

/// m ← R m Rᵀ for a symmetric m and a quarter turn: m_II ↔ m_JJ, m_IJ → −m_IJ,
/// m_IK → −s m_JK, m_JK → s m_IK.
#[inline(always)]
fn quarter_sym<const I: usize, const J: usize, const K: usize, T: Real>(m: &mut Matrix3<T>, s: T) {
    let (aii, aij, ajj, aik, ajk) = (m[(I, I)], m[(I, J)], m[(J, J)], m[(I, K)], m[(J, K)]);
    m[(I, I)] = ajj;
    m[(J, J)] = aii;
    m[(I, J)] = -aij;
    m[(J, I)] = -aij;
    m[(I, K)] = -s * ajk;
    m[(K, I)] = -s * ajk;
    m[(J, K)] = s * aik;
    m[(K, J)] = s * aik;
}

impl<T: Real> Step<T> {
    /// Parent motion vector (ω, v) → child: ω ← Rᵀ ω, v ← Rᵀ (v + ω × p).
    #[inline(always)]
    fn motion_to_child(&self, w: &mut Vector3<T>, v: &mut Vector3<T>) {
        match *self {
            Step::RotX { s, c } => {
                rot_vec_t::<1, 2, T>(w, s, c);
                rot_vec_t::<1, 2, T>(v, s, c);
            }
            Step::RotZ { s, c } => {
                rot_vec_t::<0, 1, T>(w, s, c);
                rot_vec_t::<0, 1, T>(v, s, c);
            }
            Step::QuarterX { s } => {
                quarter_vec_t::<1, 2, T>(w, s);
                quarter_vec_t::<1, 2, T>(v, s);
            }
            Step::QuarterZ { s } => {
                quarter_vec_t::<0, 1, T>(w, s);
                quarter_vec_t::<0, 1, T>(v, s);
            }
            // v + ω × t e_K: component I gets +t ω_J, J gets −t ω_I.
            Step::TransX(t) => {
                v[1] += t * w[2];
                v[2] -= t * w[1];
            }
            Step::TransZ(t) => {
                v[0] += t * w[1];
                v[1] -= t * w[0];
            }
        }
    }

    /// Child force vector (n, f) → parent: f ← R f, n ← R n + p × f.
    #[inline(always)]
    fn force_to_parent(&self, n: &mut Vector3<T>, f: &mut Vector3<T>) {
        match *self {
            Step::RotX { s, c } => {
                rot_vec::<1, 2, T>(n, s, c);
                rot_vec::<1, 2, T>(f, s, c);
            }
            Step::RotZ { s, c } => {
                rot_vec::<0, 1, T>(n, s, c);
                rot_vec::<0, 1, T>(f, s, c);
            }
            Step::QuarterX { s } => {
                quarter_vec::<1, 2, T>(n, s);
                quarter_vec::<1, 2, T>(f, s);
            }
            Step::QuarterZ { s } => {
                quarter_vec::<0, 1, T>(n, s);
                quarter_vec::<0, 1, T>(f, s);
            }
            // n + t e_K × f: component I gets −t f_J, J gets +t f_I.
            Step::TransX(t) => {
                n[1] -= t * f[2];
                n[2] += t * f[1];
            }
            Step::TransZ(t) => {
                n[0] -= t * f[1];
                n[1] += t * f[0];
            }
        }
    }

    /// Child spatial inertia → parent (the congruence Xᵀ I X of this step).
    #[inline(always)]
    fn inertia_to_parent(&self, ia: &mut Inertia6<T>) {
        match *self {
            Step::RotX { s, c } => {
                rot_sym::<1, 2, 0, T>(&mut ia.a, s, c);
                rot_mat::<1, 2, T>(&mut ia.b, s, c);
                rot_sym::<1, 2, 0, T>(&mut ia.c, s, c);
            }
            Step::RotZ { s, c } => {
                rot_sym::<0, 1, 2, T>(&mut ia.a, s, c);
                rot_mat::<0, 1, T>(&mut ia.b, s, c);
                rot_sym::<0, 1, 2, T>(&mut ia.c, s, c);
            }
            Step::QuarterX { s } => {
                quarter_sym::<1, 2, 0, T>(&mut ia.a, s);
                quarter_mat::<1, 2, T>(&mut ia.b, s);
                quarter_sym::<1, 2, 0, T>(&mut ia.c, s);
            }
            Step::QuarterZ { s } => {
                quarter_sym::<0, 1, 2, T>(&mut ia.a, s);
                quarter_mat::<0, 1, T>(&mut ia.b, s);
                quarter_sym::<0, 1, 2, T>(&mut ia.c, s);
            }
            Step::TransX(t) => shift_inertia_along::<1, 2, T>(ia, t),
            Step::TransZ(t) => shift_inertia_along::<0, 1, T>(ia, t),
        }
    }
}

impl Step {
    /// The same step over the scalar `T` (constants for dual numbers).
    #[inline(always)]
    fn cast<T: Real>(&self) -> Step<T> {
        match *self {
            Step::RotX { s, c } => Step::RotX {
                s: cst(s),
                c: cst(c),
            },
            Step::RotZ { s, c } => Step::RotZ {
                s: cst(s),
                c: cst(c),
            },
            Step::QuarterX { s } => Step::QuarterX { s: cst(s) },
            Step::QuarterZ { s } => Step::QuarterZ { s: cst(s) },
            Step::TransX(t) => Step::TransX(cst(t)),
            Step::TransZ(t) => Step::TransZ(cst(t)),
        }
    }

    #[cfg(test)]
    fn frame(&self) -> Frame {
        use crate::dynamics::rigid_body::{rot_x, rot_z};
        match *self {
            Step::RotX { s, c } => Frame::rotation(rot_x(s.atan2(c))),
            Step::RotZ { s, c } => Frame::rotation(rot_z(s.atan2(c))),
            Step::QuarterX { s } => Frame::rotation(rot_x(s * std::f64::consts::FRAC_PI_2)),
            Step::QuarterZ { s } => Frame::rotation(rot_z(s * std::f64::consts::FRAC_PI_2)),
            Step::TransX(t) => Frame::translation(Vector3::new(t, 0.0, 0.0)),
            Step::TransZ(t) => Frame::translation(Vector3::new(0.0, 0.0, t)),
        }
    }
}

/// The constant part F_i of a joint's transform as elementary steps (parent side first;
/// identity steps left out), followed by the joint motion Rot_z(q + offset) or
/// Trans_z(q + offset).
#[derive(Clone, Copy, Debug, PartialEq)]
struct JointSteps {
    fixed: [Step; 4],
    n_fixed: usize,
    offset: f64,
}

impl JointSteps {
    fn new(steps: &[Step], offset: f64) -> Self {
        let mut fixed = [Step::TransZ(0.0); 4];
        let mut n_fixed = 0;
        for s in steps {
            let identity = match *s {
                Step::RotX { s, c } | Step::RotZ { s, c } => s == 0.0 && c > 0.0,
                Step::TransX(t) | Step::TransZ(t) => t == 0.0,
                Step::QuarterX { .. } | Step::QuarterZ { .. } => false,
            };
            if !identity {
                fixed[n_fixed] = *s;
                n_fixed += 1;
            }
        }
        Self {
            fixed,
            n_fixed,
            offset,
        }
    }

    /// Steps of one DH row (the transform whose last factor is the joint motion).
    fn of_row(convention: DhConvention, joint: &DhJoint, previous: Option<&DhJoint>) -> Self {
        // Angles within 1e-15 rad of a multiple of 90° are snapped to it.
        let snapped = |a: f64| {
            let (s, c) = a.sin_cos();
            match (s.abs() < 1e-15, c.abs() < 1e-15) {
                (true, _) => (0.0, c.signum()),
                (_, true) => (s.signum(), 0.0),
                _ => (s, c),
            }
        };
        let rot_x = |a: f64| match snapped(a) {
            (s, 0.0) => Step::QuarterX { s },
            (s, c) => Step::RotX { s, c },
        };
        let rot_z = |a: f64| match snapped(a) {
            (s, 0.0) => Step::QuarterZ { s },
            (s, c) => Step::RotZ { s, c },
        };
        let revolute = joint.kind == JointType::Revolute;
        match convention {
            // Rot_x(α) Trans_x(a) Rot_z(θ) Trans_z(d); Rot_z and Trans_z commute, so the
            // joint motion can be put last either way.
            DhConvention::Modified => {
                let (fixed_z, offset) = if revolute {
                    (Step::TransZ(joint.d), joint.theta_offset)
                } else {
                    (rot_z(joint.theta_offset), joint.d)
                };
                Self::new(
                    &[rot_x(joint.alpha), Step::TransX(joint.a), fixed_z],
                    offset,
                )
            }
            // Joint i moves about z_{i−1}: constant part = B_{i−1} of the previous row.
            DhConvention::Standard => match previous {
                None => Self::new(&[], 0.0),
                Some(p) => Self::new(
                    &[
                        rot_z(p.theta_offset),
                        Step::TransZ(p.d),
                        Step::TransX(p.a),
                        rot_x(p.alpha),
                    ],
                    0.0,
                ),
            },
        }
    }

    /// The joint-motion step for the joint value q.
    #[inline(always)]
    fn motion<T: Real>(&self, kind: JointType, q: T) -> Step<T> {
        match kind {
            JointType::Revolute => {
                let (s, c) = (q + cst(self.offset)).sin_cos();
                Step::RotZ { s, c }
            }
            JointType::Prismatic => Step::TransZ(q + cst(self.offset)),
        }
    }
}

/// `m x` for x with x.z = 0.
#[inline(always)]
fn mul_xy<T: Real>(m: &Matrix3<T>, x: &Vector3<T>) -> Vector3<T> {
    m.column(0) * x.x + m.column(1) * x.y
}

/// `mᵀ x` for x with x.z = 0.
#[inline(always)]
fn tr_mul_xy<T: Real>(m: &Matrix3<T>, x: &Vector3<T>) -> Vector3<T> {
    (m.row(0) * x.x + m.row(1) * x.y).transpose()
}

/// Immutable model of a rigid serial chain with `N` joints (see the module documentation).
#[derive(Clone, Debug, PartialEq)]
pub struct SerialChain<const N: usize> {
    convention: DhConvention,
    joints: [DhJoint; N],
    bodies: [RigidBody; N],
    drives: [JointDrive; N],
    tool: Frame,
    gravity: Vector3<f64>,
    friction_velocity: f64,
    /// F_i: joint frame i at q_i = 0 in joint frame i − 1 (frame 0 for i = 1).
    fixed: [Frame; N],
    /// DH frame i in joint frame i (identity for the modified convention, B_i for standard).
    joint_to_dh: [Frame; N],
    /// Tool frame in joint frame N.
    tool_in_joint: Frame,
    /// Body i in joint frame i, about its origin.
    inertia: [BodyInertia; N],
    /// The same as 3×3 blocks, the starting value of the ABA/CRBA recursions.
    blocks: [Inertia6; N],
    /// F_i · J_i(q) as elementary steps, for the ABA.
    steps: [JointSteps; N],
}

/// Workspace of a `SerialChain<N>`: every evaluation writes here; reuse one per chain.
/// Generic in the scalar: over dual numbers the same evaluations give exact derivatives
/// with respect to the state and inputs (the chain's parameters stay f64 constants).
#[derive(Clone, Debug)]
pub struct ChainData<const N: usize, T: Real = f64> {
    /// Rotation / origin of joint frame i in joint frame i − 1 at the current q.
    rot: [Matrix3<T>; N],
    pos: [Vector3<T>; N],
    /// World poses filled by `forward_kinematics`.
    joint_world: [Frame<T>; N],
    dh_world: [Frame<T>; N],
    tool_world: Frame<T>,
    base: Frame<T>,
    /// Body velocities (angular, linear at the joint-frame origin), local coordinates.
    w: [Vector3<T>; N],
    v: [Vector3<T>; N],
    /// Velocity-product accelerations c_i.
    cw: [Vector3<T>; N],
    cv: [Vector3<T>; N],
    /// Accelerations (spatial, gravity included as base acceleration).
    aw: [Vector3<T>; N],
    av: [Vector3<T>; N],
    /// Forces: RNEA body forces, ABA bias forces p^A.
    fn_: [Vector3<T>; N],
    ff: [Vector3<T>; N],
    /// Articulated (ABA) or composite (CRBA) inertias.
    inertia: [Inertia6; N],
    /// ABA: U_i = I^A_i S_i, 1 / D_i, u_i.
    uw: [Vector3<T>; N],
    uv: [Vector3<T>; N],
    d_inv: [T; N],
    u: [T; N],
    /// ABA: joint-motion step of each joint at the current q.
    motion: [Step<T>; N],
}

impl<const N: usize, T: Real> Default for ChainData<N, T> {
    fn default() -> Self {
        Self::new()
    }
}

impl<const N: usize, T: Real> ChainData<N, T> {
    pub fn new() -> Self {
        let z = Vector3::zeros();
        Self {
            rot: [Matrix3::identity(); N],
            pos: [z; N],
            joint_world: [Frame::identity(); N],
            dh_world: [Frame::identity(); N],
            tool_world: Frame::identity(),
            base: Frame::identity(),
            w: [z; N],
            v: [z; N],
            cw: [z; N],
            cv: [z; N],
            aw: [z; N],
            av: [z; N],
            fn_: [z; N],
            ff: [z; N],
            inertia: [Inertia6::zero(); N],
            uw: [z; N],
            uv: [z; N],
            d_inv: [T::zero(); N],
            u: [T::zero(); N],
            motion: [Step::TransZ(T::zero()); N],
        }
    }

    /// World pose of DH frame i (0 = base, 1..=N) from the last `forward_kinematics`
    /// (also filled by `jacobian`, `tool_twist`, `potential_energy`); None if i > N.
    pub fn frame(&self, i: usize) -> Option<&Frame<T>> {
        if i == 0 {
            Some(&self.base)
        } else {
            self.dh_world.get(i - 1)
        }
    }

    /// World pose of the frame joint i (0-based) moves in, its z axis the joint axis, from
    /// the last `forward_kinematics`; None if i >= N.
    pub fn joint_frame(&self, i: usize) -> Option<&Frame<T>> {
        self.joint_world.get(i)
    }

    /// World pose of the tool frame from the last `forward_kinematics`.
    pub fn tool(&self) -> &Frame<T> {
        &self.tool_world
    }
}

impl<const N: usize> SerialChain<N> {
    /// Builds and validates a chain. Body i is rigid with DH frame i and given in it; `tool`
    /// is the fixed pose of the tool frame in DH frame N; `gravity` is in frame 0 (m/s²).
    /// Rules: every number finite; drive coefficients >= 0; bodies physical
    /// (`RigidBody::validate`); `tool.rot` a rotation; N >= 1.
    pub fn new(
        convention: DhConvention,
        joints: [DhJoint; N],
        bodies: [RigidBody; N],
        drives: [JointDrive; N],
        tool: Frame,
        gravity: Vector3<f64>,
    ) -> Result<Self, ChainError> {
        if N == 0 {
            return Err(ChainError::NoJoints);
        }
        for (i, j) in joints.iter().enumerate() {
            for (field, value) in [
                ("alpha", j.alpha),
                ("a", j.a),
                ("d", j.d),
                ("theta_offset", j.theta_offset),
            ] {
                if !value.is_finite() {
                    return Err(invalid(
                        format!("dh[{}].{field}", i + 1),
                        value,
                        "must be finite",
                    ));
                }
            }
        }
        for (i, b) in bodies.iter().enumerate() {
            b.validate().map_err(|source| ChainError::InvalidBody {
                link: i + 1,
                source,
            })?;
        }
        for (i, d) in drives.iter().enumerate() {
            for (field, value) in [
                ("viscous", d.viscous),
                ("coulomb", d.coulomb),
                ("armature", d.armature),
            ] {
                if !(value.is_finite() && value >= 0.0) {
                    return Err(invalid(
                        format!("joint[{}].{field}", i + 1),
                        value,
                        "must be finite and >= 0",
                    ));
                }
            }
        }
        for k in 0..3 {
            if !tool.pos[k].is_finite() {
                return Err(invalid(
                    format!("tool.pos[{}]", k + 1),
                    tool.pos[k],
                    "must be finite",
                ));
            }
            if !gravity[k].is_finite() {
                return Err(invalid(
                    format!("gravity[{}]", k + 1),
                    gravity[k],
                    "must be finite",
                ));
            }
        }
        let rot_err = tool.rotation_error();
        if rot_err.is_nan() || rot_err > 1e-9 {
            return Err(invalid(
                "tool.rot".into(),
                rot_err,
                "is its distance from a rotation (|RᵀR − I| + |det R − 1|), must be <= 1e-9",
            ));
        }

        // Constant transforms at q = 0 of each row.
        let row = |i: usize| {
            Frame::dh(
                convention,
                joints[i].alpha,
                joints[i].a,
                joints[i].d,
                joints[i].theta_offset,
            )
        };
        let (fixed, joint_to_dh): ([Frame; N], [Frame; N]) = match convention {
            DhConvention::Modified => (std::array::from_fn(row), [Frame::identity(); N]),
            DhConvention::Standard => (
                std::array::from_fn(|i| {
                    if i == 0 {
                        Frame::identity()
                    } else {
                        row(i - 1)
                    }
                }),
                std::array::from_fn(row),
            ),
        };
        let tool_in_joint = joint_to_dh[N - 1] * tool;
        let inertia: [BodyInertia; N] = std::array::from_fn(|i| {
            BodyInertia::from_body(&bodies[i].transformed(&joint_to_dh[i]))
        });
        let blocks = std::array::from_fn(|i| inertia[i].blocks());
        let steps = std::array::from_fn(|i| {
            JointSteps::of_row(convention, &joints[i], i.checked_sub(1).map(|p| &joints[p]))
        });
        Ok(Self {
            convention,
            joints,
            bodies,
            drives,
            tool,
            gravity,
            friction_velocity: 1e-3,
            fixed,
            joint_to_dh,
            tool_in_joint,
            inertia,
            blocks,
            steps,
        })
    }

    /// The same chain with another Coulomb regularisation velocity v_eps (rad/s or m/s, > 0).
    pub fn with_friction_velocity(mut self, v_eps: f64) -> Result<Self, ChainError> {
        if !(v_eps.is_finite() && v_eps > 0.0) {
            return Err(invalid(
                "friction_velocity".into(),
                v_eps,
                "must be finite and > 0",
            ));
        }
        self.friction_velocity = v_eps;
        Ok(self)
    }

    pub fn convention(&self) -> DhConvention {
        self.convention
    }
    pub fn joints(&self) -> &[DhJoint; N] {
        &self.joints
    }
    /// Bodies as given: body i in DH frame i.
    pub fn bodies(&self) -> &[RigidBody; N] {
        &self.bodies
    }
    pub fn drives(&self) -> &[JointDrive; N] {
        &self.drives
    }
    /// Tool frame in DH frame N.
    pub fn tool(&self) -> &Frame {
        &self.tool
    }
    /// Gravity in frame 0 (m/s²).
    pub fn gravity(&self) -> &Vector3<f64> {
        &self.gravity
    }
    /// Coulomb regularisation velocity v_eps.
    pub fn friction_velocity(&self) -> f64 {
        self.friction_velocity
    }

    /// Joint frame i (0-based) in joint frame i − 1 for the joint value q_i.
    #[inline(always)]
    fn local_transform<T: Real>(&self, i: usize, qi: T) -> (Matrix3<T>, Vector3<T>) {
        let f = self.fixed[i].cast::<T>();
        match self.joints[i].kind {
            JointType::Revolute => {
                // F · Rot_z(q): only the first two columns mix.
                let (s, c) = qi.sin_cos();
                let x = f.rot.column(0);
                let y = f.rot.column(1);
                let rot = Matrix3::from_columns(&[
                    x * c + y * s,
                    y * c - x * s,
                    f.rot.column(2).into_owned(),
                ]);
                (rot, f.pos)
            }
            JointType::Prismatic => (f.rot, f.pos + f.rot.column(2) * qi),
        }
    }

    #[inline(always)]
    fn update_local<T: Real>(&self, q: &SVector<T, N>, data: &mut ChainData<N, T>) {
        for i in 0..N {
            let (r, p) = self.local_transform(i, q[i]);
            data.rot[i] = r;
            data.pos[i] = p;
        }
    }

    /// Local body velocities and velocity-product accelerations c_i = v_i × S_i qd_i.
    #[inline(always)]
    fn update_velocities<T: Real>(&self, qd: &SVector<T, N>, data: &mut ChainData<N, T>) {
        for i in 0..N {
            let (mut w, mut v) = if i == 0 {
                (Vector3::zeros(), Vector3::zeros())
            } else {
                motion_to_child(&data.rot[i], &data.pos[i], &data.w[i - 1], &data.v[i - 1])
            };
            let s = qd[i];
            match self.joints[i].kind {
                JointType::Revolute => {
                    w.z += s;
                    data.cw[i] = Vector3::new(w.y * s, -w.x * s, T::zero());
                    data.cv[i] = Vector3::new(v.y * s, -v.x * s, T::zero());
                }
                JointType::Prismatic => {
                    v.z += s;
                    data.cw[i] = Vector3::zeros();
                    data.cv[i] = Vector3::new(w.y * s, -w.x * s, T::zero());
                }
            }
            data.w[i] = w;
            data.v[i] = v;
        }
    }

    /// Fills the world poses of the joint frames, the DH frames 1..N and the tool
    /// (read them with `data.frame(i)`, `data.tool()`).
    pub fn forward_kinematics<T: Real>(&self, q: &SVector<T, N>, data: &mut ChainData<N, T>) {
        self.update_local(q, data);
        self.update_world(data);
    }

    fn update_world<T: Real>(&self, data: &mut ChainData<N, T>) {
        let mut parent = Frame::identity();
        for i in 0..N {
            let jw = parent * Frame::new(data.rot[i], data.pos[i]);
            data.joint_world[i] = jw;
            data.dh_world[i] = jw * self.joint_to_dh[i].cast();
            parent = jw;
        }
        data.tool_world = parent * self.tool_in_joint.cast();
    }

    /// Geometric Jacobian of the tool in the world frame: `(v_tool, ω) = J qd`, rows 0..3
    /// linear velocity of the tool origin, rows 3..6 angular velocity. Also runs
    /// `forward_kinematics`.
    pub fn jacobian<T: Real>(
        &self,
        q: &SVector<T, N>,
        data: &mut ChainData<N, T>,
    ) -> SMatrix<T, 6, N> {
        self.forward_kinematics(q, data);
        self.jacobian_from_kinematics(data)
    }

    /// `jacobian` at the poses of the last `forward_kinematics` in `data` (no kinematics
    /// pass: for callers that need several quantities at one q).
    pub fn jacobian_from_kinematics<T: Real>(&self, data: &ChainData<N, T>) -> SMatrix<T, 6, N> {
        let pt = data.tool_world.pos;
        let mut j = SMatrix::<T, 6, N>::zeros();
        for i in 0..N {
            let jw = &data.joint_world[i];
            let z: Vector3<T> = jw.rot.column(2).into_owned();
            match self.joints[i].kind {
                JointType::Revolute => {
                    j.fixed_view_mut::<3, 1>(0, i)
                        .copy_from(&z.cross(&(pt - jw.pos)));
                    j.fixed_view_mut::<3, 1>(3, i).copy_from(&z);
                }
                JointType::Prismatic => {
                    j.fixed_view_mut::<3, 1>(0, i).copy_from(&z);
                }
            }
        }
        j
    }

    /// Tool twist in the world frame: (linear velocity of the tool origin, angular velocity).
    /// Also runs `forward_kinematics`.
    pub fn tool_twist<T: Real>(
        &self,
        q: &SVector<T, N>,
        qd: &SVector<T, N>,
        data: &mut ChainData<N, T>,
    ) -> (Vector3<T>, Vector3<T>) {
        self.forward_kinematics(q, data);
        self.tool_twist_from_kinematics(qd, data)
    }

    /// `tool_twist` at the poses of the last `forward_kinematics` in `data`.
    pub fn tool_twist_from_kinematics<T: Real>(
        &self,
        qd: &SVector<T, N>,
        data: &ChainData<N, T>,
    ) -> (Vector3<T>, Vector3<T>) {
        let pt = data.tool_world.pos;
        let mut v = Vector3::zeros();
        let mut w = Vector3::zeros();
        for i in 0..N {
            let jw = &data.joint_world[i];
            let z: Vector3<T> = jw.rot.column(2).into_owned();
            match self.joints[i].kind {
                JointType::Revolute => {
                    w += z * qd[i];
                    v += z.cross(&(pt - jw.pos)) * qd[i];
                }
                JointType::Prismatic => v += z * qd[i],
            }
        }
        (v, w)
    }

    /// Friction torques `viscous·qd + coulomb·tanh(qd / v_eps)` per joint.
    pub fn friction_torques<T: Real>(&self, qd: &SVector<T, N>) -> SVector<T, N> {
        SVector::from_fn(|i, _| self.drives[i].friction(qd[i], self.friction_velocity))
    }

    /// Inverse dynamics (recursive Newton–Euler): the joint torques that produce `qdd` at
    /// (q, qd), including gravity, armature·qdd and friction.
    /// Generic in the scalar (f64, or dual numbers for the exact derivatives of the inverse
    /// dynamics and computed-torque FMUs); the parameters enter as constants.
    pub fn rnea<T: Real>(
        &self,
        q: &SVector<T, N>,
        qd: &SVector<T, N>,
        qdd: &SVector<T, N>,
        data: &mut ChainData<N, T>,
    ) -> SVector<T, N> {
        self.update_local(q, data);
        self.update_velocities(qd, data);
        // Outward: accelerations (gravity as base acceleration −g) and body forces.
        for i in 0..N {
            let (mut aw, mut av) = if i == 0 {
                motion_to_child(
                    &data.rot[0],
                    &data.pos[0],
                    &Vector3::zeros(),
                    &-self.gravity.map(cst::<T>),
                )
            } else {
                motion_to_child(&data.rot[i], &data.pos[i], &data.aw[i - 1], &data.av[i - 1])
            };
            aw += data.cw[i];
            av += data.cv[i];
            match self.joints[i].kind {
                JointType::Revolute => aw.z += qdd[i],
                JointType::Prismatic => av.z += qdd[i],
            }
            let body = self.inertia[i].cast::<T>();
            let (n_a, f_a) = body.apply(&aw, &av);
            let (w, v) = (&data.w[i], &data.v[i]);
            let (n_v, f_v) = body.apply(w, v);
            // f = I a + v ×* I v, with v ×* (n, f) = (ω × n + v × f, ω × f).
            data.fn_[i] = n_a + w.cross(&n_v) + v.cross(&f_v);
            data.ff[i] = f_a + w.cross(&f_v);
            data.aw[i] = aw;
            data.av[i] = av;
        }
        // Inward: project on the joint axes, pass the rest to the parent.
        let mut tau = SVector::<T, N>::zeros();
        for i in (0..N).rev() {
            let (n, f) = (data.fn_[i], data.ff[i]);
            let drive = &self.drives[i];
            tau[i] = match self.joints[i].kind {
                JointType::Revolute => n.z,
                JointType::Prismatic => f.z,
            } + qdd[i] * cst::<T>(drive.armature)
                + drive.friction(qd[i], self.friction_velocity);
            if i > 0 {
                let (np, fp) = force_to_parent(&data.rot[i], &data.pos[i], &n, &f);
                data.fn_[i - 1] += np;
                data.ff[i - 1] += fp;
            }
        }
        tau
    }

    /// Gravity torques g(q) = rnea(q, 0, 0) (friction vanishes at rest).
    pub fn gravity_torques<T: Real>(
        &self,
        q: &SVector<T, N>,
        data: &mut ChainData<N, T>,
    ) -> SVector<T, N> {
        let zero = SVector::<T, N>::zeros();
        self.rnea(q, &zero, &zero, data)
    }

    /// Bias torques (Coriolis, centrifugal, gravity and friction) = rnea(q, qd, 0).
    pub fn bias_torques(
        &self,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
        data: &mut ChainData<N>,
    ) -> SVector<f64, N> {
        self.rnea(q, qd, &SVector::<f64, N>::zeros(), data)
    }

    /// Joint-space inertia M(q) by the composite-rigid-body algorithm, armature on the
    /// diagonal. Symmetric positive definite for a physical chain.
    pub fn mass_matrix(&self, q: &SVector<f64, N>, data: &mut ChainData<N>) -> SMatrix<f64, N, N> {
        self.update_local(q, data);
        data.inertia = self.blocks;
        for i in (1..N).rev() {
            let ip = inertia_to_parent(&data.rot[i], &data.pos[i], &data.inertia[i]);
            let p = &mut data.inertia[i - 1];
            p.a += ip.a;
            p.b += ip.b;
            p.c += ip.c;
        }
        let mut m = SMatrix::<f64, N, N>::zeros();
        for i in 0..N {
            let ic = &data.inertia[i];
            // F = I^c_i S_i.
            let (mut n, mut f): (Vector3<f64>, Vector3<f64>) = match self.joints[i].kind {
                JointType::Revolute => (ic.a.column(2).into_owned(), ic.b.row(2).transpose()),
                JointType::Prismatic => (ic.b.column(2).into_owned(), ic.c.column(2).into_owned()),
            };
            m[(i, i)] = self.select(i, &n, &f) + self.drives[i].armature;
            for j in (0..i).rev() {
                (n, f) = force_to_parent(&data.rot[j + 1], &data.pos[j + 1], &n, &f);
                let mij = self.select(j, &n, &f);
                m[(i, j)] = mij;
                m[(j, i)] = mij;
            }
        }
        m
    }

    /// S_iᵀ (n, f): the component of a force along joint i.
    #[inline(always)]
    fn select(&self, i: usize, n: &Vector3<f64>, f: &Vector3<f64>) -> f64 {
        match self.joints[i].kind {
            JointType::Revolute => n.z,
            JointType::Prismatic => f.z,
        }
    }

    /// Forward dynamics by the articulated-body algorithm: qdd such that
    /// `rnea(q, qd, qdd) = tau` (gravity, armature and friction included).
    ///
    /// Errors: `SingularInertia` when a joint moves no mass (its pivot D_i is <= 1e-12 of
    /// the trace of the block it is taken from, armature included), `NonFiniteAcceleration`
    /// when an input was not finite. Allocation-free.
    pub fn aba<T: Real>(
        &self,
        q: &SVector<T, N>,
        qd: &SVector<T, N>,
        tau: &SVector<T, N>,
        data: &mut ChainData<N, T>,
    ) -> Result<SVector<T, N>, ChainError> {
        // Pass 1 (outward): joint steps, velocities and c_i.
        for i in 0..N {
            let steps = &self.steps[i];
            let kind = self.joints[i].kind;
            let motion = steps.motion(kind, q[i]);
            let (mut w, mut v) = if i == 0 {
                (Vector3::zeros(), Vector3::zeros())
            } else {
                let (mut w, mut v) = (data.w[i - 1], data.v[i - 1]);
                for step in &steps.fixed[..steps.n_fixed] {
                    step.cast::<T>().motion_to_child(&mut w, &mut v);
                }
                motion.motion_to_child(&mut w, &mut v);
                (w, v)
            };
            let s = qd[i];
            match kind {
                JointType::Revolute => {
                    w.z += s;
                    data.cw[i] = Vector3::new(w.y * s, -w.x * s, T::zero());
                    data.cv[i] = Vector3::new(v.y * s, -v.x * s, T::zero());
                }
                JointType::Prismatic => {
                    v.z += s;
                    data.cw[i] = Vector3::zeros();
                    data.cv[i] = Vector3::new(w.y * s, -w.x * s, T::zero());
                }
            }
            data.motion[i] = motion;
            data.w[i] = w;
            data.v[i] = v;
        }
        // Pass 2 (inward): articulated inertia I^A_i = I_i + (carried child part) and bias
        // force p^A_i = v_i ×* I_i v_i + (carried child part). A serial chain passes one
        // contribution to one parent, so it is carried in locals, not stored per body.
        let mut carry = Inertia6::zero();
        let mut carry_n = Vector3::zeros();
        let mut carry_f = Vector3::zeros();
        for i in (0..N).rev() {
            let body = self.inertia[i].cast::<T>();
            let blocks = self.blocks[i].cast::<T>();
            let (w, v) = (&data.w[i], &data.v[i]);
            let (n, f) = body.apply(w, v);
            let pn = w.cross(&n) + v.cross(&f) + carry_n;
            let pf = w.cross(&f) + carry_f;
            let a = blocks.a + carry.a;
            let b = blocks.b + carry.b;
            let c = blocks.c + carry.c;
            let drive = &self.drives[i];
            let armature = cst::<T>(drive.armature);
            let (uw, uv, d, scale, u): (Vector3<T>, Vector3<T>, T, T, T) = match self.joints[i].kind
            {
                JointType::Revolute => (
                    a.column(2).into_owned(),
                    b.row(2).transpose(),
                    a[(2, 2)] + armature,
                    a.trace() + armature,
                    tau[i] - drive.friction(qd[i], self.friction_velocity) - pn.z,
                ),
                JointType::Prismatic => (
                    b.column(2).into_owned(),
                    c.column(2).into_owned(),
                    c[(2, 2)] + armature,
                    c.trace() + armature,
                    tau[i] - drive.friction(qd[i], self.friction_velocity) - pf.z,
                ),
            };
            // Written so that a NaN pivot also fails (d != d: NaN, for any scalar type).
            #[allow(clippy::eq_op)]
            if d != d || d <= cst::<T>(SINGULAR_PIVOT) * scale {
                return Err(ChainError::SingularInertia {
                    joint: i + 1,
                    pivot: d.to_subset_unchecked(),
                });
            }
            let d_inv = T::one() / d;
            data.uw[i] = uw;
            data.uv[i] = uv;
            data.d_inv[i] = d_inv;
            data.u[i] = u;
            if i > 0 {
                // I^a = I^A − U Uᵀ / D,  p^a = p^A + I^a c + U u / D.
                let (sw, sv) = (uw * d_inv, uv * d_inv);
                carry = Inertia6 {
                    a: sym_rank1_sub(&a, &uw, &sw),
                    b: b - uw * sv.transpose(),
                    c: sym_rank1_sub(&c, &uv, &sv),
                };
                // c_i has no z component (see pass 1), so only two columns take part.
                let (cw, cv) = (&data.cw[i], &data.cv[i]);
                carry_n = pn + mul_xy(&carry.a, cw) + mul_xy(&carry.b, cv) + sw * u;
                carry_f = pf + tr_mul_xy(&carry.b, cw) + mul_xy(&carry.c, cv) + sv * u;
                // Carry to the parent: joint motion first, then the fixed steps backwards.
                let motion = &data.motion[i];
                motion.inertia_to_parent(&mut carry);
                motion.force_to_parent(&mut carry_n, &mut carry_f);
                let steps = &self.steps[i];
                for step in steps.fixed[..steps.n_fixed].iter().rev() {
                    let step = step.cast::<T>();
                    step.inertia_to_parent(&mut carry);
                    step.force_to_parent(&mut carry_n, &mut carry_f);
                }
            }
        }
        // Pass 3 (outward): accelerations, gravity as base acceleration −g.
        let mut qdd = SVector::<T, N>::zeros();
        let mut aw = Vector3::zeros();
        let mut av = -self.gravity.map(cst::<T>);
        for i in 0..N {
            let steps = &self.steps[i];
            for step in &steps.fixed[..steps.n_fixed] {
                step.cast::<T>().motion_to_child(&mut aw, &mut av);
            }
            data.motion[i].motion_to_child(&mut aw, &mut av);
            aw += data.cw[i];
            av += data.cv[i];
            let qddi = (data.u[i] - data.uw[i].dot(&aw) - data.uv[i].dot(&av)) * data.d_inv[i];
            if !qddi.is_finite() {
                return Err(ChainError::NonFiniteAcceleration { joint: i + 1 });
            }
            match self.joints[i].kind {
                JointType::Revolute => aw.z += qddi,
                JointType::Prismatic => av.z += qddi,
            }
            qdd[i] = qddi;
        }
        Ok(qdd)
    }

    /// Kinetic energy Σ ½ vᵢᵀ Iᵢ vᵢ + Σ ½ armature·qd² (J).
    pub fn kinetic_energy<T: Real>(
        &self,
        q: &SVector<T, N>,
        qd: &SVector<T, N>,
        data: &mut ChainData<N, T>,
    ) -> T {
        self.update_local(q, data);
        self.kinetic_energy_from_kinematics(qd, data)
    }

    /// `kinetic_energy` at the joint transforms of the last `forward_kinematics` in `data`.
    pub fn kinetic_energy_from_kinematics<T: Real>(
        &self,
        qd: &SVector<T, N>,
        data: &mut ChainData<N, T>,
    ) -> T {
        self.update_velocities(qd, data);
        let half = cst::<T>(0.5);
        let mut t = T::zero();
        for i in 0..N {
            let b = self.inertia[i].cast::<T>();
            let (w, v) = (&data.w[i], &data.v[i]);
            // vᵀ I v = ω·i_o ω + m v·v + 2 v·(ω × h).
            t += half * (w.dot(&(b.i_o * w)) + b.mass * v.norm_squared()) + v.dot(&w.cross(&b.h));
            t += half * cst::<T>(self.drives[i].armature) * qd[i] * qd[i];
        }
        t
    }

    /// Gravitational potential energy V = −Σ m_i g·p_com,i (J): zero when every centre of
    /// mass lies on the plane through the frame-0 origin normal to g. Runs
    /// `forward_kinematics`.
    pub fn potential_energy<T: Real>(&self, q: &SVector<T, N>, data: &mut ChainData<N, T>) -> T {
        self.forward_kinematics(q, data);
        self.potential_energy_from_kinematics(data)
    }

    /// `potential_energy` at the poses of the last `forward_kinematics` in `data`.
    pub fn potential_energy_from_kinematics<T: Real>(&self, data: &ChainData<N, T>) -> T {
        let gravity = self.gravity.map(cst::<T>);
        let mut v = T::zero();
        for i in 0..N {
            let jw = &data.joint_world[i];
            let b = self.inertia[i].cast::<T>();
            v -= gravity.dot(&(jw.rot * b.h + jw.pos * b.mass));
        }
        v
    }
}

/// Shared test utilities (random chains, RK4, explicit DH products), also used by the
/// tests of `crate::dynamics::arms`.
#[cfg(test)]
pub(crate) mod test_support {
    use super::*;
    use nalgebra::Matrix4;

    /// SplitMix64: a tiny deterministic generator for test inputs.
    pub struct Rng(pub u64);
    impl Rng {
        pub fn next(&mut self) -> f64 {
            self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = self.0;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            z ^= z >> 31;
            (z >> 11) as f64 / (1u64 << 53) as f64
        }
        pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
            lo + (hi - lo) * self.next()
        }
        pub fn vec3(&mut self, r: f64) -> Vector3<f64> {
            Vector3::new(
                self.uniform(-r, r),
                self.uniform(-r, r),
                self.uniform(-r, r),
            )
        }
        pub fn svec<const N: usize>(&mut self, r: f64) -> SVector<f64, N> {
            SVector::from_fn(|_, _| self.uniform(-r, r))
        }
        pub fn rotation(&mut self) -> Matrix3<f64> {
            use crate::dynamics::rigid_body::{rot_x, rot_z};
            rot_z(self.uniform(-3.2, 3.2))
                * rot_x(self.uniform(-3.2, 3.2))
                * rot_z(self.uniform(-3.2, 3.2))
        }
        /// A physical body: a cloud of 3 point masses plus a rotated solid-box inertia.
        pub fn body(&mut self) -> RigidBody {
            let mut b = RigidBody::massless();
            for _ in 0..3 {
                let p = RigidBody::point_mass(self.uniform(0.1, 1.0), self.vec3(0.3)).unwrap();
                b = b.combined(&p);
            }
            let m = self.uniform(0.1, 1.0);
            let (x, y, z) = (
                self.uniform(0.01, 0.2),
                self.uniform(0.01, 0.2),
                self.uniform(0.01, 0.2),
            );
            let box_i =
                Matrix3::from_diagonal(&Vector3::new(y * y + z * z, x * x + z * z, x * x + y * y))
                    * (m / 12.0);
            let r = self.rotation();
            let solid = RigidBody::new(m, self.vec3(0.2), r * box_i * r.transpose()).unwrap();
            b.combined(&solid)
        }
        pub fn drive(&mut self) -> JointDrive {
            JointDrive {
                viscous: self.uniform(0.0, 0.5),
                coulomb: self.uniform(0.0, 0.3),
                armature: self.uniform(0.0, 0.05),
            }
        }
    }

    /// Random DH rows of the given kinds (angles ±3.2 rad, lengths ±0.5 m).
    pub fn random_rows<const N: usize>(rng: &mut Rng, kinds: [JointType; N]) -> [DhJoint; N] {
        kinds.map(|kind| DhJoint {
            kind,
            alpha: rng.uniform(-3.2, 3.2),
            a: rng.uniform(-0.5, 0.5),
            d: rng.uniform(-0.5, 0.5),
            theta_offset: rng.uniform(-3.2, 3.2),
        })
    }

    /// A random chain: random DH rows of the given kinds, random bodies, drives (zero when
    /// `with_drives` is false), tool and gravity.
    pub fn random_chain<const N: usize>(
        rng: &mut Rng,
        convention: DhConvention,
        kinds: [JointType; N],
        with_drives: bool,
    ) -> SerialChain<N> {
        let joints = random_rows(rng, kinds);
        let bodies = std::array::from_fn(|_| rng.body());
        let drives = std::array::from_fn(|_| {
            if with_drives {
                rng.drive()
            } else {
                JointDrive::default()
            }
        });
        let tool = Frame::new(rng.rotation(), rng.vec3(0.3));
        let gravity = rng.vec3(10.0);
        SerialChain::new(convention, joints, bodies, drives, tool, gravity).unwrap()
    }

    /// Elementary homogeneous matrices, written out independently of `Frame::dh`.
    pub fn rot_z4(t: f64) -> Matrix4<f64> {
        let (s, c) = t.sin_cos();
        Matrix4::new(c, -s, 0., 0., s, c, 0., 0., 0., 0., 1., 0., 0., 0., 0., 1.)
    }
    pub fn rot_x4(t: f64) -> Matrix4<f64> {
        let (s, c) = t.sin_cos();
        Matrix4::new(1., 0., 0., 0., 0., c, -s, 0., 0., s, c, 0., 0., 0., 0., 1.)
    }
    pub fn trans_z4(d: f64) -> Matrix4<f64> {
        Matrix4::new(
            1., 0., 0., 0., 0., 1., 0., 0., 0., 0., 1., d, 0., 0., 0., 1.,
        )
    }
    pub fn trans_x4(a: f64) -> Matrix4<f64> {
        Matrix4::new(
            1., 0., 0., a, 0., 1., 0., 0., 0., 0., 1., 0., 0., 0., 0., 1.,
        )
    }

    /// World poses 0T_i, i = 1..N, as explicit products of 4×4 DH matrices.
    pub fn explicit_fk<const N: usize>(
        chain: &SerialChain<N>,
        q: &SVector<f64, N>,
    ) -> [Matrix4<f64>; N] {
        let mut t = Matrix4::identity();
        std::array::from_fn(|i| {
            let j = chain.joints()[i];
            let (theta, d) = match j.kind {
                JointType::Revolute => (q[i] + j.theta_offset, j.d),
                JointType::Prismatic => (j.theta_offset, q[i] + j.d),
            };
            let a_i = match chain.convention() {
                DhConvention::Standard => {
                    rot_z4(theta) * trans_z4(d) * trans_x4(j.a) * rot_x4(j.alpha)
                }
                DhConvention::Modified => {
                    rot_x4(j.alpha) * trans_x4(j.a) * rot_z4(theta) * trans_z4(d)
                }
            };
            t *= a_i;
            t
        })
    }

    /// One classical RK4 step of the free (tau = 0) dynamics.
    pub fn rk4_step<const N: usize>(
        chain: &SerialChain<N>,
        data: &mut ChainData<N>,
        q: &mut SVector<f64, N>,
        qd: &mut SVector<f64, N>,
        h: f64,
    ) {
        let tau = SVector::<f64, N>::zeros();
        let mut f =
            |q: &SVector<f64, N>, qd: &SVector<f64, N>| chain.aba(q, qd, &tau, data).unwrap();
        let k1v = *qd;
        let k1a = f(q, qd);
        let k2v = *qd + k1a * (h / 2.0);
        let k2a = f(&(*q + k1v * (h / 2.0)), &k2v);
        let k3v = *qd + k2a * (h / 2.0);
        let k3a = f(&(*q + k2v * (h / 2.0)), &k3v);
        let k4v = *qd + k3a * h;
        let k4a = f(&(*q + k3v * h), &k4v);
        *q += (k1v + k2v * 2.0 + k3v * 2.0 + k4v) * (h / 6.0);
        *qd += (k1a + k2a * 2.0 + k3a * 2.0 + k4a) * (h / 6.0);
    }

    /// Fourth-order central difference of a scalar function of one variable.
    pub fn diff4(f: impl Fn(f64) -> f64, h: f64) -> f64 {
        (-f(2.0 * h) + 8.0 * f(h) - 8.0 * f(-h) + f(-2.0 * h)) / (12.0 * h)
    }

    /// Lagrange residual, numerically: d/dt(∂T/∂qd) − ∂T/∂q + ∂V/∂q − (rnea − friction),
    /// along q(t) = q + qd t + ½ qdd t². ∂T/∂qd uses an exact difference (T is quadratic in
    /// qd, so a central difference with step 1 has no truncation error); the other
    /// derivatives are fourth-order central differences with step 1e-3. Returns the max
    /// absolute residual and the max |tau|.
    pub fn lagrange_residual<const N: usize>(
        chain: &SerialChain<N>,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
        qdd: &SVector<f64, N>,
    ) -> (f64, f64) {
        let mut d = ChainData::<N>::new();
        let t_of = |q: &SVector<f64, N>, qd: &SVector<f64, N>| {
            chain.kinetic_energy(q, qd, &mut ChainData::new())
        };
        let v_of = |q: &SVector<f64, N>| chain.potential_energy(q, &mut ChainData::new());
        let unit = |j: usize| SVector::<f64, N>::from_fn(|i, _| if i == j { 1.0 } else { 0.0 });
        let momentum = |q: &SVector<f64, N>, qd: &SVector<f64, N>, j: usize| {
            (t_of(q, &(qd + unit(j))) - t_of(q, &(qd - unit(j)))) / 2.0
        };
        let h = 1e-3;
        let tau = chain.rnea(q, qd, qdd, &mut d) - chain.friction_torques(qd);
        let mut worst: f64 = 0.0;
        for j in 0..N {
            let dp_dt = diff4(
                |t| momentum(&(q + qd * t + qdd * (0.5 * t * t)), &(qd + qdd * t), j),
                h,
            );
            let dt_dq = diff4(|s| t_of(&(q + unit(j) * s), qd), h);
            let dv_dq = diff4(|s| v_of(&(q + unit(j) * s)), h);
            worst = worst.max((dp_dt - dt_dq + dv_dq - tau[j]).abs());
        }
        (worst, tau.amax())
    }

    /// Relative round trip error of tau → aba → qdd → rnea → tau.
    pub fn round_trip_error<const N: usize>(
        chain: &SerialChain<N>,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
        tau: &SVector<f64, N>,
    ) -> f64 {
        let mut d = ChainData::<N>::new();
        let qdd = chain.aba(q, qd, tau, &mut d).unwrap();
        let back = chain.rnea(q, qd, &qdd, &mut d);
        (back - tau).amax() / tau.amax().max(1.0)
    }
}

#[cfg(test)]
mod tests {
    use super::test_support::*;
    use super::*;
    use crate::dynamics::rigid_body::vee;
    use nalgebra::SymmetricEigen;

    const R: JointType = JointType::Revolute;
    const P: JointType = JointType::Prismatic;
    const CONVENTIONS: [DhConvention; 2] = [DhConvention::Standard, DhConvention::Modified];

    #[test]
    fn forward_kinematics_equals_explicit_dh_products() {
        let mut rng = Rng(11);
        let mut worst: f64 = 0.0;
        for conv in CONVENTIONS {
            for _ in 0..20 {
                let chain = random_chain(&mut rng, conv, [R, P, R, R, P, R], false);
                let q = rng.svec::<6>(3.0);
                let mut data = ChainData::new();
                chain.forward_kinematics(&q, &mut data);
                let t = explicit_fk(&chain, &q);
                for (i, ti) in t.iter().enumerate() {
                    worst = worst.max((data.frame(i + 1).unwrap().to_homogeneous() - ti).amax());
                }
                let tool = t[5] * chain.tool().to_homogeneous();
                worst = worst.max((data.tool().to_homogeneous() - tool).amax());
                assert_eq!(data.frame(0), Some(&Frame::identity()));
                assert!(data.frame(7).is_none());
            }
        }
        eprintln!("FK vs explicit DH: {worst:e}");
        assert!(worst < 1e-12, "max |T - T_explicit| = {worst:e}");
    }

    #[test]
    fn aba_and_rnea_round_trip_with_friction_and_armature() {
        let mut rng = Rng(12);
        let mut worst: f64 = 0.0;
        for conv in CONVENTIONS {
            for (k, with_drives) in [false, true, true].into_iter().enumerate() {
                let mut chain = random_chain(&mut rng, conv, [R, R, P, R, R, R], with_drives);
                if k == 2 {
                    // tanh not saturated at these rates.
                    chain = chain.with_friction_velocity(0.7).unwrap();
                }
                for _ in 0..10 {
                    let (q, qd, tau) =
                        (rng.svec::<6>(3.0), rng.svec::<6>(2.0), rng.svec::<6>(10.0));
                    worst = worst.max(round_trip_error(&chain, &q, &qd, &tau));
                }
            }
        }
        eprintln!("round trip: {worst:e}");
        assert!(worst < 1e-10, "relative round-trip error {worst:e}");
    }

    /// DH angles that are multiples of 90° take the quarter-turn steps of the ABA; the seed
    /// arms are made of them. Round trip against the (matrix-based) RNEA.
    #[test]
    fn aba_round_trip_on_quarter_turns_and_seed_arms() {
        use crate::dynamics::arms::{rrr_arm, zoro1, zoro1_default, RrrParams};
        let mut rng = Rng(20);
        let mut worst: f64 = 0.0;
        let quarter =
            |rng: &mut Rng| [0.0, 1.0, -1.0, 2.0][(rng.next() * 4.0) as usize] * FRAC_PI_2_TEST;
        for conv in CONVENTIONS {
            for _ in 0..5 {
                let mut chain = random_chain(&mut rng, conv, [R, P, R, R, P, R], true);
                let joints = chain.joints().map(|j| DhJoint {
                    alpha: quarter(&mut rng),
                    theta_offset: quarter(&mut rng),
                    ..j
                });
                chain = SerialChain::new(
                    conv,
                    joints,
                    *chain.bodies(),
                    *chain.drives(),
                    *chain.tool(),
                    *chain.gravity(),
                )
                .unwrap();
                let (q, qd, tau) = (rng.svec::<6>(3.0), rng.svec::<6>(2.0), rng.svec::<6>(10.0));
                worst = worst.max(round_trip_error(&chain, &q, &qd, &tau));
            }
        }
        let mut zp = zoro1_default();
        zp.drives = std::array::from_fn(|_| rng.drive());
        let rp = RrrParams {
            drives: std::array::from_fn(|_| rng.drive()),
            ..RrrParams::default()
        };
        let (zoro, rrr) = (zoro1(&zp).unwrap(), rrr_arm(&rp).unwrap());
        for _ in 0..10 {
            worst = worst.max(round_trip_error(
                &zoro,
                &rng.svec::<6>(3.0),
                &rng.svec::<6>(2.0),
                &rng.svec::<6>(10.0),
            ));
            worst = worst.max(round_trip_error(
                &rrr,
                &rng.svec::<3>(3.0),
                &rng.svec::<3>(2.0),
                &rng.svec::<3>(10.0),
            ));
        }
        eprintln!("round trip, quarter turns and seed arms: {worst:e}");
        assert!(worst < 1e-10, "{worst:e}");
    }

    /// ABA in dual numbers: the real parts are the f64 ABA's to rounding, and the ε parts,
    /// seeded one coordinate of (q, qd, tau) at a time, equal fourth-order central differences
    /// of the f64 ABA, step h = 1e-3: truncation h⁴ f⁽⁵⁾/30 ≈ 1e-13 of these O(1) chains,
    /// rounding 1.5 ε |q̈|/h = 3.3e-13 |q̈| (q̈ reaches 1e4 on the light random chains), so
    /// the bound is 1e-9 of the column's scale plus 1e-11 |q̈|. Random chains of both
    /// conventions with revolute and prismatic joints, friction with the tanh unsaturated
    /// (v_eps = 0.7) and saturated, and ZORO-1 (quarter-turn steps).
    #[test]
    fn dual_aba_is_the_f64_aba_and_its_derivative() {
        use crate::dynamics::arms::{zoro1, zoro1_default};
        use num_dual::Dual64;
        fn check<const N: usize>(chain: &SerialChain<N>, rng: &mut Rng) -> f64 {
            let (q, qd, tau) = (rng.svec::<N>(3.0), rng.svec::<N>(2.0), rng.svec::<N>(10.0));
            let mut data = ChainData::new();
            let mut dual = ChainData::<N, Dual64>::new();
            let qdd = chain.aba(&q, &qd, &tau, &mut data).unwrap();
            let mut worst: f64 = 0.0;
            for col in 0..3 * N {
                let seed = |v: &SVector<f64, N>, k: usize| {
                    SVector::<Dual64, N>::from_fn(|i, _| {
                        Dual64::new(v[i], if col == k * N + i { 1.0 } else { 0.0 })
                    })
                };
                let d = chain
                    .aba(&seed(&q, 0), &seed(&qd, 1), &seed(&tau, 2), &mut dual)
                    .unwrap();
                // num-dual's own tanh (sinh / cosh) and sin_cos round differently from
                // f64's: the real parts agree to rounding, not bit for bit.
                for i in 0..N {
                    let tol = 1e-13 * qdd.amax().max(1.0);
                    assert!((d[i].re - qdd[i]).abs() <= tol, "real part, joint {i}");
                }
                let h = 1e-3;
                let at = |dh: f64| {
                    let (mut q, mut qd, mut tau) = (q, qd, tau);
                    [&mut q, &mut qd, &mut tau][col / N][col % N] += dh;
                    chain.aba(&q, &qd, &tau, &mut ChainData::new()).unwrap()
                };
                // Fourth-order central difference.
                let fd = (at(-2.0 * h) - at(-h) * 8.0 + at(h) * 8.0 - at(2.0 * h)) / (12.0 * h);
                let eps = SVector::<f64, N>::from_fn(|i, _| d[i].eps);
                let err = (eps - fd).amax();
                let bound = 1e-9 * fd.amax().max(1.0) + 1e-11 * qdd.amax();
                assert!(err <= bound, "column {col}: {err:e} > {bound:e}");
                worst = worst.max(err / bound);
            }
            worst
        }
        let mut rng = Rng(31);
        let mut worst: f64 = 0.0;
        for conv in CONVENTIONS {
            for k in 0..3 {
                let mut chain = random_chain(&mut rng, conv, [R, P, R, R, P, R], k > 0);
                if k == 2 {
                    chain = chain.with_friction_velocity(0.7).unwrap();
                }
                for _ in 0..5 {
                    worst = worst.max(check(&chain, &mut rng));
                }
            }
        }
        let zoro = zoro1(&zoro1_default()).unwrap();
        for _ in 0..5 {
            worst = worst.max(check(&zoro, &mut rng));
        }
        eprintln!("dual ABA vs central differences: worst {worst:.2} of the bound");
    }

    /// The ABA's elementary steps compose to the joint transform F_i · J_i(q) used by the
    /// kinematics, RNEA and CRBA (angles snapped to 90° differ by < 1e-15).
    #[test]
    fn aba_steps_compose_to_joint_transforms() {
        let mut rng = Rng(21);
        let mut worst: f64 = 0.0;
        for conv in CONVENTIONS {
            for k in 0..10 {
                let mut chain = random_chain(&mut rng, conv, [R, P, R, P], false);
                if k % 2 == 1 {
                    let joints = chain.joints().map(|j| DhJoint {
                        alpha: -FRAC_PI_2_TEST,
                        theta_offset: FRAC_PI_2_TEST,
                        ..j
                    });
                    chain = SerialChain::new(
                        conv,
                        joints,
                        *chain.bodies(),
                        *chain.drives(),
                        *chain.tool(),
                        *chain.gravity(),
                    )
                    .unwrap();
                }
                for i in 0..4 {
                    let qi = rng.uniform(-3.0, 3.0);
                    let st = &chain.steps[i];
                    let mut f = Frame::identity();
                    for step in &st.fixed[..st.n_fixed] {
                        f = f * step.frame();
                    }
                    f = f * st.motion(chain.joints()[i].kind, qi).frame();
                    let (rot, pos) = chain.local_transform(i, qi);
                    worst = worst.max((f.rot - rot).amax()).max((f.pos - pos).amax());
                }
            }
        }
        assert!(worst < 1e-14, "{worst:e}");
    }

    #[test]
    fn mass_matrix_is_spd_and_aba_solves_it() {
        let mut rng = Rng(13);
        let (mut sym, mut solve, mut lin): (f64, f64, f64) = (0.0, 0.0, 0.0);
        let mut min_eig = f64::INFINITY;
        for conv in CONVENTIONS {
            for _ in 0..10 {
                let chain = random_chain(&mut rng, conv, [R, P, R, R, R, P], true);
                let mut d = ChainData::new();
                let (q, qd, tau, qdd) = (
                    rng.svec::<6>(3.0),
                    rng.svec::<6>(2.0),
                    rng.svec::<6>(10.0),
                    rng.svec::<6>(5.0),
                );
                let m = chain.mass_matrix(&q, &mut d);
                sym = sym.max((m - m.transpose()).amax());
                let eig = SymmetricEigen::new(m).eigenvalues.min();
                min_eig = min_eig.min(eig);
                let chol = m.cholesky().expect("mass matrix must be positive definite");
                let bias = chain.bias_torques(&q, &qd, &mut d);
                let expected = chol.solve(&(tau - bias));
                let qdd_aba = chain.aba(&q, &qd, &tau, &mut d).unwrap();
                solve = solve.max((qdd_aba - expected).amax() / expected.amax().max(1.0));
                // rnea is affine in qdd: rnea(qdd) = M qdd + bias.
                let r = chain.rnea(&q, &qd, &qdd, &mut d);
                lin = lin.max((r - (m * qdd + bias)).amax() / r.amax().max(1.0));
            }
        }
        eprintln!(
            "M asym {sym:e}, min eig {min_eig:e}, aba vs chol {solve:e}, rnea affine {lin:e}"
        );
        assert!(sym < 1e-15, "asymmetry {sym:e}");
        assert!(min_eig > 0.0, "min eigenvalue {min_eig:e}");
        assert!(solve < 1e-10, "aba vs Cholesky {solve:e}");
        assert!(lin < 1e-12, "rnea vs M qdd + bias {lin:e}");
    }

    #[test]
    fn jacobian_equals_numeric_derivative_of_forward_kinematics() {
        let mut rng = Rng(14);
        let (mut worst, mut twist): (f64, f64) = (0.0, 0.0);
        let h = 1e-6;
        for conv in CONVENTIONS {
            for _ in 0..10 {
                let chain = random_chain(&mut rng, conv, [R, R, P, R, P, R], false);
                let q = rng.svec::<6>(3.0);
                let mut d = ChainData::new();
                let jac = chain.jacobian(&q, &mut d);
                for j in 0..6 {
                    let mut dq = SVector::<f64, 6>::zeros();
                    dq[j] = h;
                    chain.forward_kinematics(&(q + dq), &mut d);
                    let plus = *d.tool();
                    chain.forward_kinematics(&(q - dq), &mut d);
                    let minus = *d.tool();
                    let lin = (plus.pos - minus.pos) / (2.0 * h);
                    // R(q+h) R(q−h)ᵀ ≈ exp(2h ω×).
                    let ang = vee(&(plus.rot * minus.rot.transpose())) / (2.0 * h);
                    worst = worst.max((jac.fixed_view::<3, 1>(0, j) - lin).amax());
                    worst = worst.max((jac.fixed_view::<3, 1>(3, j) - ang).amax());
                }
                let qd = rng.svec::<6>(2.0);
                let (v, w) = chain.tool_twist(&q, &qd, &mut d);
                let jqd = jac * qd;
                twist = twist
                    .max((jqd.fixed_rows::<3>(0) - v).amax())
                    .max((jqd.fixed_rows::<3>(3) - w).amax());
            }
        }
        eprintln!("J vs numeric {worst:e}, twist {twist:e}");
        assert!(worst < 1e-7, "Jacobian vs numeric FK {worst:e}");
        assert!(twist < 1e-12, "tool_twist vs J qd {twist:e}");
    }

    /// Kinetic energy from forward kinematics alone: com velocity and angular velocity of
    /// every DH frame by central differences along qd (an oracle independent of the
    /// recursions and of the body re-expression in joint frames).
    fn kinetic_energy_from_fk<const N: usize>(
        chain: &SerialChain<N>,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
    ) -> f64 {
        let h = 1e-5;
        let (mut a, mut b) = (ChainData::<N>::new(), ChainData::<N>::new());
        chain.forward_kinematics(&(q + qd * h), &mut a);
        chain.forward_kinematics(&(q - qd * h), &mut b);
        let mut t = 0.0;
        for i in 0..N {
            let (fa, fb) = (a.frame(i + 1).unwrap(), b.frame(i + 1).unwrap());
            let body = &chain.bodies()[i];
            let vc = (fa.transform_point(&body.com) - fb.transform_point(&body.com)) / (2.0 * h);
            let w = vee(&(fa.rot * fb.rot.transpose())) / (2.0 * h);
            let rot = (fa.rot + fb.rot) * 0.5;
            let i_world = rot * body.inertia_com * rot.transpose();
            t += 0.5 * body.mass * vc.norm_squared() + 0.5 * w.dot(&(i_world * w));
            t += 0.5 * chain.drives()[i].armature * qd[i] * qd[i];
        }
        t
    }

    #[test]
    fn energies_match_mass_matrix_and_forward_kinematics() {
        let mut rng = Rng(15);
        let (mut quad, mut fk, mut pot, mut grad): (f64, f64, f64, f64) = (0.0, 0.0, 0.0, 0.0);
        for conv in CONVENTIONS {
            for _ in 0..10 {
                let chain = random_chain(&mut rng, conv, [R, P, R, R, R, R], true);
                let (q, qd) = (rng.svec::<6>(3.0), rng.svec::<6>(2.0));
                let mut d = ChainData::new();
                let t = chain.kinetic_energy(&q, &qd, &mut d);
                let m = chain.mass_matrix(&q, &mut d);
                quad = quad.max((t - 0.5 * qd.dot(&(m * qd))).abs() / t);
                fk = fk.max((t - kinetic_energy_from_fk(&chain, &q, &qd)).abs() / t);
                // V = −Σ m g·p_com from the DH frames directly.
                let v = chain.potential_energy(&q, &mut d);
                let mut v_direct = 0.0;
                for i in 0..6 {
                    let b = &chain.bodies()[i];
                    v_direct -= b.mass
                        * chain
                            .gravity()
                            .dot(&d.frame(i + 1).unwrap().transform_point(&b.com));
                }
                pot = pot.max((v - v_direct).abs());
                let g = chain.gravity_torques(&q, &mut d);
                for j in 0..6 {
                    let dv = diff4(
                        |s| {
                            let mut qs = q;
                            qs[j] += s;
                            chain.potential_energy(&qs, &mut ChainData::new())
                        },
                        1e-3,
                    );
                    grad = grad.max((dv - g[j]).abs());
                }
            }
        }
        eprintln!("T vs qMq {quad:e}, T vs FK {fk:e}, V {pot:e}, grad V {grad:e}");
        assert!(quad < 1e-12, "T vs ½ qdᵀ M qd {quad:e}");
        assert!(fk < 1e-8, "T vs FK oracle {fk:e}");
        assert!(pot < 1e-12, "V vs direct sum {pot:e}");
        assert!(grad < 1e-9, "gravity torques vs ∇V {grad:e}");
    }

    #[test]
    fn rnea_satisfies_lagrange_equations() {
        let mut rng = Rng(16);
        let mut worst: f64 = 0.0;
        for conv in CONVENTIONS {
            for _ in 0..4 {
                let chain = random_chain(&mut rng, conv, [R, R, P, R, R, R], true)
                    .with_friction_velocity(0.3)
                    .unwrap();
                let (q, qd, qdd) = (rng.svec::<6>(3.0), rng.svec::<6>(2.0), rng.svec::<6>(5.0));
                let (res, scale) = lagrange_residual(&chain, &q, &qd, &qdd);
                worst = worst.max(res / scale.max(1.0));
            }
        }
        eprintln!("Lagrange {worst:e}");
        assert!(worst < 1e-6, "Lagrange residual {worst:e}");
    }

    /// A chain with one prismatic joint (R-P-R), both conventions: round trip and Lagrange.
    #[test]
    fn prismatic_joint_chain_round_trip_and_lagrange() {
        let mut rng = Rng(17);
        let (mut rt, mut lag): (f64, f64) = (0.0, 0.0);
        for conv in CONVENTIONS {
            let joints = [
                DhJoint::revolute(0.0, 0.0, 0.3, 0.0),
                DhJoint::prismatic(-FRAC_PI_2_TEST, 0.1, 0.2, 0.3),
                DhJoint::revolute(FRAC_PI_2_TEST, 0.25, 0.05, -0.4),
            ];
            let bodies = [rng.body(), rng.body(), rng.body()];
            let drives = [rng.drive(), rng.drive(), rng.drive()];
            let chain = SerialChain::new(
                conv,
                joints,
                bodies,
                drives,
                Frame::identity(),
                Vector3::new(0.0, 0.0, -9.81),
            )
            .unwrap()
            .with_friction_velocity(0.2)
            .unwrap();
            for _ in 0..5 {
                let (q, qd) = (rng.svec::<3>(1.5), rng.svec::<3>(1.0));
                rt = rt.max(round_trip_error(&chain, &q, &qd, &rng.svec::<3>(10.0)));
                let (res, scale) = lagrange_residual(&chain, &q, &qd, &rng.svec::<3>(3.0));
                lag = lag.max(res / scale.max(1.0));
            }
        }
        eprintln!("prismatic: round trip {rt:e}, Lagrange {lag:e}");
        assert!(rt < 1e-10, "round trip {rt:e}");
        assert!(lag < 1e-6, "Lagrange {lag:e}");
    }
    const FRAC_PI_2_TEST: f64 = std::f64::consts::FRAC_PI_2;

    #[test]
    fn friction_is_viscous_plus_regularised_coulomb() {
        let mut rng = Rng(18);
        let chain = random_chain(&mut rng, DhConvention::Modified, [R, P, R], true);
        let v_eps = chain.friction_velocity();
        assert_eq!(v_eps, 1e-3);
        let qd = Vector3::new(10.0 * v_eps, -0.5 * v_eps, 0.0);
        let f = chain.friction_torques(&qd);
        for i in 0..3 {
            let dr = chain.drives()[i];
            let expected = dr.viscous * qd[i] + dr.coulomb * (qd[i] / v_eps).tanh();
            assert!((f[i] - expected).abs() < 1e-15);
        }
        assert_eq!(f[2], 0.0);
        // Far above v_eps the Coulomb part is ±coulomb to 1e-8 (tanh(10) = 1 − 4e-9).
        let dr = chain.drives()[0];
        assert!((f[0] - dr.viscous * qd[0] - dr.coulomb).abs() < 1e-8 * dr.coulomb.max(1.0));
        // rnea adds exactly this friction.
        let mut d = ChainData::new();
        let (q, qdd) = (rng.svec::<3>(2.0), rng.svec::<3>(2.0));
        let frictionless = SerialChain::new(
            chain.convention(),
            *chain.joints(),
            *chain.bodies(),
            chain.drives().map(|d| JointDrive {
                viscous: 0.0,
                coulomb: 0.0,
                ..d
            }),
            *chain.tool(),
            *chain.gravity(),
        )
        .unwrap();
        let diff = chain.rnea(&q, &qd, &qdd, &mut d) - frictionless.rnea(&q, &qd, &qdd, &mut d);
        assert!((diff - f).amax() < 1e-12);
    }

    #[test]
    fn invalid_parameters_are_named() {
        let mut rng = Rng(19);
        let base = random_chain(&mut rng, DhConvention::Standard, [R, R], true);
        let rebuild = |joints: [DhJoint; 2],
                       bodies: [RigidBody; 2],
                       drives: [JointDrive; 2],
                       tool: Frame,
                       g: Vector3<f64>| {
            SerialChain::new(DhConvention::Standard, joints, bodies, drives, tool, g)
                .unwrap_err()
                .to_string()
        };
        let (j, b, dr, t, g) = (
            *base.joints(),
            *base.bodies(),
            *base.drives(),
            *base.tool(),
            *base.gravity(),
        );
        let mut jj = j;
        jj[1].alpha = f64::NAN;
        assert_eq!(rebuild(jj, b, dr, t, g), "dh[2].alpha = NaN must be finite");
        let mut dd = dr;
        dd[0].viscous = -1.0;
        assert_eq!(
            rebuild(j, b, dd, t, g),
            "joint[1].viscous = -1 must be finite and >= 0"
        );
        let mut bb = b;
        bb[1].mass = -2.0;
        assert_eq!(rebuild(j, bb, dr, t, g), "link[2]: mass = -2 must be >= 0");
        let mut tt = t;
        tt.rot *= 1.1;
        assert!(rebuild(j, b, dr, tt, g).starts_with("tool.rot = "));
        assert_eq!(
            rebuild(j, b, dr, t, Vector3::new(0.0, f64::INFINITY, 0.0)),
            "gravity[2] = inf must be finite"
        );
        assert_eq!(
            base.clone()
                .with_friction_velocity(0.0)
                .unwrap_err()
                .to_string(),
            "friction_velocity = 0 must be finite and > 0"
        );
        let none: Result<SerialChain<0>, _> = SerialChain::new(
            DhConvention::Standard,
            [],
            [],
            [],
            Frame::identity(),
            Vector3::zeros(),
        );
        assert_eq!(none.unwrap_err(), ChainError::NoJoints);
    }

    #[test]
    fn aba_reports_singular_chains_and_non_finite_inputs() {
        // Joint 2 carries only a point mass on its own axis: nothing moves when it turns.
        let joints = [
            DhJoint::revolute(0.3, 0.2, 0.1, 0.0),
            DhJoint::revolute(0.0, 0.0, 0.0, 0.0),
        ];
        let bodies = [
            RigidBody::point_mass(1.0, Vector3::new(0.3, 0.0, 0.0)).unwrap(),
            RigidBody::point_mass(1.0, Vector3::new(0.0, 0.0, 0.5)).unwrap(),
        ];
        let drives = [JointDrive::default(); 2];
        let g = Vector3::new(0.0, 0.0, -9.81);
        let chain = SerialChain::new(
            DhConvention::Modified,
            joints,
            bodies,
            drives,
            Frame::identity(),
            g,
        )
        .unwrap();
        let mut d = ChainData::new();
        let z = Vector3::zeros().fixed_rows::<2>(0).into_owned();
        let err = chain.aba(&z, &z, &z, &mut d).unwrap_err();
        assert!(
            matches!(err, ChainError::SingularInertia { joint: 2, .. }),
            "{err}"
        );
        assert!(err.to_string().starts_with("joint[2]: articulated inertia"));
        // Armature makes it regular again.
        let arm = [
            JointDrive::default(),
            JointDrive {
                armature: 0.01,
                ..Default::default()
            },
        ];
        let chain = SerialChain::new(
            DhConvention::Modified,
            joints,
            bodies,
            arm,
            Frame::identity(),
            g,
        )
        .unwrap();
        assert!(chain.aba(&z, &z, &z, &mut d).is_ok());
        let mut tau = z;
        tau[0] = f64::NAN;
        assert_eq!(
            chain.aba(&z, &z, &tau, &mut d).unwrap_err(),
            ChainError::NonFiniteAcceleration { joint: 1 }
        );
        let mut q = z;
        q[1] = f64::INFINITY;
        assert!(chain.aba(&q, &z, &z, &mut d).is_err());
    }
}
