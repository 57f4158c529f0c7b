//! The evaluations of a [`KinematicTree`] — forward kinematics, inverse dynamics (RNEA),
//! joint-space inertia (CRBA), forward dynamics (ABA), energies — and the workspace
//! [`TreeData`] they write into, allocated once per tree so that no evaluation touches the
//! heap. The recursions are Featherstone's ("Rigid Body Dynamics Algorithms", 2008: RNEA
//! table 5.1, CRBA table 6.2, ABA table 7.1) in local body frames, written in 3×3 blocks.
//!
//! Coordinates: `q` (len nq) = fixed root: joint positions; free root:
//! `[p(3) world, quat(4) = (w, x, y, z) root → world, joints…]`. `v` (len nv) = fixed root:
//! joint rates; free root: `[v_lin(3), ω(3)]` of the root body in the ROOT BODY frame
//! (Pinocchio's free flyer: v_lin = Rᵀ ṗ), then joint rates. Accelerations and joint
//! efforts follow `v` (for the free root: d/dt of those components, and the body-frame
//! force then moment). Internally motion vectors are (ω, v) and forces (n, f).

use super::description::RootJoint;
use super::model::{BodyMotion, KinematicTree, TreeError};
use crate::dynamics::spatial::{
    cst, force_to_parent, motion_to_child, rot_vec, rot_vec_t, rot_z_inertia, rotate_inertia,
    shift_inertia, shift_inertia_along, sym_rank1_sub, Inertia6, Real,
};
use nalgebra::{DMatrix, Matrix3, Matrix6, Vector3, Vector6};
use std::cmp::Ordering;

/// Relative size below which an articulated pivot D_i counts as zero (see `aba`).
const SINGULAR_PIVOT: f64 = 1e-12;

/// Workspace of a [`KinematicTree`]: every evaluation writes here; reuse one per tree.
#[derive(Clone, Debug)]
pub struct TreeData<T: Real> {
    /// Joint motion of each body: (sin q, cos q) revolute, (q, 0) prismatic.
    motion: Vec<[T; 2]>,
    /// Free root pose in the world.
    root_rot: Matrix3<T>,
    root_pos: Vector3<T>,
    /// World poses of the bodies and links, filled by `forward_kinematics`.
    pub(super) body_rot: Vec<Matrix3<T>>,
    pub(super) body_pos: Vec<Vector3<T>>,
    link_rot: Vec<Matrix3<T>>,
    link_pos: Vec<Vector3<T>>,
    /// Body velocities (angular, linear at the body origin) in body coordinates.
    w: Vec<Vector3<T>>,
    v: Vec<Vector3<T>>,
    /// Velocity-product accelerations c_i = v_i × S_i qd_i.
    cw: Vec<Vector3<T>>,
    cv: Vec<Vector3<T>>,
    /// Accelerations (gravity included as an upward base acceleration).
    aw: Vec<Vector3<T>>,
    av: Vec<Vector3<T>>,
    /// Forces: RNEA body forces, ABA bias forces p^A.
    fn_: Vec<Vector3<T>>,
    ff: Vec<Vector3<T>>,
    /// Articulated (ABA) or composite (CRBA) inertias.
    ia: Vec<Inertia6<T>>,
    /// ABA: U_i = I^A_i S_i, 1 / D_i, u_i.
    uw: Vec<Vector3<T>>,
    uv: Vec<Vector3<T>>,
    d_inv: Vec<T>,
    u: Vec<T>,
    /// Results: RNEA efforts, ABA accelerations, CRBA mass matrix.
    tau: Vec<T>,
    qdd: Vec<T>,
    mass: DMatrix<T>,
}

impl<T: Real> TreeData<T> {
    /// A workspace sized for `tree`.
    pub fn new(tree: &KinematicTree<T>) -> Self {
        let nb = tree.bodies.len();
        let nl = tree.links.len();
        let z = Vector3::zeros();
        Self {
            motion: vec![[T::zero(), T::one()]; nb],
            root_rot: Matrix3::identity(),
            root_pos: z,
            body_rot: vec![Matrix3::identity(); nb],
            body_pos: vec![z; nb],
            link_rot: vec![Matrix3::identity(); nl],
            link_pos: vec![z; nl],
            w: vec![z; nb],
            v: vec![z; nb],
            cw: vec![z; nb],
            cv: vec![z; nb],
            aw: vec![z; nb],
            av: vec![z; nb],
            fn_: vec![z; nb],
            ff: vec![z; nb],
            ia: vec![Inertia6::zero(); nb],
            uw: vec![z; nb],
            uv: vec![z; nb],
            d_inv: vec![T::zero(); nb],
            u: vec![T::zero(); nb],
            tau: vec![T::zero(); tree.nv],
            qdd: vec![T::zero(); tree.nv],
            mass: DMatrix::zeros(tree.nv, tree.nv),
        }
    }
}

