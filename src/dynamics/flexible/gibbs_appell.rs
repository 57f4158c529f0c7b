//! The Gibbs–Appell recursion of Korayem & Shafei in quasi-velocities u = (q̇_1, δ̇_11.., …, v_A, φ̇):
//! inverse dynamics ∂S/∂u̇ + ∂D/∂u + ∂V_e/∂Θ (eqs. 50–53) as a forward kinematic pass
//! (eqs. 57–62, split into quasi-acceleration and velocity parts as Korayem & Shafei do) and a
//! backward pass accumulating the force Φ and moment χ of the outboard links (eqs. 93–95,
//! 98, 100, 102); the forward form I(Θ) u̇ = Re (eqs. 54–56) with Re from the velocity pass
//! and I(Θ) column by column from unit quasi-accelerations through the acceleration pass.
//!
//! Generic over the scalar ([`KernelScalar`]) so that the same code runs on f64 and on an
//! operation-counting number in the tests. All model constants are held as that scalar in
//! [`Kernel`]; the frames, mode fields and energy definition are documented in
//! `mobile_manipulator.rs`.
//!
//! Per link i (frame i), with ρ(η) = ηx + Σ δ_j r_j and the integrals of mode_integrals.rs:
//!   s = ∫μρ = C_η x + Σδ_j C1_j (B3 = s̃), B9 = ∫μρ̃ᵀρ̃ + J0, α_f = ∫μρ×r_f + Jθ_f,
//!   β_f = C6_f + Σ_k δ_k C9_kf, and the link's inertial force and moment about O_i
//!   F = M a + ω̇×s + ω×(ω×s) + 2ω×ṡ + s̈                      (B0 r̈ + B1 − 2B2ω − B3ω̇ − ω̃B3ω)
//!   N = s×a + B9ω̇ + ω×(B9ω) + 2B8ω + Σ δ̈_f α_f + ω×Σ δ̇_f Jθ_f
//!   Q_f = C1_f·a + α_f·ω̇ − ωᵀβ_fω + 2ω·Σ_k δ̇_k C4_kf + Σ_k (C3+C7)_fk δ̈_k.

// Numeric kernels index several parallel arrays with the same mode index.
#![allow(clippy::needless_range_loop)]

use super::FlexError;
use nalgebra::{DMatrix, DVector, Field, Matrix3, Scalar, Vector3};
use num_dual::{Dual64, DualNum};
use std::cmp::Ordering;

/// The number type the recursion runs on.
pub trait KernelScalar: Scalar + Field + Copy + PartialOrd {
    fn from_f64(v: f64) -> Self;
    fn sin_cos(self) -> (Self, Self);
    fn sqrt(self) -> Self;
}

impl KernelScalar for f64 {
    #[inline(always)]
    fn from_f64(v: f64) -> Self {
        v
    }
    /// The links' elastic tip rotations (eq. 65) are small angles, three per link in every
    /// evaluation (the zero ones of modes a link does not have included), and libm's sincos
    /// costs as much as a fifth of a MobileFlex2 evaluation (it saves and restores the
    /// rounding mode): below 1/8 rad a Taylor polynomial is exact to rounding.
    #[inline(always)]
    fn sin_cos(self) -> (Self, Self) {
        if self.abs() < 0.125 {
            small_angle_sin_cos(self)
        } else {
            f64::sin_cos(self)
        }
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        f64::sqrt(self)
    }
}

/// sin x and cos x for |x| < 1/8 from their Taylor series to x⁹ and x¹⁰: the first terms left
/// out, x¹¹/11! and x¹²/12!, are below 1.2·10⁻¹⁸ and 7.2·10⁻²⁰ there, under half an ulp.
#[inline(always)]
fn small_angle_sin_cos(x: f64) -> (f64, f64) {
    let x2 = x * x;
    let s = x
        * (1.0
            + x2 * (-1.0 / 6.0
                + x2 * (1.0 / 120.0 + x2 * (-1.0 / 5040.0 + x2 * (1.0 / 362_880.0)))));
    let c = 1.0
        + x2 * (-0.5
            + x2 * (1.0 / 24.0
                + x2 * (-1.0 / 720.0 + x2 * (1.0 / 40_320.0 + x2 * (-1.0 / 3_628_800.0)))));
    (s, c)
}

