//! n viscoelastic Timoshenko links on a differential-drive platform: the Gibbs–Appell
//! equations in quasi-velocities (seed 001, eqs. 6–9, 34–65, 90–102).
//!
//! # Frames (the paper's, kept inside)
//! Frame 0 is fixed to the platform: x0 forward (heading), y0 vertical up, z0 = x0 × y0
//! (to the platform's right). Point A is the mid-point of the driving-wheel axle, G (centre of
//! mass of platform + wheels) lies at d·x0 from A, the arm base O1 at height h above G. The
//! right wheel is at +b·z0, the left at −b·z0. Yaw φ turns about y0 (positive to the left).
//! Gravity enters as the fictitious upward acceleration g·y0 of the base (seed eq. 60).
//!
//! Link i: frame i at joint i, x_i along the undeformed link, joint axis z_i. Its deformed
//! tip carries the frame x̂_i ŷ_i ẑ_i rotated by E′_i = Rz(θz) Ry(θy) Rx(θx) (eq. 65, exact)
//! with θ = Σ_j δ_ij θ_ij(L). Joint k rotates frame k relative to the previous tip frame by
//! A′_k = Rx(α_k) Rz(q_k) (eq. 64): α_1 = −90° (joint 1 vertical, z1 = y0, y1 = −z0 to the
//! left, link 1 horizontal and forward at q1 = 0), α_2 = +90° (joint 2 horizontal, ⟂ link 1,
//! axis pointing right; positive q2 lifts link 2), α_k = 0 for k ≥ 3 (parallel to joint 2).
//!
//! # World output frame (z up)
//! World = P · paper with P = [[1,0,0],[0,0,−1],[0,1,0]]: x_w = X, y_w = −Z, z_w = Y. The
//! platform pose (x, y, φ) of A in the world obeys ẋ = v_A cos φ, ẏ = v_A sin φ; φ is the
//! yaw about z_w. The end-effector frame is the tip frame of the last link, R_w = P·R.
//!
//! # Kinetic energy, dissipation, strain (what the equations are derived from)
//! T = ½M_pw|v_G|² + ½I_pw φ̇² + ½I_w(θ̇_R² + θ̇_L²) plus, for every link,
//! ∫ ½μ_i |v_Q|² + ½(ω_i + θ̇_i(η))ᵀ J_i (ω_i + θ̇_i(η)) dη, where
//! μ_i = ρA (+ tip point mass on the last link), J_i = ρ diag(I_p, I_y, I_z) constant in
//! frame i. The seed keeps only ½θ̇ᵀJθ̇ (C7); keeping the whole ½(ω+θ̇)ᵀJ(ω+θ̇) gives the
//! rigid limit the full rod inertia and costs two integrals (J0, Jθ). The tip-frame angular
//! velocity is the exact one of E′ (ω_E = Jac(θ) θ̇ with Jac the ZYX rate matrix), not the
//! linearised θ̇ that eq. (61) writes: with the exact E′ of eq. (65) only this keeps the
//! kinematics consistent (the Lagrange and energy tests need it).
//! Strain: V_e = ½Σ δᵢᵀ K_i δᵢ (eq. 40–41). Dissipation: D = ½Σ δ̇ᵢᵀ D_i δ̇ᵢ (eq. 45–46):
//! air damping γ on the transverse velocities and Kelvin–Voigt K_v on the rates of the
//! second derivatives of the transverse deflections (I_z ∂³v/∂η²∂t, I_y ∂³w/∂η²∂t), exactly
//! as eq. (44); axial and torsional modes carry no damping (as in the seed).

// Numeric kernels index several parallel arrays with the same mode index.
#![allow(clippy::needless_range_loop)]

pub use super::link_modes::ModeCounts;
use super::link_modes::{link_modes, LinkMode};
use super::mode_integrals::{LinkIntegralInput, LinkIntegrals};
use super::section::{SectionProperties, SectionShape};
use super::timoshenko::MAX_BENDING_MODES;
use super::{require_non_negative, require_positive, FlexError};
use nalgebra::{DMatrix, DVector, Matrix3, Vector3};
use std::f64::consts::FRAC_PI_2;

/// Platform and driving wheels (MODELS.md §5).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlatformParams {
    /// M_pw: mass of platform and wheels (kg).
    pub mass: f64,
    /// I_pw: yaw inertia of platform and wheels about the vertical through G (kg·m²).
    pub yaw_inertia: f64,
    /// I_w: inertia of one driving wheel about its axle (kg·m²).
    pub wheel_inertia: f64,
    /// r_a: wheel radius (m).
    pub wheel_radius: f64,
    /// b: distance from A to each wheel centre (m).
    pub half_track: f64,
    /// d: distance from A to G along x0 (m).
    pub com_offset: f64,
    /// h: height of O1 above G (m); does not enter the planar dynamics.
    pub base_height: f64,
}

impl Default for PlatformParams {
    fn default() -> Self {
        Self {
            mass: 20.0,
            yaw_inertia: 1.0,
            wheel_inertia: 0.01,
            wheel_radius: 0.10,
            half_track: 0.20,
            com_offset: 0.10,
            base_height: 0.10,
        }
    }
}

/// One link: uniform viscoelastic Timoshenko beam.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LinkParams {
    /// L (m).
    pub length: f64,
    pub section: SectionShape,
    /// E (Pa).
    pub youngs_modulus: f64,
    /// ν; G = E / (2(1 + ν)).
    pub poisson_ratio: f64,
    /// ρ (kg/m³).
    pub density: f64,
    /// γ, air damping per unit length (N·s/m²), seed eq. (44).
    pub air_damping: f64,
    /// K_v, Kelvin–Voigt coefficient (Pa·s), seed eq. (44).
    pub kelvin_voigt: f64,
    /// Numbers of assumed modes (structural).
    pub modes: ModeCounts,
}

