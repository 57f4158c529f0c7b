//! Analytical derivatives of inverse and forward dynamics of a fixed-base tree of 1-DOF
//! joints: ∂τ/∂q and ∂τ/∂v of RNEA by the recursions of Carpentier & Mansard, "Analytical
//! derivatives of rigid body dynamics algorithms" (RSS 2018, §IV, Algorithm 1 — what
//! Pinocchio's `computeRNEADerivatives` implements), and from them those of ABA:
//! ∂q̈/∂q = −M⁻¹ ∂τ/∂q|_{a = q̈}, ∂q̈/∂v = −M⁻¹ ∂τ/∂v, ∂q̈/∂τ = M⁻¹ (ibid., §V, eq. (11)),
//! M (from the same sweep's composite inertias) factored by Cholesky.
//!
//! Everything is expressed in the world frame at the world origin, where a joint's motion
//! subspace `S_k` moves with the configuration as ∂S_j/∂q_k = S_k × S_j (k an ancestor of
//! j), so that inertias and forces of a subtree are summed without frame changes. With
//! `u_k = v_λ(k) × S_k` (λ(k): the parent):
//!
//! - ∂v_i/∂q_k = S_k × v_i + u_k,
//! - ∂a_i/∂q_k = S_k × a_i + dA_k + u_k × v_i,  dA_k = a_λ(k) × S_k + v_λ(k) × u_k,
//! - ∂a_i/∂v_k = −v_i × S_k + 2 u_k,
//! - ∂f_i/∂q_k = S_k ×* f_i + I_i dA_k + B_i u_k,  ∂f_i/∂v_k = I_i (2 u_k) + B_i S_k,
//!
//! for every body i in the subtree of k, with `B_i = v_i ×* I_i − I_i v_i × + (· ×* h_i)`
//! (h_i = I_i v_i; Carpentier & Mansard's `Ẏ`-like term, Pinocchio's `doYcrb` plus the
//! momentum cross matrix). Summed over the subtree of j, τ_j = S_jᵀ F_j gives
//! ∂τ_j/∂q_k = S_jᵀ (I^c_j dA_k + B^c_j u_k) for k ⪯ j (the S_k ×* F_j term cancels against
//! ∂S_j/∂q_k), and ∂τ_j/∂q_k = S_jᵀ ∂F_k/∂q_k for j ≺ k; the same for v with
//! (2 u_k, S_k) in place of (dA_k, u_k). A free root (quaternion, nq ≠ nv) is not covered:
//! its derivatives stay with dual numbers.

use super::description::RootJoint;
use super::model::{BodyMotion, KinematicTree, TreeError};
use super::TreeData;
use nalgebra::{DMatrix, Matrix3, Matrix6, Vector3, Vector6};

/// Workspace and results of [`KinematicTree::aba_derivatives`] and
/// [`KinematicTree::rnea_derivatives`], sized once per tree (no evaluation allocates).
#[derive(Clone, Debug)]
pub struct AbaDerivatives {
    data: TreeData<f64>,
    /// World-frame motion subspaces, velocities, accelerations (gravity as an upward base
    /// acceleration), u_k, dA_k (see the module documentation).
    s: Vec<Vector6<f64>>,
    vel: Vec<Vector6<f64>>,
    acc: Vec<Vector6<f64>>,
    u: Vec<Vector6<f64>>,
    da: Vec<Vector6<f64>>,
    /// Body inertias; composite (subtree) inertias I^c and B^c; body forces f (then, in
    /// the backward sweep, the composite F); F⁰ of the bias forces; the acceleration due
    /// to q̈ (Δa); the rows S_jᵀ I^c_j, S_jᵀ B^c_j. World frame.
    i6: Vec<Matrix6<f64>>,
    ic: Vec<Matrix6<f64>>,
    bc: Vec<Matrix6<f64>>,
    f: Vec<Vector6<f64>>,
    fsum: Vec<Vector6<f64>>,
    dacc: Vec<Vector6<f64>>,
    ri: Vec<Vector6<f64>>,
    rb: Vec<Vector6<f64>>,
    /// Composite momenta Σ I_i v_i and gravity wrenches Σ I_i a_g of the subtrees (energy
    /// gradients).
    hc: Vec<Vector6<f64>>,
    gc: Vec<Vector6<f64>>,
    qdd: Vec<f64>,
    tau: Vec<f64>,
    dtau_dq: DMatrix<f64>,
    dtau_dv: DMatrix<f64>,
    /// M (lower triangle), then its Cholesky factor L; M⁻¹, ∂q̈/∂q, ∂q̈/∂v.
    chol: DMatrix<f64>,
    minv: DMatrix<f64>,
    dqdd_dq: DMatrix<f64>,
    dqdd_dv: DMatrix<f64>,
}