fn v3<T: Real>(x: &[T], i: usize) -> Vector3<T> {
    Vector3::new(x[i], x[i + 1], x[i + 2])
}

/// Rotation of a unit quaternion (w, x, y, z).
fn quat_rotation<T: Real>(w: T, x: T, y: T, z: T) -> Matrix3<T> {
    let two = cst::<T>(2.0);
    let one = T::one();
    Matrix3::new(
        one - two * (y * y + z * z),
        two * (x * y - w * z),
        two * (x * z + w * y),
        two * (x * y + w * z),
        one - two * (x * x + z * z),
        two * (y * z - w * x),
        two * (x * z - w * y),
        two * (y * z + w * x),
        one - two * (x * x + y * y),
    )
}

impl<T: Real> KinematicTree<T> {
    /// Length of q.
    pub fn nq(&self) -> usize {
        self.nq
    }
    /// Length of v (and of accelerations and efforts).
    pub fn nv(&self) -> usize {
        self.nv
    }
    pub fn root(&self) -> RootJoint {
        self.root
    }
    /// Number of links (every link of the description, merged ones included).
    pub fn n_links(&self) -> usize {
        self.links.len()
    }
    /// Index of the link called `name`.
    pub fn link_index(&self, name: &str) -> Option<usize> {
        self.link_names.iter().position(|n| n == name)
    }
    /// Names of the joints of v, in order (the free root counts once, as "root_joint").
    pub fn joint_names(&self) -> &[String] {
        &self.body_names
    }

    /// The configuration at rest: joints at zero, root at the origin with identity attitude.
    pub fn neutral(&self) -> Vec<T> {
        let mut q = vec![T::zero(); self.nq];
        if self.root == RootJoint::Free {
            q[3] = T::one();
        }
        q
    }

    /// dq/dt for the velocity v: joint rates as they are; free root ṗ = R v_lin and the
    /// quaternion rate ½ q ⊗ (0, ω) (ω in the body frame).
    pub fn q_dot(&self, q: &[T], v: &[T], out: &mut [T]) {
        assert!(q.len() == self.nq && v.len() == self.nv && out.len() == self.nq);
        match self.root {
            RootJoint::Fixed => out.copy_from_slice(v),
            RootJoint::Free => {
                let (qw, qx, qy, qz) = (q[3], q[4], q[5], q[6]);
                let pd = quat_rotation(qw, qx, qy, qz) * v3(v, 0);
                let (wx, wy, wz) = (v[3], v[4], v[5]);
                let h = cst::<T>(0.5);
                out[..3].copy_from_slice(pd.as_slice());
                out[3] = -(qx * wx + qy * wy + qz * wz) * h;
                out[4] = (qw * wx + qy * wz - qz * wy) * h;
                out[5] = (qw * wy + qz * wx - qx * wz) * h;
                out[6] = (qw * wz + qx * wy - qy * wx) * h;
                out[7..].copy_from_slice(&v[6..]);
            }
        }
    }

    /// Scales the free root's quaternion to unit length (no-op for a fixed root).
    pub fn normalize(&self, q: &mut [T]) {
        if self.root == RootJoint::Free {
            let n = (q[3] * q[3] + q[4] * q[4] + q[5] * q[5] + q[6] * q[6]).sqrt();
            for x in &mut q[3..7] {
                *x /= n;
            }
        }
    }