/// Forward-mode dual numbers: the recursion evaluated once on them gives its exact
/// directional derivative (fmi2GetDirectionalDerivative), the model's constants with zero ε.
impl KernelScalar for Dual64 {
    #[inline(always)]
    fn from_f64(v: f64) -> Self {
        Dual64::from_re(v)
    }
    #[inline(always)]
    fn sin_cos(self) -> (Self, Self) {
        DualNum::sin_cos(&self)
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        DualNum::sqrt(&self)
    }
}

#[inline(always)]
fn c<T: KernelScalar>(v: f64) -> T {
    T::from_f64(v)
}

fn ex<T: KernelScalar>() -> Vector3<T> {
    Vector3::new(T::one(), T::zero(), T::zero())
}
fn ey<T: KernelScalar>() -> Vector3<T> {
    Vector3::new(T::zero(), T::one(), T::zero())
}
fn ez<T: KernelScalar>() -> Vector3<T> {
    Vector3::new(T::zero(), T::zero(), T::one())
}

/// Rz(a).
pub fn rot_z<T: KernelScalar>(a: T) -> Matrix3<T> {
    let (s, co) = a.sin_cos();
    let (z, o) = (T::zero(), T::one());
    Matrix3::new(co, -s, z, s, co, z, z, z, o)
}

/// E′ of eq. (65) and the rate matrix Jac (ω_E = Jac θ̇ in frame i) of the ZYX angles.
pub fn tip_rotation<T: KernelScalar>(th: &Vector3<T>) -> (Matrix3<T>, Matrix3<T>) {
    let (sx, cx) = th.x.sin_cos();
    let (sy, cy) = th.y.sin_cos();
    let (sz, cz) = th.z.sin_cos();
    let (czcy, szcy) = (cz * cy, sz * cy);
    let (czsy, szsy) = (cz * sy, sz * sy);
    let e = Matrix3::new(
        czcy,
        czsy * sx - sz * cx,
        czsy * cx + sz * sx,
        szcy,
        szsy * sx + cz * cx,
        szsy * cx - cz * sx,
        -sy,
        cy * sx,
        cy * cx,
    );
    let (z, o) = (T::zero(), T::one());
    // Columns: Rz Ry e_x, Rz e_y, e_z.
    let jac = Matrix3::new(czcy, -sz, z, szcy, cz, z, -sy, z, o);
    (e, jac)
}

/// d(Jac)/dt · θ̇ for the ZYX rate matrix.
fn tip_rate_derivative<T: KernelScalar>(jac: &Matrix3<T>, thd: &Vector3<T>) -> Vector3<T> {
    let cx = jac.column(0).into_owned();
    let cy = jac.column(1).into_owned();
    let w_zy = ez::<T>() * thd.z + cy * thd.y;
    w_zy.cross(&cx) * thd.x + ez::<T>().cross(&cy) * (thd.y * thd.z)
}

/// Constants of one link for the recursion.
#[derive(Clone, Debug)]
pub struct KernelLink<T: Scalar> {
    pub(crate) m: usize,
    /// Index of q_i in Θ and u.
    pub(crate) offset: usize,
    pub(crate) length: T,
    pub(crate) mass: T,
    pub(crate) first_moment: T,
    pub(crate) c1: Vec<Vector3<T>>,
    /// C3 + C7 (modal mass of the link's own field).
    pub(crate) modal_mass: DMatrix<T>,
    pub(crate) c4: Vec<Vector3<T>>,
    /// C5 + J0.
    pub(crate) c5j0: Matrix3<T>,
    pub(crate) c6: Vec<Matrix3<T>>,
    /// C8 + Jθ.
    pub(crate) c8j: Vec<Vector3<T>>,
    pub(crate) c9: Vec<Matrix3<T>>,
    pub(crate) j_theta: Vec<Vector3<T>>,
    pub(crate) stiffness: DMatrix<T>,
    pub(crate) damping: DMatrix<T>,
    pub(crate) tip_r: Vec<Vector3<T>>,
    pub(crate) tip_theta: Vec<Vector3<T>>,
    /// Rx(α_i), the fixed part of A′_i.
    pub(crate) twist: Matrix3<T>,
    /// J_a of the joint's motor, on the joint's diagonal of I(Θ); None when 0 (no
    /// operations: the paper's count).
    pub(crate) armature: Option<T>,
}