impl AbaDerivatives {
    /// A workspace for `tree`.
    pub fn new(tree: &KinematicTree<f64>) -> Self {
        let nb = tree.bodies.len();
        let nv = tree.nv();
        let z6 = Vector6::zeros();
        let m = || DMatrix::zeros(nv, nv);
        Self {
            data: TreeData::new(tree),
            s: vec![z6; nb],
            vel: vec![z6; nb],
            acc: vec![z6; nb],
            u: vec![z6; nb],
            da: vec![z6; nb],
            i6: vec![Matrix6::zeros(); nb],
            ic: vec![Matrix6::zeros(); nb],
            bc: vec![Matrix6::zeros(); nb],
            f: vec![z6; nb],
            fsum: vec![z6; nb],
            dacc: vec![z6; nb],
            ri: vec![z6; nb],
            rb: vec![z6; nb],
            hc: vec![z6; nb],
            gc: vec![z6; nb],
            qdd: vec![0.0; nv],
            tau: vec![0.0; nv],
            dtau_dq: m(),
            dtau_dv: m(),
            chol: m(),
            minv: m(),
            dqdd_dq: m(),
            dqdd_dv: m(),
        }
    }
    /// ∂τ/∂q of the last `rnea_derivatives` (or of RNEA at a = q̈ after `aba_derivatives`).
    pub fn dtau_dq(&self) -> &DMatrix<f64> {
        &self.dtau_dq
    }
    /// ∂τ/∂v of the last `rnea_derivatives` / `aba_derivatives`.
    pub fn dtau_dv(&self) -> &DMatrix<f64> {
        &self.dtau_dv
    }
    /// τ = RNEA(q, v, a) recomputed by the derivative pass (a check of its forward sweep).
    pub fn tau(&self) -> &[f64] {
        &self.tau
    }
    /// q̈ of the last `aba_derivatives` (forward dynamics by M⁻¹ (τ − b); `aba` up to
    /// rounding).
    pub fn qdd(&self) -> &[f64] {
        &self.qdd
    }
    /// ∂q̈/∂q of the last `aba_derivatives`.
    pub fn dqdd_dq(&self) -> &DMatrix<f64> {
        &self.dqdd_dq
    }
    /// ∂q̈/∂v of the last `aba_derivatives`.
    pub fn dqdd_dv(&self) -> &DMatrix<f64> {
        &self.dqdd_dv
    }
    /// ∂q̈/∂τ = M(q)⁻¹ of the last `aba_derivatives`.
    pub fn dqdd_dtau(&self) -> &DMatrix<f64> {
        &self.minv
    }
}

/// Motion cross product m × n, (ω, v) order.
#[inline(always)]
fn mcross(m: &Vector6<f64>, n: &Vector6<f64>) -> Vector6<f64> {
    let (mw, mv) = (m.fixed_rows::<3>(0), m.fixed_rows::<3>(3));
    let (nw, nv) = (n.fixed_rows::<3>(0), n.fixed_rows::<3>(3));
    let w = mw.cross(&nw);
    let v = mw.cross(&nv) + mv.cross(&nw);
    Vector6::new(w.x, w.y, w.z, v.x, v.y, v.z)
}