impl LinkParams {
    /// Aluminium rod of MODELS.md §5: E = 70 GPa, ν = 0.33, ρ = 2700, r = 0.01, L = 0.5,
    /// γ = 0.025, K_v = 125.
    pub fn aluminium_rod(modes: ModeCounts) -> Self {
        Self {
            length: 0.5,
            section: SectionShape::SolidCircle { radius: 0.01 },
            youngs_modulus: 70e9,
            poisson_ratio: 0.33,
            density: 2700.0,
            air_damping: 0.025,
            kelvin_voigt: 125.0,
            modes,
        }
    }
}

/// Whole-system parameters.
#[derive(Clone, Debug, PartialEq)]
pub struct MobileManipulatorParams {
    pub platform: PlatformParams,
    pub links: Vec<LinkParams>,
    /// Point mass at the tip of the last link (kg).
    pub tip_mass: f64,
    /// g (m/s²).
    pub gravity: f64,
}

impl MobileManipulatorParams {
    /// MobileFlex2: the paper's case, 2 links with one bending mode each in the plane of
    /// its own joint (12 first-order states in the paper's count).
    pub fn mobile_flex2() -> Self {
        let m = ModeCounts {
            bending_y: 1,
            ..ModeCounts::default()
        };
        Self {
            platform: PlatformParams::default(),
            links: vec![LinkParams::aluminium_rod(m); 2],
            tip_mass: 0.2,
            gravity: 9.80665,
        }
    }

    /// MobileFlex3: 3 links, 2 bending modes per transverse direction, 1 axial, 1 torsional.
    pub fn mobile_flex3() -> Self {
        let m = ModeCounts {
            bending_y: 2,
            bending_z: 2,
            axial: 1,
            torsion: 1,
        };
        Self {
            links: vec![LinkParams::aluminium_rod(m); 3],
            ..Self::mobile_flex2()
        }
    }

    /// The same system with every link rigid (zero modes): the rigid counterpart.
    pub fn rigid_counterpart(&self) -> Self {
        let mut p = self.clone();
        for l in &mut p.links {
            l.modes = ModeCounts::rigid();
        }
        p
    }
}

/// One link of the built model.
#[derive(Clone, Debug)]
pub struct LinkModel {
    length: f64,
    section: SectionProperties,
    shear_modulus: f64,
    modes: Vec<LinkMode>,
    integrals: LinkIntegrals,
    /// Index of q_i in Θ and in the quasi-velocity vector; δ_ij follow it.
    offset: usize,
    /// Rx(α_i), the fixed part of A′_i.
    twist: Matrix3<f64>,
}

impl LinkModel {
    pub fn length(&self) -> f64 {
        self.length
    }
    pub fn section(&self) -> &SectionProperties {
        &self.section
    }
    pub fn shear_modulus(&self) -> f64 {
        self.shear_modulus
    }
    pub fn modes(&self) -> &[LinkMode] {
        &self.modes
    }
    pub fn integrals(&self) -> &LinkIntegrals {
        &self.integrals
    }
    /// Index of q_i in Θ (and of q̇_i in the quasi-velocities).
    pub fn offset(&self) -> usize {
        self.offset
    }
    /// Twist α_i of joint i about the previous tip frame's x axis (rad).
    pub fn twist(&self) -> &Matrix3<f64> {
        &self.twist
    }
}

/// Indices of the ODE state x (length `len`):
/// `[Θ = (q_1, δ_11.., q_2, δ_21.., …) | x_A, y_A, φ | θ_R, θ_L | u = (q̇_1, δ̇_11.., …, v_A, φ̇)]`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StateLayout {
    /// Number of links n.
    pub links: usize,
    /// Length of Θ (n + Σ m_i).
    pub theta: usize,
    /// Number of quasi-velocities (theta + 2).
    pub quasi: usize,
    /// Start of (x_A, y_A, φ).
    pub pose: usize,
    /// Start of (θ_R, θ_L).
    pub wheels: usize,
    /// Start of the quasi-velocities.
    pub velocities: usize,
    /// Total state length 2·theta + 7.
    pub len: usize,
}

/// Scratch of one link.
#[derive(Clone, Debug)]
struct LinkWork {
    // Configuration (Θ only).
    e_tip: Vec<Vector3<f64>>, // Jac·θ_f(L): ∂(tip-frame ang. vel.)/∂δ̇_f in frame i
    theta_tip: Vector3<f64>,
    jac: Matrix3<f64>,
    r_next: Matrix3<f64>, // frame i+1 (or the tip frame for the last link) in frame i
    p: Vector3<f64>,      // O_{i+1} − O_i in frame i
    s: Vector3<f64>,      // ∫μρ
    b9: Matrix3<f64>,     // ∫μ ρ̃ᵀρ̃ + J0
    alpha: Vec<Vector3<f64>>,
    beta: Vec<Matrix3<f64>>,
    // Velocity stage.
    omega: Vector3<f64>,
    // Backward accumulators: force Φ and moment χ (about O_i) of links i..n, frame i.
    phi: Vector3<f64>,
    chi: Vector3<f64>,
    // Per-mode generalised inertial force of the link's own field.
    q: Vec<f64>,
    // Forward kinematics (absolute, paper frame) for outputs.
    r_abs: Matrix3<f64>,
    o_abs: Vector3<f64>,
}