/// Constants of the whole system for the recursion.
#[derive(Clone, Debug)]
pub struct Kernel<T: Scalar> {
    pub(crate) links: Vec<KernelLink<T>>,
    pub(crate) theta_len: usize,
    /// M_pw.
    pub(crate) platform_mass: T,
    /// d.
    pub(crate) com_offset: T,
    /// M_pw + 2 I_w / r_a² (eq. 37).
    pub(crate) translational_inertia: T,
    /// M_pw d² + I_pw + 2 I_w b² / r_a² (eq. 38).
    pub(crate) yaw_inertia_total: T,
    pub(crate) gravity: T,
}

/// Scratch of one link.
#[derive(Clone, Debug)]
pub(crate) struct LinkWork<T: Scalar> {
    pub(crate) e_tip: Vec<Vector3<T>>, // Jac·θ_f(L)
    pub(crate) jac: Matrix3<T>,
    pub(crate) r_next: Matrix3<T>, // frame i+1 (tip frame for the last link) in frame i
    pub(crate) p: Vector3<T>,      // O_{i+1} − O_i in frame i
    pub(crate) s: Vector3<T>,
    pub(crate) b9: Matrix3<T>,
    pub(crate) alpha: Vec<Vector3<T>>,
    pub(crate) beta: Vec<Matrix3<T>>,
    pub(crate) phi: Vector3<T>,
    pub(crate) chi: Vector3<T>,
    pub(crate) q: Vec<T>,
    pub(crate) r_abs: Matrix3<T>,
    pub(crate) o_abs: Vector3<T>,
}

/// Mutable scratch of one evaluation (allocated once by `workspace()`).
#[derive(Clone, Debug)]
pub struct Workspace<T: Scalar = f64> {
    pub(crate) links: Vec<LinkWork<T>>,
    pub(crate) r01: Matrix3<T>,
    pub(crate) inertia: DMatrix<T>,
    pub(crate) factor: DMatrix<T>,
    /// Θ for which `factor` holds the Cholesky factor of I(Θ), when `factor_holds` (set by
    /// `forward_dynamics`), so that a Jacobian estimate at the same Θ reuses it.
    pub(crate) factored_theta: Vec<T>,
    pub(crate) factor_holds: bool,
    /// Columns of I(Θ)⁻¹ for one link's modal coordinates (the elastic Jacobian's scratch).
    pub(crate) compliance_columns: DMatrix<T>,
    pub(crate) bias: DVector<T>,
    pub(crate) column: DVector<T>,
    pub(crate) unit: DVector<T>,
    pub(crate) rhs: DVector<T>,
    /// Generalised input forces (filled by the caller of `forward_dynamics`).
    pub(crate) input: DVector<T>,
    /// 1 / L_kk of `factor` (the elastic Jacobian's scratch).
    pub(crate) reciprocal_pivots: Vec<T>,
}

impl<T: KernelScalar> Workspace<T> {
    /// The inertia matrix I(Θ) of the last evaluation that built it.
    pub fn inertia(&self) -> &DMatrix<T> {
        &self.inertia
    }
}

impl Kernel<f64> {
    /// The same constants in another scalar type (the operation count, `op_count.rs`; dual
    /// numbers for the directional derivatives, the constants with zero ε).
    pub(crate) fn convert<U: KernelScalar>(&self) -> Kernel<U> {
        let v = |x: &Vector3<f64>| x.map(U::from_f64);
        let m3 = |x: &Matrix3<f64>| x.map(U::from_f64);
        let dm = |x: &DMatrix<f64>| x.map(U::from_f64);
        Kernel {
            links: self
                .links
                .iter()
                .map(|l| KernelLink {
                    m: l.m,
                    offset: l.offset,
                    length: U::from_f64(l.length),
                    mass: U::from_f64(l.mass),
                    first_moment: U::from_f64(l.first_moment),
                    c1: l.c1.iter().map(v).collect(),
                    modal_mass: dm(&l.modal_mass),
                    c4: l.c4.iter().map(v).collect(),
                    c5j0: m3(&l.c5j0),
                    c6: l.c6.iter().map(m3).collect(),
                    c8j: l.c8j.iter().map(v).collect(),
                    c9: l.c9.iter().map(m3).collect(),
                    j_theta: l.j_theta.iter().map(v).collect(),
                    stiffness: dm(&l.stiffness),
                    damping: dm(&l.damping),
                    tip_r: l.tip_r.iter().map(v).collect(),
                    tip_theta: l.tip_theta.iter().map(v).collect(),
                    twist: m3(&l.twist),
                    armature: l.armature.map(U::from_f64),
                })
                .collect(),
            theta_len: self.theta_len,
            platform_mass: U::from_f64(self.platform_mass),
            com_offset: U::from_f64(self.com_offset),
            translational_inertia: U::from_f64(self.translational_inertia),
            yaw_inertia_total: U::from_f64(self.yaw_inertia_total),
            gravity: U::from_f64(self.gravity),
        }
    }
}

