//! `MobileFlex2`, `MobileFlex3` and any generated `MobileFlex<n>`: n viscoelastic Timoshenko
//! links on a differential-drive platform (Korayem & Shafei, doc/models.md §5), one generic adapter over
//! the structural configuration (link count and mode counts per link).
//!
//! State: the dynamics' `[Θ | x_A, y_A, φ | θ_R, θ_L | u]` followed by
//! `[E_dissipated, W_input]`: the integrals of the dissipation power 2D = Σ δ̇ᵀDδ̇ (seed
//! eq. 45–46) and of the input power Σ τ_i q̇_i + τ_R θ̇_R + τ_L θ̇_L, so that
//! T + V + E_dissipated − W_input is constant up to the solver tolerance.

use crate::cosim::interface::{
    BoolParamRef, CalcRef, InputRef, IntParamRef, InterfaceBuilder, OutputRef, ParamRef,
    Parameters, RealDecl, StateRef,
};
use crate::cosim::param_table::ParamTable;
use crate::cosim::scene::{colors, Part};
use crate::cosim::{Model, Scene, Shape, Sketch};
use crate::dynamics::flexible::link_modes::{BendingBasis, ModeKind};
use crate::dynamics::flexible::mobile_manipulator::{check_finite, cst, FlexScalar};
use crate::dynamics::flexible::section::SectionShape;
use crate::dynamics::flexible::static_deflection;
use crate::dynamics::flexible::{
    LinkParams, MobileManipulator, MobileManipulatorParams, ModeCounts, QuasiStatic, Workspace,
};
use nalgebra::{Scalar, Vector3};
use num_dual::Dual64;

/// Mode kinds in the order the dynamics store them inside a link, with their variable names.
const KINDS: [(ModeKind, &str, &str); 4] = [
    (
        ModeKind::BendingY,
        "bending_y",
        "bending along the link's y axis (in the plane its own joint drives)",
    ),
    (
        ModeKind::BendingZ,
        "bending_z",
        "bending along the link's z axis (out of its joint's plane)",
    ),
    (ModeKind::Axial, "axial", "axial (tension-compression)"),
    (ModeKind::Torsion, "torsion", "torsional"),
];

fn count_of(m: &ModeCounts, k: ModeKind) -> usize {
    match k {
        ModeKind::BendingY => m.bending_y,
        ModeKind::BendingZ => m.bending_z,
        ModeKind::Axial => m.axial,
        ModeKind::Torsion => m.torsion,
    }
}

/// Structural configuration of one FMU: the mode counts of every link (the link count is
/// their number). Fixed when the FMU is generated.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FlexConfig {
    pub links: Vec<ModeCounts>,
    /// The bending mode shapes (`basis=loaded` in the spec; the paper's by default).
    pub basis: BendingBasis,
}

/// Largest link count a generated FMU may have.
pub const MAX_LINKS: usize = 12;

impl FlexConfig {
    /// The paper's case: two links, one bending mode each in the plane of its own joint.
    pub fn mobile_flex2() -> Self {
        Self::from_params(&MobileManipulatorParams::mobile_flex2())
    }

    /// Three links, two bending modes per transverse direction, one axial, one torsional.
    pub fn mobile_flex3() -> Self {
        Self::from_params(&MobileManipulatorParams::mobile_flex3())
    }

    fn from_params(p: &MobileManipulatorParams) -> Self {
        FlexConfig {
            links: p.links.iter().map(|l| l.modes).collect(),
            basis: p.basis,
        }
    }

    /// Compact text form `by=1,1;bz=0,0;ax=0,0;tor=0,0` (one number per link per kind), as
    /// `robofmu flex` takes it and a generated FMU's `resources/model.json` carries it.
    pub fn spec(&self) -> String {
        let list = |k: ModeKind| {
            self.links
                .iter()
                .map(|m| count_of(m, k).to_string())
                .collect::<Vec<_>>()
                .join(",")
        };
        let counts = format!(
            "by={};bz={};ax={};tor={}",
            list(ModeKind::BendingY),
            list(ModeKind::BendingZ),
            list(ModeKind::Axial),
            list(ModeKind::Torsion)
        );
        // The paper's basis is left out: the specs of existing FMUs stay as they were.
        match self.basis {
            BendingBasis::Paper => counts,
            b => format!("{counts};basis={}", b.name()),
        }
    }

    /// Parses [`Self::spec`]; every kind must list one count per link.
    pub fn parse(spec: &str) -> Result<Self, String> {
        let mut lists: [Option<Vec<usize>>; 4] = [None, None, None, None];
        let mut basis = BendingBasis::Paper;
        for part in spec.split(';').map(str::trim).filter(|p| !p.is_empty()) {
            let (key, vals) = part
                .split_once('=')
                .ok_or_else(|| format!("'{part}': expected key=counts"))?;
            let idx = match key.trim() {
                "basis" => {
                    basis = BendingBasis::parse(vals)?;
                    continue;
                }
                "by" => 0,
                "bz" => 1,
                "ax" => 2,
                "tor" => 3,
                k => return Err(format!("unknown mode kind '{k}' (by, bz, ax, tor, basis)")),
            };
            let v = vals
                .split(',')
                .map(|s| {
                    s.trim()
                        .parse::<usize>()
                        .map_err(|e| format!("{key}: '{s}' is not a mode count: {e}"))
                })
                .collect::<Result<Vec<_>, _>>()?;
            lists[idx] = Some(v);
        }
        let n = lists
            .iter()
            .flatten()
            .map(Vec::len)
            .next()
            .ok_or("the configuration lists no mode counts")?;
        if n == 0 || n > MAX_LINKS {
            return Err(format!("{n} links: must be 1..={MAX_LINKS}"));
        }
        let get = |i: usize| -> Result<Vec<usize>, String> {
            match &lists[i] {
                Some(v) if v.len() == n => Ok(v.clone()),
                Some(v) => Err(format!(
                    "{} lists {} counts for {n} links",
                    ["by", "bz", "ax", "tor"][i],
                    v.len()
                )),
                None => Ok(vec![0; n]),
            }
        };
        let (by, bz, ax, tor) = (get(0)?, get(1)?, get(2)?, get(3)?);
        let links: Vec<ModeCounts> = (0..n)
            .map(|i| ModeCounts {
                bending_y: by[i],
                bending_z: bz[i],
                axial: ax[i],
                torsion: tor[i],
            })
            .collect();
        // The dynamics refuse too many modes at build time; refuse them here, before a
        // compiler run, with the same rule.
        let cfg = FlexConfig { links, basis };
        MobileManipulator::new(cfg.default_params()).map_err(|e| e.to_string())?;
        Ok(cfg)
    }

    /// The dynamics' parameters of this configuration at the FMU's start values.
    pub fn default_params(&self) -> MobileManipulatorParams {
        let mut p = MobileManipulatorParams::mobile_flex2();
        p.links = self
            .links
            .iter()
            .map(|&m| LinkParams::aluminium_rod(m))
            .collect();
        p.basis = self.basis;
        p
    }

    /// Total number of modes.
    pub fn total_modes(&self) -> usize {
        self.links.iter().map(ModeCounts::total).sum()
    }
}