/// Mutable scratch of one evaluation; build it with [`MobileManipulator::workspace`].
#[derive(Clone, Debug)]
pub struct Workspace {
    links: Vec<LinkWork>,
    r01: Matrix3<f64>,
    inertia: DMatrix<f64>,
    factor: DMatrix<f64>,
    bias: DVector<f64>,
    column: DVector<f64>,
    unit: DVector<f64>,
    rhs: DVector<f64>,
}

impl Workspace {
    /// The inertia matrix I(Θ) of the last evaluation that built it.
    pub fn inertia(&self) -> &DMatrix<f64> {
        &self.inertia
    }
}

/// End-effector pose in the world frame (z up).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose {
    pub position: Vector3<f64>,
    pub rotation: Matrix3<f64>,
}

/// The built model (immutable).
#[derive(Clone, Debug)]
pub struct MobileManipulator {
    params: MobileManipulatorParams,
    links: Vec<LinkModel>,
    layout: StateLayout,
}

const X: Vector3<f64> = Vector3::new(1.0, 0.0, 0.0);
const Y: Vector3<f64> = Vector3::new(0.0, 1.0, 0.0);
const Z: Vector3<f64> = Vector3::new(0.0, 0.0, 1.0);

fn rot_x(a: f64) -> Matrix3<f64> {
    let (s, c) = a.sin_cos();
    Matrix3::new(1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c)
}

fn rot_y(a: f64) -> Matrix3<f64> {
    let (s, c) = a.sin_cos();
    Matrix3::new(c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c)
}

fn rot_z(a: f64) -> Matrix3<f64> {
    let (s, c) = a.sin_cos();
    Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0)
}

/// Paper frame → z-up world frame.
pub fn paper_to_world() -> Matrix3<f64> {
    Matrix3::new(1.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 1.0, 0.0)
}

/// Twist α_k of joint k (1-based) about the previous frame's x axis.
pub fn joint_twist(k: usize) -> f64 {
    match k {
        1 => -FRAC_PI_2,
        2 => FRAC_PI_2,
        _ => 0.0,
    }
}

/// E′ of eq. (65) and the rate matrix Jac (ω_E = Jac θ̇, frame i) of the ZYX angles.
fn tip_rotation(th: &Vector3<f64>) -> (Matrix3<f64>, Matrix3<f64>) {
    let (sx, cx) = th.x.sin_cos();
    let (sy, cy) = th.y.sin_cos();
    let (sz, cz) = th.z.sin_cos();
    let e = Matrix3::new(
        cz * cy,
        cz * sy * sx - sz * cx,
        cz * sy * cx + sz * sx,
        sz * cy,
        sz * sy * sx + cz * cx,
        sz * sy * cx - cz * sx,
        -sy,
        cy * sx,
        cy * cx,
    );
    // Columns: Rz Ry e_x, Rz e_y, e_z.
    let jac = Matrix3::new(cz * cy, -sz, 0.0, sz * cy, cz, 0.0, -sy, 0.0, 1.0);
    (e, jac)
}

/// d(Jac)/dt · θ̇ for the ZYX rate matrix.
fn tip_rate_derivative(jac: &Matrix3<f64>, thd: &Vector3<f64>) -> Vector3<f64> {
    let cx = jac.column(0).into_owned();
    let cy = jac.column(1).into_owned();
    let w_zy = Z * thd.z + cy * thd.y;
    w_zy.cross(&cx) * thd.x + Z.cross(&cy) * (thd.y * thd.z)
}

fn check_finite(name: &str, v: &[f64]) -> Result<(), FlexError> {
    match v.iter().position(|x| !x.is_finite()) {
        Some(i) => Err(FlexError::NonFinite(format!("{name}[{i}] = {}", v[i]))),
        None => Ok(()),
    }
}

fn check_len(name: &str, v: &[f64], n: usize) -> Result<(), FlexError> {
    if v.len() == n {
        Ok(())
    } else {
        Err(FlexError::Dimension(format!(
            "{name} has length {} but must have length {n}",
            v.len()
        )))
    }
}