/// Force cross product m ×* f, motion m = (ω, v), force f = (n, f).
#[inline(always)]
fn fcross(m: &Vector6<f64>, f: &Vector6<f64>) -> Vector6<f64> {
    let (mw, mv) = (m.fixed_rows::<3>(0), m.fixed_rows::<3>(3));
    let (fnn, ff) = (f.fixed_rows::<3>(0), f.fixed_rows::<3>(3));
    let n = mw.cross(&fnn) + mv.cross(&ff);
    let f = mw.cross(&ff);
    Vector6::new(n.x, n.y, n.z, f.x, f.y, f.z)
}

#[inline(always)]
fn skew(v: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -v.z, v.y, v.z, 0.0, -v.x, -v.y, v.x, 0.0)
}

impl KinematicTree<f64> {
    /// Whether [`Self::rnea_derivatives`] and [`Self::aba_derivatives`] apply: a fixed root
    /// (every joint 1-DOF, nq = nv).
    pub fn has_analytic_derivatives(&self) -> bool {
        self.root == RootJoint::Fixed
    }

    /// Forward sweep without the joint accelerations: world poses, S, v, the bias
    /// accelerations a⁰ (a = 0), u, body inertias I, B and bias forces f⁰.
    fn derivative_kinematics(&self, q: &[f64], v: &[f64], d: &mut AbaDerivatives) {
        assert!(
            self.has_analytic_derivatives(),
            "analytic derivatives need a fixed root"
        );
        assert!(q.len() == self.nq && v.len() == self.nv);
        self.update_motion(q, &mut d.data);
        self.body_world_poses(&mut d.data);
        let a0 = Vector6::new(0.0, 0.0, 0.0, 0.0, 0.0, self.gravity);
        for (b, body) in self.bodies.iter().enumerate() {
            let r = &d.data.body_rot[b];
            let p = &d.data.body_pos[b];
            let z = r.column(2).into_owned();
            let s = match body.motion {
                BodyMotion::Revolute => {
                    let l = p.cross(&z);
                    Vector6::new(z.x, z.y, z.z, l.x, l.y, l.z)
                }
                BodyMotion::Prismatic => Vector6::new(0.0, 0.0, 0.0, z.x, z.y, z.z),
                BodyMotion::Free => unreachable!("fixed root"),
            };
            let (vp, ap) = match body.parent {
                None => (Vector6::zeros(), a0),
                Some(pp) => (d.vel[pp], d.acc[pp]),
            };
            let qd = v[body.iv];
            let u = mcross(&vp, &s);
            let vel = vp + s * qd;
            let acc = ap + u * qd;
            // World inertia at the world origin: h_O = m p + R h, I_O = R i_o Rᵀ − m p̃p̃ −
            // p̃ h̃ − h̃ p̃ (parallel axes; h = R h the first moment about the body origin).
            let inr = &body.inertia;
            let m = inr.mass;
            let hs = r * inr.h;
            let ho = p * m + hs;
            let (pt, ht) = (skew(p), skew(&hs));
            let io = r * inr.i_o * r.transpose() - pt * pt * m - pt * ht - ht * pt;
            let hot = skew(&ho);
            let mut i6 = Matrix6::zeros();
            i6.fixed_view_mut::<3, 3>(0, 0).copy_from(&io);
            i6.fixed_view_mut::<3, 3>(0, 3).copy_from(&hot);
            i6.fixed_view_mut::<3, 3>(3, 0).copy_from(&(-hot));
            for k in 3..6 {
                i6[(k, k)] = m;
            }
            let h = i6 * vel;
            let f = i6 * acc + fcross(&vel, &h);
            // B = v×* I − I v× + (· ×* h). With X = v×* I = [[ω̃ I_O − ṽ H̃, ω̃ H̃ + m ṽ],
            // [−ω̃ H̃, m ω̃]] and I v× = −Xᵀ (I symmetric, (v×)ᵀ = −v×*): B = X + Xᵀ + (· ×* h),
            // whose lower-right block vanishes; u ×* h = (−h̃_n u_ω − h̃_f u_v, −h̃_f u_ω).
            let wt = skew(&vel.fixed_rows::<3>(0).into_owned());
            let vt = skew(&vel.fixed_rows::<3>(3).into_owned());
            let hn = skew(&h.fixed_rows::<3>(0).into_owned());
            let hf = skew(&h.fixed_rows::<3>(3).into_owned());
            let x11 = wt * io - vt * hot;
            let wh = wt * hot;
            let x12 = wh + vt * m;
            let x21 = -wh;
            let mut bm = Matrix6::zeros();
            bm.fixed_view_mut::<3, 3>(0, 0)
                .copy_from(&(x11 + x11.transpose() - hn));
            bm.fixed_view_mut::<3, 3>(0, 3)
                .copy_from(&(x12 + x21.transpose() - hf));
            bm.fixed_view_mut::<3, 3>(3, 0)
                .copy_from(&(x21 + x12.transpose() - hf));
            d.s[b] = s;
            d.vel[b] = vel;
            d.acc[b] = acc;
            d.u[b] = u;
            d.hc[b] = h;
            d.gc[b] = i6 * a0;
            d.i6[b] = i6;
            d.ic[b] = i6;
            d.bc[b] = bm;
            d.f[b] = f;
        }
    }