/// The Model Exchange state in the dynamics' order `[Θ | x_A, y_A, φ | θ_R, θ_L | u]` plus
/// the two energies, with the structure of Gibbs–Appell's equations: Θ' = u_Θ, the platform
/// pose and wheel angles follow from (v_A, φ̇) and φ, and the quasi-accelerations
/// I(Θ)⁻¹ Re(Θ, u, τ) depend on neither the platform pose nor the wheel angles (the ground
/// is flat and level).
fn declare_flex_states(
    b: &mut InterfaceBuilder,
    modes: &[usize],
    tau: &[InputRef],
    tau_r: InputRef,
    tau_l: InputRef,
) -> FlexStates {
    let n_theta = modes.len() + modes.iter().sum::<usize>();
    let theta: Vec<StateRef> = (1..=n_theta)
        .map(|k| {
            b.state(
                &format!("theta[{k}]"),
                "joint angle or modal amplitude",
                None,
                None,
            )
        })
        .collect();
    let pose = [
        b.state("base.x", "x of A (world)", Some("m"), Some("m/s")),
        b.state("base.y", "y of A (world)", Some("m"), Some("m/s")),
        b.state("base.phi", "platform heading", Some("rad"), Some("rad/s")),
    ];
    let wheels = super::states(
        b,
        "wheel.angle",
        2,
        "right, left wheel angle",
        "rad",
        "rad/s",
    );
    let u: Vec<StateRef> = (1..=n_theta + 2)
        .map(|k| {
            b.state(
                &format!("u[{k}]"),
                "quasi-velocity (Θ', v_A, φ')",
                None,
                None,
            )
        })
        .collect();
    let (va, phid) = (u[n_theta], u[n_theta + 1]);
    for (t, v) in theta.iter().zip(&u) {
        b.derivative_depends(*t, &[*v], &[]);
    }
    b.derivative_depends(pose[0], &[va, pose[2]], &[]);
    b.derivative_depends(pose[1], &[va, pose[2]], &[]);
    b.derivative_depends(pose[2], &[phid], &[]);
    for &w in &wheels {
        b.derivative_depends(w, &[va, phid], &[]);
    }
    let dynamic: Vec<StateRef> = theta.iter().chain(&u).copied().collect();
    let inputs: Vec<InputRef> = tau.iter().copied().chain([tau_r, tau_l]).collect();
    for &k in &u {
        b.derivative_depends(k, &dynamic, &inputs);
    }
    // Θ holds each link's joint angle followed by its modal amplitudes: the dissipation
    // Σ δ̇ᵀDδ̇ is a function of the modal rates, the input power Σ τ q̇ + τ_R θ̇_R + τ_L θ̇_L
    // of the joint rates, v_A and φ̇.
    let mut modal = Vec::new();
    let mut driven = Vec::new();
    let mut k = 0;
    for &m in modes {
        driven.push(u[k]);
        modal.extend_from_slice(&u[k + 1..k + 1 + m]);
        k += 1 + m;
    }
    driven.extend([va, phid]);
    let energy = super::energy_states(b, &modal, &driven, &inputs);
    FlexStates {
        theta,
        pose,
        wheels: [wheels[0], wheels[1]],
        u,
        energy,
        inputs,
    }
}

/// The state handles, for the outputs' dependencies.
#[derive(Debug, PartialEq)]
struct FlexStates {
    theta: Vec<StateRef>,
    pose: [StateRef; 3],
    wheels: [StateRef; 2],
    u: Vec<StateRef>,
    energy: [StateRef; 2],
    inputs: Vec<InputRef>,
}

/// What each output depends on (its ModelStructure entry): the true sparsity of g, checked
/// against its exact Jacobian in tests/flex_jacobian.rs. With `model.quasi_static_axial_torsion`
/// on, the axial and torsional deflections are solved from the load (Θ and u of the other
/// coordinates and every input), so everything that depends on them does too; the
/// structure is fixed when the FMU is generated, so it is the union of both modes.
struct OutputDeps {
    /// Θ and u of the coordinates that are never quasi-static.
    theta_dyn: Vec<StateRef>,
    u_dyn: Vec<StateRef>,
    /// The configuration has axial or torsional modes (quasi-static when asked).
    has_qs: bool,
    /// Index in Θ of each link's joint angle.
    joint: Vec<usize>,
    /// What each coordinate of Θ is: its link and mode kind (None: the joint angle).
    kinds: Vec<(usize, Option<ModeKind>)>,
    links: Vec<ModeCounts>,
}

impl FlexStates {
    /// The handles `declare_flex_states` will return (states are numbered in declaration
    /// order, the inputs τ_1..τ_n, τ_R, τ_L are the only ones), known before it runs so that
    /// the outputs declared before the states can name them; `declare` checks them.
    fn predicted(cfg: &FlexConfig) -> Self {
        let n = cfg.links.len();
        let nt = n + cfg.total_modes();
        let s = StateRef;
        FlexStates {
            theta: (0..nt).map(s).collect(),
            pose: [s(nt), s(nt + 1), s(nt + 2)],
            wheels: [s(nt + 3), s(nt + 4)],
            u: (nt + 5..2 * nt + 7).map(s).collect(),
            energy: [s(2 * nt + 7), s(2 * nt + 8)],
            inputs: (0..n + 2).map(InputRef).collect(),
        }
    }
}

impl OutputDeps {
    fn new(cfg: &FlexConfig, st: &FlexStates) -> Self {
        let (mut theta_dyn, mut u_dyn, mut joint) = (Vec::new(), Vec::new(), Vec::new());
        let mut k = 0;
        for m in &cfg.links {
            joint.push(k);
            let dynamic = 1 + m.bending_y + m.bending_z;
            for j in 0..1 + m.total() {
                if j < dynamic {
                    theta_dyn.push(st.theta[k + j]);
                    u_dyn.push(st.u[k + j]);
                }
            }
            k += 1 + m.total();
        }
        let has_qs = cfg.links.iter().any(|m| m.axial + m.torsion > 0);
        // The platform's quasi-velocities v_A, φ̇ load the quasi-static modes too.
        u_dyn.extend_from_slice(&st.u[k..k + 2]);
        let mut kinds = Vec::new();
        for (i, m) in cfg.links.iter().enumerate() {
            kinds.push((i, None));
            for (kind, _, _) in KINDS {
                kinds.extend(std::iter::repeat_n((i, Some(kind)), count_of(m, kind)));
            }
        }
        OutputDeps {
            theta_dyn,
            u_dyn,
            has_qs,
            joint,
            kinds,
            links: cfg.links.clone(),
        }
    }

    /// The coordinates of Θ that move the tip frame's position (`column` None) or its
    /// column 0, 1, 2 (x, y, z axis). The modes' tip displacement and rotation (Korayem &
    /// Shafei, eqs. 63–65): axial modes stretch but do not turn (θ = 0), torsion turns about
    /// the link's x axis but does not move its centre line (r = 0), so the last link's
    /// torsion moves neither the tip nor its x axis; a turn about z (a joint, a bending_y
    /// mode) of link i ≥ 2 leaves the tip's z axis alone when no link from i on turns
    /// about another axis (bending_z, torsion) and the joints after it are parallel
    /// (α_k = 0 for k ≥ 3; for link 1 only without a second joint, α_2 = 90°).
    fn tip_frame(&self, theta: &[StateRef], column: Option<usize>) -> Vec<StateRef> {
        let n = self.links.len();
        let tilts_from = |i: usize| self.links[i..].iter().any(|m| m.bending_z + m.torsion > 0);
        theta
            .iter()
            .zip(&self.kinds)
            .filter(|(_, &(i, kind))| {
                let last = i + 1 == n;
                match (column, kind) {
                    (None, Some(ModeKind::Torsion)) => !last,
                    (None, _) => true,
                    (Some(_), Some(ModeKind::Axial)) => false,
                    (Some(0), Some(ModeKind::Torsion)) => !last,
                    (Some(2), None | Some(ModeKind::BendingY)) => {
                        !((i >= 1 || n == 1) && !tilts_from(i))
                    }
                    _ => true,
                }
            })
            .map(|(s, _)| *s)
            .collect()
    }

    /// The part of `theta` that can change a height (a z coordinate in the world): joint 1
    /// turns about the vertical, and link 1's in-plane bending (along y_1, turning about
    /// z_1 = vertical) and its axial stretch (along the horizontal x_1) move nothing up or
    /// down; its out-of-plane bending and torsion do.
    fn heights(&self, theta: &[StateRef]) -> Vec<StateRef> {
        theta
            .iter()
            .zip(&self.kinds)
            .filter(|(_, kind)| {
                !matches!(
                    kind,
                    (0, None | Some(ModeKind::BendingY) | Some(ModeKind::Axial))
                )
            })
            .map(|(s, _)| *s)
            .collect()
    }

    /// Θ as the kinetic energy sees it: the last link's torsion turns it about its own
    /// axis, which moves no mass (r = 0) and leaves the rotary inertia J constant in frame i.
    fn kinetic(&self, theta: &[StateRef]) -> Vec<StateRef> {
        let n = self.links.len();
        theta
            .iter()
            .zip(&self.kinds)
            .filter(|(_, &(i, kind))| !(i + 1 == n && kind == Some(ModeKind::Torsion)))
            .map(|(s, _)| *s)
            .collect()
    }

