//! n viscoelastic Timoshenko links on a differential-drive platform: the Gibbs–Appell
//! equations in quasi-velocities (Korayem & Shafei, eqs. 6–9, 34–65, 90–102).
//!
//! # Frames (the paper's, kept inside)
//! Frame 0 is fixed to the platform: x0 forward (heading), y0 vertical up, z0 = x0 × y0
//! (to the platform's right). Point A is the mid-point of the driving-wheel axle, G (centre of
//! mass of platform + wheels) lies at d·x0 from A, the arm base O1 at height h above G. The
//! right wheel is at +b·z0, the left at −b·z0. Yaw φ turns about y0 (positive to the left).
//! Gravity enters as the fictitious upward acceleration g·y0 of the base (Korayem & Shafei, eq. 60).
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
//! frame i. Korayem & Shafei keep only ½θ̇ᵀJθ̇ (C7); keeping the whole ½(ω+θ̇)ᵀJ(ω+θ̇) gives the
//! rigid limit the full rod inertia and costs two integrals (J0, Jθ). The tip-frame angular
//! velocity is the exact one of E′ (ω_E = Jac(θ) θ̇ with Jac the ZYX rate matrix), not the
//! linearised θ̇ that eq. (61) writes: with the exact E′ of eq. (65) only this keeps the
//! kinematics consistent (the Lagrange and energy tests need it).
//! Strain: V_e = ½Σ δᵢᵀ K_i δᵢ (eq. 40–41). Dissipation: D = ½Σ δ̇ᵢᵀ D_i δ̇ᵢ (eq. 45–46):
//! air damping γ on the transverse velocities and Kelvin–Voigt K_v on the rates of the
//! second derivatives of the transverse deflections (I_z ∂³v/∂η²∂t, I_y ∂³w/∂η²∂t), exactly
//! as eq. (44). Korayem & Shafei have bending modes only; on the axial and torsional modes we apply
//! the same material law (σ = Eε + K_v ε̇, one retardation time K_v/E): A (∂²u/∂η∂t)² and
//! (G/E) J (∂²θx/∂η∂t)², so that every strain of a viscoelastic link is damped.

// Numeric kernels index several parallel arrays with the same mode index.
#![allow(clippy::needless_range_loop)]

pub use super::gibbs_appell::Workspace;
use super::gibbs_appell::{
    cholesky_factor_in_place, cholesky_solve_reciprocal_from, Kernel, KernelLink, KernelScalar,
};
pub use super::link_modes::BendingBasis;
pub use super::link_modes::ModeCounts;
use super::link_modes::{link_modes_held, loaded_ends, LinkMode};
use super::mode_integrals::{LinkIntegralInput, LinkIntegrals};
use super::section::{SectionProperties, SectionShape};
use super::timoshenko::MAX_BENDING_MODES;
use super::{require_non_negative, require_positive, FlexError};
use nalgebra::{DMatrix, DVector, Matrix3, RealField, Vector3};
use num_dual::Dual64;
use std::f64::consts::FRAC_PI_2;

/// Platform and driving wheels (doc/models.md §5).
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
    /// γ, air damping per unit length (N·s/m²), Korayem & Shafei, eq. (44).
    pub air_damping: f64,
    /// K_v, Kelvin–Voigt coefficient (Pa·s), Korayem & Shafei, eq. (44).
    pub kelvin_voigt: f64,
    /// Numbers of assumed modes (structural).
    pub modes: ModeCounts,
    /// J_a, the reflected rotor inertia of the link's joint motor (kg·m²): ½J_a q̇_i² on
    /// the joint's diagonal of I(Θ) (the rotor turns with the joint rate); 0 in the paper.
    pub armature: f64,
}

