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
    Parameters, StateRef,
};
use crate::cosim::scene::{colors, Part};
use crate::cosim::{Model, Scene, Shape, Sketch};
use crate::dynamics::flexible::link_modes::{BendingBasis, ModeKind};
use crate::dynamics::flexible::section::SectionShape;
use crate::dynamics::flexible::{
    LinkParams, MobileManipulator, MobileManipulatorParams, ModeCounts, PlatformParams,
    QuasiStatic, Workspace,
};
use nalgebra::Vector3;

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
) {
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
    super::energy_states(b, &modal, &driven, &inputs);
}

/// Handles of one link's variables.
pub struct LinkHandles {
    youngs_modulus: ParamRef,
    poisson_ratio: ParamRef,
    density: ParamRef,
    length: ParamRef,
    section: IntParamRef,
    radius: ParamRef,
    inner_radius: ParamRef,
    width: ParamRef,
    height: ParamRef,
    air_damping: ParamRef,
    kelvin_voigt: ParamRef,
    /// Natural frequencies, in the dynamics' mode order.
    freq: Vec<CalcRef>,
    delta: Vec<OutputRef>,
    deltad: Vec<OutputRef>,
}

/// Handles of every variable.
pub struct FlexLayout {
    links: Vec<LinkHandles>,
    tip_mass: ParamRef,
    g: ParamRef,
    platform_mass: ParamRef,
    platform_yaw_inertia: ParamRef,
    wheel_inertia: ParamRef,
    wheel_radius: ParamRef,
    half_track: ParamRef,
    com_offset: ParamRef,
    base_height: ParamRef,
    q0: Vec<ParamRef>,
    qd0: Vec<ParamRef>,
    /// J_a of each joint's motor.
    armature: Vec<ParamRef>,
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

/// The FMU model: dynamics (immutable), workspace, initial state, torque scratch.
pub struct MobileFlex {
    mm: MobileManipulator,
    ws: Workspace,
    l: &'static FlexLayout,
    x0: Vec<f64>,
    tau: Vec<f64>,
    /// Length of the dynamics' state (the two energy integrals follow it).
    n_dyn: usize,
    /// The axial and torsional modes quasi-static (`model.quasi_static_axial_torsion`, and
    /// the model has such modes).
    qs: Option<QuasiStatic>,
    /// Scratch of the outputs with quasi-static modes: the state with δ_s solved, and a
    /// derivative it needs.
    resolved: Vec<f64>,
    scratch: Vec<f64>,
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
    fn params(
        cfg: &FlexConfig,
        l: &FlexLayout,
        p: &Parameters,
    ) -> Result<MobileManipulatorParams, String> {
        let mut links = Vec::with_capacity(cfg.links.len());
        for (i, (modes, h)) in cfg.links.iter().zip(&l.links).enumerate() {
            let nu = p.real(h.poisson_ratio);
            if !(nu.is_finite() && nu > -1.0 && nu < 0.5) {
                return Err(format!("link[{}].nu = {nu} must lie in (-1, 0.5)", i + 1));
            }
            links.push(LinkParams {
                length: p.real(h.length),
                section: Self::section(i + 1, h, p)?,
                youngs_modulus: p.real(h.youngs_modulus),
                poisson_ratio: nu,
                density: p.real(h.density),
                air_damping: p.real(h.air_damping),
                kelvin_voigt: p.real(h.kelvin_voigt),
                modes: *modes,
                armature: p.real(l.armature[i]),
            });
        }
        Ok(MobileManipulatorParams {
            platform: PlatformParams {
                mass: p.real(l.platform_mass),
                yaw_inertia: p.real(l.platform_yaw_inertia),
                wheel_inertia: p.real(l.wheel_inertia),
                wheel_radius: p.real(l.wheel_radius),
                half_track: p.real(l.half_track),
                com_offset: p.real(l.com_offset),
                base_height: p.real(l.base_height),
            },
            links,
            tip_mass: p.real(l.tip_mass),
            gravity: p.real(l.g),
            basis: cfg.basis,
        })
    }

    fn torques(&mut self, u: &[f64]) -> (f64, f64) {
        for (t, r) in self.tau.iter_mut().zip(&self.l.tau) {
            *t = u[r.0];
        }
        (u[self.l.tau_r.0], u[self.l.tau_l.0])
    }