impl<T: KernelScalar> Kernel<T> {
    /// Number of quasi-velocities.
    pub fn quasi_len(&self) -> usize {
        self.theta_len + 2
    }

    /// A workspace sized for this kernel (allocates; do it once).
    pub(crate) fn workspace(&self) -> Workspace<T> {
        let z3 = Vector3::zeros();
        let links = self
            .links
            .iter()
            .map(|l| LinkWork {
                e_tip: vec![z3; l.m],
                jac: Matrix3::identity(),
                r_next: Matrix3::identity(),
                p: z3,
                s: z3,
                b9: Matrix3::zeros(),
                alpha: vec![z3; l.m],
                beta: vec![Matrix3::zeros(); l.m],
                phi: z3,
                chi: z3,
                q: vec![T::zero(); l.m],
                r_abs: Matrix3::identity(),
                o_abs: z3,
            })
            .collect();
        let nq = self.quasi_len();
        Workspace {
            links,
            r01: Matrix3::identity(),
            inertia: DMatrix::zeros(nq, nq),
            factor: DMatrix::zeros(nq, nq),
            factored_theta: vec![T::zero(); self.theta_len],
            factor_holds: false,
            compliance_columns: DMatrix::zeros(
                nq,
                self.links.iter().map(|l| l.m).max().unwrap_or(0),
            ),
            bias: DVector::zeros(nq),
            column: DVector::zeros(nq),
            unit: DVector::zeros(nq),
            rhs: DVector::zeros(nq),
            input: DVector::zeros(nq),
            reciprocal_pivots: vec![T::zero(); nq],
        }
    }

    /// Configuration-dependent quantities: s (B3), B9, α, β, tip position and rotation E′,
    /// rotations between consecutive frames (eqs. 15, 21, 32, 33, 63–65).
    pub(crate) fn configure(&self, ws: &mut Workspace<T>, theta: &[T]) {
        let n = self.links.len();
        ws.r01 = self.links[0].twist * rot_z(theta[0]);
        for i in 0..n {
            let li = &self.links[i];
            let m = li.m;
            let d = &theta[li.offset + 1..li.offset + 1 + m];
            let w = &mut ws.links[i];
            let mut s = Vector3::new(li.first_moment, T::zero(), T::zero());
            let mut b9 = li.c5j0;
            let mut p = Vector3::new(li.length, T::zero(), T::zero());
            let mut th = Vector3::zeros();
            for j in 0..m {
                s += li.c1[j] * d[j];
                b9 += (li.c6[j] + li.c6[j].transpose()) * d[j];
                p += li.tip_r[j] * d[j];
                th += li.tip_theta[j] * d[j];
            }
            for f in 0..m {
                // β_f = C6_f + Σ_k δ_k C9_kf (eq. 33); α_f = C8_f + Σ_k δ_k C4_kf (eq. 32) + Jθ_f.
                let mut beta = li.c6[f];
                let mut alpha = li.c8j[f];
                for k in 0..m {
                    beta += li.c9[k * m + f] * d[k];
                    alpha += li.c4[k * m + f] * d[k];
                }
                b9 += li.c9[f * m + f] * (d[f] * d[f]);
                for k in 0..f {
                    let cc = li.c9[f * m + k];
                    b9 += (cc + cc.transpose()) * (d[f] * d[k]);
                }
                w.beta[f] = beta;
                w.alpha[f] = alpha;
            }
            let (e, jac) = tip_rotation(&th);
            for f in 0..m {
                w.e_tip[f] = jac * li.tip_theta[f];
            }
            w.s = s;
            w.b9 = b9;
            w.p = p;
            w.jac = jac;
            w.r_next = if i + 1 < n {
                let nx = &self.links[i + 1];
                e * nx.twist * rot_z(theta[nx.offset])
            } else {
                e
            };
        }
    }