    /// Backward sweep of the composites I^c, B^c (in place: afterwards `ic[b]`, `bc[b]` are
    /// body b's subtree's) and of M's lower triangle, M_jk = S_jᵀ I^c_j S_k for k ⪯ j (plus
    /// armature), into `d.chol`.
    fn derivative_composites(&self, d: &mut AbaDerivatives) {
        let n = self.nv;
        let m = d.chol.as_mut_slice();
        m.fill(0.0);
        for b in (0..self.bodies.len()).rev() {
            let body = &self.bodies[b];
            let ri = d.ic[b] * d.s[b];
            d.ri[b] = ri;
            d.rb[b] = d.bc[b].tr_mul(&d.s[b]);
            let i = body.iv;
            let mut k = b;
            loop {
                let kb = &self.bodies[k];
                // Column-major, lower triangle: (i, kv) with kv <= i.
                m[i + kb.iv * n] = ri.dot(&d.s[k]);
                match kb.parent {
                    Some(p) => k = p,
                    None => break,
                }
            }
            m[i + i * n] += body.armature;
            if let Some(p) = body.parent {
                let (ic, bc, hc, gc) = (d.ic[b], d.bc[b], d.hc[b], d.gc[b]);
                d.ic[p] += ic;
                d.bc[p] += bc;
                d.hc[p] += hc;
                d.gc[p] += gc;
            }
        }
    }

    /// With the joint accelerations `a`: a_i = a⁰_i + Σ_{l ⪯ i} S_l a_l, f_i = f⁰_i + I_i
    /// Δa_i, dA_k; then the backward sweep of F and the rows of ∂τ/∂q, ∂τ/∂v (see the
    /// module documentation), and τ.
    fn derivative_rows(&self, a: &[f64], d: &mut AbaDerivatives) {
        for (b, body) in self.bodies.iter().enumerate() {
            let (ap, dap) = match body.parent {
                None => (
                    Vector6::new(0.0, 0.0, 0.0, 0.0, 0.0, self.gravity),
                    Vector6::zeros(),
                ),
                Some(p) => (d.acc[p], d.dacc[p]),
            };
            let da = dap + d.s[b] * a[body.iv];
            d.dacc[b] = da;
            d.acc[b] += da;
            d.f[b] += d.i6[b] * da;
            let vp = match body.parent {
                None => Vector6::zeros(),
                Some(p) => d.vel[p],
            };
            d.da[b] = mcross(&ap, &d.s[b]) + mcross(&vp, &d.u[b]);
        }
        let n = self.nv;
        let dq = d.dtau_dq.as_mut_slice();
        let dv = d.dtau_dv.as_mut_slice();
        for b in (0..self.bodies.len()).rev() {
            let body = &self.bodies[b];
            let (s, fc) = (d.s[b], d.f[b]);
            let i = body.iv;
            d.tau[i] = s.dot(&fc) + body.armature * a[i];
            // Row S_jᵀ I^c_j, S_jᵀ B^c_j against every k ⪯ j.
            let (ri, rb) = (d.ri[b], d.rb[b]);
            let mut k = b;
            loop {
                let kb = &self.bodies[k];
                let at = i + kb.iv * n;
                dq[at] = ri.dot(&d.da[k]) + rb.dot(&d.u[k]);
                dv[at] = 2.0 * ri.dot(&d.u[k]) + rb.dot(&d.s[k]);
                match kb.parent {
                    Some(p) => k = p,
                    None => break,
                }
            }
            // ∂F_b/∂q_b, ∂F_b/∂v_b against every strict ancestor j ≺ b.
            if let Some(parent) = body.parent {
                let (ic, bc) = (&d.ic[b], &d.bc[b]);
                let dfdq = fcross(&s, &fc) + ic * d.da[b] + bc * d.u[b];
                let dfdv = ic * (d.u[b] * 2.0) + bc * s;
                let mut j = parent;
                loop {
                    let jb = &self.bodies[j];
                    let at = jb.iv + i * n;
                    dq[at] = d.s[j].dot(&dfdq);
                    dv[at] = d.s[j].dot(&dfdv);
                    match jb.parent {
                        Some(p) => j = p,
                        None => break,
                    }
                }
                d.f[parent] += fc;
            }
        }
    }

