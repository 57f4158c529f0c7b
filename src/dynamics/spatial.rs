//! Spatial algebra in 3×3 blocks (Featherstone, "Rigid Body Dynamics Algorithms", ch. 2),
//! shared by the serial-chain and kinematic-tree engines and generic over the scalar (f64,
//! or a dual number for exact derivatives): motion vectors (ω, v) and force vectors (n, f)
//! as pairs of 3-vectors, spatial inertias as three 3×3 blocks, in local frames. Besides the
//! general rigid transform, the elementary ones — a rotation about, or a translation along, a
//! coordinate axis — touch two rows/columns only, which is what the engines' joint motions
//! (and the serial chain's DH steps) are.

use crate::dynamics::rigid_body::RigidBody;
use nalgebra::{Matrix3, RealField, Vector3};

/// The scalar of the tree engine: f64 for simulation, a dual number for derivatives.
pub trait Real: RealField + Copy {}
impl<T: RealField + Copy> Real for T {}

/// An f64 constant as a `T` (exact for f64; for dual numbers a constant, zero derivative).
#[inline(always)]
pub fn cst<T: Real>(x: f64) -> T {
    nalgebra::convert(x)
}

/// Spatial inertia (rigid, composite or articulated) at a frame origin as 3×3 blocks
/// `[[a, b], [bᵀ, c]]` acting on (ω, v): moment `n = a ω + b v`, force `f = bᵀ ω + c v`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inertia6<T: Real = f64> {
    pub a: Matrix3<T>,
    pub b: Matrix3<T>,
    pub c: Matrix3<T>,
}

impl Inertia6<f64> {
    /// The same inertia over the scalar `T` (constants for dual numbers).
    #[inline(always)]
    pub fn cast<T: Real>(&self) -> Inertia6<T> {
        Inertia6 {
            a: self.a.map(cst::<T>),
            b: self.b.map(cst::<T>),
            c: self.c.map(cst::<T>),
        }
    }
}

impl<T: Real> Inertia6<T> {
    pub fn zero() -> Self {
        Self {
            a: Matrix3::zeros(),
            b: Matrix3::zeros(),
            c: Matrix3::zeros(),
        }
    }

    #[inline(always)]
    pub fn add(&mut self, o: &Inertia6<T>) {
        self.a += o.a;
        self.b += o.b;
        self.c += o.c;
    }

    /// `I·(ω, v)` = (a ω + b v, bᵀ ω + c v).
    #[inline(always)]
    pub fn apply(&self, w: &Vector3<T>, v: &Vector3<T>) -> (Vector3<T>, Vector3<T>) {
        (self.a * w + self.b * v, self.b.tr_mul(w) + self.c * v)
    }
}

/// Rigid-body inertia about a body-frame origin: mass m, first moment h = m·c, rotational
/// inertia about the origin `i_o`; as blocks `a = i_o`, `b = skew(h)`, `c = m·1`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BodyInertia<T: Real = f64> {
    pub mass: T,
    pub h: Vector3<T>,
    pub i_o: Matrix3<T>,
}

impl BodyInertia<f64> {
    /// The same inertia over the scalar `T` (constants for dual numbers).
    #[inline(always)]
    pub fn cast<T: Real>(&self) -> BodyInertia<T> {
        BodyInertia {
            mass: cst(self.mass),
            h: self.h.map(cst::<T>),
            i_o: self.i_o.map(cst::<T>),
        }
    }

    /// The inertia of `body` (given in the frame whose origin is the reference point).
    pub fn from_body(body: &RigidBody) -> Self {
        Self {
            mass: body.mass,
            h: body.first_moment(),
            i_o: body.inertia_about_origin(),
        }
    }
}

impl<T: Real> BodyInertia<T> {
    pub fn blocks(&self) -> Inertia6<T> {
        Inertia6 {
            a: self.i_o,
            b: skew(&self.h),
            c: Matrix3::identity() * self.mass,
        }
    }

    /// Spatial momentum `I·(ω, v)` = (i_o ω + h × v, m v + ω × h).
    #[inline(always)]
    pub fn apply(&self, w: &Vector3<T>, v: &Vector3<T>) -> (Vector3<T>, Vector3<T>) {
        (
            self.i_o * w + self.h.cross(v),
            v * self.mass + w.cross(&self.h),
        )
    }

    /// Bias force `v ×* I v` = (ω × n + v × f, ω × f) with (n, f) = I v (Featherstone eq. 2.29
    /// applied to the body's own momentum).
    #[inline(always)]
    pub fn bias(&self, w: &Vector3<T>, v: &Vector3<T>) -> (Vector3<T>, Vector3<T>) {
        let (n, f) = self.apply(w, v);
        (w.cross(&n) + v.cross(&f), w.cross(&f))
    }
}