    /// Velocity-dependent and gravity terms of the equations (u̇ = 0) plus K δ + D δ̇: the
    /// velocity parts of eqs. (57)–(62) and the recursion (90)–(102), so Re = Q − bias.
    pub(crate) fn bias_terms(
        &self,
        ws: &mut Workspace<T>,
        theta: &[T],
        u: &[T],
        out: &mut DVector<T>,
    ) {
        let n = self.links.len();
        let nt = self.theta_len;
        let (va, phid) = (u[nt], u[nt + 1]);
        let d = self.com_offset;
        let two = c::<T>(2.0);
        let (x, y, z) = (ex::<T>(), ey::<T>(), ez::<T>());
        // Base: ω0 = φ̇ y0; velocity part of a_O1 (eq. 60) with gravity as g y0.
        let omega0 = y * phid;
        let a0 = x * (-(d * phid * phid)) + y * self.gravity - z * (va * phid);
        let rt = ws.r01.transpose();
        let mut qd = u[0];
        let mut omega_in = rt * omega0;
        let mut omega = omega_in + z * qd;
        let mut wdot = omega_in.cross(&z) * qd;
        let mut acc = rt * a0;
        for i in 0..n {
            let li = &self.links[i];
            let m = li.m;
            let dd = &u[li.offset + 1..li.offset + 1 + m];
            let w = &mut ws.links[i];
            let mut s_dot = Vector3::zeros();
            let mut b8w = Vector3::zeros();
            let mut jthd = Vector3::zeros();
            let mut p_dot = Vector3::zeros();
            let mut thd = Vector3::zeros();
            let mut omega_e = Vector3::zeros();
            for k in 0..m {
                s_dot += li.c1[k] * dd[k];
                b8w += w.beta[k] * omega * dd[k];
                jthd += li.j_theta[k] * dd[k];
                p_dot += li.tip_r[k] * dd[k];
                thd += li.tip_theta[k] * dd[k];
                omega_e += w.e_tip[k] * dd[k];
            }
            // S_i (eq. 91) and T_i (eq. 92), with the rotary-inertia gyroscopic term.
            w.phi = acc * li.mass
                + wdot.cross(&w.s)
                + omega.cross(&omega.cross(&w.s))
                + omega.cross(&s_dot) * two;
            w.chi = w.s.cross(&acc)
                + w.b9 * wdot
                + omega.cross(&(w.b9 * omega))
                + b8w * two
                + omega.cross(&jthd);
            // Q_jf velocity part (eq. 97 without K and D).
            for f in 0..m {
                let mut c4sum = Vector3::zeros();
                for k in 0..m {
                    c4sum += li.c4[k * m + f] * dd[k];
                }
                w.q[f] = li.c1[f].dot(&acc) + w.alpha[f].dot(&wdot)
                    - omega.dot(&(w.beta[f] * omega))
                    + two * omega.dot(&c4sum);
            }
            // Propagate to the next joint (velocity parts of eqs. 59–62).
            if i + 1 < n {
                let p = w.p;
                let acc_tip = acc
                    + wdot.cross(&p)
                    + omega.cross(&omega.cross(&p))
                    + omega.cross(&p_dot) * two;
                let omega_hat = omega + omega_e;
                let wdot_hat = wdot + tip_rate_derivative(&w.jac, &thd) + omega.cross(&omega_e);
                let r = w.r_next.transpose();
                qd = u[self.links[i + 1].offset];
                omega_in = r * omega_hat;
                omega = omega_in + z * qd;
                wdot = r * wdot_hat + omega_in.cross(&z) * qd;
                acc = r * acc_tip;
            }
        }
        self.backward(ws, out);
        // Platform's own terms (eqs. 37–38), K δ + D δ̇ (eqs. 43, 48).
        out[nt] -= self.platform_mass * d * phid * phid;
        out[nt + 1] += self.platform_mass * d * va * phid;
        for li in &self.links {
            let o = li.offset + 1;
            for f in 0..li.m {
                let mut kd = T::zero();
                for k in 0..li.m {
                    kd += li.stiffness[(f, k)] * theta[o + k] + li.damping[(f, k)] * u[o + k];
                }
                out[o + f] += kd;
            }
        }
    }