impl MobileManipulator {
    /// Validates the parameters, computes the modes and their integrals.
    pub fn new(params: MobileManipulatorParams) -> Result<Self, FlexError> {
        let pf = &params.platform;
        require_positive("platform.mass", pf.mass)?;
        require_positive("platform.yaw_inertia", pf.yaw_inertia)?;
        require_non_negative("platform.wheel_inertia", pf.wheel_inertia)?;
        require_positive("platform.wheel_radius", pf.wheel_radius)?;
        require_positive("platform.half_track", pf.half_track)?;
        if !pf.com_offset.is_finite() {
            return Err(FlexError::InvalidParameter(format!(
                "platform.com_offset = {} must be finite",
                pf.com_offset
            )));
        }
        if !pf.base_height.is_finite() {
            return Err(FlexError::InvalidParameter(format!(
                "platform.base_height = {} must be finite",
                pf.base_height
            )));
        }
        require_non_negative("tip.mass", params.tip_mass)?;
        require_non_negative("g", params.gravity)?;
        if params.links.is_empty() {
            return Err(FlexError::InvalidParameter(
                "links: the arm must have at least one link".into(),
            ));
        }
        let n = params.links.len();
        let mut links = Vec::with_capacity(n);
        let mut offset = 0;
        for (i, lp) in params.links.iter().enumerate() {
            let name = |f: &str| format!("link[{}].{f}", i + 1);
            require_positive(&name("length"), lp.length)?;
            require_positive(&name("E"), lp.youngs_modulus)?;
            require_positive(&name("rho"), lp.density)?;
            require_non_negative(&name("gamma"), lp.air_damping)?;
            require_non_negative(&name("kv"), lp.kelvin_voigt)?;
            for (count, what) in [
                (lp.modes.bending_y, "modes.bending_y"),
                (lp.modes.bending_z, "modes.bending_z"),
            ] {
                if count > MAX_BENDING_MODES {
                    return Err(FlexError::InvalidParameter(format!(
                        "{} = {count} must be <= {MAX_BENDING_MODES}",
                        name(what)
                    )));
                }
            }
            for (count, what) in [
                (lp.modes.axial, "modes.axial"),
                (lp.modes.torsion, "modes.torsion"),
            ] {
                if count > 20 {
                    return Err(FlexError::InvalidParameter(format!(
                        "{} = {count} must be <= 20",
                        name(what)
                    )));
                }
            }
            let section = lp
                .section
                .properties(lp.poisson_ratio)
                .map_err(|e| match e {
                    FlexError::InvalidParameter(m) => {
                        FlexError::InvalidParameter(format!("link[{}]: {m}", i + 1))
                    }
                    other => other,
                })?;
            let g = lp.youngs_modulus / (2.0 * (1.0 + lp.poisson_ratio));
            let modes = link_modes(
                lp.modes,
                lp.youngs_modulus,
                g,
                lp.density,
                &section,
                lp.length,
            )?;
            let integrals = LinkIntegrals::new(&LinkIntegralInput {
                modes: &modes,
                section: &section,
                youngs_modulus: lp.youngs_modulus,
                shear_modulus: g,
                density: lp.density,
                length: lp.length,
                tip_mass: if i + 1 == n { params.tip_mass } else { 0.0 },
                air_damping: lp.air_damping,
                kelvin_voigt: lp.kelvin_voigt,
            })?;
            let m = modes.len();
            links.push(LinkModel {
                length: lp.length,
                section,
                shear_modulus: g,
                modes,
                integrals,
                offset,
                twist: rot_x(joint_twist(i + 1)),
            });
            offset += 1 + m;
        }
        let theta = offset;
        let layout = StateLayout {
            links: n,
            theta,
            quasi: theta + 2,
            pose: theta,
            wheels: theta + 3,
            velocities: theta + 5,
            len: 2 * theta + 7,
        };
        Ok(Self {
            params,
            links,
            layout,
        })
    }

    pub fn params(&self) -> &MobileManipulatorParams {
        &self.params
    }

    pub fn links(&self) -> &[LinkModel] {
        &self.links
    }

    pub fn layout(&self) -> StateLayout {
        self.layout
    }

    /// A workspace sized for this model (allocates; do it once).
    pub fn workspace(&self) -> Workspace {
        let links = self
            .links
            .iter()
            .map(|l| {
                let m = l.modes.len();
                LinkWork {
                    e_tip: vec![Vector3::zeros(); m],
                    theta_tip: Vector3::zeros(),
                    jac: Matrix3::identity(),
                    r_next: Matrix3::identity(),
                    p: Vector3::zeros(),
                    s: Vector3::zeros(),
                    b9: Matrix3::zeros(),
                    alpha: vec![Vector3::zeros(); m],
                    beta: vec![Matrix3::zeros(); m],
                    omega: Vector3::zeros(),
                    phi: Vector3::zeros(),
                    chi: Vector3::zeros(),
                    q: vec![0.0; m],
                    r_abs: Matrix3::identity(),
                    o_abs: Vector3::zeros(),
                }
            })
            .collect();
        let nq = self.layout.quasi;
        Workspace {
            links,
            r01: Matrix3::identity(),
            inertia: DMatrix::zeros(nq, nq),
            factor: DMatrix::zeros(nq, nq),
            bias: DVector::zeros(nq),
            column: DVector::zeros(nq),
            unit: DVector::zeros(nq),
            rhs: DVector::zeros(nq),
        }
    }