impl LinkParams {
    /// Aluminium rod of doc/models.md §5: E = 70 GPa, ν = 0.33, ρ = 2700, r = 0.01, L = 0.5,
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
            armature: 0.0,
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
    /// The links' bending mode shapes (the paper's clamped-free ones by default).
    pub basis: BendingBasis,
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
            basis: BendingBasis::Paper,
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

/// One link as drawn by [`MobileManipulator::deflected_links`] (world frame, z up).
#[derive(Clone, Debug, PartialEq)]
pub struct DeflectedLink {
    /// Centre line from the joint to the tip.
    pub points: Vec<Vector3<f64>>,
    /// Axis of the joint at the link's start.
    pub joint_axis: Vector3<f64>,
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
    kernel: Kernel<f64>,
    /// The same constants in dual numbers (zero ε): the directional derivatives.
    dual: Kernel<Dual64>,
}

/// The scalars the whole model runs on, through the same generic code (monomorphised, so
/// the f64 path is the one it always was): f64, and forward-mode dual numbers for the exact
/// directional derivatives of the FMUs (`fmi2GetDirectionalDerivative`).
pub trait FlexScalar: KernelScalar + RealField {
    /// The recursion's constants in this scalar.
    fn kernel(mm: &MobileManipulator) -> &Kernel<Self>;
    /// The value (the real part of a dual number): for the checks that choose a branch.
    fn value(self) -> f64;
}

impl FlexScalar for f64 {
    #[inline(always)]
    fn kernel(mm: &MobileManipulator) -> &Kernel<f64> {
        &mm.kernel
    }
    #[inline(always)]
    fn value(self) -> f64 {
        self
    }
}

impl FlexScalar for Dual64 {
    #[inline(always)]
    fn kernel(mm: &MobileManipulator) -> &Kernel<Dual64> {
        &mm.dual
    }
    #[inline(always)]
    fn value(self) -> f64 {
        self.re
    }
}

/// An f64 constant as T (exact for f64, zero ε for a dual number).
#[inline(always)]
pub(crate) fn cst<T: FlexScalar>(v: f64) -> T {
    <T as KernelScalar>::from_f64(v)
}

fn axis<T: FlexScalar>(v: &Vector3<f64>) -> Vector3<T> {
    v.map(cst::<T>)
}

fn rot_y_in<T: FlexScalar>(a: T) -> Matrix3<T> {
    let (s, c) = KernelScalar::sin_cos(a);
    let (z, o) = (T::zero(), T::one());
    Matrix3::new(c, z, s, z, o, z, -s, z, c)
}

pub(crate) const X: Vector3<f64> = Vector3::new(1.0, 0.0, 0.0);
pub(crate) const Y: Vector3<f64> = Vector3::new(0.0, 1.0, 0.0);
pub(crate) const Z: Vector3<f64> = Vector3::new(0.0, 0.0, 1.0);

pub(crate) fn rot_x(a: f64) -> Matrix3<f64> {
    let (s, c) = a.sin_cos();
    Matrix3::new(1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c)
}

pub(crate) fn rot_y(a: f64) -> Matrix3<f64> {
    let (s, c) = a.sin_cos();
    Matrix3::new(c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c)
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

/// Every value (real part) finite, or an error naming the first that is not.
pub(crate) fn check_finite<T: FlexScalar>(name: &str, v: &[T]) -> Result<(), FlexError> {
    match v.iter().position(|x| !x.value().is_finite()) {
        Some(i) => Err(FlexError::NonFinite(format!(
            "{name}[{i}] = {}",
            v[i].value()
        ))),
        None => Ok(()),
    }
}

fn check_len<T>(name: &str, v: &[T], n: usize) -> Result<(), FlexError> {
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
            require_non_negative(&format!("joint[{}].armature", i + 1), lp.armature)?;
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
            let ends = match params.basis {
                BendingBasis::Paper => None,
                BendingBasis::Loaded => Some(loaded_ends(&params, i)?),
            };
            let modes = link_modes_held(
                lp.modes,
                lp.youngs_modulus,
                g,
                lp.density,
                &section,
                lp.length,
                ends.as_ref(),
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
        let kernel = Kernel {
            links: links
                .iter()
                .zip(&params.links)
                .map(|(l, lp)| {
                    let li = &l.integrals;
                    KernelLink {
                        m: li.m,
                        offset: l.offset,
                        length: l.length,
                        mass: li.mass,
                        first_moment: li.first_moment,
                        c1: li.c1.clone(),
                        modal_mass: &li.c3 + &li.c7,
                        c4: li.c4.clone(),
                        c5j0: li.c5 + li.j0,
                        c6: li.c6.clone(),
                        c8j: li.c8.iter().zip(&li.j_theta).map(|(a, b)| a + b).collect(),
                        c9: li.c9.clone(),
                        j_theta: li.j_theta.clone(),
                        stiffness: li.stiffness.clone(),
                        damping: li.damping.clone(),
                        tip_r: li.tip_r.clone(),
                        tip_theta: li.tip_theta.clone(),
                        twist: l.twist,
                        armature: (lp.armature != 0.0).then_some(lp.armature),
                    }
                })
                .collect(),
            theta_len: theta,
            platform_mass: pf.mass,
            com_offset: pf.com_offset,
            translational_inertia: pf.mass + 2.0 * pf.wheel_inertia / pf.wheel_radius.powi(2),
            yaw_inertia_total: pf.mass * pf.com_offset.powi(2)
                + pf.yaw_inertia
                + 2.0 * pf.wheel_inertia * pf.half_track.powi(2) / pf.wheel_radius.powi(2),
            gravity: params.gravity,
        };
        Ok(Self {
            params,
            links,
            layout,
            dual: kernel.convert(),
            kernel,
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
        self.kernel.workspace()
    }

    /// A workspace in another scalar (dual numbers for the directional derivatives).
    pub fn workspace_in<T: FlexScalar>(&self) -> Workspace<T> {
        T::kernel(self).workspace()
    }

    /// The recursion's constants (f64), e.g. to convert to another scalar type.
    pub(crate) fn kernel(&self) -> &Kernel<f64> {
        &self.kernel
    }

    fn check_theta_u(&self, theta: &[f64], u: &[f64]) -> Result<(), FlexError> {
        check_len("theta", theta, self.layout.theta)?;
        check_len("u", u, self.layout.quasi)?;
        check_finite("theta", theta)?;
        check_finite("u", u)
    }

    /// Inertia matrix I(Θ) of eq. (54) (quasi-velocity order of eq. 55).
    pub fn inertia_matrix<'w>(
        &self,
        ws: &'w mut Workspace,
        theta: &[f64],
    ) -> Result<&'w DMatrix<f64>, FlexError> {
        check_len("theta", theta, self.layout.theta)?;
        check_finite("theta", theta)?;
        self.kernel.configure(ws, theta);
        self.kernel.build_inertia(ws);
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
        self.input_forces_in(tau_joints, tau_r, tau_l, out);
        Ok(())
    }

    /// [`Self::input_forces`] in any scalar, lengths and values unchecked.
    pub(crate) fn input_forces_in<T: FlexScalar>(
        &self,
        tau_joints: &[T],
        tau_r: T,
        tau_l: T,
        out: &mut [T],
    ) {
        out.iter_mut().for_each(|v| *v = T::zero());
        for (lm, t) in self.links.iter().zip(tau_joints) {
            out[lm.offset] = *t;
        }
        let pf = &self.params.platform;
        let nt = self.layout.theta;
        out[nt] = (tau_r + tau_l) / cst(pf.wheel_radius);
        out[nt + 1] = cst::<T>(pf.half_track) * (tau_r - tau_l) / cst(pf.wheel_radius);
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
        self.kernel.inverse_dynamics(ws, theta, u, udot, out);
        check_finite("inverse dynamics", out)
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
        check_len("tau_joints", tau_joints, self.links.len())?;
        check_finite("tau_joints", tau_joints)?;
        check_finite("tau_r, tau_l", &[tau_r, tau_l])?;
        self.quasi_accelerations_in(ws, theta, u, tau_joints, tau_r, tau_l, udot)?;
        check_finite("quasi-accelerations", udot)
    }

    /// [`Self::quasi_accelerations`] in any scalar, lengths and values unchecked.
    #[allow(clippy::too_many_arguments)] // same inputs as `derivatives`, split state
    pub(crate) fn quasi_accelerations_in<T: FlexScalar>(
        &self,
        ws: &mut Workspace<T>,
        theta: &[T],
        u: &[T],
        tau_joints: &[T],
        tau_r: T,
        tau_l: T,
        udot: &mut [T],
    ) -> Result<(), FlexError> {
        // The generalised input forces go through udot, then the kernel overwrites it.
        self.input_forces_in(tau_joints, tau_r, tau_l, udot);
        let mut q_in = std::mem::replace(&mut ws.input, DVector::zeros(0));
        q_in.copy_from_slice(udot);
        let res = T::kernel(self).forward_dynamics(ws, theta, u, q_in.as_slice(), udot);
        ws.input = q_in;
        res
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
        self.derivatives_checked(ws, x, tau_joints, tau_r, tau_l, dx)
    }

    /// [`Self::derivatives`] in any scalar, with its checks (on the values).
    pub(crate) fn derivatives_checked<T: FlexScalar>(
        &self,
        ws: &mut Workspace<T>,
        x: &[T],
        tau_joints: &[T],
        tau_r: T,
        tau_l: T,
        dx: &mut [T],
    ) -> Result<(), FlexError> {
        let l = self.layout;
        check_len("x", x, l.len)?;
        check_len("dx", dx, l.len)?;
        check_finite("x", x)?;
        check_len("tau_joints", tau_joints, self.links.len())?;
        check_finite("tau_joints", tau_joints)?;
        check_finite("tau_r, tau_l", &[tau_r, tau_l])?;
        self.derivatives_in(ws, x, tau_joints, tau_r, tau_l, dx)?;
        check_finite("quasi-accelerations", &dx[l.velocities..])
    }

    /// [`Self::derivatives`] in any scalar, lengths and values unchecked.
    pub(crate) fn derivatives_in<T: FlexScalar>(
        &self,
        ws: &mut Workspace<T>,
        x: &[T],
        tau_joints: &[T],
        tau_r: T,
        tau_l: T,
        dx: &mut [T],
    ) -> Result<(), FlexError> {
        let l = self.layout;
        self.position_rates(x, dx);
        let theta = &x[..l.theta];
        let u = &x[l.velocities..];
        let (_, udot) = dx.split_at_mut(l.velocities);
        self.quasi_accelerations_in(ws, theta, u, tau_joints, tau_r, tau_l, udot)
    }

    /// The kinematic part of the state derivative: Θ' = u_Θ, the platform pose from (v_A, φ̇)
    /// and φ, the wheel angles from (v_A, φ̇) (lengths checked by the caller).
    pub(crate) fn position_rates<T: FlexScalar>(&self, x: &[T], dx: &mut [T]) {
        let l = self.layout;
        let u = &x[l.velocities..];
        let (va, phi, phid) = (u[l.theta], x[l.pose + 2], u[l.theta + 1]);
        let pf = &self.params.platform;
        let (b, r) = (cst::<T>(pf.half_track), cst::<T>(pf.wheel_radius));
        let (sin, cos) = KernelScalar::sin_cos(phi);
        dx[..l.theta].copy_from_slice(&u[..l.theta]);
        dx[l.pose] = va * cos;
        dx[l.pose + 1] = va * sin;
        dx[l.pose + 2] = phid;
        dx[l.wheels] = (va + b * phid) / r;
        dx[l.wheels + 1] = (va - b * phid) / r;
    }

    /// The states whose rate is another state exactly in [`Self::position_rates`]: (Θ_k, u_k)
    /// (q̇_i and δ̇_ij are quasi-velocities, eq. 55) and (φ, φ̇), leaving out the coordinates
    /// `quasi_static` lists (their rates are zero).
    pub fn rate_pairs(&self, quasi_static: &[usize]) -> Vec<(usize, usize)> {
        let l = self.layout;
        (0..l.theta)
            .filter(|k| !quasi_static.contains(k))
            .map(|k| (k, l.velocities + k))
            .chain([(l.pose + 2, l.velocities + l.theta + 1)])
            .collect()
    }

    /// The stiff part of ∂f/∂x (layout [`StateLayout`]) into the top-left `len × len` block
    /// of `jac`: the kinematic rows exactly (Θ' = u_Θ, the platform pose and the wheel angles
    /// of [`Self::position_rates`]), and in the acceleration rows the elastic and viscous
    /// forces only, ∂u̇/∂δ = −I(Θ)⁻¹K and ∂u̇/∂δ̇ = −I(Θ)⁻¹D (∂V/∂Θ and ∂D/∂u of Korayem &
    /// Shafei, eqs. 50–54: the strain energy and the Kelvin–Voigt dissipation are quadratic
    /// in δ and δ̇): the terms the flexible links' fast modes come from. Left out: the change of I(Θ), the velocity terms and gravity
    /// with the state, the slow rigid-body and coupling part. One factorisation of I(Θ) and
    /// two solves per modal coordinate: the W of a W-method, instead of one evaluation per
    /// state for a forward-difference Jacobian.
    ///
    /// `quasi_static` lists the modal coordinates (indices in Θ) of a [`QuasiStatic`]
    /// treatment: their rates are zero whatever the state, so their rows and columns are,
    /// and the others' accelerations come from the dynamic block of I(Θ) alone.
    ///
    /// [`QuasiStatic`]: super::QuasiStatic
    pub fn elastic_jacobian(
        &self,
        ws: &mut Workspace,
        x: &[f64],
        quasi_static: &[usize],
        jac: &mut DMatrix<f64>,
    ) -> Result<(), FlexError> {
        let l = self.layout;
        check_len("x", x, l.len)?;
        check_finite("x", x)?;
        if jac.nrows() < l.len || jac.ncols() < l.len {
            return Err(FlexError::Dimension(format!(
                "jacobian is {}x{}, needs at least {n}x{n}",
                jac.nrows(),
                jac.ncols(),
                n = l.len
            )));
        }
        if let Some(&c) = quasi_static.iter().find(|&&c| c >= l.theta) {
            return Err(FlexError::Dimension(format!(
                "quasi-static coordinate {c} is not in Θ (length {})",
                l.theta
            )));
        }
        let k = &self.kernel;
        let theta = &x[..l.theta];
        // The last evaluation of the derivatives at this Θ (a W-method's first stage) left the
        // factor of I(Θ): reused. With quasi-static coordinates the factor is of another matrix.
        let reuse = quasi_static.is_empty() && ws.factor_holds && ws.factored_theta == theta;
        if !reuse {
            k.configure(ws, theta);
            k.build_inertia(ws);
            ws.factor.copy_from(&ws.inertia);
            ws.factor_holds = false;
            for &c in quasi_static {
                // Decoupled with a unit pivot: the solves below then see the dynamic block.
                ws.factor.row_mut(c).fill(0.0);
                ws.factor.column_mut(c).fill(0.0);
                ws.factor[(c, c)] = 1.0;
            }
            cholesky_factor_in_place(&mut ws.factor)?;
            if quasi_static.is_empty() {
                ws.factor_holds = true;
                ws.factored_theta.copy_from_slice(theta);
            }
        }
        jac.view_mut((0, 0), (l.len, l.len)).fill(0.0);
        for i in 0..l.theta {
            jac[(i, l.velocities + i)] = 1.0;
        }
        // The rates of (x_A, y_A, φ, θ_R, θ_L) from (v_A, φ̇) and φ (`position_rates`).
        let pf = &self.params.platform;
        let (b, r) = (pf.half_track, pf.wheel_radius);
        let (va_col, phid_col) = (l.velocities + l.theta, l.velocities + l.theta + 1);
        let (va, phi) = (x[va_col], x[l.pose + 2]);
        let (sin, cos) = phi.sin_cos();
        jac[(l.pose, va_col)] = cos;
        jac[(l.pose, l.pose + 2)] = -va * sin;
        jac[(l.pose + 1, va_col)] = sin;
        jac[(l.pose + 1, l.pose + 2)] = va * cos;
        jac[(l.pose + 2, phid_col)] = 1.0;
        jac[(l.wheels, va_col)] = 1.0 / r;
        jac[(l.wheels, phid_col)] = b / r;
        jac[(l.wheels + 1, va_col)] = 1.0 / r;
        jac[(l.wheels + 1, phid_col)] = -b / r;
        // Per link, the columns G = I⁻¹ e_{o+i} of its dynamic modal coordinates (one solve
        // each, from the factor's reciprocal pivots), then ∂u̇/∂δ = −G K and ∂u̇/∂δ̇ = −G D on
        // the link's block, column by contiguous column.
        let mut g = std::mem::replace(&mut ws.compliance_columns, DMatrix::zeros(0, 0));
        let nq = g.nrows();
        let factor = ws.factor.as_slice();
        let pivots = &mut ws.reciprocal_pivots;
        for (k, p) in pivots.iter_mut().enumerate() {
            *p = 1.0 / factor[k * nq + k];
        }
        let rows = jac.nrows();
        for li in &k.links {
            let o = li.offset + 1;
            let dynamic = |i: usize| !quasi_static.contains(&(o + i));
            for i in (0..li.m).filter(|&i| dynamic(i)) {
                let x = &mut g.as_mut_slice()[i * nq..(i + 1) * nq];
                x.fill(0.0);
                x[o + i] = 1.0;
                cholesky_solve_reciprocal_from(factor, pivots, x, o + i);
            }
            for j in (0..li.m).filter(|&j| dynamic(j)) {
                for (forces, col) in [(&li.stiffness, o + j), (&li.damping, l.velocities + o + j)] {
                    let start = col * rows + l.velocities;
                    let out = &mut jac.as_mut_slice()[start..start + l.quasi];
                    out.fill(0.0);
                    for i in (0..li.m).filter(|&i| dynamic(i)) {
                        let c = forces[(i, j)];
                        if c != 0.0 {
                            let gi = &g.as_slice()[i * nq..i * nq + l.quasi];
                            for (y, gv) in out.iter_mut().zip(gi) {
                                *y -= gv * c;
                            }
                        }
                    }
                }
            }
        }
        ws.compliance_columns = g;
        for &c in quasi_static {
            jac[(c, l.velocities + c)] = 0.0;
            for j in 0..l.len {
                jac[(l.velocities + c, j)] = 0.0;
            }
        }
        Ok(())
    }

    /// Kinetic energy T (J), directly from the link velocities (not from I(Θ)).
    pub fn kinetic_energy(
        &self,
        ws: &mut Workspace,
        theta: &[f64],
        u: &[f64],
    ) -> Result<f64, FlexError> {
        self.check_theta_u(theta, u)?;
        Ok(self.kinetic_energy_in(ws, theta, u))
    }

    /// [`Self::kinetic_energy`] in any scalar, lengths and values unchecked.
    pub(crate) fn kinetic_energy_in<T: FlexScalar>(
        &self,
        ws: &mut Workspace<T>,
        theta: &[T],
        u: &[T],
    ) -> T {
        let kernel = T::kernel(self);
        kernel.configure(ws, theta);
        let pf = &self.params.platform;
        let nt = self.layout.theta;
        let (va, phid) = (u[nt], u[nt + 1]);
        let (b, r) = (cst::<T>(pf.half_track), cst::<T>(pf.wheel_radius));
        let (wr, wl) = ((va + b * phid) / r, (va - b * phid) / r);
        let half = cst::<T>(0.5);
        let mut t = half * cst(pf.mass) * (va * va + cst::<T>(pf.com_offset.powi(2)) * phid * phid)
            + half * cst(pf.yaw_inertia) * phid * phid
            + half * cst(pf.wheel_inertia) * (wr * wr + wl * wl);
        let (x, y, z) = (axis::<T>(&X), axis::<T>(&Y), axis::<T>(&Z));
        let rt = ws.r01.transpose();
        let omega_in = rt * (y * phid);
        let mut omega = omega_in + z * u[0];
        let mut v = rt * (x * va - z * (cst::<T>(pf.com_offset) * phid));
        let n = self.links.len();
        for i in 0..n {
            let lm = &self.links[i];
            let li = &kernel.links[i];
            let m = li.m;
            let dd = &u[lm.offset + 1..lm.offset + 1 + m];
            let w = &ws.links[i];
            let mut s_dot = Vector3::zeros();
            let mut p_dot = Vector3::zeros();
            let mut omega_e = Vector3::zeros();
            let mut wa = T::zero();
            let mut qq = T::zero();
            for k in 0..m {
                s_dot += li.c1[k] * dd[k];
                p_dot += li.tip_r[k] * dd[k];
                omega_e += w.e_tip[k] * dd[k];
                wa += omega.dot(&w.alpha[k]) * dd[k];
                for j in 0..m {
                    // C3 + C7, summed in f64 when the kernel was built.
                    qq += dd[k] * dd[j] * li.modal_mass[(k, j)];
                }
            }
            t += half * li.mass * v.norm_squared()
                + v.dot(&(omega.cross(&w.s) + s_dot))
                + half * omega.dot(&(w.b9 * omega))
                + wa
                + half * qq;
            if i + 1 < n {
                let r = w.r_next.transpose();
                let v_tip = v + omega.cross(&w.p) + p_dot;
                let om_in = r * (omega + omega_e);
                omega = om_in + z * u[self.links[i + 1].offset];
                v = r * v_tip;
            }
        }
        for (lm, lp) in self.links.iter().zip(&self.params.links) {
            let q = u[lm.offset];
            t += cst::<T>(0.5 * lp.armature) * (q * q);
        }
        t
    }

    /// Potential energy V (J): gravity of the links and tip mass (reference: A on the
    /// ground, Y = 0) plus strain ½ Σ δᵀKδ. The platform's own gravity is constant and left
    /// out.
    pub fn potential_energy(&self, ws: &mut Workspace, theta: &[f64]) -> Result<f64, FlexError> {
        check_len("theta", theta, self.layout.theta)?;
        check_finite("theta", theta)?;
        Ok(self.potential_energy_in(ws, theta))
    }

    /// [`Self::potential_energy`] in any scalar, lengths and values unchecked.
    pub(crate) fn potential_energy_in<T: FlexScalar>(
        &self,
        ws: &mut Workspace<T>,
        theta: &[T],
    ) -> T {
        let kernel = T::kernel(self);
        kernel.configure(ws, theta);
        let zero = T::zero();
        self.forward_positions(ws, zero, zero, zero);
        let g = cst::<T>(self.params.gravity);
        let half = cst::<T>(0.5);
        let mut v = T::zero();
        for ((lm, li), w) in self.links.iter().zip(&kernel.links).zip(&ws.links) {
            v += g * (li.mass * w.o_abs.y + (w.r_abs * w.s).y);
            let o = lm.offset + 1;
            for j in 0..li.m {
                for k in 0..li.m {
                    v += half * theta[o + j] * li.stiffness[(j, k)] * theta[o + k];
                }
            }
        }
        v
    }

    /// Dissipation power 2D = Σ δ̇ᵀ D δ̇ (W).
    pub fn dissipation_power(&self, u: &[f64]) -> Result<f64, FlexError> {
        check_len("u", u, self.layout.quasi)?;
        Ok(self.dissipation_power_in(u))
    }

    /// [`Self::dissipation_power`] in any scalar, length unchecked.
    pub(crate) fn dissipation_power_in<T: FlexScalar>(&self, u: &[T]) -> T {
        let mut p = T::zero();
        for (lm, li) in self.links.iter().zip(&T::kernel(self).links) {
            let o = lm.offset + 1;
            for j in 0..li.m {
                for k in 0..li.m {
                    p += u[o + j] * li.damping[(j, k)] * u[o + k];
                }
            }
        }
        p
    }

    /// Absolute frames (paper inertial frame) of every link for a platform at (x_A, y_A, φ)
    /// (world coordinates of A). Needs `configure` first.
    fn forward_positions<T: FlexScalar>(&self, ws: &mut Workspace<T>, xa: T, ya: T, phi: T) {
        let pf = &self.params.platform;
        let r0 = rot_y_in(phi);
        let a = Vector3::new(xa, T::zero(), -ya);
        let (x, y) = (axis::<T>(&X), axis::<T>(&Y));
        let mut o = a + r0 * (x * cst::<T>(pf.com_offset) + y * cst::<T>(pf.base_height));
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
        let (position, rotation) = self.end_effector_pose_in(ws, x);
        Ok(Pose { position, rotation })
    }

    /// [`Self::end_effector_pose`] (position, rotation) in any scalar, x unchecked.
    pub(crate) fn end_effector_pose_in<T: FlexScalar>(
        &self,
        ws: &mut Workspace<T>,
        x: &[T],
    ) -> (Vector3<T>, Matrix3<T>) {
        let l = self.layout;
        T::kernel(self).configure(ws, &x[..l.theta]);
        self.forward_positions(ws, x[l.pose], x[l.pose + 1], x[l.pose + 2]);
        let last = &ws.links[self.links.len() - 1];
        let p = paper_to_world().map(cst::<T>);
        (
            p * (last.o_abs + last.r_abs * last.p),
            p * last.r_abs * last.r_next,
        )
    }

    /// World positions (z up) of A, G, O1, every joint and the deflected tip, from the full
    /// state x: the polyline of a drawing of the system. Allocates (not for the hot path).
    pub fn skeleton(&self, ws: &mut Workspace, x: &[f64]) -> Result<Vec<Vector3<f64>>, FlexError> {
        let l = self.layout;
        check_len("x", x, l.len)?;
        check_finite("x", x)?;
        let theta = &x[..l.theta];
        self.kernel.configure(ws, theta);
        let (xa, ya, phi) = (x[l.pose], x[l.pose + 1], x[l.pose + 2]);
        self.forward_positions(ws, xa, ya, phi);
        let pf = &self.params.platform;
        let p = paper_to_world();
        let a = Vector3::new(xa, 0.0, -ya);
        let g = a + rot_y(phi) * (X * pf.com_offset);
        let mut pts = vec![p * a, p * g];
        pts.extend(ws.links.iter().map(|w| p * w.o_abs));
        let last = &ws.links[self.links.len() - 1];
        pts.push(p * (last.o_abs + last.r_abs * last.p));
        Ok(pts)
    }

    /// World points (z up) along every link's centre line, `stations` (>= 2) per link from
    /// its joint to its tip, each displaced by the assumed-mode field Σ_j δ_ij r_ij(η) with
    /// every δ multiplied by `magnify` (1 draws the true shape). The chain is placed with the
    /// magnified δ too, so each link starts at the drawn tip of the one before.
    pub fn deflected_links(
        &self,
        ws: &mut Workspace,
        x: &[f64],
        stations: usize,
        magnify: f64,
    ) -> Result<Vec<DeflectedLink>, FlexError> {
        let l = self.layout;
        check_len("x", x, l.len)?;
        check_finite("x", x)?;
        let mut theta = x[..l.theta].to_vec();
        for lm in &self.links {
            for d in &mut theta[lm.offset + 1..lm.offset + 1 + lm.modes.len()] {
                *d *= magnify;
            }
        }
        self.kernel.configure(ws, &theta);
        self.forward_positions(ws, x[l.pose], x[l.pose + 1], x[l.pose + 2]);
        let p = paper_to_world();
        let n = stations.max(2);
        Ok(self
            .links
            .iter()
            .zip(&ws.links)
            .map(|(lm, w)| {
                let d = &theta[lm.offset + 1..lm.offset + 1 + lm.modes.len()];
                let points = (0..n)
                    .map(|k| {
                        let eta = lm.length * k as f64 / (n - 1) as f64;
                        let mut r = X * eta;
                        for (mode, dj) in lm.modes.iter().zip(d) {
                            r += mode.sample(eta).r * *dj;
                        }
                        p * (w.o_abs + w.r_abs * r)
                    })
                    .collect();
                DeflectedLink {
                    points,
                    joint_axis: p * w.r_abs.column(2),
                }
            })
            .collect())
    }

    /// End-effector position of the rigid counterpart (same q and platform pose, all δ = 0).
    pub fn rigid_end_effector_position(
        &self,
        ws: &mut Workspace,
        x: &[f64],
    ) -> Result<Vector3<f64>, FlexError> {
        let l = self.layout;
        check_len("x", x, l.len)?;
        check_finite("x", x)?;
        Ok(self.rigid_end_effector_position_in(ws, x))
    }

    /// [`Self::rigid_end_effector_position`] in any scalar, x unchecked.
    pub(crate) fn rigid_end_effector_position_in<T: FlexScalar>(
        &self,
        ws: &mut Workspace<T>,
        x: &[T],
    ) -> Vector3<T> {
        let l = self.layout;
        // Zero the modal coordinates in a copy of Θ held in the workspace's rhs buffer.
        let mut buf = std::mem::replace(&mut ws.rhs, DVector::zeros(0));
        buf.fill(T::zero());
        for lm in &self.links {
            buf[lm.offset] = x[lm.offset];
        }
        T::kernel(self).configure(ws, &buf.as_slice()[..l.theta]);
        self.forward_positions(ws, x[l.pose], x[l.pose + 1], x[l.pose + 2]);
        ws.rhs = buf;
        let last = &ws.links[self.links.len() - 1];
        paper_to_world().map(cst::<T>) * (last.o_abs + last.r_abs * last.p)
    }

    /// World velocity of point A from the state (for the no-side-slip check).
    pub fn platform_velocity(&self, x: &[f64]) -> Result<Vector3<f64>, FlexError> {
        let l = self.layout;
        check_len("x", x, l.len)?;
        let (va, phi) = (x[l.velocities + l.theta], x[l.pose + 2]);
        Ok(Vector3::new(va * phi.cos(), va * phi.sin(), 0.0))
    }
}