    /// `own` (dynamic mode) and, with quasi-static modes, the load that solves them.
    fn with_load(&self, own: &[StateRef]) -> Vec<StateRef> {
        let mut v = own.to_vec();
        if self.has_qs {
            for s in self.theta_dyn.iter().chain(&self.u_dyn) {
                if !v.contains(s) {
                    v.push(*s);
                }
            }
        }
        v
    }

    /// The inputs of an output that sees the quasi-static deflections.
    fn load_inputs<'a>(&self, st: &'a FlexStates) -> &'a [InputRef] {
        if self.has_qs {
            &st.inputs
        } else {
            &[]
        }
    }
}

/// Handles of one link's variables.
pub struct LinkHandles {
    /// The section: its shape and the dimensions that shape reads (E, ρ, L, ν, γ, K_v go
    /// straight into the link's parameters through the layout's table).
    section: IntParamRef,
    radius: ParamRef,
    inner_radius: ParamRef,
    width: ParamRef,
    height: ParamRef,
    /// Natural frequencies, in the dynamics' mode order.
    freq: Vec<CalcRef>,
    delta: Vec<OutputRef>,
    deltad: Vec<OutputRef>,
}

/// Handles of every variable.
pub struct FlexLayout {
    links: Vec<LinkHandles>,
    /// Every real parameter that is a field of the dynamics' parameters (links' material,
    /// length and damping, the joints' armature, the platform, the tip mass, g).
    params: ParamTable<MobileManipulatorParams>,
    q0: Vec<ParamRef>,
    qd0: Vec<ParamRef>,
    /// x0, y0, phi0, v0, phid0 of the platform.
    base0: [ParamRef; 5],
    tau: Vec<InputRef>,
    tau_r: InputRef,
    tau_l: InputRef,
    q: Vec<OutputRef>,
    qd: Vec<OutputRef>,
    /// x, y, phi, v, phid.
    base: [OutputRef; 5],
    /// θ_R, θ_L, θ̇_R, θ̇_L.
    wheels: [OutputRef; 4],
    ee_p: [OutputRef; 3],
    ee_quat: [OutputRef; 4],
    ee_r: [OutputRef; 9],
    ee_p_rigid: [OutputRef; 3],
    kinetic: OutputRef,
    potential: OutputRef,
    dissipated: OutputRef,
    input_work: OutputRef,
    input_power: OutputRef,
    /// `model.quasi_static_axial_torsion`: the axial and torsional modes quasi-static.
    quasi_static: BoolParamRef,
    /// `model.start_at_static_deflection`: the modes start at their static deflection.
    start_deflected: BoolParamRef,
}

/// Section shapes of the `link[i].section` enumeration (values from 1).
const SECTIONS: &[(&str, &str)] = &[
    ("solid_circle", "solid circle of radius link[i].radius"),
    (
        "hollow_tube",
        "circular tube, outer radius link[i].radius, inner radius link[i].inner_radius",
    ),
    (
        "rectangle",
        "solid rectangle, link[i].width along the link's y axis, link[i].height along z",
    ),
];

/// How much the 3D view magnifies link deflections (they are millimetres on metre links).
pub const DEFLECTION_MAGNIFY: f64 = 100.0;

/// The FMU model: dynamics (immutable), initial state, and the scratch of an evaluation in
/// f64 (the FMU's equations) and in dual numbers (their exact directional derivatives).
pub struct MobileFlex {
    mm: MobileManipulator,
    l: &'static FlexLayout,
    x0: Vec<f64>,
    /// Length of the dynamics' state (the two energy integrals follow it).
    n_dyn: usize,
    /// The joint angles' columns of ∂f/∂x, which `rosw` takes by differences beside the
    /// elastic estimate ([`Model::differenced_columns`]).
    joint_columns: Vec<usize>,
    /// The other columns where the estimate falls short, for rosw4's lagged correction
    /// ([`Model::corrected_columns`]).
    corrected_columns: Vec<usize>,
    /// [`MobileManipulator::rate_pairs`], for the implicit solvers ([`Model::rate_pairs`]).
    rate_pairs: Vec<(usize, usize)>,
    f: Eval<f64>,
    dual: Eval<Dual64>,
}

/// The scratch of one evaluation of f and g in the scalar T, and the equations in T (one
/// generic code for the values and for their directional derivatives).
struct Eval<T: Scalar> {
    ws: Workspace<T>,
    tau: Vec<T>,
    /// The axial and torsional modes quasi-static (`model.quasi_static_axial_torsion`, and
    /// the model has such modes).
    qs: Option<QuasiStatic<T>>,
    /// Scratch of the outputs with quasi-static modes: the state with δ_s solved, and a
    /// derivative it needs.
    resolved: Vec<T>,
    scratch: Vec<T>,
}

fn positive(name: &str, v: f64) -> Result<f64, String> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(format!("{name} = {v} must be finite and > 0"))
    }
}

impl MobileFlex {
    fn section(i: usize, h: &LinkHandles, p: &Parameters) -> Result<SectionShape, String> {
        let name = |f: &str| format!("link[{i}].{f}");
        match p.int(h.section) {
            1 => Ok(SectionShape::SolidCircle {
                radius: positive(&name("radius"), p.real(h.radius))?,
            }),
            2 => {
                let outer = positive(&name("radius"), p.real(h.radius))?;
                let inner = positive(&name("inner_radius"), p.real(h.inner_radius))?;
                if inner >= outer {
                    return Err(format!(
                        "{} = {inner} must be < {} = {outer}",
                        name("inner_radius"),
                        name("radius")
                    ));
                }
                Ok(SectionShape::HollowTube {
                    outer_radius: outer,
                    inner_radius: inner,
                })
            }
            3 => Ok(SectionShape::Rectangle {
                width: positive(&name("width"), p.real(h.width))?,
                height: positive(&name("height"), p.real(h.height))?,
            }),
            v => Err(format!(
                "{} = {v} is not 1 (solid_circle), 2 (hollow_tube) or 3 (rectangle)",
                name("section")
            )),
        }
    }

    /// The dynamics' parameters from the FMU's.
    fn params(l: &FlexLayout, p: &Parameters) -> Result<MobileManipulatorParams, String> {
        let mut params = l.params.values(p);
        for (i, (link, h)) in params.links.iter_mut().zip(&l.links).enumerate() {
            let nu = link.poisson_ratio;
            if !(nu.is_finite() && nu > -1.0 && nu < 0.5) {
                return Err(format!("link[{}].nu = {nu} must lie in (-1, 0.5)", i + 1));
            }
            link.section = Self::section(i + 1, h, p)?;
        }
        Ok(params)
    }
}

impl<T: FlexScalar> Eval<T> {
    fn new(mm: &MobileManipulator, qs: Option<QuasiStatic<T>>) -> Self {
        let lay = mm.layout();
        Eval {
            ws: mm.workspace_in(),
            tau: vec![T::zero(); mm.links().len()],
            qs,
            resolved: vec![T::zero(); lay.len],
            scratch: vec![T::zero(); lay.len],
        }
    }

    fn torques(&mut self, l: &FlexLayout, u: &[T]) -> (T, T) {
        for (t, r) in self.tau.iter_mut().zip(&l.tau) {
            *t = u[r.0];
        }
        (u[l.tau_r.0], u[l.tau_l.0])
    }

    /// Input power Σ τ_i q̇_i + τ_R θ̇_R + τ_L θ̇_L (equal to Q·u, Korayem & Shafei, eq. 49).
    fn input_power(&self, mm: &MobileManipulator, x: &[T], tau_r: T, tau_l: T) -> T {
        let lay = mm.layout();
        let u = &x[lay.velocities..lay.len];
        let pf = &mm.params().platform;
        let (va, phid) = (u[lay.theta], u[lay.theta + 1]);
        let (b, r) = (cst::<T>(pf.half_track), cst::<T>(pf.wheel_radius));
        let wr = (va + b * phid) / r;
        let wl = (va - b * phid) / r;
        // As f64's Sum folds: from -0.
        let mut joints = cst::<T>(-0.0);
        for (lm, t) in mm.links().iter().zip(&self.tau) {
            joints += *t * u[lm.offset()];
        }
        joints + tau_r * wr + tau_l * wl
    }