    #[inline(always)]
    pub(super) fn update_motion(&self, q: &[T], data: &mut TreeData<T>) {
        assert_eq!(
            q.len(),
            self.nq,
            "q has length {}, nq = {}",
            q.len(),
            self.nq
        );
        for (body, m) in self.bodies.iter().zip(data.motion.iter_mut()) {
            match body.motion {
                BodyMotion::Revolute => {
                    let (s, c) = q[body.iq].sin_cos();
                    *m = [s, c];
                }
                BodyMotion::Prismatic => *m = [q[body.iq], T::zero()],
                BodyMotion::Free => {
                    data.root_rot = quat_rotation(q[3], q[4], q[5], q[6]);
                    data.root_pos = v3(q, 0);
                }
            }
        }
    }

    /// Parent motion vector → body `b`'s frame: the constant joint placement, then the
    /// joint motion.
    #[inline(always)]
    fn to_child(
        &self,
        b: usize,
        m: [T; 2],
        w: &Vector3<T>,
        v: &Vector3<T>,
    ) -> (Vector3<T>, Vector3<T>) {
        let body = &self.bodies[b];
        let (mut w, mut v) = if body.rot_identity {
            (*w, v + w.cross(&body.tree_pos))
        } else {
            motion_to_child(&body.tree_rot, &body.tree_pos, w, v)
        };
        match body.motion {
            BodyMotion::Revolute => {
                rot_vec_t::<0, 1, T>(&mut w, m[0], m[1]);
                rot_vec_t::<0, 1, T>(&mut v, m[0], m[1]);
            }
            BodyMotion::Prismatic => {
                // v + ω × t e_z.
                v.x += m[0] * w.y;
                v.y -= m[0] * w.x;
            }
            BodyMotion::Free => unreachable!("the free root has no parent body"),
        }
        (w, v)
    }

    /// Body `b`'s force vector → its parent's frame (the transpose of `to_child`).
    #[inline(always)]
    fn force_to_parent(
        &self,
        b: usize,
        m: [T; 2],
        n: &Vector3<T>,
        f: &Vector3<T>,
    ) -> (Vector3<T>, Vector3<T>) {
        let body = &self.bodies[b];
        let (mut n, mut f) = (*n, *f);
        match body.motion {
            BodyMotion::Revolute => {
                rot_vec::<0, 1, T>(&mut n, m[0], m[1]);
                rot_vec::<0, 1, T>(&mut f, m[0], m[1]);
            }
            BodyMotion::Prismatic => {
                // n + t e_z × f.
                n.x -= m[0] * f.y;
                n.y += m[0] * f.x;
            }
            BodyMotion::Free => unreachable!("the free root has no parent body"),
        }
        if body.rot_identity {
            (n + body.tree_pos.cross(&f), f)
        } else {
            force_to_parent(&body.tree_rot, &body.tree_pos, &n, &f)
        }
    }

    /// Body `b`'s spatial inertia → its parent's frame (the congruence Xᵀ I X).
    #[inline(always)]
    fn inertia_to_parent(&self, b: usize, m: [T; 2], i: &mut Inertia6<T>) {
        let body = &self.bodies[b];
        match body.motion {
            BodyMotion::Revolute => rot_z_inertia(i, m[0], m[1]),
            BodyMotion::Prismatic => shift_inertia_along::<0, 1, T>(i, m[0]),
            BodyMotion::Free => unreachable!("the free root has no parent body"),
        }
        if !body.rot_identity {
            rotate_inertia(&body.tree_rot, i);
        }
        if !body.pos_zero {
            shift_inertia(&body.tree_pos, i);
        }
    }

    /// Pose of body `b` in its parent (world for the free root).
    #[inline(always)]
    fn local_pose(&self, b: usize, data: &TreeData<T>) -> (Matrix3<T>, Vector3<T>) {
        let body = &self.bodies[b];
        let m = data.motion[b];
        let r = &body.tree_rot;
        match body.motion {
            BodyMotion::Revolute => {
                // R_t · Rot_z(q): only the first two columns mix.
                let (s, c) = (m[0], m[1]);
                let (x, y) = (r.column(0), r.column(1));
                let rot = Matrix3::from_columns(&[
                    x * c + y * s,
                    y * c - x * s,
                    r.column(2).into_owned(),
                ]);
                (rot, body.tree_pos)
            }
            BodyMotion::Prismatic => (*r, body.tree_pos + r.column(2) * m[0]),
            BodyMotion::Free => (data.root_rot, data.root_pos),
        }
    }