/// Cross-product matrix: `skew(v) · w = v × w`.
#[inline(always)]
pub fn skew<T: Real>(v: &Vector3<T>) -> Matrix3<T> {
    let z = T::zero();
    Matrix3::new(z, -v.z, v.y, v.z, z, -v.x, -v.y, v.x, z)
}

/// Motion vector of the parent expressed at the child (child pose `rot`, `pos` in the
/// parent): ω_c = Rᵀ ω, v_c = Rᵀ (v + ω × r).
#[inline(always)]
pub fn motion_to_child<T: Real>(
    rot: &Matrix3<T>,
    pos: &Vector3<T>,
    w: &Vector3<T>,
    v: &Vector3<T>,
) -> (Vector3<T>, Vector3<T>) {
    (rot.tr_mul(w), rot.tr_mul(&(v + w.cross(pos))))
}

/// Force vector of the child expressed at the parent: f_p = R f, n_p = R n + r × f_p.
#[inline(always)]
pub fn force_to_parent<T: Real>(
    rot: &Matrix3<T>,
    pos: &Vector3<T>,
    n: &Vector3<T>,
    f: &Vector3<T>,
) -> (Vector3<T>, Vector3<T>) {
    let fp = rot * f;
    (rot * n + pos.cross(&fp), fp)
}

/// `skew(r) · m`, column by column (18 multiplications instead of 27).
#[inline(always)]
fn cross_columns<T: Real>(r: &Vector3<T>, m: &Matrix3<T>) -> Matrix3<T> {
    let c0 = r.cross(&m.column(0).into_owned());
    let c1 = r.cross(&m.column(1).into_owned());
    let c2 = r.cross(&m.column(2).into_owned());
    Matrix3::from_columns(&[c0, c1, c2])
}

/// `R m Rᵀ` for a symmetric m, computing only the upper triangle of the result.
#[inline(always)]
fn rotate_symmetric<T: Real>(rot: &Matrix3<T>, m: &Matrix3<T>) -> Matrix3<T> {
    let t = rot * m;
    let (r0, r1, r2) = (rot.row(0), rot.row(1), rot.row(2));
    let (t0, t1, t2) = (t.row(0), t.row(1), t.row(2));
    let s00 = t0.dot(&r0);
    let s01 = t0.dot(&r1);
    let s02 = t0.dot(&r2);
    let s11 = t1.dot(&r1);
    let s12 = t1.dot(&r2);
    let s22 = t2.dot(&r2);
    Matrix3::new(s00, s01, s02, s01, s11, s12, s02, s12, s22)
}

/// Rotates a child spatial inertia into parent axes (same origin): a' = R a Rᵀ, etc.
#[inline(always)]
pub fn rotate_inertia<T: Real>(rot: &Matrix3<T>, i: &mut Inertia6<T>) {
    i.a = rotate_symmetric(rot, &i.a);
    i.b = rot * i.b * rot.transpose();
    i.c = rotate_symmetric(rot, &i.c);
}

/// Moves the reference point of a spatial inertia (axes unchanged) from the child origin to
/// the parent origin, r = child origin in the parent (Featherstone's shift, r× = skew(r)):
/// `b_o = b + r× c`, `a_o = a − b r× + r× b_oᵀ`, `c_o = c`.
#[inline(always)]
pub fn shift_inertia<T: Real>(pos: &Vector3<T>, i: &mut Inertia6<T>) {
    let b_o = i.b + cross_columns(pos, &i.c);
    // −b r× = (r× bᵀ)ᵀ.
    let y = cross_columns(pos, &i.b.transpose());
    let z = cross_columns(pos, &b_o.transpose());
    i.a += y.transpose() + z;
    i.b = b_o;
}

/// Congruence `Xᵀ I X` that carries a spatial inertia from a child frame (pose `rot`, `pos`
/// in the parent) to the parent origin and axes: rotate, then shift.
#[inline(always)]
pub fn inertia_to_parent<T: Real>(
    rot: &Matrix3<T>,
    pos: &Vector3<T>,
    i: &Inertia6<T>,
) -> Inertia6<T> {
    let mut o = *i;
    rotate_inertia(rot, &mut o);
    shift_inertia(pos, &mut o);
    o
}

// Elementary transforms. (I, J) is the plane of a rotation and K its axis, with
// e_I × e_J = e_K: x ↔ (I, J) = (1, 2), z ↔ (0, 1). The rotation R maps
// e_I → c e_I + s e_J, e_J → −s e_I + c e_J.

/// x ← Rᵀ x.
#[inline(always)]
pub fn rot_vec_t<const I: usize, const J: usize, T: Real>(x: &mut Vector3<T>, s: T, c: T) {
    let (xi, xj) = (x[I], x[J]);
    x[I] = c * xi + s * xj;
    x[J] = c * xj - s * xi;
}