    /// Configuration-dependent quantities (B3 via s, B9, α, β, tip kinematics, rotations).
    fn configure(&self, ws: &mut Workspace, theta: &[f64]) {
        let n = self.links.len();
        ws.r01 = self.links[0].twist * rot_z(theta[0]);
        for i in 0..n {
            let lm = &self.links[i];
            let li = &lm.integrals;
            let m = li.m;
            let d = &theta[lm.offset + 1..lm.offset + 1 + m];
            let w = &mut ws.links[i];
            // s = ∫μρ (B3 = s̃, eq. 15), B9 (eq. 21) + J0, p, θ(L).
            let mut s = Vector3::new(li.first_moment, 0.0, 0.0);
            let mut b9 = li.c5 + li.j0;
            let mut p = Vector3::new(lm.length, 0.0, 0.0);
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
                let mut alpha = li.c8[f] + li.j_theta[f];
                for k in 0..m {
                    beta += li.c9[k * m + f] * d[k];
                    alpha += li.c4[k * m + f] * d[k];
                }
                b9 += li.c9[f * m + f] * (d[f] * d[f]);
                for k in 0..f {
                    let c = li.c9[f * m + k];
                    b9 += (c + c.transpose()) * (d[f] * d[k]);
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
            w.theta_tip = th;
            w.jac = jac;
            w.r_next = if i + 1 < n {
                let nx = &self.links[i + 1];
                e * nx.twist * rot_z(theta[nx.offset])
            } else {
                e
            };
        }
    }

    /// Velocity-dependent and gravity terms of ∂S/∂u̇ (u̇ = 0), plus K δ + D δ̇ (eqs. 57–62
    /// velocity parts, 90–102 recursion). Result in `out` (length `quasi`).
    fn bias_terms(&self, ws: &mut Workspace, theta: &[f64], u: &[f64], out: &mut DVector<f64>) {
        let n = self.links.len();
        let pf = &self.params.platform;
        let nt = self.layout.theta;
        let (va, phid) = (u[nt], u[nt + 1]);
        let d = pf.com_offset;
        // Base: ω0 = φ̇ y0, velocity part of a_O1 (eq. 60) with gravity g y0.
        let omega0 = Y * phid;
        let a0 = X * (-d * phid * phid) + Y * self.params.gravity - Z * (va * phid);
        let rt = ws.r01.transpose();
        let mut qd = u[0];
        let mut omega_in = rt * omega0;
        let mut omega = omega_in + Z * qd;
        let mut wdot = omega_in.cross(&Z) * qd;
        let mut acc = rt * a0;
        for i in 0..n {
            let lm = &self.links[i];
            let li = &lm.integrals;
            let m = li.m;
            let dd = &u[lm.offset + 1..lm.offset + 1 + m];
            let w = &mut ws.links[i];
            w.omega = omega;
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
            // S_i (eq. 91) and T_i (eq. 92) with the rotary-inertia gyroscopic term.
            let f_v = acc * li.mass
                + wdot.cross(&w.s)
                + omega.cross(&omega.cross(&w.s))
                + omega.cross(&s_dot) * 2.0;
            let n_v = w.s.cross(&acc)
                + w.b9 * wdot
                + omega.cross(&(w.b9 * omega))
                + b8w * 2.0
                + omega.cross(&jthd);
            // Q_jf velocity part (eq. 97 without K and D).
            for f in 0..m {
                let mut c4sum = Vector3::zeros();
                for k in 0..m {
                    c4sum += li.c4[k * m + f] * dd[k];
                }
                w.q[f] = li.c1[f].dot(&acc) + w.alpha[f].dot(&wdot)
                    - omega.dot(&(w.beta[f] * omega))
                    + 2.0 * omega.dot(&c4sum);
            }
            w.phi = f_v;
            w.chi = n_v;
            // Propagate to the next joint (eqs. 59–62, velocity parts).
            if i + 1 < n {
                let p = w.p;
                let acc_tip = acc
                    + wdot.cross(&p)
                    + omega.cross(&omega.cross(&p))
                    + omega.cross(&p_dot) * 2.0;
                let omega_hat = omega + omega_e;
                let wdot_hat = wdot + tip_rate_derivative(&w.jac, &thd) + omega.cross(&omega_e);
                let r = w.r_next.transpose();
                qd = u[self.links[i + 1].offset];
                omega_in = r * omega_hat;
                omega = omega_in + Z * qd;
                wdot = r * wdot_hat + omega_in.cross(&Z) * qd;
                acc = r * acc_tip;
            }
        }
        self.backward(ws, out);
        // Platform's own terms (eqs. 37–38 velocity parts), K δ + D δ̇ (eqs. 43, 48).
        out[nt] -= pf.mass * d * phid * phid;
        out[nt + 1] += pf.mass * d * va * phid;
        for lm in &self.links {
            let li = &lm.integrals;
            let o = lm.offset + 1;
            for f in 0..li.m {
                let mut kd = 0.0;
                for k in 0..li.m {
                    kd += li.stiffness[(f, k)] * theta[o + k] + li.damping[(f, k)] * u[o + k];
                }
                out[o + f] += kd;
            }
        }
    }

    /// Quasi-acceleration part of ∂S/∂u̇ at zero velocity, no gravity: I(Θ) u̇. Coordinates
    /// of links before `first_link` must have zero u̇ (they are skipped in the forward pass).
    fn acceleration_terms(
        &self,
        ws: &mut Workspace,
        theta: &[f64],
        udot: &DVector<f64>,
        first_link: usize,
        out: &mut DVector<f64>,
    ) {
        let n = self.links.len();
        let pf = &self.params.platform;
        let nt = self.layout.theta;
        let (vad, phidd) = (udot[nt], udot[nt + 1]);
        let d = pf.com_offset;
        let mut wdot;
        let mut acc;
        if first_link == 0 {
            let rt = ws.r01.transpose();
            wdot = rt * (Y * phidd) + Z * udot[0];
            acc = rt * (X * vad - Z * (d * phidd));
        } else {
            wdot = Z * udot[self.links[first_link].offset];
            acc = Vector3::zeros();
        }
        for i in 0..n {
            let w = &mut ws.links[i];
            if i < first_link {
                w.phi = Vector3::zeros();
                w.chi = Vector3::zeros();
                w.q.iter_mut().for_each(|q| *q = 0.0);
                continue;
            }
            let lm = &self.links[i];
            let li = &lm.integrals;
            let m = li.m;
            let dd = &udot.as_slice()[lm.offset + 1..lm.offset + 1 + m];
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
                let mut mq = 0.0;
                for k in 0..m {
                    mq += (li.c3[(f, k)] + li.c7[(f, k)]) * dd[k];
                }
                w.q[f] = li.c1[f].dot(&acc) + w.alpha[f].dot(&wdot) + mq;
            }
            if i + 1 < n {
                let r = w.r_next.transpose();
                let acc_tip = acc + wdot.cross(&w.p) + p_dd;
                wdot = r * (wdot + wdot_e) + Z * udot[self.links[i + 1].offset];
                acc = r * acc_tip;
            }
        }
        let _ = theta;
        self.backward(ws, out);
        let (mw, iw, ra, b) = (pf.mass, pf.wheel_inertia, pf.wheel_radius, pf.half_track);
        out[nt] += (mw + 2.0 * iw / (ra * ra)) * vad;
        out[nt + 1] += (mw * d * d + pf.yaw_inertia + 2.0 * iw * b * b / (ra * ra)) * phidd;
    }