    /// ∂τ/∂q and ∂τ/∂v of `rnea(q, v, a)` (armature·a has none), into `d` (read with
    /// `dtau_dq`, `dtau_dv`). Panics for a free root (see `has_analytic_derivatives`).
    pub fn rnea_derivatives(&self, q: &[f64], v: &[f64], a: &[f64], d: &mut AbaDerivatives) {
        assert_eq!(a.len(), self.nv);
        self.derivative_kinematics(q, v, d);
        self.derivative_composites(d);
        for b in 0..self.bodies.len() {
            d.dacc[b] = Vector6::zeros();
        }
        self.derivative_rows(a, d);
    }

    /// q̈ = M⁻¹ (τ − b(q, v)) (forward dynamics, the composites' M and the bias forces of
    /// the same sweep; equal to `aba` up to rounding) and its partial derivatives ∂q̈/∂q,
    /// ∂q̈/∂v, ∂q̈/∂τ = M⁻¹, into `d` (Carpentier & Mansard 2018, §V: ∂q̈/∂x = −M⁻¹
    /// ∂RNEA/∂x at a = q̈). Errors: `SingularInertia` when M's Cholesky meets a pivot <= 0
    /// (or NaN), `NonFiniteAcceleration` when q̈ is not finite. Panics for a free root (see
    /// `has_analytic_derivatives`).
    pub fn aba_derivatives(
        &self,
        q: &[f64],
        v: &[f64],
        tau: &[f64],
        d: &mut AbaDerivatives,
    ) -> Result<(), TreeError> {
        let n = self.nv;
        assert_eq!(tau.len(), n);
        self.derivative_kinematics(q, v, d);
        self.derivative_composites(d);
        // Bias forces b_j = S_j · F⁰_j, F⁰ the backward sum of f⁰ (on a copy: the rows
        // below sum f after adding I Δa).
        for b in 0..self.bodies.len() {
            d.fsum[b] = d.f[b];
            d.dacc[b] = Vector6::zeros();
        }
        for b in (0..self.bodies.len()).rev() {
            let body = &self.bodies[b];
            d.qdd[body.iv] = tau[body.iv] - d.s[b].dot(&d.fsum[b]);
            if let Some(p) = body.parent {
                let f = d.fsum[b];
                d.fsum[p] += f;
            }
        }
        // Cholesky M = L Lᵀ in place (lower triangle, column-major), q̈, then M⁻¹.
        let l = d.chol.as_mut_slice();
        for j in 0..n {
            let mut djj = l[j + j * n];
            for k in 0..j {
                djj -= l[j + k * n] * l[j + k * n];
            }
            // Written so that a NaN pivot fails too.
            if djj.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
                return Err(TreeError::SingularInertia {
                    joint: self.body_names[j].clone(),
                });
            }
            let ljj = djj.sqrt();
            l[j + j * n] = ljj;
            for i in j + 1..n {
                let mut x = l[i + j * n];
                for k in 0..j {
                    x -= l[i + k * n] * l[j + k * n];
                }
                l[i + j * n] = x / ljj;
            }
        }
        let l = &*l;
        let solve = |x: &mut [f64], from: usize| {
            for i in from..n {
                let mut y = x[i];
                for k in from..i {
                    y -= l[i + k * n] * x[k];
                }
                x[i] = y / l[i + i * n];
            }
            for i in (0..n).rev() {
                let mut y = x[i];
                for k in i + 1..n {
                    y -= l[k + i * n] * x[k];
                }
                x[i] = y / l[i + i * n];
            }
        };
        solve(&mut d.qdd, 0);
        if let Some(i) = d.qdd.iter().position(|x| !x.is_finite()) {
            let b = self.bodies.iter().position(|b| b.iv == i).unwrap_or(0);
            return Err(TreeError::NonFiniteAcceleration {
                joint: self.body_names[b].clone(),
            });
        }
        let minv = d.minv.as_mut_slice();
        for c in 0..n {
            // e_c: L y = e_c has y_i = 0 for i < c.
            let col = &mut minv[c * n..(c + 1) * n];
            col.fill(0.0);
            col[c] = 1.0;
            solve(col, c);
        }
        let a = std::mem::take(&mut d.qdd);
        self.derivative_rows(&a, d);
        d.qdd = a;
        d.dqdd_dq.gemm(-1.0, &d.minv, &d.dtau_dq, 0.0);
        d.dqdd_dv.gemm(-1.0, &d.minv, &d.dtau_dv, 0.0);
        Ok(())
    }

    /// After `aba_derivatives` or `rnea_derivatives` at (q, v): the gradients of the kinetic
    /// energy (armature included) and of the gravitational potential, ∂T/∂q_k = u_k · H_k,
    /// ∂T/∂v_k = S_k · H_k + armature v_k (= (M v)_k), ∂V/∂q_k = S_k · G_k, with H_k, G_k
    /// the subtree's momentum and gravity wrench in the world frame. (T = ½ Σ v_iᵀ I_i v_i
    /// is invariant under a rigid motion of the subtree, so only ∂v_i/∂q_k − S_k × v_i = u_k
    /// counts; G_k: gravity efforts are V's gradient.)
    pub fn energy_gradients(
        &self,
        d: &AbaDerivatives,
        v: &[f64],
        dt_dq: &mut [f64],
        dt_dv: &mut [f64],
        dv_dq: &mut [f64],
    ) {
        for (b, body) in self.bodies.iter().enumerate() {
            let i = body.iv;
            dt_dq[i] = d.u[b].dot(&d.hc[b]);
            dt_dv[i] = d.s[b].dot(&d.hc[b]) + body.armature * v[i];
            dv_dq[i] = d.s[b].dot(&d.gc[b]);
        }
    }

    /// After `aba_derivatives` or `rnea_derivatives` at q: link `link`'s world pose
    /// (rotation, origin) and, for every joint k it moves with, `f(k's index in v, ∂ω,
    /// ∂p)`: the rotation changes as ∂R/∂q_k = [∂ω]× R, the origin by ∂p (for S_k = (ω, v)
    /// at the world origin: ∂ω = ω, ∂p = ω × p + v).
    pub fn link_pose_derivatives(
        &self,
        d: &AbaDerivatives,
        link: usize,
        mut f: impl FnMut(usize, Vector3<f64>, Vector3<f64>),
    ) -> (Matrix3<f64>, Vector3<f64>) {
        let l = &self.links[link];
        let Some(b) = l.body else {
            return (l.rot, l.pos);
        };
        let (br, bp) = (&d.data.body_rot[b], &d.data.body_pos[b]);
        let (rot, p) = (br * l.rot, br * l.pos + bp);
        let mut k = b;
        loop {
            let s = &d.s[k];
            let w = s.fixed_rows::<3>(0).into_owned();
            let lin = s.fixed_rows::<3>(3).into_owned();
            f(self.bodies[k].iv, w, w.cross(&p) + lin);
            match self.bodies[k].parent {
                Some(pp) => k = pp,
                None => break,
            }
        }
        (rot, p)
    }
}