/// x ← R x.
#[inline(always)]
pub fn rot_vec<const I: usize, const J: usize, T: Real>(x: &mut Vector3<T>, s: T, c: T) {
    let (xi, xj) = (x[I], x[J]);
    x[I] = c * xi - s * xj;
    x[J] = s * xi + c * xj;
}

/// m ← R m Rᵀ (rows I, J then columns I, J: 24 multiplications).
#[inline(always)]
pub fn rot_mat<const I: usize, const J: usize, T: Real>(m: &mut Matrix3<T>, s: T, c: T) {
    for k in 0..3 {
        let (mi, mj) = (m[(I, k)], m[(J, k)]);
        m[(I, k)] = c * mi - s * mj;
        m[(J, k)] = s * mi + c * mj;
    }
    for k in 0..3 {
        let (mi, mj) = (m[(k, I)], m[(k, J)]);
        m[(k, I)] = c * mi - s * mj;
        m[(k, J)] = s * mi + c * mj;
    }
}

/// m ← R m Rᵀ for a symmetric m, keeping it exactly symmetric (14 multiplications).
#[inline(always)]
pub fn rot_sym<const I: usize, const J: usize, const K: usize, T: Real>(
    m: &mut Matrix3<T>,
    s: T,
    c: T,
) {
    let (aii, aij, ajj) = (m[(I, I)], m[(I, J)], m[(J, J)]);
    let (aik, ajk) = (m[(I, K)], m[(J, K)]);
    // 2×2 block: [c −s; s c] [aii aij; aij ajj] [c s; −s c].
    let (pii, pij) = (c * aii - s * aij, c * aij - s * ajj);
    let (pji, pjj) = (s * aii + c * aij, s * aij + c * ajj);
    let nii = c * pii - s * pij;
    let nij = s * pii + c * pij;
    let njj = s * pji + c * pjj;
    let nik = c * aik - s * ajk;
    let njk = s * aik + c * ajk;
    m[(I, I)] = nii;
    m[(J, J)] = njj;
    m[(I, J)] = nij;
    m[(J, I)] = nij;
    m[(I, K)] = nik;
    m[(K, I)] = nik;
    m[(J, K)] = njk;
    m[(K, J)] = njk;
}

/// Spatial inertia of the child carried to the parent of a translation t e_K:
/// b_o = b + t S c, a_o = a − t b S + t S b_oᵀ with S = skew(e_K) (S_JI = 1, S_IJ = −1).
#[inline(always)]
pub fn shift_inertia_along<const I: usize, const J: usize, T: Real>(ia: &mut Inertia6<T>, t: T) {
    let (a, b, c) = (&mut ia.a, &mut ia.b, &ia.c);
    for p in 0..3 {
        // −t b S: column I gets −t b[:, J], column J gets +t b[:, I].
        let (bpi, bpj) = (b[(p, I)], b[(p, J)]);
        a[(p, I)] -= t * bpj;
        a[(p, J)] += t * bpi;
    }
    for q in 0..3 {
        b[(J, q)] += t * c[(I, q)];
        b[(I, q)] -= t * c[(J, q)];
    }
    for q in 0..3 {
        // +t S b_oᵀ: row J gets +t b_o[:, I]ᵀ, row I gets −t b_o[:, J]ᵀ.
        let (bqi, bqj) = (b[(q, I)], b[(q, J)]);
        a[(J, q)] += t * bqi;
        a[(I, q)] -= t * bqj;
    }
}

/// Child spatial inertia → parent for a rotation about z (a revolute joint's motion).
#[inline(always)]
pub fn rot_z_inertia<T: Real>(i: &mut Inertia6<T>, s: T, c: T) {
    rot_sym::<0, 1, 2, T>(&mut i.a, s, c);
    rot_mat::<0, 1, T>(&mut i.b, s, c);
    rot_sym::<0, 1, 2, T>(&mut i.c, s, c);
}

/// `m − u sᵀ` for a symmetric m where u sᵀ is symmetric too (s = u / D): the upper triangle
/// is computed and mirrored.
#[inline(always)]
pub fn sym_rank1_sub<T: Real>(m: &Matrix3<T>, u: &Vector3<T>, s: &Vector3<T>) -> Matrix3<T> {
    let m00 = m[(0, 0)] - u.x * s.x;
    let m01 = m[(0, 1)] - u.x * s.y;
    let m02 = m[(0, 2)] - u.x * s.z;
    let m11 = m[(1, 1)] - u.y * s.y;
    let m12 = m[(1, 2)] - u.y * s.z;
    let m22 = m[(2, 2)] - u.z * s.z;
    Matrix3::new(m00, m01, m02, m01, m11, m12, m02, m12, m22)
}