    /// Quasi-acceleration part at zero velocity and without gravity: I(Θ) u̇. The u̇ of the
    /// coordinates of links before `first_link` must be zero (the pass starts there).
    pub(crate) fn acceleration_terms(
        &self,
        ws: &mut Workspace<T>,
        udot: &DVector<T>,
        first_link: usize,
        out: &mut DVector<T>,
    ) {
        let n = self.links.len();
        let nt = self.theta_len;
        let (vad, phidd) = (udot[nt], udot[nt + 1]);
        let (x, y, z) = (ex::<T>(), ey::<T>(), ez::<T>());
        let mut wdot;
        let mut acc;
        if first_link == 0 {
            // eqs. (59), (61) at the base: ω̇0 = φ̈ y0, a_O1 = v̇_A x0 − d φ̈ z0.
            let rt = ws.r01.transpose();
            wdot = rt * (y * phidd) + z * udot[0];
            acc = rt * (x * vad - z * (self.com_offset * phidd));
        } else {
            wdot = z * udot[self.links[first_link].offset];
            acc = Vector3::zeros();
        }
        for i in 0..n {
            let w = &mut ws.links[i];
            if i < first_link {
                w.phi = Vector3::zeros();
                w.chi = Vector3::zeros();
                w.q.iter_mut().for_each(|q| *q = T::zero());
                continue;
            }
            let li = &self.links[i];
            let m = li.m;
            let dd = &udot.as_slice()[li.offset + 1..li.offset + 1 + m];
            let mut s_dd = Vector3::zeros();
            let mut alpha_dd = Vector3::zeros();
            let mut p_dd = Vector3::zeros();
            let mut wdot_e = Vector3::zeros();
            for k in 0..m {
                s_dd += li.c1[k] * dd[k];
                alpha_dd += w.alpha[k] * dd[k];
                p_dd += li.tip_r[k] * dd[k];
                wdot_e += w.e_tip[k] * dd[k];
            }
            w.phi = acc * li.mass + wdot.cross(&w.s) + s_dd;
            w.chi = w.s.cross(&acc) + w.b9 * wdot + alpha_dd;
            for f in 0..m {
                let mut mq = T::zero();
                for k in 0..m {
                    mq += li.modal_mass[(f, k)] * dd[k];
                }
                w.q[f] = li.c1[f].dot(&acc) + w.alpha[f].dot(&wdot) + mq;
            }
            if i + 1 < n {
                let r = w.r_next.transpose();
                let acc_tip = acc + wdot.cross(&w.p) + p_dd;
                wdot = r * (wdot + wdot_e) + z * udot[self.links[i + 1].offset];
                acc = r * acc_tip;
            }
        }
        self.backward(ws, out);
        for li in &self.links[first_link..] {
            if let Some(ja) = li.armature {
                out[li.offset] += ja * udot[li.offset];
            }
        }
        out[nt] += self.translational_inertia * vad;
        out[nt + 1] += self.yaw_inertia_total * phidd;
    }

    /// Backward recursion (eqs. 93–95, 98, 100, 102): accumulates Φ and χ from the tip and
    /// projects them on every quasi-velocity. Expects each link's own F in `phi`, N in
    /// `chi` and own-mode forces in `q`.
    fn backward(&self, ws: &mut Workspace<T>, out: &mut DVector<T>) {
        let n = self.links.len();
        let nt = self.theta_len;
        let mut phi_next = Vector3::zeros(); // R Φ_{i+1}, frame i
        let mut chi_next = Vector3::zeros(); // R χ_{i+1}, frame i (about O_{i+1})
        for i in (0..n).rev() {
            let li = &self.links[i];
            let w = &mut ws.links[i];
            for f in 0..li.m {
                out[li.offset + 1 + f] =
                    w.q[f] + li.tip_r[f].dot(&phi_next) + w.e_tip[f].dot(&chi_next);
            }
            w.phi += phi_next;
            w.chi += chi_next + w.p.cross(&phi_next);
            out[li.offset] = w.chi.z;
            if i > 0 {
                let r = ws.links[i - 1].r_next;
                phi_next = r * ws.links[i].phi;
                chi_next = r * ws.links[i].chi;
            }
        }
        let phi0 = ws.r01 * ws.links[0].phi;
        let chi0 = ws.r01 * ws.links[0].chi;
        out[nt] = phi0.x;
        out[nt + 1] = chi0.y - self.com_offset * phi0.z;
    }