    /// Backward recursion (eqs. 93–95, 98, 100, 102): accumulates Φ and χ from the tip and
    /// projects on every quasi-velocity. Expects each link's own F in `phi`, N in `chi`, and
    /// own-mode forces in `q`.
    fn backward(&self, ws: &mut Workspace, out: &mut DVector<f64>) {
        let n = self.links.len();
        let nt = self.layout.theta;
        let mut phi_next = Vector3::zeros(); // R Φ_{i+1} in frame i
        let mut chi_next = Vector3::zeros(); // R χ_{i+1} in frame i (about O_{i+1})
        for i in (0..n).rev() {
            let lm = &self.links[i];
            let w = &mut ws.links[i];
            for f in 0..lm.integrals.m {
                out[lm.offset + 1 + f] =
                    w.q[f] + lm.integrals.tip_r[f].dot(&phi_next) + w.e_tip[f].dot(&chi_next);
            }
            w.phi += phi_next;
            w.chi += chi_next + w.p.cross(&phi_next);
            out[lm.offset] = w.chi.z;
            if i > 0 {
                let r = ws.links[i - 1].r_next;
                phi_next = r * ws.links[i].phi;
                chi_next = r * ws.links[i].chi;
            }
        }
        let phi0 = ws.r01 * ws.links[0].phi;
        let chi0 = ws.r01 * ws.links[0].chi;
        let d = self.params.platform.com_offset;
        out[nt] = X.dot(&phi0);
        out[nt + 1] = Y.dot(&chi0) - d * Z.dot(&phi0);
    }

    fn check_theta_u(&self, theta: &[f64], u: &[f64]) -> Result<(), FlexError> {
        check_len("theta", theta, self.layout.theta)?;
        check_len("u", u, self.layout.quasi)?;
        check_finite("theta", theta)?;
        check_finite("u", u)
    }

    /// Builds I(Θ) into the workspace column by column (unit quasi-accelerations through
    /// the acceleration recursion; symmetric by construction up to round-off).
    fn build_inertia(&self, ws: &mut Workspace, theta: &[f64]) {
        let nq = self.layout.quasi;
        let nt = self.layout.theta;
        let mut unit = std::mem::replace(&mut ws.unit, DVector::zeros(0));
        let mut col = std::mem::replace(&mut ws.column, DVector::zeros(0));
        unit.fill(0.0);
        let mut link_of = 0;
        for k in 0..nq {
            if k < nt {
                while link_of + 1 < self.links.len() && self.links[link_of + 1].offset <= k {
                    link_of += 1;
                }
            }
            let first = if k < nt { link_of } else { 0 };
            unit[k] = 1.0;
            self.acceleration_terms(ws, theta, &unit, first, &mut col);
            unit[k] = 0.0;
            ws.inertia.set_column(k, &col);
        }
        // Average the two triangles: the exact matrix is symmetric.
        for r in 0..nq {
            for c in 0..r {
                let a = 0.5 * (ws.inertia[(r, c)] + ws.inertia[(c, r)]);
                ws.inertia[(r, c)] = a;
                ws.inertia[(c, r)] = a;
            }
        }
        ws.unit = unit;
        ws.column = col;
    }