    /// f: the dynamics' state derivative and the two energy integrals' rates.
    fn derivatives(
        &mut self,
        mm: &MobileManipulator,
        l: &FlexLayout,
        x: &[T],
        u: &[T],
        dx: &mut [T],
    ) -> Result<(), String> {
        let (tau_r, tau_l) = self.torques(l, u);
        let lay = mm.layout();
        let nd = lay.len;
        let dissipation = if let Some(qs) = self.qs.as_mut() {
            qs.derivatives(
                mm,
                &mut self.ws,
                &x[..nd],
                &self.tau,
                tau_r,
                tau_l,
                &mut dx[..nd],
            )
            .map_err(|e| e.to_string())?;
            // The quasi-static rates are zero whatever x holds for them.
            mm.dissipation_power_in(qs.u())
        } else {
            mm.derivatives_checked(
                &mut self.ws,
                &x[..nd],
                &self.tau,
                tau_r,
                tau_l,
                &mut dx[..nd],
            )
            .map_err(|e| e.to_string())?;
            mm.dissipation_power_in(&x[lay.velocities..nd])
        };
        dx[nd] = dissipation;
        dx[nd + 1] = self.input_power(mm, x, tau_r, tau_l);
        Ok(())
    }

    /// g: every output in declaration order.
    fn outputs(
        &mut self,
        mm: &MobileManipulator,
        l: &FlexLayout,
        x: &[T],
        u: &[T],
        y: &mut [T],
    ) -> Result<(), String> {
        let (tau_r, tau_l) = self.torques(l, u);
        let lay = mm.layout();
        let nd = lay.len;
        let xd = if let Some(qs) = self.qs.as_mut() {
            // Solve the quasi-static deflection at this state and input.
            qs.derivatives(
                mm,
                &mut self.ws,
                &x[..nd],
                &self.tau,
                tau_r,
                tau_l,
                &mut self.scratch,
            )
            .map_err(|e| e.to_string())?;
            qs.resolved_state(mm, &x[..nd], &mut self.resolved);
            &self.resolved[..]
        } else {
            &x[..nd]
        };
        let err = |e: crate::dynamics::flexible::FlexError| e.to_string();
        check_finite("x", xd).map_err(err)?;
        let v = lay.velocities;
        for (k, (lm, h)) in mm.links().iter().zip(&l.links).enumerate() {
            let o = lm.offset();
            y[l.q[k].0] = xd[o];
            y[l.qd[k].0] = xd[v + o];
            for j in 0..h.delta.len() {
                y[h.delta[j].0] = xd[o + 1 + j];
                y[h.deltad[j].0] = xd[v + o + 1 + j];
            }
        }
        let pf = mm.params().platform;
        let (va, phid) = (xd[v + lay.theta], xd[v + lay.theta + 1]);
        let base = [xd[lay.pose], xd[lay.pose + 1], xd[lay.pose + 2], va, phid];
        for (r, val) in l.base.iter().zip(base) {
            y[r.0] = val;
        }
        let (b, r) = (cst::<T>(pf.half_track), cst::<T>(pf.wheel_radius));
        let wheels = [
            xd[lay.wheels],
            xd[lay.wheels + 1],
            (va + b * phid) / r,
            (va - b * phid) / r,
        ];
        for (r, val) in l.wheels.iter().zip(wheels) {
            y[r.0] = val;
        }
        let (position, rotation) = mm.end_effector_pose_in(&mut self.ws, xd);
        // The quaternion's sign convention (w >= 0) is piecewise: its derivative is the one
        // of the branch taken at the point.
        let quat = super::quaternion_wxyz(&rotation);
        for i in 0..3 {
            y[l.ee_p[i].0] = position[i];
            for c in 0..3 {
                y[l.ee_r[3 * i + c].0] = rotation[(i, c)];
            }
        }
        for (r, val) in l.ee_quat.iter().zip(quat) {
            y[r.0] = val;
        }
        let rigid = mm.rigid_end_effector_position_in(&mut self.ws, xd);
        for i in 0..3 {
            y[l.ee_p_rigid[i].0] = rigid[i];
        }
        let (theta, uq) = (&xd[..lay.theta], &xd[v..]);
        y[l.kinetic.0] = mm.kinetic_energy_in(&mut self.ws, theta, uq);
        y[l.potential.0] = mm.potential_energy_in(&mut self.ws, theta);
        y[l.dissipated.0] = x[nd];
        y[l.input_work.0] = x[nd + 1];
        y[l.input_power.0] = self.input_power(mm, x, tau_r, tau_l);
        Ok(())
    }
}

/// A parameter in `unit` that may not be negative.
fn not_negative(unit: &'static str) -> impl Fn(RealDecl<'_>) -> RealDecl<'_> {
    move |d| d.unit(unit).min(0.0)
}

fn declare_link(
    b: &mut InterfaceBuilder,
    table: &mut ParamTable<MobileManipulatorParams>,
    i: usize,
    modes: &ModeCounts,
    basis: BendingBasis,
    st: &FlexStates,
    deps: &OutputDeps,
) -> LinkHandles {
    // Θ index of the link's joint angle; its modes follow in the order of KINDS.
    let o = deps.joint[i - 1];
    let mut mode = 0;
    let k = i - 1;
    let def = LinkParams::aluminium_rod(*modes);
    let r_def = match def.section {
        SectionShape::SolidCircle { radius } => radius,
        _ => 0.01,
    };
    let name = |field: &str| format!("link[{i}].{field}");
    let what = |what: &str| format!("{what} of link {i}");
    table.real(
        b,
        &name("E"),
        &what("Young's modulus E"),
        not_negative("Pa"),
        move |p| &mut p.links[k].youngs_modulus,
    );
    table.real(
        b,
        &name("rho"),
        &what("density"),
        not_negative("kg/m3"),
        move |p| &mut p.links[k].density,
    );
    table.real(
        b,
        &name("length"),
        &what("length L"),
        not_negative("m"),
        move |p| &mut p.links[k].length,
    );
    // The section's dimensions: which of them count depends on its shape.
    let mut dimension = |field: &str, description: &str, start: f64| {
        not_negative("m")(b.real(name(field), what(description)))
            .start(start)
            .parameter()
    };
    let radius = dimension("radius", "section radius (outer radius of a tube)", r_def);
    let inner_radius = dimension(
        "inner_radius",
        "inner radius of a hollow_tube section",
        0.008,
    );
    let width = dimension(
        "width",
        "width along the link's y axis of a rectangle section",
        0.02,
    );
    let height = dimension(
        "height",
        "height along the link's z axis of a rectangle section",
        0.02,
    );
    table.real(
        b,
        &name("gamma"),
        &what("air damping gamma per unit length on the transverse velocities (Korayem & Shafei, eq. 44)"),
        not_negative("Pa.s"),
        move |p| &mut p.links[k].air_damping,
    );
    table.real(
        b,
        &name("kv"),
        &what("Kelvin-Voigt coefficient K_v: sigma = E eps + K_v d(eps)/dt on the bending curvature (Korayem & Shafei, eq. 44), axial strain and twist (retardation time K_v/E)"),
        not_negative("Pa.s"),
        move |p| &mut p.links[k].kelvin_voigt,
    );
    table.real(
        b,
        &name("nu"),
        &format!("Poisson ratio of link {i}: G = E/(2(1+nu)), Cowper shear factor"),
        |d| d.unit("1").min(-0.999).max(0.499),
        move |p| &mut p.links[k].poisson_ratio,
    );
    let section = b.enumeration_parameter(
        &format!("link[{i}].section"),
        &format!("cross-section shape of link {i}"),
        "SectionShape",
        SECTIONS,
        1,
    );
    let mut freq = Vec::new();
    let mut delta = Vec::new();
    let mut deltad = Vec::new();
    for (kind, name, what) in KINDS {
        for j in 1..=count_of(modes, kind) {
            freq.push(
                b.real(
                    format!("link[{i}].{name}.freq[{j}]"),
                    match basis {
                        BendingBasis::Paper => format!(
                            "natural frequency of {what} mode {j} of link {i}, clamped-free, alone"
                        ),
                        BendingBasis::Loaded => format!(
                            "natural frequency of {what} mode {j} of link {i} as its basis holds it (bending: the joint's pin with its armature, the outer links as a tip body; axial, torsion: clamped-free)"
                        ),
                    },
                )
                .unit("Hz")
                .calculated(),
            );
        }
    }
    for (kind, name, what) in KINDS {
        let (unit, scale) = match kind {
            ModeKind::Torsion => ("rad", "tip twist"),
            ModeKind::Axial => ("m", "tip elongation"),
            _ => ("m", "tip deflection"),
        };
        // Axial and torsional deflections are solved from the load when quasi-static.
        let solved = matches!(kind, ModeKind::Axial | ModeKind::Torsion);
        for j in 1..=count_of(modes, kind) {
            let own = [st.theta[o + 1 + mode + j - 1]];
            let (states, inputs) = if solved {
                (deps.with_load(&own), deps.load_inputs(st))
            } else {
                (own.to_vec(), &[][..])
            };
            delta.push(
                b.real(
                    format!("link[{i}].{name}.delta[{j}]"),
                    format!(
                        "modal coordinate of {what} mode {j} of link {i} ({scale} it contributes)"
                    ),
                )
                .unit(unit)
                .of_states(&states)
                .output_fed_by(inputs),
            );
        }
        for j in 1..=count_of(modes, kind) {
            let unit = if unit == "rad" { "rad/s" } else { "m/s" };
            deltad.push(
                b.real(
                    format!("link[{i}].{name}.deltad[{j}]"),
                    format!("rate of the modal coordinate of {what} mode {j} of link {i}"),
                )
                .unit(unit)
                .of_states(&[st.u[o + 1 + mode + j - 1]])
                .output(),
            );
        }
        mode += count_of(modes, kind);
    }
    LinkHandles {
        section,
        radius,
        inner_radius,
        width,
        height,
        freq,
        delta,
        deltad,
    }
}

