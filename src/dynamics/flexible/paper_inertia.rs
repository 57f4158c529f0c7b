//! The inertia matrix I(Θ) of Korayem & Shafei in the paper's own closed form (section 4.1,
//! Exp. (I)–(IV), eqs. 66–89): every entry is written directly as a sum over links of the
//! composite matrices σ, ψ, ξ, γ, U, λ, V, W (eqs. 73–88) of the configuration, contracted
//! with the partial-acceleration directions z_j, θ_jf(l_j), r_jf(l_j), x0, y0, z0 of eqs.
//! (66)–(72), and the platform terms of eqs. (37)–(38) and (89).
//!
//! Why it exists: the model builds I(Θ) column by column from unit quasi-accelerations through
//! the recursion of `gibbs_appell.rs`. Issue 6 accepts that route only together with a test
//! showing that it equals the paper's expressions; this module is those expressions, an
//! independent route to I(Θ): no recursion, no propagated accelerations, its own frames and
//! rotations (eqs. 63–65 composed by products), the same per-link integrals
//! (`LinkIntegrals`). It is a test oracle only.
//!
//! Frames and kinematics are those of `mobile_manipulator.rs` (paper frames: y0 vertical).
//! jR_i is the rotation of frame i in frame j, jr_{O_i/O_j} the vector from O_j to O_i
//! written in frame j, p_t = r_{O_{t+1}/O_t} in frame t, ã the skew matrix of a.
//! Per link i: B0 = ∫μ, B3 = s̃ with s = ∫μρ (eq. 15), B9 (eq. 21), α_if (eq. 32), C1_if,
//! C3 + C7 (modal mass).
//!
//! Where the model keeps more than Korayem & Shafei, the terms are added here explicitly:
//! - B9 includes J0 = ∫J dη and α_if includes Jθ_if = ∫Jθ_if dη: the model keeps the whole
//!   section rotary inertia ½(ω+θ̇)ᵀJ(ω+θ̇), Korayem & Shafei only ½θ̇ᵀJθ̇ (C7).
//! - θ_jf(l_j) of eqs. (68)–(69) is the tip angular-velocity direction of the exact E′ of
//!   eq. (65), Jac(θ_j(l_j)) θ_jf(l_j) (Jac the ZYX rate matrix): eq. (61) writes the
//!   linearised θ̈(l_j). With bending about z only (MobileFlex2) Jac θ_jf = θ_jf exactly.
//! - The platform's own rows (j = 0) need jr_{O_i/O_0}, which the paper never defines: we take
//!   O_0 := O_1, i.e. the yaw rotation about y0 through O_1 with the offset d of G carried by
//!   separate −d z0 terms, exactly as the φ̈ column of Exp. (I) does.
//!
//! What is printed and what is reconstructed (the extraction of Korayem & Shafei garbled parts):
//! - Exp. (I), joint rows: the v̇_A and φ̈ columns are printed and used as printed; the q̈_k
//!   column is printed in part (σ − ψ, the U sum) and its sign checked; the δ̈_kt column is
//!   printed except for the sign of the U_k+ term (−, from eq. 69) and the limits of the own
//!   C1 and α terms (k = j+1..n and k = j..n: link j's own α_jt·z_j is not zero).
//! - Exp. (II), deflection rows: the φ̈ column is printed (read through the glyph errors); the
//!   δ̈_kt column is garbled (one term lost, limits and some symbols unreadable) and the v̇_A
//!   column lost the λ term: both reconstructed from the definition.
//! - Exp. (III), translation row: printed.
//! - Exp. (IV), yaw row: not readable at all, reconstructed from the definition.
//!
//! "Reconstructed from the definition" means: the coefficient of the quasi-acceleration in
//! eqs. (50)–(53), i.e. Σ over links of B0 ∂a/∂u̇_r·∂a/∂u̇_c − ∂a/∂u̇_rᵀB3 ∂ω̇/∂u̇_c plus
//! ∂ω̇/∂u̇_rᵀB3 ∂a/∂u̇_c + ∂ω̇/∂u̇_rᵀB9 ∂ω̇/∂u̇_c plus the link's own C1, α, C3 + C7 terms,
//! with the partial accelerations (66)–(72), written with the σ/ψ/ξ/γ/U/λ/V/W sums.
//!
//! The lower ("gray") part is filled by symmetry, as the paper does ([`Fill::Symmetry`]);
//! [`Fill::Direct`] also evaluates the lower halves of the joint–joint and deflection–
//! deflection blocks from the same formulas, which exercises their k < j branches.