    /// Input power Σ τ_i q̇_i + τ_R θ̇_R + τ_L θ̇_L (equal to Q·u, Korayem & Shafei, eq. 49).
    fn input_power(&self, x: &[f64], tau_r: f64, tau_l: f64) -> f64 {
        let lay = self.mm.layout();
        let u = &x[lay.velocities..self.n_dyn];
        let pf = &self.mm.params().platform;
        let (va, phid) = (u[lay.theta], u[lay.theta + 1]);
        let wr = (va + pf.half_track * phid) / pf.wheel_radius;
        let wl = (va - pf.half_track * phid) / pf.wheel_radius;
        let joints: f64 = self
            .mm
            .links()
            .iter()
            .zip(&self.tau)
            .map(|(lm, t)| t * u[lm.offset()])
            .sum();
        joints + tau_r * wr + tau_l * wl
    }
}

fn declare_link(
    b: &mut InterfaceBuilder,
    i: usize,
    modes: &ModeCounts,
    basis: BendingBasis,
) -> LinkHandles {
    let def = LinkParams::aluminium_rod(*modes);
    let (r_def, _) = match def.section {
        SectionShape::SolidCircle { radius } => (radius, 0.0),
        _ => (0.01, 0.0),
    };
    let mut real = |field: &str, what: &str, unit: &'static str, start: f64, min: f64| {
        b.real(format!("link[{i}].{field}"), format!("{what} of link {i}"))
            .unit(unit)
            .start(start)
            .min(min)
            .parameter()
    };
    let youngs_modulus = real("E", "Young's modulus E", "Pa", def.youngs_modulus, 0.0);
    let density = real("rho", "density", "kg/m3", def.density, 0.0);
    let length = real("length", "length L", "m", def.length, 0.0);
    let radius = real(
        "radius",
        "section radius (outer radius of a tube)",
        "m",
        r_def,
        0.0,
    );
    let inner_radius = real(
        "inner_radius",
        "inner radius of a hollow_tube section",
        "m",
        0.008,
        0.0,
    );
    let width = real(
        "width",
        "width along the link's y axis of a rectangle section",
        "m",
        0.02,
        0.0,
    );
    let height = real(
        "height",
        "height along the link's z axis of a rectangle section",
        "m",
        0.02,
        0.0,
    );
    let air_damping = real(
        "gamma",
        "air damping gamma per unit length on the transverse velocities (Korayem & Shafei, eq. 44)",
        "Pa.s",
        def.air_damping,
        0.0,
    );
    let kelvin_voigt = real(
        "kv",
        "Kelvin-Voigt coefficient K_v: sigma = E eps + K_v d(eps)/dt on the bending curvature (Korayem & Shafei, eq. 44), axial strain and twist (retardation time K_v/E)",
        "Pa.s",
        def.kelvin_voigt,
        0.0,
    );
    let poisson_ratio = b
        .real(
            format!("link[{i}].nu"),
            format!("Poisson ratio of link {i}: G = E/(2(1+nu)), Cowper shear factor"),
        )
        .unit("1")
        .start(def.poisson_ratio)
        .min(-0.999)
        .max(0.499)
        .parameter();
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
        for j in 1..=count_of(modes, kind) {
            delta.push(
                b.real(
                    format!("link[{i}].{name}.delta[{j}]"),
                    format!(
                        "modal coordinate of {what} mode {j} of link {i} ({scale} it contributes)"
                    ),
                )
                .unit(unit)
                .output(),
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
                .output(),
            );
        }
    }
    LinkHandles {
        youngs_modulus,
        poisson_ratio,
        density,
        length,
        section,
        radius,
        inner_radius,
        width,
        height,
        air_damping,
        kelvin_voigt,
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
        let def = MobileManipulatorParams::mobile_flex2();
        let pf = def.platform;
        let links = cfg
            .links
            .iter()
            .enumerate()
            .map(|(i, m)| declare_link(b, i + 1, m, cfg.basis))
            .collect();
        let mut real = |name: &str, what: &str, unit: &'static str, start: f64| {
            b.real(name, what)
                .unit(unit)
                .start(start)
                .min(0.0)
                .parameter()
        };
        let tip_mass = real(
            "tip.mass",
            "point mass at the tip of the last link",
            "kg",
            def.tip_mass,
        );
        let g = real(
            "g",
            "gravitational acceleration, along -z of the world",
            "m/s2",
            def.gravity,
        );
        let platform_mass = real(
            "platform.mass",
            "M_pw: mass of platform and wheels",
            "kg",
            pf.mass,
        );
        let platform_yaw_inertia = real(
            "platform.yaw_inertia",
            "I_pw: yaw inertia of platform and wheels about the vertical through G",
            "kg.m2",
            pf.yaw_inertia,
        );
        let wheel_inertia = real(
            "platform.wheel_inertia",
            "I_w: inertia of each driving wheel about its axle",
            "kg.m2",
            pf.wheel_inertia,
        );
        let wheel_radius = real(
            "platform.wheel_radius",
            "r_a: radius of the driving wheels",
            "m",
            pf.wheel_radius,
        );
        let half_track = real(
            "platform.half_track",
            "b: distance from A (mid-axle) to each driving wheel",
            "m",
            pf.half_track,
        );
        let com_offset = b
            .real(
                "platform.com_offset",
                "d: distance from A forward to G, the centre of mass below the arm base O1",
            )
            .unit("m")
            .start(pf.com_offset)
            .parameter();
        let base_height = b
            .real(
                "base.height",
                "height of the arm base O1 above G (enters only positions and gravity)",
            )
            .unit("m")
            .start(pf.base_height)
            .parameter();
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
        declare_flex_states(b, &modes, &tau, tau_r, tau_l);
        let q = (1..=n)
            .map(|i| {
                b.real(format!("q[{i}]"), format!("angle of joint {i}"))
                    .angle()
                    .output()
            })
            .collect();
        let qd = (1..=n)
            .map(|i| {
                b.real(format!("qd[{i}]"), format!("rate of joint {i}"))
                    .unit("rad/s")
                    .display("deg/s")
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
        let base = array(|k| {
            let (name, what, unit, disp) = base_out[k];
            let d = b.real(name, what).unit(unit);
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
        let wheels = array(|k| {
            let (name, what, unit) = wheel_out[k];
            b.real(name, what).unit(unit).output()
        });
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
            .output()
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
            .output()
        });
        let ee_r = array(|k| {
            let (r, c) = (k / 3 + 1, k % 3 + 1);
            b.real(
                format!("ee.R[{r},{c}]"),
                format!("end-effector rotation matrix, row {r} column {c} (world from tip frame)"),
            )
            .unit("1")
            .output()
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
            .output()
        });
        let kinetic = b
            .real(
                "energy.kinetic",
                "kinetic energy T of platform, wheels and links",
            )
            .unit("J")
            .output();
        let potential = b
            .real(
                "energy.potential",
                "potential energy V: gravity of links and tip mass (A on the ground = 0) plus strain",
            )
            .unit("J")
            .output();
        let dissipated = b
            .real(
                "energy.dissipated",
                "energy dissipated by air damping and Kelvin-Voigt since the start (integral of 2D)",
            )
            .unit("J")
            .output();
        let input_work = b
            .real(
                "energy.input",
                "work done by joint and wheel torques since the start",
            )
            .unit("J")
            .output();
        let mut all_inputs = tau.clone();
        all_inputs.extend([tau_r, tau_l]);
        let input_power = b
            .real(
                "power.input",
                "power of the joint and wheel torques, sum tau_i qd_i + tauR wR + tauL wL",
            )
            .unit("W")
            .output_fed_by(&all_inputs);
        // Declared last: the value references of the earlier variables stay as they were.
        let armature = (1..=n)
            .map(|i| {
                b.real(
                    format!("joint[{i}].armature"),
                    format!(
                        "reflected rotor inertia of the motor of joint {i}, on the joint's diagonal of the mass matrix (0: the paper's case)"
                    ),
                )
                .unit("kg.m2")
                .start(0.0)
                .min(0.0)
                .parameter()
            })
            .collect();
        // Declared after the armatures, so that every other variable keeps its value reference.
        let quasi_static = b.boolean_parameter(
            "model.quasi_static_axial_torsion",
            "axial and torsional modes quasi-static: their inertia and damping neglected, their \
             stiffness kept (the deflection follows the load; their states stay 0, their \
             delta outputs are the solved deflection, their deltad 0); off = the paper's model",
            false,
        );
        FlexLayout {
            armature,
            links,
            tip_mass,
            g,
            platform_mass,
            platform_yaw_inertia,
            wheel_inertia,
            wheel_radius,
            half_track,
            com_offset,
            base_height,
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
        }
    }

    fn build(
        cfg: &'static FlexConfig,
        l: &'static FlexLayout,
        p: &Parameters,
    ) -> Result<Self, String> {
        let params = Self::params(cfg, l, p)?;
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
        Ok(MobileFlex {
            qs,
            resolved: vec![0.0; lay.len],
            scratch: vec![0.0; lay.len],
            ws: mm.workspace(),
            tau: vec![0.0; cfg.links.len()],
            n_dyn: lay.len,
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
        let (tau_r, tau_l) = self.torques(u);
        let nd = self.n_dyn;
        let lay = self.mm.layout();
        let dissipation = if let Some(qs) = self.qs.as_mut() {
            qs.derivatives(
                &self.mm,
                &mut self.ws,
                &x[..nd],
                &self.tau,
                tau_r,
                tau_l,
                &mut dx[..nd],
            )
            .map_err(|e| e.to_string())?;
            // The quasi-static rates are zero whatever x holds for them.
            self.mm.dissipation_power(qs.u())
        } else {
            self.mm
                .derivatives(
                    &mut self.ws,
                    &x[..nd],
                    &self.tau,
                    tau_r,
                    tau_l,
                    &mut dx[..nd],
                )
                .map_err(|e| e.to_string())?;
            self.mm.dissipation_power(&x[lay.velocities..nd])
        };
        dx[nd] = dissipation.map_err(|e| e.to_string())?;
        dx[nd + 1] = self.input_power(x, tau_r, tau_l);
        Ok(())
    }

    fn outputs(&mut self, _t: f64, x: &[f64], u: &[f64], y: &mut [f64]) -> Result<(), String> {
        let (tau_r, tau_l) = self.torques(u);
        let l = self.l;
        let nd = self.n_dyn;
        let lay = self.mm.layout();
        let xd = if let Some(qs) = self.qs.as_mut() {
            // Solve the quasi-static deflection at this state and input.
            qs.derivatives(
                &self.mm,
                &mut self.ws,
                &x[..nd],
                &self.tau,
                tau_r,
                tau_l,
                &mut self.scratch,
            )
            .map_err(|e| e.to_string())?;
            qs.resolved_state(&self.mm, &x[..nd], &mut self.resolved);
            &self.resolved[..]
        } else {
            &x[..nd]
        };
        let v = lay.velocities;
        for (k, (lm, h)) in self.mm.links().iter().zip(&l.links).enumerate() {
            let o = lm.offset();
            y[l.q[k].0] = xd[o];
            y[l.qd[k].0] = xd[v + o];
            for j in 0..h.delta.len() {
                y[h.delta[j].0] = xd[o + 1 + j];
                y[h.deltad[j].0] = xd[v + o + 1 + j];
            }
        }
        let pf = self.mm.params().platform;
        let (va, phid) = (xd[v + lay.theta], xd[v + lay.theta + 1]);
        let base = [xd[lay.pose], xd[lay.pose + 1], xd[lay.pose + 2], va, phid];
        for (r, val) in l.base.iter().zip(base) {
            y[r.0] = val;
        }
        let wheels = [
            xd[lay.wheels],
            xd[lay.wheels + 1],
            (va + pf.half_track * phid) / pf.wheel_radius,
            (va - pf.half_track * phid) / pf.wheel_radius,
        ];
        for (r, val) in l.wheels.iter().zip(wheels) {
            y[r.0] = val;
        }
        let err = |e: crate::dynamics::flexible::FlexError| e.to_string();
        let pose = self.mm.end_effector_pose(&mut self.ws, xd).map_err(err)?;
        let quat = super::quaternion_wxyz(&pose.rotation);
        for i in 0..3 {
            y[l.ee_p[i].0] = pose.position[i];
            for c in 0..3 {
                y[l.ee_r[3 * i + c].0] = pose.rotation[(i, c)];
            }
        }
        for (r, val) in l.ee_quat.iter().zip(quat) {
            y[r.0] = val;
        }
        let rigid = self
            .mm
            .rigid_end_effector_position(&mut self.ws, xd)
            .map_err(err)?;
        for i in 0..3 {
            y[l.ee_p_rigid[i].0] = rigid[i];
        }
        let (theta, uq) = (&xd[..lay.theta], &xd[v..]);
        y[l.kinetic.0] = self
            .mm
            .kinetic_energy(&mut self.ws, theta, uq)
            .map_err(err)?;
        y[l.potential.0] = self.mm.potential_energy(&mut self.ws, theta).map_err(err)?;
        y[l.dissipated.0] = x[nd];
        y[l.input_work.0] = x[nd + 1];
        y[l.input_power.0] = self.input_power(x, tau_r, tau_l);
        Ok(())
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
        let Ok(pts) = self.mm.skeleton(&mut self.ws, &x[..nd]) else {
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
            .deflected_links(&mut self.ws, &x[..nd], 12, DEFLECTION_MAGNIFY)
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
}