    /// Builds I(Θ) (after `configure`) column by column from unit quasi-accelerations.
    pub(crate) fn build_inertia(&self, ws: &mut Workspace<T>) {
        let nq = self.quasi_len();
        let nt = self.theta_len;
        let mut unit = std::mem::replace(&mut ws.unit, DVector::zeros(0));
        let mut col = std::mem::replace(&mut ws.column, DVector::zeros(0));
        unit.fill(T::zero());
        let mut link_of = 0;
        for k in 0..nq {
            if k < nt {
                while link_of + 1 < self.links.len() && self.links[link_of + 1].offset <= k {
                    link_of += 1;
                }
            }
            let first = if k < nt { link_of } else { 0 };
            unit[k] = T::one();
            self.acceleration_terms(ws, &unit, first, &mut col);
            unit[k] = T::zero();
            ws.inertia.set_column(k, &col);
        }
        // Average the two triangles: the exact matrix is symmetric.
        let half = c::<T>(0.5);
        for r in 0..nq {
            for cc in 0..r {
                let a = half * (ws.inertia[(r, cc)] + ws.inertia[(cc, r)]);
                ws.inertia[(r, cc)] = a;
                ws.inertia[(cc, r)] = a;
            }
        }
        ws.unit = unit;
        ws.column = col;
    }

    /// Inverse dynamics ∂S/∂u̇ + ∂D/∂u + ∂V/∂Θ (gravity through the base acceleration).
    /// Slice lengths are the caller's duty (checked by `MobileManipulator`).
    pub(crate) fn inverse_dynamics(
        &self,
        ws: &mut Workspace<T>,
        theta: &[T],
        u: &[T],
        udot: &[T],
        out: &mut [T],
    ) {
        self.configure(ws, theta);
        let mut bias = std::mem::replace(&mut ws.bias, DVector::zeros(0));
        let mut col = std::mem::replace(&mut ws.column, DVector::zeros(0));
        let mut unit = std::mem::replace(&mut ws.unit, DVector::zeros(0));
        self.bias_terms(ws, theta, u, &mut bias);
        unit.copy_from_slice(udot);
        self.acceleration_terms(ws, &unit, 0, &mut col);
        for (k, o) in out.iter_mut().enumerate() {
            *o = bias[k] + col[k];
        }
        ws.bias = bias;
        ws.column = col;
        ws.unit = unit;
    }

    /// Forward dynamics: builds Re = Q − bias and I(Θ), solves I u̇ = Re by Cholesky.
    /// Slice lengths are the caller's duty (checked by `MobileManipulator`).
    pub(crate) fn forward_dynamics(
        &self,
        ws: &mut Workspace<T>,
        theta: &[T],
        u: &[T],
        q_in: &[T],
        udot: &mut [T],
    ) -> Result<(), FlexError> {
        let mut rhs = std::mem::replace(&mut ws.rhs, DVector::zeros(0));
        let mut bias = std::mem::replace(&mut ws.bias, DVector::zeros(0));
        self.configure(ws, theta);
        self.bias_terms(ws, theta, u, &mut bias);
        for k in 0..rhs.len() {
            rhs[k] = q_in[k] - bias[k];
        }
        ws.bias = bias;
        self.build_inertia(ws);
        ws.factor.copy_from(&ws.inertia);
        let res = cholesky_solve_in_place(&mut ws.factor, &mut rhs);
        ws.factor_holds = res.is_ok();
        ws.factored_theta.copy_from_slice(theta);
        udot.copy_from_slice(rhs.as_slice());
        ws.rhs = rhs;
        res
    }
}

/// In-place Cholesky factorisation A = LLᵀ (lower triangle) and solve A x = b (x in b).
pub(crate) fn cholesky_solve_in_place<T: KernelScalar>(
    a: &mut DMatrix<T>,
    b: &mut DVector<T>,
) -> Result<(), FlexError> {
    cholesky_factor_in_place(a)?;
    cholesky_solve_factored(a, b);
    Ok(())
}