// Numeric kernels index several parallel arrays with the same mode index.
#![allow(clippy::needless_range_loop)]

use super::gibbs_appell::rot_z;
use super::mobile_manipulator::{rot_x, rot_y, MobileManipulator, X, Y, Z};
use super::mode_integrals::skew;
use super::FlexError;
use nalgebra::{DMatrix, Matrix3, Vector3};

/// How the lower triangle is obtained.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Fill {
    /// Only the paper's white regions are evaluated, the gray ones mirrored (as the paper does).
    Symmetry,
    /// The joint–joint and deflection–deflection blocks are evaluated whole; only the blocks
    /// for which the paper gives no row formula are mirrored.
    Direct,
}

/// Configuration-dependent quantities of one link.
struct LinkTerms {
    b0: f64,
    b3: Matrix3<f64>,
    b9: Matrix3<f64>,
    c1: Vec<Vector3<f64>>,
    alpha: Vec<Vector3<f64>>,
    /// C3 + C7.
    modal_mass: DMatrix<f64>,
    /// r_jf(l_j), frame j.
    r_tip: Vec<Vector3<f64>>,
    /// Jac θ_jf(l_j), frame j.
    th_tip: Vec<Vector3<f64>>,
    /// p̃_j, the skew matrix of r_{O_{j+1}/O_j} in frame j.
    p_tilde: Matrix3<f64>,
}

/// The whole configuration; links are numbered 1..=n as in the paper, frame 0 is the platform.
struct Config {
    n: usize,
    links: Vec<LinkTerms>,
    /// 0R_i, i = 0..=n.
    r0: Vec<Matrix3<f64>>,
    /// O_i in frame 0 (origin at O_1), i = 0..=n, with O_0 := O_1.
    o: Vec<Vector3<f64>>,
}

/// Which quasi-velocity an index of u is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Coord {
    /// q̇_j (paper link number j).
    Joint(usize),
    /// δ̇_jf (link j, 0-based mode f).
    Mode(usize, usize),
    VA,
    Phi,
}

impl Coord {
    /// The block order of Fig. 2: joints, deflections, v_A, φ.
    fn block(self) -> usize {
        match self {
            Coord::Joint(_) => 0,
            Coord::Mode(..) => 1,
            Coord::VA => 2,
            Coord::Phi => 3,
        }
    }
}

impl Config {
    fn new(model: &MobileManipulator, theta: &[f64]) -> Self {
        let n = model.links().len();
        let mut links = Vec::with_capacity(n);
        let mut r0 = vec![Matrix3::identity(); n + 1];
        let mut o = vec![Vector3::zeros(); n + 1];
        // Rotation of the previous tip frame (the platform frame for joint 1) and O_i, frame 0.
        let mut r = Matrix3::identity();
        let mut pos = Vector3::zeros();
        for (idx, lm) in model.links().iter().enumerate() {
            let li = lm.integrals();
            let m = li.m;
            let off = lm.offset();
            let d = &theta[off + 1..off + 1 + m];
            // Korayem & Shafei, eqs. (63)–(64): 0R_i = 0R_{i−1} E′_{i−1} A′_i, A′_i = Rx(α_i) Rz(q_i).
            r = r * lm.twist() * rot_z(theta[off]);
            r0[idx + 1] = r;
            o[idx + 1] = pos;
            // Korayem & Shafei, eq. (15): B3 = C2 + Σ δ C̃1 (the skew matrix of s = ∫μρ).
            let mut s = Vector3::new(li.first_moment, 0.0, 0.0);
            // Korayem & Shafei, eq. (21) with β of eq. (33), plus J0 (model: full rotary inertia).
            let mut b9 = li.c5 + li.j0;
            let mut p = Vector3::new(lm.length(), 0.0, 0.0);
            let mut th = Vector3::zeros();
            for j in 0..m {
                let mut beta = li.c6[j];
                for k in 0..m {
                    beta += li.c9[k * m + j] * d[k];
                }
                b9 += (li.c6[j].transpose() + beta) * d[j];
                s += li.c1[j] * d[j];
                p += li.tip_r[j] * d[j];
                th += li.tip_theta[j] * d[j];
            }
            // Korayem & Shafei, eq. (32), plus Jθ (model: full rotary inertia).
            let alpha = (0..m)
                .map(|f| {
                    let mut a = li.c8[f] + li.j_theta[f];
                    for k in 0..m {
                        a += li.c4[k * m + f] * d[k];
                    }
                    a
                })
                .collect();
            // Korayem & Shafei, eq. (65), E′ = Rz Ry Rx composed by products; its rate matrix has the
            // columns Rz Ry x, Rz y, z.
            let (rz, rzy) = (rot_z(th.z), rot_z(th.z) * rot_y(th.y));
            let e = rzy * rot_x(th.x);
            let jac = Matrix3::from_columns(&[rzy * X, rz * Y, Z]);
            links.push(LinkTerms {
                b0: li.mass,
                b3: skew(&s),
                b9,
                c1: li.c1.clone(),
                alpha,
                modal_mass: &li.c3 + &li.c7,
                r_tip: li.tip_r.clone(),
                th_tip: li.tip_theta.iter().map(|t| jac * t).collect(),
                p_tilde: skew(&p),
            });
            pos += r * p;
            r *= e;
        }
        o[0] = o[1];
        Self { n, links, r0, o }
    }