    pub(super) fn body_world_poses(&self, data: &mut TreeData<T>) {
        for b in 0..self.bodies.len() {
            let (r, p) = self.local_pose(b, data);
            let (r, p) = match self.bodies[b].parent {
                None => (r, p),
                Some(pp) => (
                    data.body_rot[pp] * r,
                    data.body_rot[pp] * p + data.body_pos[pp],
                ),
            };
            data.body_rot[b] = r;
            data.body_pos[b] = p;
        }
    }

    /// World pose of every body and every link (merged ones too); read with `link_pose`.
    pub fn forward_kinematics(&self, q: &[T], data: &mut TreeData<T>) {
        self.update_motion(q, data);
        self.body_world_poses(data);
        for (k, l) in self.links.iter().enumerate() {
            let (r, p) = match l.body {
                None => (l.rot, l.pos),
                Some(b) => (
                    data.body_rot[b] * l.rot,
                    data.body_rot[b] * l.pos + data.body_pos[b],
                ),
            };
            data.link_rot[k] = r;
            data.link_pos[k] = p;
        }
    }

    /// World pose (rotation, origin) of link `link` from the last `forward_kinematics`.
    pub fn link_pose(&self, data: &TreeData<T>, link: usize) -> (Matrix3<T>, Vector3<T>) {
        (data.link_rot[link], data.link_pos[link])
    }

    /// Body velocities and c_i = v_i × S_i qd_i, root to leaves.
    #[inline(always)]
    fn velocities(&self, v: &[T], data: &mut TreeData<T>) {
        assert_eq!(
            v.len(),
            self.nv,
            "v has length {}, nv = {}",
            v.len(),
            self.nv
        );
        let z = Vector3::zeros();
        for (b, body) in self.bodies.iter().enumerate() {
            if body.motion == BodyMotion::Free {
                data.w[b] = v3(v, 3);
                data.v[b] = v3(v, 0);
                data.cw[b] = z;
                data.cv[b] = z;
                continue;
            }
            let (mut w, mut lin) = match body.parent {
                None => (z, z),
                Some(p) => self.to_child(b, data.motion[b], &data.w[p], &data.v[p]),
            };
            let s = v[body.iv];
            if body.motion == BodyMotion::Revolute {
                w.z += s;
                data.cw[b] = Vector3::new(w.y * s, -w.x * s, T::zero());
                data.cv[b] = Vector3::new(lin.y * s, -lin.x * s, T::zero());
            } else {
                lin.z += s;
                data.cw[b] = z;
                data.cv[b] = Vector3::new(w.y * s, -w.x * s, T::zero());
            }
            data.w[b] = w;
            data.v[b] = lin;
        }
    }

    /// Acceleration of the parent of body `b` (the world's is the upward g: gravity as a
    /// base acceleration, Featherstone §5.3) carried into `b`, plus c_b.
    #[inline(always)]
    fn parent_acceleration(&self, b: usize, data: &TreeData<T>) -> (Vector3<T>, Vector3<T>) {
        let (pw, pv) = match self.bodies[b].parent {
            None => (
                Vector3::zeros(),
                Vector3::new(T::zero(), T::zero(), self.gravity),
            ),
            Some(p) => (data.aw[p], data.av[p]),
        };
        let (aw, av) = self.to_child(b, data.motion[b], &pw, &pv);
        (aw + data.cw[b], av + data.cv[b])
    }

    /// Gravity as the free root's base acceleration, in its body frame: Rᵀ (0, 0, g).
    #[inline(always)]
    fn root_gravity(&self, data: &TreeData<T>) -> Vector3<T> {
        data.root_rot.row(2).transpose() * self.gravity
    }