/// In-place Cholesky factorisation A = LLᵀ (L in the lower triangle). The loops run down
/// the columns of the column-major storage (contiguous) and subtract in the textbook order,
/// l_ij = (a_ij − Σ_{k<j} l_ik l_jk) / l_jj with k ascending, so that the factor does not
/// depend on the loop order.
pub(crate) fn cholesky_factor_in_place<T: KernelScalar>(
    a: &mut DMatrix<T>,
) -> Result<(), FlexError> {
    let n = a.nrows();
    let mut scale = T::zero();
    for i in 0..n {
        if a[(i, i)] > scale {
            scale = a[(i, i)];
        }
    }
    let tol = scale * c::<T>(1e-14);
    let m = a.as_mut_slice();
    for j in 0..n {
        let mut d = m[j * n + j];
        for k in 0..j {
            d -= m[k * n + j] * m[k * n + j];
        }
        // Rejects non-positive and NaN pivots.
        if d.partial_cmp(&tol) != Some(Ordering::Greater) {
            return Err(FlexError::SingularInertia(format!(
                "pivot {j} = {d:?} is not positive (scale {scale:?})"
            )));
        }
        let ljj = d.sqrt();
        let (left, right) = m.split_at_mut(j * n);
        let col_j = &mut right[..n];
        col_j[j] = ljj;
        for k in 0..j {
            let col_k = &left[k * n..(k + 1) * n];
            let ljk = col_k[j];
            for (x, lik) in col_j[j + 1..].iter_mut().zip(&col_k[j + 1..]) {
                *x -= *lik * ljk;
            }
        }
        for x in col_j[j + 1..].iter_mut() {
            *x /= ljj;
        }
    }
    Ok(())
}

/// Solves LLᵀ x = b (x in b) with L from [`cholesky_factor_in_place`]: forward by columns
/// of L, back by rows of Lᵀ (columns of L again), both contiguous, in the textbook order of
/// the sums.
pub(crate) fn cholesky_solve_factored<T: KernelScalar>(a: &DMatrix<T>, b: &mut DVector<T>) {
    cholesky_solve_factored_from(a, b.as_mut_slice(), 0);
}

/// [`cholesky_solve_factored`] for a `b` whose first `first` entries are zero (the forward
/// pass starts there: L is lower triangular).
pub(crate) fn cholesky_solve_factored_from<T: KernelScalar>(
    a: &DMatrix<T>,
    x: &mut [T],
    first: usize,
) {
    let l = a.as_slice();
    let n = a.nrows();
    substitute(l, x, first, |v, k| v / l[k * n + k]);
}

/// [`cholesky_solve_factored_from`] with the reciprocals of L's pivots given: multiplications
/// where it divides (the elastic Jacobian's many solves with one factor; its W is an estimate,
/// so the last bits it changes do not matter).
pub(crate) fn cholesky_solve_reciprocal_from(
    factor: &[f64],
    reciprocal_pivots: &[f64],
    x: &mut [f64],
    first: usize,
) {
    substitute(factor, x, first, |v, k| v * reciprocal_pivots[k]);
}

/// Forward substitution with L (column-major, n × n for an x of length n) from row `first`,
/// then back substitution with Lᵀ; `pivot(v, k)` is v / L_kk.
#[inline(always)]
fn substitute<T: KernelScalar>(l: &[T], x: &mut [T], first: usize, pivot: impl Fn(T, usize) -> T) {
    let n = x.len();
    for k in first..n {
        let col = &l[k * n..(k + 1) * n];
        let y = pivot(x[k], k);
        x[k] = y;
        for (xi, lik) in x[k + 1..].iter_mut().zip(&col[k + 1..]) {
            *xi -= *lik * y;
        }
    }
    for i in (0..n).rev() {
        let col = &l[i * n..(i + 1) * n];
        let mut s = x[i];
        for (lki, xk) in col[i + 1..].iter().zip(&x[i + 1..]) {
            s -= *lki * *xk;
        }
        x[i] = pivot(s, i);
    }
}

#[cfg(test)]
mod tests {
    use super::small_angle_sin_cos;

    /// The polynomial agrees with libm to 2 ulp over the whole range it serves.
    #[test]
    fn small_angle_sin_cos_is_libm_to_rounding() {
        let mut worst: f64 = 0.0;
        for k in -100_000..=100_000 {
            let x = 0.125 * (k as f64 / 100_000.0) * (1.0 - f64::EPSILON);
            let (s, c) = small_angle_sin_cos(x);
            let (s0, c0) = x.sin_cos();
            worst = worst
                .max((s - s0).abs() / (s0.abs().max(f64::MIN_POSITIVE) * f64::EPSILON))
                .max((c - c0).abs() / (c0 * f64::EPSILON));
        }
        assert!(worst <= 2.0, "{worst} ulp");
        assert_eq!(small_angle_sin_cos(0.0), (0.0, 1.0));
    }
}