    fn l(&self, i: usize) -> &LinkTerms {
        &self.links[i - 1]
    }

    /// jR_i.
    fn rot(&self, j: usize, i: usize) -> Matrix3<f64> {
        self.r0[j].transpose() * self.r0[i]
    }

    /// The skew matrix of jr_{O_i/O_base}.
    fn r_tilde(&self, j: usize, i: usize, base: usize) -> Matrix3<f64> {
        skew(&(self.r0[j].transpose() * (self.o[i] - self.o[base])))
    }

    fn sum(
        &self,
        range: impl Iterator<Item = usize>,
        f: impl Fn(usize) -> Matrix3<f64>,
    ) -> Matrix3<f64> {
        range.map(f).fold(Matrix3::zeros(), |a, b| a + b)
    }

    /// Σ_{i=from}^{n} jR_i B9_i iR_k.
    fn sigma_from(&self, j: usize, k: usize, from: usize) -> Matrix3<f64> {
        self.sum(from..=self.n, |i| {
            self.rot(j, i) * self.l(i).b9 * self.rot(i, k)
        })
    }
    /// Σ_{i=from}^{n} jR_i B3_i iR_k.
    fn xi_from(&self, j: usize, k: usize, from: usize) -> Matrix3<f64> {
        self.sum(from..=self.n, |i| {
            self.rot(j, i) * self.l(i).b3 * self.rot(i, k)
        })
    }
    /// Σ_{i=from}^{n} jr̃_{O_i/O_base} jR_i B3_i iR_k.
    fn psi_from(&self, j: usize, k: usize, from: usize, base: usize) -> Matrix3<f64> {
        self.sum(from..=self.n, |i| {
            self.r_tilde(j, i, base) * self.rot(j, i) * self.l(i).b3 * self.rot(i, k)
        })
    }
    /// Σ_{i=from}^{n} jr̃_{O_i/O_base} B0_i jR_t.
    fn gamma_from(&self, j: usize, t: usize, from: usize, base: usize) -> Matrix3<f64> {
        self.sum(from..=self.n, |i| {
            self.r_tilde(j, i, base) * self.l(i).b0 * self.rot(j, t)
        })
    }