    /// Inverse dynamics (recursive Newton–Euler): the efforts that produce the acceleration
    /// `a` at (q, v), gravity and armature·a included. Allocation-free.
    pub fn rnea<'d>(&self, q: &[T], v: &[T], a: &[T], data: &'d mut TreeData<T>) -> &'d [T] {
        assert_eq!(
            a.len(),
            self.nv,
            "a has length {}, nv = {}",
            a.len(),
            self.nv
        );
        self.rnea_impl(q, v, Some(a), data)
    }

    /// Coriolis, centrifugal and gravity efforts: rnea(q, v, 0).
    pub fn nonlinear_effects<'d>(&self, q: &[T], v: &[T], data: &'d mut TreeData<T>) -> &'d [T] {
        self.rnea_impl(q, v, None, data)
    }

    fn rnea_impl<'d>(
        &self,
        q: &[T],
        v: &[T],
        a: Option<&[T]>,
        data: &'d mut TreeData<T>,
    ) -> &'d [T] {
        self.update_motion(q, data);
        self.velocities(v, data);
        let acc = |i: usize| a.map_or(T::zero(), |a| a[i]);
        for (b, body) in self.bodies.iter().enumerate() {
            let (aw, av) = match body.motion {
                BodyMotion::Free => {
                    let ang = Vector3::new(acc(3), acc(4), acc(5));
                    let lin = Vector3::new(acc(0), acc(1), acc(2));
                    (ang, lin + self.root_gravity(data))
                }
                BodyMotion::Revolute => {
                    let (mut aw, av) = self.parent_acceleration(b, data);
                    aw.z += acc(body.iv);
                    (aw, av)
                }
                BodyMotion::Prismatic => {
                    let (aw, mut av) = self.parent_acceleration(b, data);
                    av.z += acc(body.iv);
                    (aw, av)
                }
            };
            // f = I a + v ×* I v.
            let (n, f) = body.inertia.apply(&aw, &av);
            let (bn, bf) = body.inertia.bias(&data.w[b], &data.v[b]);
            data.fn_[b] = n + bn;
            data.ff[b] = f + bf;
            data.aw[b] = aw;
            data.av[b] = av;
        }
        for (b, body) in self.bodies.iter().enumerate().rev() {
            let (n, f) = (data.fn_[b], data.ff[b]);
            match body.motion {
                BodyMotion::Free => {
                    data.tau[..3].copy_from_slice(f.as_slice());
                    data.tau[3..6].copy_from_slice(n.as_slice());
                }
                BodyMotion::Revolute => data.tau[body.iv] = n.z + body.armature * acc(body.iv),
                BodyMotion::Prismatic => data.tau[body.iv] = f.z + body.armature * acc(body.iv),
            }
            if let Some(p) = body.parent {
                let (np, fp) = self.force_to_parent(b, data.motion[b], &n, &f);
                data.fn_[p] += np;
                data.ff[p] += fp;
            }
        }
        &data.tau
    }

    /// Joint-space inertia M(q) (composite-rigid-body algorithm), armature on the diagonal;
    /// for a free root, the first 6 rows/columns are in v's order (v_lin, ω). Symmetric
    /// positive definite for a valid tree. Allocation-free (the matrix lives in `data`).
    pub fn mass_matrix<'d>(&self, q: &[T], data: &'d mut TreeData<T>) -> &'d DMatrix<T> {
        self.update_motion(q, data);
        for (ia, body) in data.ia.iter_mut().zip(&self.bodies) {
            *ia = body.blocks;
        }
        for b in (0..self.bodies.len()).rev() {
            if let Some(p) = self.bodies[b].parent {
                let mut i = data.ia[b];
                self.inertia_to_parent(b, data.motion[b], &mut i);
                data.ia[p].add(&i);
            }
        }
        let m = &mut data.mass;
        m.fill(T::zero());
        for (b, body) in self.bodies.iter().enumerate() {
            let ic = &data.ia[b];
            let (mut n, mut f) = match body.motion {
                BodyMotion::Free => {
                    // Rows (f, n), columns (v_lin, ω): f = bᵀ ω + c v, n = a ω + b v.
                    // The diagonal blocks from their upper triangles: M exactly symmetric.
                    for r in 0..3 {
                        for c in 0..3 {
                            let (lo, hi) = (r.min(c), r.max(c));
                            m[(r, c)] = ic.c[(lo, hi)];
                            m[(r, c + 3)] = ic.b[(c, r)];
                            m[(r + 3, c)] = ic.b[(r, c)];
                            m[(r + 3, c + 3)] = ic.a[(lo, hi)];
                        }
                    }
                    continue;
                }
                // F = I^c_b S_b.
                BodyMotion::Revolute => (ic.a.column(2).into_owned(), ic.b.row(2).transpose()),
                BodyMotion::Prismatic => (ic.b.column(2).into_owned(), ic.c.column(2).into_owned()),
            };
            let i = body.iv;
            m[(i, i)] = select(body.motion, &n, &f) + body.armature;
            let mut j = b;
            while let Some(p) = self.bodies[j].parent {
                (n, f) = self.force_to_parent(j, data.motion[j], &n, &f);
                j = p;
                let pj = &self.bodies[j];
                if pj.motion == BodyMotion::Free {
                    for r in 0..3 {
                        m[(i, r)] = f[r];
                        m[(r, i)] = f[r];
                        m[(i, r + 3)] = n[r];
                        m[(r + 3, i)] = n[r];
                    }
                } else {
                    let mij = select(pj.motion, &n, &f);
                    m[(i, pj.iv)] = mij;
                    m[(pj.iv, i)] = mij;
                }
            }
        }
        &data.mass
    }

    /// Forward dynamics by the articulated-body algorithm: the acceleration `a` such that
    /// `rnea(q, v, a) = tau` (gravity and armature included, as Pinocchio 3's `aba`).
    ///
    /// Errors: `SingularInertia` when a joint's pivot D_i is <= 1e-12 of the trace of the
    /// block it is taken from (armature included), or the free root's articulated 6×6
    /// inertia is not positive definite; `NonFiniteAcceleration` when an input was not
    /// finite. Allocation-free.
    pub fn aba<'d>(
        &self,
        q: &[T],
        v: &[T],
        tau: &[T],
        data: &'d mut TreeData<T>,
    ) -> Result<&'d [T], TreeError> {
        assert_eq!(
            tau.len(),
            self.nv,
            "tau has length {}, nv = {}",
            tau.len(),
            self.nv
        );
        self.update_motion(q, data);
        self.velocities(v, data);
        for (b, body) in self.bodies.iter().enumerate() {
            data.ia[b] = body.blocks;
            let (n, f) = body.inertia.bias(&data.w[b], &data.v[b]);
            data.fn_[b] = n;
            data.ff[b] = f;
        }
        // Inward: I^A_i, p^A_i; each body passes I^a, p^a to its parent.
        for (b, body) in self.bodies.iter().enumerate().rev() {
            let revolute = match body.motion {
                BodyMotion::Free => continue,
                BodyMotion::Revolute => true,
                BodyMotion::Prismatic => false,
            };
            let ia = &data.ia[b];
            let (pn, pf) = (data.fn_[b], data.ff[b]);
            let arm = body.armature;
            let (uw, uv, d, scale, u) = if revolute {
                (
                    ia.a.column(2).into_owned(),
                    ia.b.row(2).transpose(),
                    ia.a[(2, 2)] + arm,
                    ia.a.trace() + arm,
                    tau[body.iv] - pn.z,
                )
            } else {
                (
                    ia.b.column(2).into_owned(),
                    ia.c.column(2).into_owned(),
                    ia.c[(2, 2)] + arm,
                    ia.c.trace() + arm,
                    tau[body.iv] - pf.z,
                )
            };
            // Written so that a NaN pivot fails too.
            if d.partial_cmp(&(cst::<T>(SINGULAR_PIVOT) * scale)) != Some(Ordering::Greater) {
                return Err(TreeError::SingularInertia {
                    joint: self.body_names[b].clone(),
                });
            }
            let d_inv = T::one() / d;
            data.uw[b] = uw;
            data.uv[b] = uv;
            data.d_inv[b] = d_inv;
            data.u[b] = u;
            if let Some(p) = body.parent {
                // I^a = I^A − U Uᵀ / D,  p^a = p^A + I^a c + U u / D.
                let (sw, sv) = (uw * d_inv, uv * d_inv);
                let mut carry = Inertia6 {
                    a: sym_rank1_sub(&ia.a, &uw, &sw),
                    b: ia.b - uw * sv.transpose(),
                    c: sym_rank1_sub(&ia.c, &uv, &sv),
                };
                let (cw, cv) = (&data.cw[b], &data.cv[b]);
                let (cn, cf) = carry.apply(cw, cv);
                let (n, f) = (pn + cn + sw * u, pf + cf + sv * u);
                let m = data.motion[b];
                self.inertia_to_parent(b, m, &mut carry);
                let (n, f) = self.force_to_parent(b, m, &n, &f);
                data.ia[p].add(&carry);
                data.fn_[p] += n;
                data.ff[p] += f;
            }
        }
        // Outward: accelerations.
        for (b, body) in self.bodies.iter().enumerate() {
            let (aw, av) = match body.motion {
                BodyMotion::Free => {
                    let ia = &data.ia[b];
                    let mut m6 = Matrix6::zeros();
                    m6.fixed_view_mut::<3, 3>(0, 0).copy_from(&ia.a);
                    m6.fixed_view_mut::<3, 3>(0, 3).copy_from(&ia.b);
                    m6.fixed_view_mut::<3, 3>(3, 0).copy_from(&ia.b.transpose());
                    m6.fixed_view_mut::<3, 3>(3, 3).copy_from(&ia.c);
                    let (pn, pf) = (data.fn_[b], data.ff[b]);
                    let rhs = Vector6::new(
                        tau[3] - pn.x,
                        tau[4] - pn.y,
                        tau[5] - pn.z,
                        tau[0] - pf.x,
                        tau[1] - pf.y,
                        tau[2] - pf.z,
                    );
                    let singular = || TreeError::SingularInertia {
                        joint: self.body_names[b].clone(),
                    };
                    // a_0 = (I^A_0)⁻¹ (τ_0 − p^A_0), gravity included as base acceleration.
                    let a0 = m6.cholesky().ok_or_else(singular)?.solve(&rhs);
                    let (aw, av) = (a0.fixed_rows::<3>(0).into_owned(), a0.fixed_rows::<3>(3));
                    let lin = av - self.root_gravity(data);
                    for k in 0..3 {
                        data.qdd[k] = lin[k];
                        data.qdd[k + 3] = aw[k];
                    }
                    if !lin.iter().chain(aw.iter()).all(|x| x.is_finite()) {
                        return Err(TreeError::NonFiniteAcceleration {
                            joint: self.body_names[b].clone(),
                        });
                    }
                    (aw, av.into_owned())
                }
                _ => {
                    let (mut aw, mut av) = self.parent_acceleration(b, data);
                    let qdd =
                        (data.u[b] - data.uw[b].dot(&aw) - data.uv[b].dot(&av)) * data.d_inv[b];
                    if !qdd.is_finite() {
                        return Err(TreeError::NonFiniteAcceleration {
                            joint: self.body_names[b].clone(),
                        });
                    }
                    if body.motion == BodyMotion::Revolute {
                        aw.z += qdd;
                    } else {
                        av.z += qdd;
                    }
                    data.qdd[body.iv] = qdd;
                    (aw, av)
                }
            };
            data.aw[b] = aw;
            data.av[b] = av;
        }
        Ok(&data.qdd)
    }

    /// Kinetic energy Σ ½ vᵢᵀ Iᵢ vᵢ + Σ ½ armature·qd² (J).
    pub fn kinetic_energy(&self, q: &[T], v: &[T], data: &mut TreeData<T>) -> T {
        self.update_motion(q, data);
        self.velocities(v, data);
        let half = cst::<T>(0.5);
        let mut e = T::zero();
        for (b, body) in self.bodies.iter().enumerate() {
            let i = &body.inertia;
            let (w, lin) = (&data.w[b], &data.v[b]);
            // vᵀ I v = ω·i_o ω + m v·v + 2 v·(ω × h).
            e += half * (w.dot(&(i.i_o * w)) + i.mass * lin.norm_squared())
                + lin.dot(&w.cross(&i.h));
            if body.motion != BodyMotion::Free {
                e += half * body.armature * v[body.iv] * v[body.iv];
            }
        }
        e
    }

    /// Gravitational potential energy Σ m g z_com (J), zero when the centre of mass is at
    /// z = 0 (bodies fixed to the world count nothing, as in Pinocchio).
    pub fn potential_energy(&self, q: &[T], data: &mut TreeData<T>) -> T {
        self.update_motion(q, data);
        self.body_world_poses(data);
        let mut e = T::zero();
        for (b, body) in self.bodies.iter().enumerate() {
            let r = &data.body_rot[b];
            let i = &body.inertia;
            e += self.gravity * (r.row(2).dot(&i.h.transpose()) + data.body_pos[b].z * i.mass);
        }
        e
    }
}

/// S_iᵀ (n, f): the component of a force along a one-DOF joint.
#[inline(always)]
fn select<T: Real>(motion: BodyMotion, n: &Vector3<T>, f: &Vector3<T>) -> T {
    match motion {
        BodyMotion::Prismatic => f.z,
        _ => n.z,
    }
}