    /// Inertia matrix I(Θ) of eq. (54) (quasi-velocity order of eq. 55).
    pub fn inertia_matrix<'w>(
        &self,
        ws: &'w mut Workspace,
        theta: &[f64],
    ) -> Result<&'w DMatrix<f64>, FlexError> {
        check_len("theta", theta, self.layout.theta)?;
        check_finite("theta", theta)?;
        self.configure(ws, theta);
        self.build_inertia(ws, theta);
        Ok(&ws.inertia)
    }

    /// Generalised forces of the inputs (eq. 49): τ_i on q_i, (τR+τL)/r_a on v_A,
    /// b(τR−τL)/r_a on φ, 0 on the modes.
    pub fn input_forces(
        &self,
        tau_joints: &[f64],
        tau_r: f64,
        tau_l: f64,
        out: &mut [f64],
    ) -> Result<(), FlexError> {
        check_len("tau_joints", tau_joints, self.links.len())?;
        check_len("out", out, self.layout.quasi)?;
        check_finite("tau_joints", tau_joints)?;
        check_finite("tau_r, tau_l", &[tau_r, tau_l])?;
        out.iter_mut().for_each(|v| *v = 0.0);
        for (lm, t) in self.links.iter().zip(tau_joints) {
            out[lm.offset] = *t;
        }
        let pf = &self.params.platform;
        let nt = self.layout.theta;
        out[nt] = (tau_r + tau_l) / pf.wheel_radius;
        out[nt + 1] = pf.half_track * (tau_r - tau_l) / pf.wheel_radius;
        Ok(())
    }

    /// Inverse dynamics, Gibbs–Appell form (eqs. 50–53): ∂S/∂u̇ + ∂D/∂u + ∂V/∂Θ (gravity in
    /// S through the base acceleration g·y0) for given Θ, u, u̇. Equals
    /// [`Self::input_forces`] along a motion of the system.
    pub fn inverse_dynamics(
        &self,
        ws: &mut Workspace,
        theta: &[f64],
        u: &[f64],
        udot: &[f64],
        out: &mut [f64],
    ) -> Result<(), FlexError> {
        self.check_theta_u(theta, u)?;
        check_len("udot", udot, self.layout.quasi)?;
        check_len("out", out, self.layout.quasi)?;
        check_finite("udot", udot)?;
        self.configure(ws, theta);
        let mut bias = std::mem::replace(&mut ws.bias, DVector::zeros(0));
        let mut col = std::mem::replace(&mut ws.column, DVector::zeros(0));
        let mut unit = std::mem::replace(&mut ws.unit, DVector::zeros(0));
        self.bias_terms(ws, theta, u, &mut bias);
        unit.copy_from_slice(udot);
        self.acceleration_terms(ws, theta, &unit, 0, &mut col);
        for (k, o) in out.iter_mut().enumerate() {
            *o = bias[k] + col[k];
        }
        ws.bias = bias;
        ws.column = col;
        ws.unit = unit;
        Ok(())
    }

    /// Forward dynamics: solves I(Θ) u̇ = Re (eqs. 54–56, 90–102) for the quasi-accelerations.
    #[allow(clippy::too_many_arguments)] // same inputs as `derivatives`, split state
    pub fn quasi_accelerations(
        &self,
        ws: &mut Workspace,
        theta: &[f64],
        u: &[f64],
        tau_joints: &[f64],
        tau_r: f64,
        tau_l: f64,
        udot: &mut [f64],
    ) -> Result<(), FlexError> {
        self.check_theta_u(theta, u)?;
        check_len("udot", udot, self.layout.quasi)?;
        let mut rhs = std::mem::replace(&mut ws.rhs, DVector::zeros(0));
        let res = self.input_forces(tau_joints, tau_r, tau_l, rhs.as_mut_slice());
        if let Err(e) = res {
            ws.rhs = rhs;
            return Err(e);
        }
        self.configure(ws, theta);
        let mut bias = std::mem::replace(&mut ws.bias, DVector::zeros(0));
        self.bias_terms(ws, theta, u, &mut bias);
        rhs -= &bias;
        ws.bias = bias;
        self.build_inertia(ws, theta);
        ws.factor.copy_from(&ws.inertia);
        let res = cholesky_solve_in_place(&mut ws.factor, &mut rhs);
        udot.copy_from_slice(rhs.as_slice());
        ws.rhs = rhs;
        res?;
        check_finite("quasi-accelerations", udot)
    }

    /// Time derivative of the ODE state (layout [`StateLayout`]).
    pub fn derivatives(
        &self,
        ws: &mut Workspace,
        x: &[f64],
        tau_joints: &[f64],
        tau_r: f64,
        tau_l: f64,
        dx: &mut [f64],
    ) -> Result<(), FlexError> {
        let l = self.layout;
        check_len("x", x, l.len)?;
        check_len("dx", dx, l.len)?;
        check_finite("x", x)?;
        let theta = &x[..l.theta];
        let u = &x[l.velocities..];
        let (va, phi, phid) = (u[l.theta], x[l.pose + 2], u[l.theta + 1]);
        let pf = &self.params.platform;
        dx[..l.theta].copy_from_slice(&u[..l.theta]);
        dx[l.pose] = va * phi.cos();
        dx[l.pose + 1] = va * phi.sin();
        dx[l.pose + 2] = phid;
        dx[l.wheels] = (va + pf.half_track * phid) / pf.wheel_radius;
        dx[l.wheels + 1] = (va - pf.half_track * phid) / pf.wheel_radius;
        let (_, udot) = dx.split_at_mut(l.velocities);
        self.quasi_accelerations(ws, theta, u, tau_joints, tau_r, tau_l, udot)
    }

    /// Kinetic energy T (J), directly from the link velocities (not from I(Θ)).
    pub fn kinetic_energy(
        &self,
        ws: &mut Workspace,
        theta: &[f64],
        u: &[f64],
    ) -> Result<f64, FlexError> {
        self.check_theta_u(theta, u)?;
        self.configure(ws, theta);
        let pf = &self.params.platform;
        let nt = self.layout.theta;
        let (va, phid) = (u[nt], u[nt + 1]);
        let (wr, wl) = (
            (va + pf.half_track * phid) / pf.wheel_radius,
            (va - pf.half_track * phid) / pf.wheel_radius,
        );
        let mut t = 0.5 * pf.mass * (va * va + pf.com_offset.powi(2) * phid * phid)
            + 0.5 * pf.yaw_inertia * phid * phid
            + 0.5 * pf.wheel_inertia * (wr * wr + wl * wl);
        let rt = ws.r01.transpose();
        let omega_in = rt * (Y * phid);
        let mut omega = omega_in + Z * u[0];
        let mut v = rt * (X * va - Z * (pf.com_offset * phid));
        let n = self.links.len();
        for i in 0..n {
            let lm = &self.links[i];
            let li = &lm.integrals;
            let m = li.m;
            let dd = &u[lm.offset + 1..lm.offset + 1 + m];
            let w = &ws.links[i];
            let mut s_dot = Vector3::zeros();
            let mut p_dot = Vector3::zeros();
            let mut omega_e = Vector3::zeros();
            let mut wa = 0.0;
            let mut qq = 0.0;
            for k in 0..m {
                s_dot += li.c1[k] * dd[k];
                p_dot += li.tip_r[k] * dd[k];
                omega_e += w.e_tip[k] * dd[k];
                wa += omega.dot(&w.alpha[k]) * dd[k];
                for j in 0..m {
                    qq += dd[k] * dd[j] * (li.c3[(k, j)] + li.c7[(k, j)]);
                }
            }
            t += 0.5 * li.mass * v.norm_squared()
                + v.dot(&(omega.cross(&w.s) + s_dot))
                + 0.5 * omega.dot(&(w.b9 * omega))
                + wa
                + 0.5 * qq;
            if i + 1 < n {
                let r = w.r_next.transpose();
                let v_tip = v + omega.cross(&w.p) + p_dot;
                let om_in = r * (omega + omega_e);
                omega = om_in + Z * u[self.links[i + 1].offset];
                v = r * v_tip;
            }
        }
        Ok(t)
    }

    /// Potential energy V (J): gravity of the links and tip mass (reference: A on the
    /// ground, Y = 0) plus strain ½ Σ δᵀKδ. The platform's own gravity is constant and left
    /// out.
    pub fn potential_energy(&self, ws: &mut Workspace, theta: &[f64]) -> Result<f64, FlexError> {
        check_len("theta", theta, self.layout.theta)?;
        check_finite("theta", theta)?;
        self.configure(ws, theta);
        self.forward_positions(ws, 0.0, 0.0, 0.0, theta);
        let g = self.params.gravity;
        let mut v = 0.0;
        for (lm, w) in self.links.iter().zip(&ws.links) {
            let li = &lm.integrals;
            v += g * (li.mass * w.o_abs.y + (w.r_abs * w.s).y);
            let o = lm.offset + 1;
            for j in 0..li.m {
                for k in 0..li.m {
                    v += 0.5 * theta[o + j] * li.stiffness[(j, k)] * theta[o + k];
                }
            }
        }
        Ok(v)
    }

    /// Dissipation power 2D = Σ δ̇ᵀ D δ̇ (W).
    pub fn dissipation_power(&self, u: &[f64]) -> Result<f64, FlexError> {
        check_len("u", u, self.layout.quasi)?;
        let mut p = 0.0;
        for lm in &self.links {
            let li = &lm.integrals;
            let o = lm.offset + 1;
            for j in 0..li.m {
                for k in 0..li.m {
                    p += u[o + j] * li.damping[(j, k)] * u[o + k];
                }
            }
        }
        Ok(p)
    }

    /// Absolute frames (paper inertial frame) of every link for a platform at (x_A, y_A, φ)
    /// (world coordinates of A). Needs `configure` first.
    fn forward_positions(&self, ws: &mut Workspace, xa: f64, ya: f64, phi: f64, theta: &[f64]) {
        let _ = theta;
        let pf = &self.params.platform;
        let r0 = rot_y(phi);
        let a = Vector3::new(xa, 0.0, -ya);
        let mut o = a + r0 * (X * pf.com_offset + Y * pf.base_height);
        let mut r = r0 * ws.r01;
        for w in ws.links.iter_mut() {
            w.r_abs = r;
            w.o_abs = o;
            o += r * w.p;
            r *= w.r_next;
        }
    }

    /// End-effector pose (tip frame of the last link, deflection included) in the world
    /// frame, from the full state x.
    pub fn end_effector_pose(&self, ws: &mut Workspace, x: &[f64]) -> Result<Pose, FlexError> {
        let l = self.layout;
        check_len("x", x, l.len)?;
        check_finite("x", x)?;
        let theta = &x[..l.theta];
        self.configure(ws, theta);
        self.forward_positions(ws, x[l.pose], x[l.pose + 1], x[l.pose + 2], theta);
        let last = &ws.links[self.links.len() - 1];
        let p = paper_to_world();
        Ok(Pose {
            position: p * (last.o_abs + last.r_abs * last.p),
            rotation: p * last.r_abs * last.r_next,
        })
    }

    /// End-effector position of the rigid counterpart (same q and platform pose, all δ = 0).
    pub fn rigid_end_effector_position(
        &self,
        ws: &mut Workspace,
        x: &[f64],
    ) -> Result<Vector3<f64>, FlexError> {
        let l = self.layout;
        check_len("x", x, l.len)?;
        // Zero the modal coordinates in a copy of Θ held in the workspace's rhs buffer.
        let mut buf = std::mem::replace(&mut ws.rhs, DVector::zeros(0));
        buf.fill(0.0);
        for lm in &self.links {
            buf[lm.offset] = x[lm.offset];
        }
        check_finite("x", x)?;
        self.configure(ws, &buf.as_slice()[..l.theta]);
        self.forward_positions(ws, x[l.pose], x[l.pose + 1], x[l.pose + 2], &[]);
        ws.rhs = buf;
        let last = &ws.links[self.links.len() - 1];
        Ok(paper_to_world() * (last.o_abs + last.r_abs * last.p))
    }

    /// World velocity of point A from the state (for the no-side-slip check).
    pub fn platform_velocity(&self, x: &[f64]) -> Result<Vector3<f64>, FlexError> {
        let l = self.layout;
        check_len("x", x, l.len)?;
        let (va, phi) = (x[l.velocities + l.theta], x[l.pose + 2]);
        Ok(Vector3::new(va * phi.cos(), va * phi.sin(), 0.0))
    }
}