    // Korayem & Shafei, eq. (73)
    fn sigma(&self, j: usize, k: usize) -> Matrix3<f64> {
        self.sigma_from(j, k, k.max(j))
    }
    // Korayem & Shafei, eq. (76)
    fn sigma_p(&self, j: usize, k: usize) -> Matrix3<f64> {
        self.sigma_from(j, k, (k + 1).max(j))
    }
    // Korayem & Shafei, eq. (81)
    fn sigma_pp(&self, j: usize, k: usize) -> Matrix3<f64> {
        self.sigma_from(j, k, (k + 1).max(j + 1))
    }
    // Korayem & Shafei, eq. (74)
    fn psi(&self, j: usize, k: usize) -> Matrix3<f64> {
        self.psi_from(j, k, k.max(j + 1), j)
    }
    // Korayem & Shafei, eq. (77)
    fn psi_p(&self, j: usize, k: usize) -> Matrix3<f64> {
        self.psi_from(j, k, (k + 1).max(j + 1), j)
    }
    // Korayem & Shafei, eq. (84)
    fn psi_pp(&self, j: usize, k: usize) -> Matrix3<f64> {
        self.psi_from(j, k, (k + 1).max(j + 2), j + 1)
    }
    // Korayem & Shafei, eq. (79)
    fn xi_p(&self, j: usize, k: usize) -> Matrix3<f64> {
        self.xi_from(j, k, (k + 1).max(j))
    }
    // Korayem & Shafei, eq. (82)
    fn xi_pp(&self, j: usize, k: usize) -> Matrix3<f64> {
        self.xi_from(j, k, (k + 1).max(j + 1))
    }
    // Korayem & Shafei, eq. (80)
    fn gamma(&self, j: usize, t: usize) -> Matrix3<f64> {
        self.gamma_from(j, t, (t + 1).max(j + 1), j)
    }
    // Korayem & Shafei, eq. (85)
    fn gamma_pp(&self, j: usize, t: usize) -> Matrix3<f64> {
        self.gamma_from(j, t, (t + 1).max(j + 2), j + 1)
    }
    /// Σ_{t=from}^{n−1} c_t p̃_t tR_k.
    fn chain(&self, k: usize, from: usize, c: impl Fn(usize) -> Matrix3<f64>) -> Matrix3<f64> {
        self.sum(from..self.n, |t| c(t) * self.l(t).p_tilde * self.rot(t, k))
    }
    // Korayem & Shafei, eq. (75)
    fn u(&self, j: usize, k: usize) -> Matrix3<f64> {
        self.chain(k, k, |t| self.gamma(j, t) + self.xi_p(j, t))
    }
    // Korayem & Shafei, eq. (78)
    fn u_p(&self, j: usize, k: usize) -> Matrix3<f64> {
        self.chain(k, k + 1, |t| self.gamma(j, t) + self.xi_p(j, t))
    }
    // Korayem & Shafei, eq. (87)
    fn u_pp(&self, j: usize, k: usize) -> Matrix3<f64> {
        self.chain(k, k + 1, |t| self.gamma_pp(j, t) + self.xi_pp(j, t))
    }
    // Korayem & Shafei, eq. (88)
    fn lambda(&self, j: usize, k: usize) -> Matrix3<f64> {
        let mass: f64 = ((k + 1).max(j + 1)..=self.n).map(|i| self.l(i).b0).sum();
        self.rot(j, k) * mass
    }
    // Korayem & Shafei, eq. (83)
    fn v(&self, j: usize, k: usize) -> Matrix3<f64> {
        self.chain(k, k + 1, |t| self.lambda(j, t))
    }
    // Korayem & Shafei, eq. (86): the sum stops at t = j − 1 (inboard of link j).
    fn w(&self, j: usize, k: usize) -> Matrix3<f64> {
        self.sum(k + 1..j, |t| {
            self.rot(j, t) * self.l(t).p_tilde * self.rot(t, k)
        })
    }

    /// Exp. (I), column q̈_k of the equation of joint j (printed in part, sign of U checked).
    fn joint_joint(&self, j: usize, k: usize) -> f64 {
        Z.dot(&((self.sigma(j, k) - self.psi(j, k) - self.u(j, k)) * Z))
    }

    /// Exp. (I), column δ̈_kt of the equation of joint j (printed; sign of the U_k+ term and
    /// limits of the own C1 and α terms reconstructed from eqs. 66–69).
    fn joint_mode(&self, j: usize, k: usize, t: usize) -> f64 {
        let lk = self.l(k);
        let (th, r) = (lk.th_tip[t], lk.r_tip[t]);
        let mut v = (self.sigma_p(j, k) - self.psi_p(j, k) - self.u_p(j, k)) * th
            + (self.xi_p(j, k) + self.gamma(j, k)) * r;
        // Link k's own B1 and B6 terms: a_k depends on q̈_j for k > j, ω̇_k for k ≥ j.
        if k > j {
            v += self.r_tilde(j, k, j) * self.rot(j, k) * lk.c1[t];
        }
        if k >= j {
            v += self.rot(j, k) * lk.alpha[t];
        }
        Z.dot(&v)
    }