fn array<T, const N: usize>(f: impl FnMut(usize) -> T) -> [T; N] {
    std::array::from_fn(f)
}

impl Model for MobileFlex {
    type Config = FlexConfig;
    type Layout = FlexLayout;

    fn declare(cfg: &FlexConfig, b: &mut InterfaceBuilder) -> FlexLayout {
        b.default_experiment(5.0, 1e-3);
        let n = cfg.links.len();
        // Start values: the paper's platform, tip mass and g, and the default rod with
        // this configuration's modes for every link.
        let mut params = ParamTable::with_defaults(MobileManipulatorParams {
            links: cfg
                .links
                .iter()
                .map(|m| LinkParams::aluminium_rod(*m))
                .collect(),
            basis: cfg.basis,
            ..MobileManipulatorParams::mobile_flex2()
        });
        let st = FlexStates::predicted(cfg);
        let deps = OutputDeps::new(cfg, &st);
        let links = cfg
            .links
            .iter()
            .enumerate()
            .map(|(i, m)| declare_link(b, &mut params, i + 1, m, cfg.basis, &st, &deps))
            .collect();
        type Field = fn(&mut MobileManipulatorParams) -> &mut f64;
        let globals: [(&str, &str, &'static str, bool, Field); 9] = [
            (
                "tip.mass",
                "point mass at the tip of the last link",
                "kg",
                true,
                |p| &mut p.tip_mass,
            ),
            (
                "g",
                "gravitational acceleration, along -z of the world",
                "m/s2",
                true,
                |p| &mut p.gravity,
            ),
            (
                "platform.mass",
                "M_pw: mass of platform and wheels",
                "kg",
                true,
                |p| &mut p.platform.mass,
            ),
            (
                "platform.yaw_inertia",
                "I_pw: yaw inertia of platform and wheels about the vertical through G",
                "kg.m2",
                true,
                |p| &mut p.platform.yaw_inertia,
            ),
            (
                "platform.wheel_inertia",
                "I_w: inertia of each driving wheel about its axle",
                "kg.m2",
                true,
                |p| &mut p.platform.wheel_inertia,
            ),
            (
                "platform.wheel_radius",
                "r_a: radius of the driving wheels",
                "m",
                true,
                |p| &mut p.platform.wheel_radius,
            ),
            (
                "platform.half_track",
                "b: distance from A (mid-axle) to each driving wheel",
                "m",
                true,
                |p| &mut p.platform.half_track,
            ),
            (
                "platform.com_offset",
                "d: distance from A forward to G, the centre of mass below the arm base O1",
                "m",
                false,
                |p| &mut p.platform.com_offset,
            ),
            (
                "base.height",
                "height of the arm base O1 above G (enters only positions and gravity)",
                "m",
                false,
                |p| &mut p.platform.base_height,
            ),
        ];
        for (name, what, unit, positive, field) in globals {
            if positive {
                params.real(b, name, what, not_negative(unit), field);
            } else {
                params.real(b, name, what, |d| d.unit(unit), field);
            }
        }
        let q0 = (1..=n)
            .map(|i| {
                b.real(format!("q0[{i}]"), format!("initial angle of joint {i}"))
                    .angle()
                    .start(0.0)
                    .parameter()
            })
            .collect();
        let qd0 = (1..=n)
            .map(|i| {
                b.real(format!("qd0[{i}]"), format!("initial rate of joint {i}"))
                    .unit("rad/s")
                    .display("deg/s")
                    .start(0.0)
                    .parameter()
            })
            .collect();
        let base0_names: [(&str, &str, &'static str); 5] = [
            ("base.x0", "initial x of A (world)", "m"),
            ("base.y0", "initial y of A (world)", "m"),
            ("base.phi0", "initial heading of the platform", "rad"),
            ("base.v0", "initial forward speed of A", "m/s"),
            ("base.phid0", "initial yaw rate", "rad/s"),
        ];
        let base0 = array(|k| {
            let (name, what, unit) = base0_names[k];
            let d = b.real(name, what).unit(unit).start(0.0);
            match unit {
                "rad" => d.display("deg"),
                "rad/s" => d.display("deg/s"),
                _ => d,
            }
            .parameter()
        });
        let tau: Vec<InputRef> = (1..=n)
            .map(|i| {
                b.real(format!("tau[{i}]"), format!("motor torque at joint {i}"))
                    .unit("N.m")
                    .input()
            })
            .collect();
        let tau_r = b
            .real(
                "tauR",
                "torque on the right driving wheel (positive drives forward)",
            )
            .unit("N.m")
            .input();
        let tau_l = b
            .real(
                "tauL",
                "torque on the left driving wheel (positive drives forward)",
            )
            .unit("N.m")
            .input();
        let modes: Vec<usize> = cfg.links.iter().map(ModeCounts::total).collect();
        let declared = declare_flex_states(b, &modes, &tau, tau_r, tau_l);
        assert_eq!(declared, st, "the states are numbered as predicted");
        let (theta, u) = (&st.theta, &st.u);
        let [sx, sy, sphi] = st.pose;
        let (va, phid) = (u[u.len() - 2], u[u.len() - 1]);
        let joints: Vec<StateRef> = deps.joint.iter().map(|&k| theta[k]).collect();
        let with = |a: &[StateRef], b: &[StateRef]| -> Vec<StateRef> {
            a.iter().chain(b).copied().collect()
        };
        let q = (1..=n)
            .map(|i| {
                b.real(format!("q[{i}]"), format!("angle of joint {i}"))
                    .angle()
                    .of_states(&[joints[i - 1]])
                    .output()
            })
            .collect();
        let qd = (1..=n)
            .map(|i| {
                b.real(format!("qd[{i}]"), format!("rate of joint {i}"))
                    .unit("rad/s")
                    .display("deg/s")
                    .of_states(&[u[deps.joint[i - 1]]])
                    .output()
            })
            .collect();
        let base_out: [(&str, &str, &'static str, Option<&'static str>); 5] = [
            (
                "base.x",
                "x of A, the mid-point of the wheel axle (world)",
                "m",
                None,
            ),
            ("base.y", "y of A (world)", "m", None),
            (
                "base.phi",
                "heading of the platform, yaw about world z",
                "rad",
                Some("deg"),
            ),
            (
                "base.v",
                "forward speed v_A of A (no sideways slip)",
                "m/s",
                None,
            ),
            ("base.phid", "yaw rate", "rad/s", Some("deg/s")),
        ];
        let base_of = [sx, sy, sphi, va, phid];
        let base = array(|k| {
            let (name, what, unit, disp) = base_out[k];
            let d = b.real(name, what).unit(unit).of_states(&[base_of[k]]);
            match disp {
                Some(u) => d.display(u),
                None => d,
            }
            .output()
        });
        let wheel_out: [(&str, &str, &'static str); 4] = [
            ("wheelR.angle", "angle of the right driving wheel", "rad"),
            ("wheelL.angle", "angle of the left driving wheel", "rad"),
            ("wheelR.rate", "rate of the right driving wheel", "rad/s"),
            ("wheelL.rate", "rate of the left driving wheel", "rad/s"),
        ];
        let wheel_of = [
            vec![st.wheels[0]],
            vec![st.wheels[1]],
            vec![va, phid],
            vec![va, phid],
        ];
        let wheels = array(|k| {
            let (name, what, unit) = wheel_out[k];
            b.real(name, what)
                .unit(unit)
                .of_states(&wheel_of[k])
                .output()
        });
        // The tip pose: Θ, and the platform's pose as it moves the point (x, y by x_A,
        // y_A and the heading; the height by neither) or turns the frame (the heading turns
        // rows 1, 2 of R; row 3 and the height see Θ alone).
        let loads = deps.load_inputs(&st);
        // A height (z, row 3 of R) sees only the Θ that can tilt or lift.
        let heights = deps.heights(theta);
        let pose_deps = |column: Option<usize>, platform: &[StateRef], height: bool| {
            let mut frame = deps.tip_frame(theta, column);
            if height {
                frame.retain(|s| heights.contains(s));
            }
            deps.with_load(&with(&frame, platform))
        };
        let ee_p_deps = [
            pose_deps(None, &[sx, sphi], false),
            pose_deps(None, &[sy, sphi], false),
            pose_deps(None, &[], true),
        ];
        let ee_r_deps = |row: usize, column: usize| {
            let turned = [sphi];
            pose_deps(Some(column), if row < 2 { &turned } else { &[] }, row == 2)
        };
        // The quaternion is a function of every entry of R.
        let quat_deps = {
            let mut v = ee_r_deps(0, 0);
            for k in 1..9 {
                for s in ee_r_deps(k / 3, k % 3) {
                    if !v.contains(&s) {
                        v.push(s);
                    }
                }
            }
            v
        };
        let rigid_deps = [
            with(&joints, &[sx, sphi]),
            with(&joints, &[sy, sphi]),
            joints
                .iter()
                .filter(|s| heights.contains(s))
                .copied()
                .collect(),
        ];
        let xyz = ["x", "y", "z"];
        let ee_p = array(|i| {
            b.real(
                format!("ee.p[{}]", i + 1),
                format!(
                    "end-effector (deflected tip of link {n}) position {} (world)",
                    xyz[i]
                ),
            )
            .unit("m")
            .of_states(&ee_p_deps[i])
            .output_fed_by(loads)
        });
        let wxyz = ["w", "x", "y", "z"];
        let ee_quat = array(|i| {
            b.real(
                format!("ee.quat[{}]", i + 1),
                format!(
                    "end-effector orientation quaternion {} (w >= 0), deflection included",
                    wxyz[i]
                ),
            )
            .unit("1")
            .of_states(&quat_deps)
            .output_fed_by(loads)
        });
        let ee_r = array(|k| {
            let (r, c) = (k / 3 + 1, k % 3 + 1);
            b.real(
                format!("ee.R[{r},{c}]"),
                format!("end-effector rotation matrix, row {r} column {c} (world from tip frame)"),
            )
            .unit("1")
            .of_states(&ee_r_deps(k / 3, k % 3))
            .output_fed_by(loads)
        });
        let ee_p_rigid = array(|i| {
            b.real(
                format!("ee.p_rigid[{}]", i + 1),
                format!(
                    "end-effector position {} of the rigid counterpart (same q and platform, all delta = 0)",
                    xyz[i]
                ),
            )
            .unit("m")
            .of_states(&rigid_deps[i])
            .output()
        });
        let kinetic = b
            .real(
                "energy.kinetic",
                "kinetic energy T of platform, wheels and links",
            )
            .unit("J")
            .of_states(&deps.with_load(&with(&deps.kinetic(theta), u)))
            .output_fed_by(loads);
        let potential = b
            .real(
                "energy.potential",
                "potential energy V: gravity of links and tip mass (A on the ground = 0) plus strain",
            )
            .unit("J")
            // Gravity sees the heights, the strain every mode: all of Θ but joint 1's turn.
            .of_states(&deps.with_load(&theta[1..]))
            .output_fed_by(loads);
        let dissipated = b
            .real(
                "energy.dissipated",
                "energy dissipated by air damping and Kelvin-Voigt since the start (integral of 2D)",
            )
            .unit("J")
            .of_states(&st.energy[..1])
            .output();
        let input_work = b
            .real(
                "energy.input",
                "work done by joint and wheel torques since the start",
            )
            .unit("J")
            .of_states(&st.energy[1..])
            .output();
        let mut all_inputs = tau.clone();
        all_inputs.extend([tau_r, tau_l]);
        let input_power = b
            .real(
                "power.input",
                "power of the joint and wheel torques, sum tau_i qd_i + tauR wR + tauL wL",
            )
            .unit("W")
            .of_states(&with(
                &deps.joint.iter().map(|&k| u[k]).collect::<Vec<_>>(),
                &[va, phid],
            ))
            .output_fed_by(&all_inputs);
        // Declared last: the value references of the earlier variables stay as they were.
        for k in 0..n {
            let i = k + 1;
            params.real(
                b,
                &format!("joint[{i}].armature"),
                &format!(
                    "reflected rotor inertia of the motor of joint {i}, on the joint's diagonal of the mass matrix (0: the paper's case)"
                ),
                not_negative("kg.m2"),
                move |p| &mut p.links[k].armature,
            );
        }
        // Declared after the armatures, so that every other variable keeps its value reference.
        let quasi_static = b.boolean_parameter(
            "model.quasi_static_axial_torsion",
            "axial and torsional modes quasi-static: their inertia and damping neglected, their \
             stiffness kept (the deflection follows the load; their states stay 0, their \
             delta outputs are the solved deflection, their deltad 0); off = the paper's model",
            false,
        );
        let start_deflected = b.boolean_parameter(
            "model.start_at_static_deflection",
            "the modes start at their static deflection under gravity and the load of the \
             initial rates (modal rates 0), so that a motion begins without the ringing of \
             an undeformed start; off = undeformed, the paper's start",
            false,
        );
        FlexLayout {
            links,
            params,
            q0,
            qd0,
            base0,
            tau,
            tau_r,
            tau_l,
            q,
            qd,
            base,
            wheels,
            ee_p,
            ee_quat,
            ee_r,
            ee_p_rigid,
            kinetic,
            potential,
            dissipated,
            input_work,
            input_power,
            quasi_static,
            start_deflected,
        }
    }

    fn build(
        _: &'static FlexConfig,
        l: &'static FlexLayout,
        p: &Parameters,
    ) -> Result<Self, String> {
        let params = Self::params(l, p)?;
        let mm = MobileManipulator::new(params).map_err(|e| e.to_string())?;
        let lay = mm.layout();
        let mut x0 = vec![0.0; lay.len + 2];
        for (k, lm) in mm.links().iter().enumerate() {
            x0[lm.offset()] = p.real(l.q0[k]);
            x0[lay.velocities + lm.offset()] = p.real(l.qd0[k]);
        }
        let [bx, by, bphi, bv, bphid] = p.reals(&l.base0);
        x0[lay.pose] = bx;
        x0[lay.pose + 1] = by;
        x0[lay.pose + 2] = bphi;
        x0[lay.velocities + lay.theta] = bv;
        x0[lay.velocities + lay.theta + 1] = bphid;
        let qs = if p.boolean(l.quasi_static) {
            QuasiStatic::new(&mm, &[ModeKind::Axial, ModeKind::Torsion])
                .map_err(|e| e.to_string())?
        } else {
            None
        };
        let frozen = qs.as_ref().map_or(&[][..], |q| q.coords());
        if p.boolean(l.start_deflected) {
            let (theta, u) = x0.split_at_mut(lay.velocities);
            static_deflection::solve(
                &mm,
                &mut mm.workspace(),
                &mut theta[..lay.theta],
                &u[..lay.quasi],
            )
            .map_err(|e| format!("model.start_at_static_deflection: {e}"))?;
            // The quasi-static coordinates' states stay 0 (solved at every evaluation).
            for &c in frozen {
                x0[c] = 0.0;
            }
        }
        // For rosw4's lagged correction: every column the estimate leaves out or holds in
        // part, but the joint angles' (differenced) and what is quasi-static (no rate, not a
        // state of the dynamics).
        let joint_columns: Vec<usize> = mm.links().iter().map(|lm| lm.offset()).collect();
        let corrected_columns = (0..lay.theta)
            .filter(|c| !joint_columns.contains(c))
            .filter(|c| !frozen.contains(c))
            .chain(
                (0..lay.quasi)
                    .filter(|c| !frozen.contains(c))
                    .map(|c| lay.velocities + c),
            )
            .collect();
        Ok(MobileFlex {
            rate_pairs: mm.rate_pairs(frozen),
            dual: Eval::new(&mm, qs.as_ref().map(QuasiStatic::in_scalar)),
            f: Eval::new(&mm, qs),
            n_dyn: lay.len,
            joint_columns,
            corrected_columns,
            mm,
            l,
            x0,
        })
    }

    fn state_len(&self) -> usize {
        self.n_dyn + 2
    }

    fn initial_state(&mut self, x: &mut [f64]) -> Result<(), String> {
        x.copy_from_slice(&self.x0);
        Ok(())
    }

    #[inline]
    fn derivatives(&mut self, _t: f64, x: &[f64], u: &[f64], dx: &mut [f64]) -> Result<(), String> {
        self.f.derivatives(&self.mm, self.l, x, u, dx)
    }

    fn outputs(&mut self, _t: f64, x: &[f64], u: &[f64], y: &mut [f64]) -> Result<(), String> {
        self.f.outputs(&self.mm, self.l, x, u, y)
    }

    fn provides_directional_derivative(_: &FlexConfig) -> bool {
        true
    }

    /// The elastic part of ∂f/∂x for `rosw` ([`MobileManipulator::elastic_jacobian`], the
    /// quasi-static coordinates' rows and columns zero); the two energy integrals' rows and
    /// columns are zero too (slow, and a W-method keeps its order with any W). Measured on
    /// the bench's motion of MobileFlex3 over 1 s at 1 ms: 1.6e-2 m from the reference with
    /// this estimate alone, 8e-5 m with the joint angles' columns differenced besides
    /// ([`Self::differenced_columns`]: gravity and the arm's configuration, which the
    /// whipping motion turns through), 1.2e-4 m with the whole Jacobian differenced.
    fn jacobian_estimate(
        &mut self,
        _t: f64,
        x: &[f64],
        _u: &[f64],
        w: &mut nalgebra::DMatrix<f64>,
    ) -> Result<bool, String> {
        let nd = self.n_dyn;
        let frozen = self.f.qs.as_ref().map_or(&[][..], |q| q.coords());
        self.mm
            .elastic_jacobian(&mut self.f.ws, &x[..nd], frozen, w)
            .map_err(|e| e.to_string())?;
        for i in nd..w.nrows() {
            w.row_mut(i).fill(0.0);
            w.column_mut(i).fill(0.0);
        }
        Ok(true)
    }

    fn differenced_columns(&self) -> &[usize] {
        &self.joint_columns
    }

    fn corrected_columns(&self) -> &[usize] {
        &self.corrected_columns
    }

    fn rate_pairs(&self) -> &[(usize, usize)] {
        &self.rate_pairs
    }

    /// f and g once in dual numbers: the recursion, the Cholesky solve, the quasi-static
    /// passes and the outputs differentiated exactly.
    fn dual_equations(
        &mut self,
        _t: f64,
        x: &[Dual64],
        u: &[Dual64],
        dx: &mut [Dual64],
        dy: &mut [Dual64],
    ) -> Result<(), String> {
        self.dual.derivatives(&self.mm, self.l, x, u, dx)?;
        self.dual.outputs(&self.mm, self.l, x, u, dy)
    }

    fn calculated(&self, c: &mut [f64]) {
        for (lm, h) in self.mm.links().iter().zip(&self.l.links) {
            for (mode, r) in lm.modes().iter().zip(&h.freq) {
                c[r.0] = mode.frequency_hz();
            }
        }
    }

    fn sketch(&mut self, x: &[f64]) -> Sketch {
        let nd = self.n_dyn;
        let Ok(pts) = self.mm.skeleton(&mut self.f.ws, &x[..nd]) else {
            return Sketch::default();
        };
        let pf = self.mm.params().platform;
        let lay = self.mm.layout();
        let phi = x[lay.pose + 2];
        let (s, c) = phi.sin_cos();
        let (a, g) = (pts[0], pts[1]);
        // Platform outline: a rectangle around the axle and G, wheels on the axle ends.
        let fwd = [c, s, 0.0];
        let left = [-s, c, 0.0];
        let at = |p: &nalgebra::Vector3<f64>, f: f64, l: f64| {
            [
                p[0] + f * fwd[0] + l * left[0],
                p[1] + f * fwd[1] + l * left[1],
                p[2],
            ]
        };
        let (b, d) = (pf.half_track, pf.com_offset.abs().max(0.05));
        let outline = vec![
            at(&a, -d, b),
            at(&a, 2.0 * d, b),
            at(&a, 2.0 * d, -b),
            at(&a, -d, -b),
            at(&a, -d, b),
        ];
        let r = pf.wheel_radius;
        let wheel = |side: f64| vec![at(&a, -r, side * b), at(&a, r, side * b)];
        let arm: Vec<[f64; 3]> = std::iter::once(at(&g, 0.0, 0.0))
            .chain(pts[2..].iter().map(|p| [p[0], p[1], p[2]]))
            .collect();
        Sketch {
            dots: arm[1..].to_vec(),
            polylines: vec![outline, wheel(1.0), wheel(-1.0), arm],
        }
    }

    /// The platform as a box on its two wheels (each with a spoke, so that its angle shows),
    /// joints as cylinders along their axes, and every link along its deflected centre line
    /// with the modal coordinates magnified by [`DEFLECTION_MAGNIFY`] (a note says so).
    fn scene(&mut self, x: &[f64]) -> Scene {
        let nd = self.n_dyn;
        let lay = self.mm.layout();
        let pf = self.mm.params().platform;
        let links = match self
            .mm
            .deflected_links(&mut self.f.ws, &x[..nd], 12, DEFLECTION_MAGNIFY)
        {
            Ok(l) => l,
            Err(_) => return Scene::default(),
        };
        let (xa, ya, phi) = (x[lay.pose], x[lay.pose + 1], x[lay.pose + 2]);
        let yaw = nalgebra::Rotation3::from_axis_angle(&Vector3::z_axis(), phi).into_inner();
        let a = Vector3::new(xa, ya, 0.0);
        let (fwd, left) = (yaw.column(0).into_owned(), yaw.column(1).into_owned());
        let (b, r) = (pf.half_track, pf.wheel_radius);
        let d = pf.com_offset.abs().max(0.05);
        let h = pf.base_height.max(0.2 * r);
        let mut scene = Scene::default();
        scene.parts.push(Part::placed(
            Shape::Box,
            a + fwd * (0.5 * d) + Vector3::z() * (0.5 * h),
            &yaw,
            [3.0 * d, 1.6 * b, h],
            colors::PLATFORM,
        ));
        let wheel_angles = [x[lay.wheels], x[lay.wheels + 1]];
        for (side, angle) in [1.0, -1.0].into_iter().zip(wheel_angles) {
            let c = a + left * (side * b);
            scene
                .parts
                .push(Part::joint(c, left, r, 0.25 * r).with_color(colors::WHEEL));
            // The spoke turns with the wheel about its axle (the wheel's y axis).
            let spin = nalgebra::Rotation3::from_axis_angle(&Vector3::y_axis(), angle).into_inner();
            scene.parts.push(Part::placed(
                Shape::Box,
                c + left * (side * 0.15 * r),
                &(yaw * spin),
                [1.8 * r, 0.05 * r, 0.15 * r],
                colors::JOINT,
            ));
        }
        let total: f64 = self.mm.links().iter().map(|l| l.length()).sum();
        let rod = 0.02 * total;
        if let Some(first) = links.first().and_then(|l| l.points.first()) {
            // The column from the platform top to the first joint.
            let top = Vector3::new(first.x, first.y, h.min(first.z));
            scene.parts.push(Part::rod(top, *first, rod, colors::BASE));
        }
        for link in &links {
            scene.parts.push(Part::joint(
                link.points[0],
                link.joint_axis,
                1.8 * rod,
                5.0 * rod,
            ));
            scene.tube(&link.points, rod, colors::LINK);
        }
        if let Some(tip) = links.last().and_then(|l| l.points.last()) {
            scene
                .parts
                .push(Part::sphere(*tip, 1.6 * rod, colors::TOOL));
        }
        scene.parts.push(Part::axes(a, &yaw, 2.0 * b));
        scene.notes.push(format!(
            "link deflections drawn {DEFLECTION_MAGNIFY}\u{d7} magnified"
        ));
        scene
    }

    fn scene_outputs(&self) -> Vec<usize> {
        let l = self.l;
        let mut v: Vec<usize> = l
            .links
            .iter()
            .flat_map(|h| h.delta.iter().map(|r| r.0))
            .collect();
        v.extend(l.q.iter().map(|r| r.0));
        v.extend(l.base[..3].iter().map(|r| r.0));
        v.extend(l.wheels[..2].iter().map(|r| r.0));
        v
    }

    fn state_from_outputs(&mut self, y: &[f64], x: &mut [f64]) -> Result<(), String> {
        let l = self.l;
        let lay = self.mm.layout();
        for (k, (lm, h)) in self.mm.links().iter().zip(&l.links).enumerate() {
            let o = lm.offset();
            x[o] = y[l.q[k].0];
            for (j, r) in h.delta.iter().enumerate() {
                x[o + 1 + j] = y[r.0];
            }
        }
        for i in 0..3 {
            x[lay.pose + i] = y[l.base[i].0];
        }
        for i in 0..2 {
            x[lay.wheels + i] = y[l.wheels[i].0];
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    // The XML of a generated configuration, as the FMI layer writes it (a test sees every layer).
    use crate::fmi2::catalog::FmuEntry;
    use crate::fmi2::description_files::generated;
    use crate::models::{mobile_flex_entry, parse_mobile_flex_spec};

    fn four_links() -> FlexConfig {
        let m = |by, bz, ax, tor| ModeCounts {
            bending_y: by,
            bending_z: bz,
            axial: ax,
            torsion: tor,
        };
        FlexConfig {
            links: vec![m(3, 0, 0, 0), m(3, 1, 0, 0), m(3, 0, 1, 0), m(3, 0, 0, 1)],
            basis: BendingBasis::Loaded,
        }
    }

    #[test]
    fn spec_round_trips() {
        for c in [
            FlexConfig::mobile_flex2(),
            FlexConfig::mobile_flex3(),
            four_links(),
        ] {
            assert_eq!(FlexConfig::parse(&c.spec()).unwrap(), c, "{}", c.spec());
        }
        assert_eq!(
            FlexConfig::mobile_flex2().spec(),
            "by=1,1;bz=0,0;ax=0,0;tor=0,0"
        );
        // Kinds not listed have no modes.
        assert_eq!(
            FlexConfig::parse("by=1,1").unwrap(),
            FlexConfig::mobile_flex2()
        );
    }

    #[test]
    fn bad_specs_are_refused_with_a_reason() {
        for (bad, why) in [
            ("by=1,1;bz=0", "lists 1 counts for 2 links"),
            ("by=x", "not a mode count"),
            ("foo=1", "unknown mode kind"),
            ("", "no mode counts"),
            ("by=99", "must be <="),
            ("by=1;basis=clamped", "unknown bending basis"),
        ] {
            let e = FlexConfig::parse(bad).unwrap_err();
            assert!(e.contains(why), "{bad}: {e}");
        }
        assert!(parse_mobile_flex_spec("4x:by=1").is_err());
        assert!(parse_mobile_flex_spec("by=1").is_err());
    }

    /// A configuration parsed from its spec (as `robofmu flex` and a generated FMU's
    /// manifest give it) and the same configuration built directly are the same interface:
    /// same GUID, same variables.
    #[test]
    fn generated_entry_and_xml_agree_for_a_four_link_config() {
        let cfg = four_links();
        let text = format!("MobileFlex4Test:{}", cfg.spec());
        let (id, parsed) = parse_mobile_flex_spec(&text).unwrap();
        let a = FmuEntry::from(mobile_flex_entry(&id, parsed));
        let b = FmuEntry::from(mobile_flex_entry("MobileFlex4Test", cfg.clone()));
        assert_eq!(a.guid, b.guid);
        a.interface.check_rules().unwrap();
        let xml = generated(&a, "2026-01-01T00:00:00Z").unwrap();
        assert!(xml.contains(a.guid));
        for name in [
            "link[4].bending_y.delta[3]",
            "link[2].bending_z.freq[1]",
            "link[3].axial.deltad[1]",
            "link[4].torsion.delta[1]",
            "tau[4]",
            "q0[4]",
        ] {
            assert!(a.interface.value_reference(name).is_some(), "{name}");
            assert!(xml.contains(&format!("name=\"{name}\"")), "{name}");
        }
        assert!(a.interface.value_reference("tau[5]").is_none());
        let freqs = a
            .interface
            .variables
            .iter()
            .filter(|v| v.name.contains(".freq["))
            .count();
        assert_eq!(freqs, cfg.total_modes());
        // A unit of this configuration builds and has the state length of the dynamics
        // (2·(n + Σm) + 7) plus the two energy integrals.
        let mut u = a.instantiate();
        u.exit_initialization().unwrap();
        let s = u.state();
        assert_eq!(s.x.len(), 2 * (4 + cfg.total_modes()) + 7 + 2);
    }

    #[test]
    fn illegal_parameters_are_refused_with_their_name() {
        let e = mobile_flex_entry("MobileFlex2", FlexConfig::mobile_flex2());
        for (name, value, rule) in [
            ("link[2].E", 0.0, "link[2].E = 0"),
            ("link[1].radius", 0.0, "link[1].radius = 0"),
            ("link[1].length", 0.0, "link[1].length = 0"),
            ("platform.wheel_radius", 0.0, "platform.wheel_radius = 0"),
        ] {
            let mut u = e.instantiate();
            let vr = e.interface.value_reference(name).unwrap() as usize;
            u.set_real(vr, value).unwrap();
            let err = u.exit_initialization().unwrap_err();
            assert!(err.contains(rule), "{name}: {err}");
        }
        // hollow tube with inner >= outer
        let mut u = e.instantiate();
        let vr = |n: &str| e.interface.value_reference(n).unwrap() as usize;
        u.set_integer(vr("link[1].section"), 2).unwrap();
        u.set_real(vr("link[1].inner_radius"), 0.02).unwrap();
        let err = u.exit_initialization().unwrap_err();
        assert!(
            err.contains("link[1].inner_radius = 0.02 must be < link[1].radius"),
            "{err}"
        );
    }

    #[test]
    fn a_static_deflection_the_links_cannot_carry_fails_initialisation_with_its_reason() {
        // link[2] a thousand million times softer than aluminium: its weight would bend it far
        // beyond its length, where the assumed modes mean nothing, and initialisation fails
        // with the parameter and the link named; at the default E the same start initialises.
        let e = mobile_flex_entry("MobileFlex2", FlexConfig::mobile_flex2());
        let vr = |n: &str| e.interface.value_reference(n).unwrap() as usize;
        let mut u = e.instantiate();
        u.set_boolean(vr("model.start_at_static_deflection"), true)
            .unwrap();
        u.set_real(vr("link[2].E"), 70.0).unwrap();
        let err = u.exit_initialization().unwrap_err();
        assert!(
            err.contains("model.start_at_static_deflection") && err.contains("link 2"),
            "{err}"
        );
        let mut u = e.instantiate();
        u.set_boolean(vr("model.start_at_static_deflection"), true)
            .unwrap();
        u.exit_initialization().unwrap();
    }
}