/// In-place Cholesky factorisation A = LLᵀ (lower triangle) and solve A x = b (x in b).
fn cholesky_solve_in_place(a: &mut DMatrix<f64>, b: &mut DVector<f64>) -> Result<(), FlexError> {
    let n = a.nrows();
    let scale = (0..n).map(|i| a[(i, i)].abs()).fold(0.0, f64::max);
    for j in 0..n {
        let mut d = a[(j, j)];
        for k in 0..j {
            d -= a[(j, k)] * a[(j, k)];
        }
        // Also rejects NaN pivots.
        if d.is_nan() || d <= 1e-14 * scale {
            return Err(FlexError::SingularInertia(format!(
                "pivot {j} = {d:e} (scale {scale:e}) is not positive"
            )));
        }
        let ljj = d.sqrt();
        a[(j, j)] = ljj;
        for i in (j + 1)..n {
            let mut s = a[(i, j)];
            for k in 0..j {
                s -= a[(i, k)] * a[(j, k)];
            }
            a[(i, j)] = s / ljj;
        }
    }
    for i in 0..n {
        let mut s = b[i];
        for k in 0..i {
            s -= a[(i, k)] * b[k];
        }
        b[i] = s / a[(i, i)];
    }
    for i in (0..n).rev() {
        let mut s = b[i];
        for k in (i + 1)..n {
            s -= a[(k, i)] * b[k];
        }
        b[i] = s / a[(i, i)];
    }
    Ok(())
}