    /// Exp. (I), column v̇_A of the equation of joint j (printed).
    fn joint_va(&self, j: usize) -> f64 {
        Z.dot(&((self.xi_p(j, 0) + self.gamma(j, 0)) * X))
    }

    /// Exp. (I), column φ̈ of the equation of joint j (printed).
    fn joint_phi(&self, j: usize, d: f64) -> f64 {
        let rot = (self.sigma_p(j, 0) - self.psi_p(j, 0) - self.u_p(j, 0)) * Y;
        let trans = (self.xi_p(j, 0) + self.gamma(j, 0)) * Z * d;
        Z.dot(&(rot - trans))
    }

    /// Exp. (II), column δ̈_kt of the equation of mode f of link j (reconstructed).
    fn mode_mode(&self, j: usize, f: usize, k: usize, t: usize) -> f64 {
        let (lj, lk) = (self.l(j), self.l(k));
        let (thj, rj, c1j, aj) = (lj.th_tip[f], lj.r_tip[f], lj.c1[f], lj.alpha[f]);
        let (thk, rk) = (lk.th_tip[t], lk.r_tip[t]);
        // Outboard links i > max(j, k).
        let mut s = thj.dot(&((self.sigma_pp(j, k) - self.psi_pp(j, k) - self.u_pp(j, k)) * thk))
            - rj.dot(&((self.v(j, k) + self.xi_pp(j, k)) * thk))
            + thj.dot(&((self.gamma_pp(j, k) + self.xi_pp(j, k)) * rk))
            + rj.dot(&(self.lambda(j, k) * rk));
        // Link j's own C1 and α terms (a_j, ω̇_j depend on δ̈_kt for k < j).
        if k < j {
            s += c1j.dot(&(self.rot(j, k) * rk)) - c1j.dot(&(self.w(j, k) * thk))
                + aj.dot(&(self.rot(j, k) * thk));
        }
        // Link k's own C1 and α terms (a_k, ω̇_k depend on δ̈_jf for k > j).
        if k > j {
            let (c1k, ak) = (lk.c1[t], lk.alpha[t]);
            s += rj.dot(&(self.rot(j, k) * c1k))
                + thj.dot(&(self.r_tilde(j, k, j + 1) * self.rot(j, k) * c1k))
                + thj.dot(&(self.rot(j, k) * ak));
        }
        if k == j {
            s += lj.modal_mass[(f, t)];
        }
        s
    }

    /// Exp. (II), column v̇_A of the equation of mode f of link j (reconstructed: the printed
    /// line lost the λ term).
    fn mode_va(&self, j: usize, f: usize) -> f64 {
        let lj = self.l(j);
        let (thj, rj, c1j) = (lj.th_tip[f], lj.r_tip[f], lj.c1[f]);
        rj.dot(&(self.lambda(j, 0) * X))
            + thj.dot(&((self.gamma_pp(j, 0) + self.xi_pp(j, 0)) * X))
            + c1j.dot(&(self.rot(j, 0) * X))
    }

    /// Exp. (II), column φ̈ of the equation of mode f of link j (printed).
    fn mode_phi(&self, j: usize, f: usize, d: f64) -> f64 {
        let lj = self.l(j);
        let (thj, rj, c1j, aj) = (lj.th_tip[f], lj.r_tip[f], lj.c1[f], lj.alpha[f]);
        let xi = self.xi_pp(j, 0);
        thj.dot(&((self.sigma_pp(j, 0) - self.psi_pp(j, 0) - self.u_pp(j, 0)) * Y))
            - d * thj.dot(&((self.gamma_pp(j, 0) + xi) * Z))
            - d * rj.dot(&(self.lambda(j, 0) * Z))
            - d * c1j.dot(&(self.rot(j, 0) * Z))
            - c1j.dot(&(self.w(j, 0) * Y))
            + aj.dot(&(self.rot(j, 0) * Y))
            - rj.dot(&((self.v(j, 0) + xi) * Y))
    }

    /// Korayem & Shafei, eq. (89): M_tot.
    fn total_mass(&self) -> f64 {
        self.links.iter().map(|l| l.b0).sum()
    }

    /// Exp. (III), column φ̈ of the translation equation (printed).
    fn va_phi(&self) -> f64 {
        -X.dot(&((self.v(0, 0) + self.xi_p(0, 0)) * Y))
    }

    /// Exp. (IV), the arm's part of the φ̈ coefficient in the yaw equation (reconstructed): the
    /// yaw about y0 through O_1 (the joint-0 form of Exp. (I)'s φ̈ column, with O_0 := O_1),
    /// twice its cross term with the translation −d z0 of O_1, and that translation alone.
    fn phi_phi_arm(&self, d: f64) -> f64 {
        Y.dot(&((self.sigma_p(0, 0) - self.psi_p(0, 0) - self.u_p(0, 0)) * Y))
            - 2.0 * d * Y.dot(&((self.xi_p(0, 0) + self.gamma(0, 0)) * Z))
            + d * d * self.total_mass()
    }
}

/// I(Θ) assembled from the paper's Exp. (I)–(IV), in the quasi-velocity order of eq. (55).
pub(crate) fn paper_inertia(
    model: &MobileManipulator,
    theta: &[f64],
    fill: Fill,
) -> Result<DMatrix<f64>, FlexError> {
    let layout = model.layout();
    if theta.len() != layout.theta {
        return Err(FlexError::Dimension(format!(
            "theta has length {} but must have length {}",
            theta.len(),
            layout.theta
        )));
    }
    if let Some(i) = theta.iter().position(|v| !v.is_finite()) {
        return Err(FlexError::NonFinite(format!("theta[{i}] = {}", theta[i])));
    }
    let cfg = Config::new(model, theta);
    let pf = model.params().platform;
    let d = pf.com_offset;
    let nt = layout.theta;
    let mut coords = Vec::with_capacity(layout.quasi);
    for (i, lm) in model.links().iter().enumerate() {
        coords.push(Coord::Joint(i + 1));
        coords.extend((0..lm.integrals().m).map(|f| Coord::Mode(i + 1, f)));
    }
    coords.extend([Coord::VA, Coord::Phi]);
    debug_assert_eq!(coords.len(), nt + 2);

    let entry = |r: Coord, c: Coord| -> f64 {
        match (r, c) {
            (Coord::Joint(j), Coord::Joint(k)) => cfg.joint_joint(j, k),
            (Coord::Joint(j), Coord::Mode(k, t)) => cfg.joint_mode(j, k, t),
            (Coord::Joint(j), Coord::VA) => cfg.joint_va(j),
            (Coord::Joint(j), Coord::Phi) => cfg.joint_phi(j, d),
            (Coord::Mode(j, f), Coord::Mode(k, t)) => cfg.mode_mode(j, f, k, t),
            (Coord::Mode(j, f), Coord::VA) => cfg.mode_va(j, f),
            (Coord::Mode(j, f), Coord::Phi) => cfg.mode_phi(j, f, d),
            // Exp. (III), column v̇_A (printed, with eq. 89 and the platform of eq. 37).
            (Coord::VA, Coord::VA) => {
                cfg.total_mass() + pf.mass + 2.0 * pf.wheel_inertia / pf.wheel_radius.powi(2)
            }
            (Coord::VA, Coord::Phi) => cfg.va_phi(),
            // Exp. (IV) plus the platform and wheels of eq. (38).
            (Coord::Phi, Coord::Phi) => {
                cfg.phi_phi_arm(d)
                    + pf.mass * d * d
                    + pf.yaw_inertia
                    + 2.0 * pf.wheel_inertia * (pf.half_track / pf.wheel_radius).powi(2)
            }
            _ => unreachable!("the paper gives no row formula for {r:?}, {c:?}"),
        }
    };

    // Fig. 2: a block row evaluates the blocks at and right of its diagonal block (the
    // upper triangle of the diagonal blocks only, unless Direct); the rest is gray.
    let evaluated = |a: usize, r: Coord, b: usize, c: Coord| {
        r.block() < c.block() || (r.block() == c.block() && (b >= a || fill == Fill::Direct))
    };
    let nq = coords.len();
    let mut out = DMatrix::zeros(nq, nq);
    for (a, &r) in coords.iter().enumerate() {
        for (b, &c) in coords.iter().enumerate() {
            if evaluated(a, r, b, c) {
                out[(a, b)] = entry(r, c);
            }
        }
    }
    for (a, &r) in coords.iter().enumerate() {
        for (b, &c) in coords.iter().enumerate() {
            if !evaluated(a, r, b, c) {
                out[(a, b)] = out[(b, a)];
            }
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::flexible::mobile_manipulator_tests::Lcg;
    use crate::dynamics::flexible::MobileManipulatorParams;

    /// Random Θ: joint angles over the whole circle, modal coordinates up to 0.05 (tip
    /// deflections up to a tenth of the link for unit-tip modes), larger than the tests of
    /// the model use so that the δ-dependent terms (B3, B9, α, E′) weigh.
    fn random_theta(model: &MobileManipulator, rng: &mut Lcg) -> Vec<f64> {
        let mut theta = vec![0.0; model.layout().theta];
        for lm in model.links() {
            theta[lm.offset()] = std::f64::consts::PI * rng.next();
            for j in 0..lm.integrals().m {
                theta[lm.offset() + 1 + j] = 0.05 * rng.next();
            }
        }
        theta
    }

    const BLOCKS: [&str; 4] = [
        "joint-joint",
        "joint-deflection",
        "deflection-deflection",
        "platform rows",
    ];

    /// Block of an entry: 0 joint–joint, 1 joint–deflection (either side), 2 deflection–
    /// deflection, 3 any entry in the rows (or, by symmetry, the columns) of v_A and φ.
    fn block_of(model: &MobileManipulator, r: usize, c: usize) -> usize {
        let nt = model.layout().theta;
        if r >= nt || c >= nt {
            return 3;
        }
        let is_joint = |k: usize| model.links().iter().any(|l| l.offset() == k);
        match (is_joint(r), is_joint(c)) {
            (true, true) => 0,
            (false, false) => 2,
            _ => 1,
        }
    }

    /// Worst errors of one block: relative to max|I|, to the block's own max|I|, and entry by
    /// entry relative to √(I_rr I_cc) (so that small entries of a block count too).
    #[derive(Clone, Copy, Default)]
    struct Errors {
        global: f64,
        block: f64,
        entry: f64,
    }

    /// Compares the paper's closed form with the recursion at `states` random states.
    fn compare(model: &MobileManipulator, fill: Fill, states: usize, seed: u64) -> [Errors; 4] {
        let mut rng = Lcg(seed);
        let mut ws = model.workspace();
        let mut worst = [Errors::default(); 4];
        for _ in 0..states {
            let theta = random_theta(model, &mut rng);
            let paper = paper_inertia(model, &theta, fill).unwrap();
            let rec = model.inertia_matrix(&mut ws, &theta).unwrap();
            let scale = rec.amax();
            let mut err = [0.0_f64; 4];
            let mut size = [0.0_f64; 4];
            for r in 0..rec.nrows() {
                for c in 0..rec.ncols() {
                    let b = block_of(model, r, c);
                    let e = (paper[(r, c)] - rec[(r, c)]).abs();
                    err[b] = err[b].max(e);
                    size[b] = size[b].max(rec[(r, c)].abs());
                    let diag = (rec[(r, r)] * rec[(c, c)]).sqrt();
                    worst[b].entry = worst[b].entry.max(e / diag);
                }
            }
            for b in 0..4 {
                assert!(size[b] > 0.0, "block {} is empty", BLOCKS[b]);
                worst[b].global = worst[b].global.max(err[b] / scale);
                worst[b].block = worst[b].block.max(err[b] / size[b]);
            }
        }
        worst
    }

    fn check(name: &str, model: &MobileManipulator, fill: Fill, seed: u64) {
        let worst = compare(model, fill, 60, seed);
        for (b, w) in worst.iter().enumerate() {
            eprintln!(
                "{name} ({fill:?}), {}: max|ΔI|/max|I| = {:.2e}, /max|I_block| = {:.2e}, \
                 entrywise /√(I_rr I_cc) = {:.2e}",
                BLOCKS[b], w.global, w.block, w.entry
            );
        }
        let overall = worst.iter().map(|w| w.global).fold(0.0, f64::max);
        assert!(overall <= 1e-12, "{name}: {overall:e}");
        for (b, w) in worst.iter().enumerate() {
            for (what, v) in [("global", w.global), ("block", w.block), ("entry", w.entry)] {
                assert!(v <= 1e-12, "{name}, {} ({what}): {v:e}", BLOCKS[b]);
            }
        }
    }

    #[test]
    fn paper_two_link_case_equals_the_recursion() {
        // MobileFlex2: two links, one bending mode each in its joint's plane (about z only),
        // so Jac θ_jf(l_j) = θ_jf(l_j) and the formulas are the paper's eqs. (66)–(89) as
        // printed or reconstructed, plus J0 and Jθ.
        let model = MobileManipulator::new(MobileManipulatorParams::mobile_flex2()).unwrap();
        let mut rng = Lcg(5);
        for _ in 0..10 {
            let cfg = Config::new(&model, &random_theta(&model, &mut rng));
            for (lt, lm) in cfg.links.iter().zip(model.links()) {
                for (a, b) in lt.th_tip.iter().zip(&lm.integrals().tip_theta) {
                    assert!((a - b).norm() <= 1e-15 * b.norm());
                }
            }
        }
        check("MobileFlex2", &model, Fill::Symmetry, 21);
    }

    #[test]
    fn three_link_case_with_all_mode_kinds_equals_the_recursion() {
        // MobileFlex3: three links, two bending modes per transverse direction, one axial,
        // one torsional. The formulas carry over unchanged: nothing in eqs. (66)–(89) assumes
        // a kind of mode (r_jf and θ_jf are general 3-vectors); only θ_jf(l_j) becomes
        // Jac θ_jf(l_j) (exact E′), and the third link brings in the n−2 sums (U_k+, V_k, W_k).
        // An offset d other than the default exercises the d terms with other weights.
        let mut p = MobileManipulatorParams::mobile_flex3();
        p.platform.com_offset = 0.13;
        let model = MobileManipulator::new(p).unwrap();
        check("MobileFlex3", &model, Fill::Symmetry, 22);
    }

    #[test]
    fn gray_part_from_the_formulas_equals_the_mirrored_part() {
        // Evaluated directly, the lower halves of the joint–joint and deflection–deflection
        // blocks go through the k < j branches of Exp. (I) and (II) (link j's own C1, α and W
        // terms), which the symmetric fill never evaluates: they must equal the upper halves,
        // and the whole matrix the recursion.
        let mut p = MobileManipulatorParams::mobile_flex3();
        p.platform.com_offset = 0.13;
        for (name, model) in [
            (
                "MobileFlex2",
                MobileManipulator::new(MobileManipulatorParams::mobile_flex2()).unwrap(),
            ),
            ("MobileFlex3", MobileManipulator::new(p).unwrap()),
        ] {
            let mut rng = Lcg(23);
            let mut worst: f64 = 0.0;
            for _ in 0..20 {
                let theta = random_theta(&model, &mut rng);
                let direct = paper_inertia(&model, &theta, Fill::Direct).unwrap();
                let mirrored = paper_inertia(&model, &theta, Fill::Symmetry).unwrap();
                worst = worst.max((&direct - &mirrored).amax() / mirrored.amax());
                let asym = (&direct - direct.transpose()).amax() / direct.amax();
                assert!(asym <= 1e-13, "{name}: asymmetry {asym:e}");
            }
            eprintln!("{name}: max|I_direct − I_mirrored|/max|I| = {worst:.2e}");
            assert!(worst <= 1e-13, "{name}: {worst:e}");
            check(name, &model, Fill::Direct, 24);
        }
    }

    #[test]
    fn rejects_bad_configurations() {
        let model = MobileManipulator::new(MobileManipulatorParams::mobile_flex2()).unwrap();
        let n = model.layout().theta;
        assert!(matches!(
            paper_inertia(&model, &vec![0.0; n + 1], Fill::Symmetry),
            Err(FlexError::Dimension(_))
        ));
        let mut theta = vec![0.0; n];
        theta[1] = f64::NAN;
        assert!(matches!(
            paper_inertia(&model, &theta, Fill::Symmetry),
            Err(FlexError::NonFinite(_))
        ));
    }
}
