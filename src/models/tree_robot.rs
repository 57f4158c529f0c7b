//! Every rigid robot described at run time (a URDF, a DH table) as an FMU: joint torques in;
//! joint states, accelerations, frame poses and energies out; masses, centres of mass,
//! inertias, friction, armature and gravity as parameters, so that studies can vary them.
//!
//! Joints are numbered 1..n in the description's order, which is Pinocchio's
//! (`model.names[1:]` of `buildModelFromUrdf`), so the two compare index by index.
//!
//! State: `[q(nq), v(nv), E_dissipated, W_input]`, with for a free root `q = [p, quat(w, x,
//! y, z), joints]` and `v = [v_lin, w]` in the root body frame (Pinocchio's FreeFlyer); the
//! quaternion is a non-minimal coordinate, renormalised on every accepted step.

use crate::cosim::interface::{
    InputRef, InterfaceBuilder, OutputRef, ParamRef, Parameters, RealDecl, StateRef,
};
use crate::cosim::model::forward_mode;
use crate::cosim::scene::{colors, Part};
use crate::cosim::ModelEntry;
use crate::cosim::{Model, Scene, Shape, Sketch};
use crate::dynamics::end_stop::EndStops;
use crate::dynamics::kinematic_tree::description::{
    inertia_matrix, Geometry, Inertial, JointKind, RobotDescription, RootJoint,
};
use crate::dynamics::kinematic_tree::{AbaDerivatives, KinematicTree, TreeData};
use crate::dynamics::serial_chain::JointDrive;
use crate::dynamics::spatial::Real;
use crate::models::ports::{components, EnergyOutputs, EnergyStates, WXYZ, XYZ};
use crate::models::stop_params::{StopKind, StopParams};
use crate::robot_import::urdf::{check_inertia, rpy_matrix};
use nalgebra::{Matrix3, Vector3};
use num_dual::Dual64;
use std::collections::HashSet;

/// Regularisation velocity of the Coulomb friction (rad/s or m/s), as the serial arms use.
const FRICTION_VELOCITY: f64 = 1e-3;

/// The catalog entry of a generated tree robot; `identity` = the manifest bytes.
pub fn entry(id: &str, robot: RobotDescription, identity: &[u8]) -> Result<ModelEntry, String> {
    // Refuse a broken description before declaring anything from it.
    KinematicTree::new(&robot).map_err(|e| e.to_string())?;
    let config = TreeConfig::new(robot);
    let description = format!(
        "{} ({} joints{}, {} bodies) from {}, torque-driven",
        config.robot.name,
        config.joints.len(),
        match config.robot.root {
            RootJoint::Fixed => "",
            RootJoint::Free => " on a free-floating base",
        },
        config.bodies.len(),
        config.robot.source
    );
    let doc = documentation(&config);
    Ok(ModelEntry::with_identity::<TreeRobot>(
        config,
        id,
        &description,
        doc,
        identity,
    ))
}

/// The description and the names the interface derives from it.
pub struct TreeConfig {
    pub robot: RobotDescription,
    /// Indices into `robot.joints` of joints 1..n.
    pub joints: Vec<usize>,
    /// Indices into `robot.links` of the links with mass parameters (`link[k]`, k = 1..).
    pub bodies: Vec<usize>,
    /// (link index, identifier used in `frame.<identifier>`).
    pub frames: Vec<(usize, String)>,
}

impl TreeConfig {
    pub fn new(robot: RobotDescription) -> Self {
        let joints: Vec<usize> = robot.moving_joints().collect();
        // Bodies in tree order: the root link, then each joint's child.
        let order = std::iter::once(robot.root_link).chain(robot.joints.iter().map(|j| j.child));
        let bodies = order
            .filter(|&l| robot.links[l].inertial.is_some())
            .collect();
        let mut used = HashSet::new();
        let frames = robot
            .frames
            .iter()
            .map(|&l| (l, unique_identifier(&robot.links[l].name, &mut used)))
            .collect();
        TreeConfig {
            robot,
            joints,
            bodies,
            frames,
        }
    }

    fn nq(&self) -> usize {
        self.joints.len()
            + if self.robot.root == RootJoint::Free {
                7
            } else {
                0
            }
    }

    fn nv(&self) -> usize {
        self.joints.len()
            + if self.robot.root == RootJoint::Free {
                6
            } else {
                0
            }
    }
}

/// A link name as an FMI identifier (FMI 2.0 §2.2.9 structured names): every character
/// other than an ASCII letter, digit or `_` becomes `_`, a leading digit gets a `_` before
/// it, and a name already taken gets `_2`, `_3`, … appended.
pub fn identifier(name: &str) -> String {
    let mut s: String = name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect();
    if s.is_empty() || s.starts_with(|c: char| c.is_ascii_digit()) {
        s.insert(0, '_');
    }
    s
}

fn unique_identifier(name: &str, used: &mut HashSet<String>) -> String {
    let base = identifier(name);
    let mut s = base.clone();
    let mut k = 2;
    while !used.insert(s.clone()) {
        s = format!("{base}_{k}");
        k += 1;
    }
    s
}

struct BodyParams {
    mass: ParamRef,
    com: [ParamRef; 3],
    inertia: [ParamRef; 6],
}

struct FrameOutputs {
    link: usize,
    p: [OutputRef; 3],
    quat: [OutputRef; 4],
}

struct RootHandles {
    p0: [ParamRef; 3],
    quat0: [ParamRef; 4],
    v0: [ParamRef; 3],
    w0: [ParamRef; 3],
    p: [OutputRef; 3],
    quat: [OutputRef; 4],
    v: [OutputRef; 3],
    w: [OutputRef; 3],
}

/// Handles of every variable of a tree-robot FMU.
pub struct TreeLayout {
    g: ParamRef,
    q0: Vec<ParamRef>,
    qd0: Vec<ParamRef>,
    viscous: Vec<ParamRef>,
    coulomb: Vec<ParamRef>,
    armature: Vec<ParamRef>,
    /// `joint[i].q_min`, `joint[i].q_max` of the joints with a URDF range.
    range: Vec<Option<[ParamRef; 2]>>,
    /// Stops of the revolute joints and of the prismatic ones (where the robot has such
    /// joints with a range); off (stiffness 0) by default.
    stops: Option<StopParams>,
    linear_stops: Option<StopParams>,
    bodies: Vec<BodyParams>,
    root: Option<RootHandles>,
    tau: Vec<InputRef>,
    q: Vec<OutputRef>,
    qd: Vec<OutputRef>,
    qdd: Vec<OutputRef>,
    frames: Vec<FrameOutputs>,
    energy: EnergyOutputs,
    power: OutputRef,
}

impl TreeLayout {
    /// Where the joints start in q and in v: after the free root's 7 (position, quaternion)
    /// and 6 (twist) coordinates, or at 0.
    fn joint_offsets(&self) -> (usize, usize) {
        if self.root.is_some() {
            (7, 6)
        } else {
            (0, 0)
        }
    }
}

/// The tree-robot model: the engine in f64 (simulation) and in dual numbers (exact
/// directional derivatives), drives, initial state.
pub struct TreeRobot {
    f: Engine<f64>,
    dual: Engine<Dual64>,
    cfg: &'static TreeConfig,
    l: &'static TreeLayout,
    drives: Vec<JointDrive>,
    /// The joint-range stops, one per moving joint (stiffness 0: none).
    stops: Vec<EndStops>,
    x0: Vec<f64>,
    /// The analytical Jacobian of `f` at the last point asked (fixed root only).
    jacobian: Option<Box<StateJacobian>>,
}

/// The tree engine over the scalar `T` (immutable) with its workspace; `f` and `g` of the
/// model are written once, generic in `T`.
struct Engine<T: Real> {
    tree: KinematicTree<T>,
    data: TreeData<T>,
    /// Scratch: joint torques after friction, dq/dt (sized once).
    tau: Vec<T>,
    qdot: Vec<T>,
}

const INERTIA: [&str; 6] = ["ixx", "ixy", "ixz", "iyy", "iyz", "izz"];

/// The URDF position range of moving joint `i`, for the joints that can have stops: revolute
/// and prismatic joints whose `<limit>` gives `lower < upper` (continuous joints have none).
fn joint_range(cfg: &TreeConfig, i: usize) -> Option<(f64, f64)> {
    let j = &cfg.robot.joints[cfg.joints[i]];
    match (j.kind, j.limit) {
        (JointKind::Revolute | JointKind::Prismatic, Some(l)) if l.lower < l.upper => {
            Some((l.lower, l.upper))
        }
        _ => None,
    }
}

fn joint_unit(kind: JointKind) -> (&'static str, &'static str, &'static str, &'static str) {
    // (position, rate, acceleration, effort)
    match kind {
        JointKind::Prismatic => ("m", "m/s", "m/s2", "N"),
        _ => ("rad", "rad/s", "rad/s2", "N.m"),
    }
}

/// The continuous states of a tree robot for Model Exchange, in state-vector order
/// `[root p, root quat, q, root v, root w, qd, E_dissipated, W_input]` (root parts only for a
/// free root).
struct States {
    root_p: Vec<StateRef>,
    root_quat: Vec<StateRef>,
    q: Vec<StateRef>,
    root_v: Vec<StateRef>,
    root_w: Vec<StateRef>,
    qd: Vec<StateRef>,
    /// Every velocity state (root twist, then joint rates).
    v: Vec<StateRef>,
    /// What the accelerations depend on: the root attitude (gravity in the body frame), the
    /// joint positions and every velocity; not the root position.
    dynamics: Vec<StateRef>,
    dissipated: StateRef,
    input: StateRef,
}

impl States {
    /// The states a link's world pose depends on: the root pose and the joints on its path
    /// from the root.
    fn pose_of(&self, cfg: &TreeConfig, link: usize) -> Vec<StateRef> {
        let robot = &cfg.robot;
        let mut deps: Vec<StateRef> = self.root_p.iter().chain(&self.root_quat).copied().collect();
        let mut l = link;
        while let Some(j) = robot.joints.iter().position(|j| j.child == l) {
            if let Some(i) = cfg.joints.iter().position(|&k| k == j) {
                deps.push(self.q[i]);
            }
            l = robot.joints[j].parent;
        }
        deps
    }
}

/// Declares the states and the structure of their derivatives: `q' = qd`; for a free root
/// `p' = R(quat)·v` and `quat' = ½ quat ⊗ (0, w)` (each component independent of itself);
/// `v' = ABA(attitude, q, v, tau)`; `E_dissipated' = friction(qd)·qd`, `W_input' = tau·qd`.
fn declare_states(cfg: &TreeConfig, b: &mut InterfaceBuilder, tau: &[InputRef]) -> States {
    let robot = &cfg.robot;
    let joint = |i: usize| &robot.joints[cfg.joints[i]];
    let free = robot.root == RootJoint::Free;
    let n = cfg.joints.len();
    let vector = |b: &mut InterfaceBuilder,
                  name: &str,
                  k: usize,
                  what: &str,
                  u: &'static str,
                  du: &'static str| {
        (0..if free { k } else { 0 })
            .map(|c| b.state(&format!("{name}[{}]", c + 1), what, Some(u), Some(du)))
            .collect::<Vec<_>>()
    };
    let root_p = vector(b, "root.p", 3, "root position (world)", "m", "m/s");
    let root_quat = vector(
        b,
        "root.quat",
        4,
        "root attitude quaternion (w, x, y, z)",
        "1",
        "1/s",
    );
    let q: Vec<StateRef> = (0..n)
        .map(|i| {
            let (u, du, ..) = joint_unit(joint(i).kind);
            b.state(
                &format!("q[{}]", i + 1),
                format!("position of joint {}", i + 1),
                Some(u),
                Some(du),
            )
        })
        .collect();
    let root_v = vector(
        b,
        "root.v",
        3,
        "root linear velocity (root body frame)",
        "m/s",
        "m/s2",
    );
    let root_w = vector(
        b,
        "root.w",
        3,
        "root angular velocity (root body frame)",
        "rad/s",
        "rad/s2",
    );
    let qd: Vec<StateRef> = (0..n)
        .map(|i| {
            let (_, u, du, _) = joint_unit(joint(i).kind);
            b.state(
                &format!("qd[{}]", i + 1),
                format!("rate of joint {}", i + 1),
                Some(u),
                Some(du),
            )
        })
        .collect();
    let v: Vec<StateRef> = root_v.iter().chain(&root_w).chain(&qd).copied().collect();
    let dynamics: Vec<StateRef> = root_quat.iter().chain(&q).chain(&v).copied().collect();
    let attitude_and_v: Vec<StateRef> = root_quat.iter().chain(&root_v).copied().collect();
    for &s in &root_p {
        b.derivative_depends(s, &attitude_and_v, &[]);
    }
    for (c, &s) in root_quat.iter().enumerate() {
        let others: Vec<StateRef> = root_quat
            .iter()
            .enumerate()
            .filter(|(k, _)| *k != c)
            .map(|(_, r)| *r)
            .chain(root_w.iter().copied())
            .collect();
        b.derivative_depends(s, &others, &[]);
    }
    for i in 0..n {
        b.derivative_depends(q[i], &[qd[i]], &[]);
    }
    for &s in &v {
        b.derivative_depends(s, &dynamics, tau);
    }
    // Friction and the stops' dampers: the rates, and the positions of joints with stops.
    let lossy: Vec<StateRef> = qd
        .iter()
        .copied()
        .chain(
            (0..n)
                .filter(|&i| joint_range(cfg, i).is_some())
                .map(|i| q[i]),
        )
        .collect();
    let [dissipated, input] = super::energy_states(b, &lossy, &qd, tau);
    States {
        root_p,
        root_quat,
        q,
        root_v,
        root_w,
        qd,
        v,
        dynamics,
        dissipated,
        input,
    }
}

/// A joint quantity in `unit`, shown in degrees where it is an angle.
fn joint_real<'a>(
    b: &'a mut InterfaceBuilder,
    name: String,
    what: String,
    unit: &'static str,
) -> RealDecl<'a> {
    let d = b.real(name, what).unit(unit);
    match unit {
        "rad" => d.display("deg"),
        "rad/s" => d.display("deg/s"),
        _ => d,
    }
}

impl Model for TreeRobot {
    type Config = TreeConfig;
    type Layout = TreeLayout;

    fn declare(cfg: &TreeConfig, b: &mut InterfaceBuilder) -> TreeLayout {
        let robot = &cfg.robot;
        let g = b
            .real("g", "gravitational acceleration along world -z")
            .unit("m/s2")
            .min(0.0)
            .start(robot.gravity)
            .parameter();
        let joint = |i: usize| &robot.joints[cfg.joints[i]];
        let n = cfg.joints.len();
        let kind_name = |k: JointKind| match k {
            JointKind::Revolute => "revolute",
            JointKind::Continuous => "continuous",
            JointKind::Prismatic => "prismatic",
            JointKind::Fixed => "fixed",
        };
        let label = |i: usize| {
            format!(
                "joint {} ('{}', {})",
                i + 1,
                joint(i).name,
                kind_name(joint(i).kind)
            )
        };
        let q0 = (0..n)
            .map(|i| {
                let (u, ..) = joint_unit(joint(i).kind);
                joint_real(
                    b,
                    format!("q0[{}]", i + 1),
                    format!("initial position of {}", label(i)),
                    u,
                )
                .start(0.0)
                .parameter()
            })
            .collect();
        let qd0 = (0..n)
            .map(|i| {
                let (_, u, ..) = joint_unit(joint(i).kind);
                joint_real(
                    b,
                    format!("qd0[{}]", i + 1),
                    format!("initial rate of {}", label(i)),
                    u,
                )
                .start(0.0)
                .parameter()
            })
            .collect();
        let drive = |b: &mut InterfaceBuilder,
                     field: &str,
                     what: &str,
                     start: &dyn Fn(usize) -> f64|
         -> Vec<ParamRef> {
            (0..n)
                .map(|i| {
                    let unit = match (field, joint(i).kind) {
                        ("viscous", JointKind::Prismatic) => "N.s/m",
                        ("viscous", _) => "N.m.s/rad",
                        ("coulomb", JointKind::Prismatic) => "N",
                        ("coulomb", _) => "N.m",
                        (_, JointKind::Prismatic) => "kg",
                        _ => "kg.m2",
                    };
                    b.real(
                        format!("joint[{}].{field}", i + 1),
                        format!("{what} of {}", label(i)),
                    )
                    .unit(unit)
                    .min(0.0)
                    .start(start(i))
                    .parameter()
                })
                .collect()
        };
        let viscous = drive(
            b,
            "viscous",
            "viscous friction coefficient (URDF dynamics damping)",
            &|i| joint(i).damping,
        );
        let coulomb = drive(
            b,
            "coulomb",
            "Coulomb friction, tanh-regularised (URDF dynamics friction)",
            &|i| joint(i).friction,
        );
        let armature = drive(
            b,
            "armature",
            "rotor inertia reflected to the joint",
            &|i| joint(i).armature,
        );
        let range = (0..n)
            .map(|i| {
                let (lower, upper) = joint_range(cfg, i)?;
                let (u, ..) = joint_unit(joint(i).kind);
                let end = |b: &mut InterfaceBuilder, name: &str, what: &str, v: f64| {
                    joint_real(
                        b,
                        format!("joint[{}].{name}", i + 1),
                        format!(
                            "{what} of the range of {} (URDF limit; stops act beyond it)",
                            label(i)
                        ),
                        u,
                    )
                    .start(v)
                    .parameter()
                };
                Some([
                    end(b, "q_min", "lower end", lower),
                    end(b, "q_max", "upper end", upper),
                ])
            })
            .collect::<Vec<_>>();
        let has = |kind: JointKind| (0..n).any(|i| joint(i).kind == kind && range[i].is_some());
        let stops = has(JointKind::Revolute).then(|| {
            StopParams::declare(
                b,
                "stop.",
                "the revolute joints",
                "[joint[i].q_min, joint[i].q_max]; off by default",
                StopKind::Rotational,
                (0.0, 0.0),
            )
        });
        let linear_stops = has(JointKind::Prismatic).then(|| {
            StopParams::declare(
                b,
                "stop.linear.",
                "the prismatic joints",
                "[joint[i].q_min, joint[i].q_max]; off by default",
                StopKind::Linear,
                (0.0, 0.0),
            )
        });
        let bodies = cfg
            .bodies
            .iter()
            .enumerate()
            .map(|(k, &li)| {
                let link = &robot.links[li];
                let Inertial { mass, com, inertia } = link.inertial.expect("bodies have inertials");
                let prefix = format!("link[{}]", k + 1);
                BodyParams {
                    mass: b
                        .real(
                            format!("{prefix}.mass"),
                            format!("mass of link '{}'", link.name),
                        )
                        .unit("kg")
                        .min(0.0)
                        .start(mass)
                        .parameter(),
                    com: components(
                        b,
                        &format!("{prefix}.com"),
                        &format!(
                            "centre of mass of link '{}', {{}} in the link frame",
                            link.name
                        ),
                        XYZ,
                        |c, d| d.unit("m").start(com[c]).parameter(),
                    ),
                    inertia: components(
                        b,
                        &format!("{prefix}.inertia"),
                        &format!(
                            "inertia {{}} of link '{}' about its centre of mass, link-frame axes",
                            link.name
                        ),
                        INERTIA,
                        |c, d| d.unit("kg.m2").start(inertia[c]).parameter(),
                    ),
                }
            })
            .collect();
        let root = (robot.root == RootJoint::Free).then(|| RootHandles {
            p0: components(
                b,
                "root.p0",
                "initial root position {} (world)",
                XYZ,
                |_, d| d.unit("m").start(0.0).parameter(),
            ),
            quat0: components(
                b,
                "root.quat0",
                "initial root attitude quaternion {} (root to world; normalised)",
                WXYZ,
                |c, d| {
                    d.unit("1")
                        .start(if c == 0 { 1.0 } else { 0.0 })
                        .parameter()
                },
            ),
            v0: components(
                b,
                "root.v0",
                "initial root linear velocity {} (root body frame)",
                XYZ,
                |_, d| d.unit("m/s").start(0.0).parameter(),
            ),
            w0: components(
                b,
                "root.w0",
                "initial root angular velocity {} (root body frame)",
                XYZ,
                |_, d| d.unit("rad/s").start(0.0).parameter(),
            ),
            p: [OutputRef(0); 3],
            quat: [OutputRef(0); 4],
            v: [OutputRef(0); 3],
            w: [OutputRef(0); 3],
        });
        let tau: Vec<InputRef> = (0..n)
            .map(|i| {
                let (.., u) = joint_unit(joint(i).kind);
                b.real(
                    format!("tau[{}]", i + 1),
                    format!("actuator effort at {}", label(i)),
                )
                .unit(u)
                .input()
            })
            .collect();
        let st = declare_states(cfg, b, &tau);
        let q = (0..n)
            .map(|i| {
                let (u, ..) = joint_unit(joint(i).kind);
                joint_real(
                    b,
                    format!("q[{}]", i + 1),
                    format!("position of {}", label(i)),
                    u,
                )
                .of_states(&[st.q[i]])
                .output()
            })
            .collect();
        let qd = (0..n)
            .map(|i| {
                let (_, u, ..) = joint_unit(joint(i).kind);
                joint_real(
                    b,
                    format!("qd[{}]", i + 1),
                    format!("rate of {}", label(i)),
                    u,
                )
                .of_states(&[st.qd[i]])
                .output()
            })
            .collect();
        let qdd = (0..n)
            .map(|i| {
                let (_, _, u, _) = joint_unit(joint(i).kind);
                b.real(
                    format!("qdd[{}]", i + 1),
                    format!("acceleration of {}", label(i)),
                )
                .unit(u)
                .of_states(&st.dynamics)
                .output_fed_by(&tau)
            })
            .collect();
        let root = root.map(|mut r| {
            r.p = components(b, "root.p", "root position {} (world)", XYZ, |c, d| {
                d.unit("m").of_states(&[st.root_p[c]]).output()
            });
            r.quat = components(
                b,
                "root.quat",
                "root attitude quaternion {} (root to world)",
                WXYZ,
                |c, d| d.unit("1").of_states(&[st.root_quat[c]]).output(),
            );
            r.v = components(
                b,
                "root.v",
                "root linear velocity {} (root body frame)",
                XYZ,
                |c, d| d.unit("m/s").of_states(&[st.root_v[c]]).output(),
            );
            r.w = components(
                b,
                "root.w",
                "root angular velocity {} (root body frame)",
                XYZ,
                |c, d| d.unit("rad/s").of_states(&[st.root_w[c]]).output(),
            );
            r
        });
        let frames = cfg
            .frames
            .iter()
            .map(|(link, ident)| {
                let name = &robot.links[*link].name;
                let pose = st.pose_of(cfg, *link);
                FrameOutputs {
                    link: *link,
                    p: components(
                        b,
                        &format!("frame.{ident}.p"),
                        &format!("origin of link '{name}', {{}} (world)"),
                        XYZ,
                        |_, d| d.unit("m").of_states(&pose).output(),
                    ),
                    quat: components(
                        b,
                        &format!("frame.{ident}.quat"),
                        &format!(
                            "attitude of link '{name}', quaternion {{}} (link to world, w >= 0)"
                        ),
                        WXYZ,
                        |_, d| d.unit("1").of_states(&pose).output(),
                    ),
                }
            })
            .collect();
        let kinetic: Vec<StateRef> = st.q.iter().chain(&st.v).copied().collect();
        let potential: Vec<StateRef> = st
            .root_p
            .iter()
            .chain(&st.root_quat)
            .chain(&st.q)
            .copied()
            .collect();
        let energy = EnergyOutputs::declare(
            b,
            EnergyStates {
                kinetic: &kinetic,
                potential: &potential,
                dissipated: st.dissipated,
                input: st.input,
            },
        );
        let power = b
            .real("power.input", "power of the joint efforts, sum tau_i qd_i")
            .unit("W")
            .of_states(&st.qd)
            .output_fed_by(&tau);
        b.default_experiment(2.0, 1e-3);
        TreeLayout {
            g,
            q0,
            qd0,
            viscous,
            coulomb,
            armature,
            range,
            stops,
            linear_stops,
            bodies,
            root,
            tau,
            q,
            qd,
            qdd,
            frames,
            energy,
            power,
        }
    }

    fn build(
        cfg: &'static TreeConfig,
        l: &'static TreeLayout,
        p: &Parameters,
    ) -> Result<Self, String> {
        let mut robot = cfg.robot.clone();
        robot.gravity = p.real(l.g);
        let mut drives = Vec::with_capacity(cfg.joints.len());
        for (i, &ji) in cfg.joints.iter().enumerate() {
            let d = JointDrive {
                viscous: p.real(l.viscous[i]),
                coulomb: p.real(l.coulomb[i]),
                armature: p.real(l.armature[i]),
            };
            for (what, v) in [
                ("viscous", d.viscous),
                ("coulomb", d.coulomb),
                ("armature", d.armature),
            ] {
                if v.is_nan() || v < 0.0 {
                    return Err(format!("joint[{}].{what} = {v} must be >= 0", i + 1));
                }
            }
            let j = &mut robot.joints[ji];
            j.damping = d.viscous;
            j.friction = d.coulomb;
            j.armature = d.armature;
            drives.push(d);
        }
        let mut stops = Vec::with_capacity(cfg.joints.len());
        for (i, range) in l.range.iter().enumerate() {
            let family = match cfg.robot.joints[cfg.joints[i]].kind {
                JointKind::Prismatic => &l.linear_stops,
                _ => &l.stops,
            };
            let (stiffness, damping) = family.as_ref().map_or((0.0, 0.0), |f| f.values(p));
            let (lower, upper) = range.map_or((0.0, 0.0), |[lo, hi]| (p.real(lo), p.real(hi)));
            if range.is_some() && (lower >= upper || lower.is_nan() || upper.is_nan()) {
                return Err(format!(
                    "joint[{0}].q_min = {lower} must be below joint[{0}].q_max = {upper}",
                    i + 1
                ));
            }
            stops.push(EndStops {
                lower,
                upper,
                stiffness: if range.is_some() { stiffness } else { 0.0 },
                damping,
            });
        }
        for (k, (&li, h)) in cfg.bodies.iter().zip(&l.bodies).enumerate() {
            let mass = p.real(h.mass);
            if mass.is_nan() || mass < 0.0 {
                return Err(format!("link[{}].mass = {mass} must be >= 0", k + 1));
            }
            let com = p.reals(&h.com);
            let c = p.reals(&h.inertia);
            let i = inertia_matrix(&c);
            check_inertia(&i).map_err(|why| format!("link[{}].inertia {why}", k + 1))?;
            robot.links[li].inertial = Some(Inertial {
                mass,
                com,
                inertia: c,
            });
        }
        let tree = KinematicTree::new(&robot).map_err(|e| e.to_string())?;
        let (nq, nv) = (cfg.nq(), cfg.nv());
        let mut x0 = vec![0.0; nq + nv + 2];
        let (jq, jv) = match &l.root {
            Some(r) => {
                let quat = p.reals(&r.quat0);
                let norm = quat.iter().map(|c| c * c).sum::<f64>().sqrt();
                if norm.is_nan() || norm <= 1e-9 {
                    return Err(format!(
                        "root.quat0 = {quat:?} has no direction: it must be a non-zero quaternion"
                    ));
                }
                x0[..3].copy_from_slice(&p.reals(&r.p0));
                for c in 0..4 {
                    x0[3 + c] = quat[c] / norm;
                }
                x0[nq..nq + 3].copy_from_slice(&p.reals(&r.v0));
                x0[nq + 3..nq + 6].copy_from_slice(&p.reals(&r.w0));
                (7, nq + 6)
            }
            None => (0, nq),
        };
        for i in 0..cfg.joints.len() {
            x0[jq + i] = p.real(l.q0[i]);
            x0[jv + i] = p.real(l.qd0[i]);
        }
        let jacobian = tree
            .has_analytic_derivatives()
            .then(|| Box::new(StateJacobian::new(&tree, x0.len())));
        Ok(TreeRobot {
            jacobian,
            dual: Engine::new(tree.cast()),
            f: Engine::new(tree),
            cfg,
            l,
            drives,
            stops,
            x0,
        })
    }

    fn state_len(&self) -> usize {
        self.x0.len()
    }

    fn initial_state(&mut self, x: &mut [f64]) -> Result<(), String> {
        x.copy_from_slice(&self.x0);
        Ok(())
    }

    fn derivatives(&mut self, _t: f64, x: &[f64], u: &[f64], dx: &mut [f64]) -> Result<(), String> {
        self.f
            .derivatives(self.cfg, self.l, &self.drives, &self.stops, x, u, dx)
    }

    fn outputs(&mut self, _t: f64, x: &[f64], u: &[f64], y: &mut [f64]) -> Result<(), String> {
        self.f
            .outputs(self.cfg, self.l, &self.drives, &self.stops, x, u, y)
    }

    fn provides_directional_derivative(_: &TreeConfig) -> bool {
        true
    }

    fn dual_equations(
        &mut self,
        _t: f64,
        x: &[Dual64],
        u: &[Dual64],
        dx: &mut [Dual64],
        dy: &mut [Dual64],
    ) -> Result<(), String> {
        let (e, cfg, l, drives, stops) =
            (&mut self.dual, self.cfg, self.l, &self.drives, &self.stops);
        e.derivatives(cfg, l, drives, stops, x, u, dx)?;
        e.outputs(cfg, l, drives, stops, x, u, dy)
    }

    /// A fixed root: the analytical Jacobians of f and g (Carpentier & Mansard) once per
    /// (x, u), then J·s per seed, since an importer asks for the columns one by one at the
    /// same point. A free root (quaternion state, nq ≠ nv): forward mode through
    /// [`Model::dual_equations`].
    fn directional_derivative(
        &mut self,
        t: f64,
        x: &[f64],
        u: &[f64],
        sx: &[f64],
        su: &[f64],
        dx: &mut [f64],
        dy: &mut [f64],
    ) -> Result<(), String> {
        if let Some(jac) = self.jacobian.as_mut() {
            jac.update(
                &self.f.tree,
                self.l,
                &self.drives,
                &self.stops,
                x,
                u,
                dy.len(),
            )?;
            jac.apply(sx, su, dx, dy);
            return Ok(());
        }
        forward_mode(x, u, sx, su, dx, dy, |x, u, fx, gy| {
            self.dual_equations(t, x, u, fx, gy)
        })
    }

    fn accept_state(&mut self, x: &mut [f64]) -> Result<bool, String> {
        if self.l.root.is_none() {
            return Ok(false);
        }
        let norm = x[3..7].iter().map(|c| c * c).sum::<f64>().sqrt();
        if norm.is_nan() || norm <= 0.5 {
            return Err(format!(
                "the root quaternion has norm {norm}: the state is corrupt"
            ));
        }
        if norm == 1.0 {
            return Ok(false);
        }
        for c in &mut x[3..7] {
            *c /= norm;
        }
        Ok(true)
    }

    /// The skeleton (a rod from each link's origin to each child's), every moving joint as a
    /// cylinder along its axis, the URDF's primitive visuals and STL meshes (kept under
    /// `resources/meshes/`), and the axes of the output frames.
    fn scene(&mut self, x: &[f64]) -> Scene {
        let q = &x[..self.cfg.nq()];
        self.f.tree.forward_kinematics(q, &mut self.f.data);
        let robot = &self.cfg.robot;
        let poses: Vec<(Matrix3<f64>, Vector3<f64>)> = (0..robot.links.len())
            .map(|l| self.f.tree.link_pose(&self.f.data, l))
            .collect();
        // Sizes of the drawn joints follow the robot's size: the sum of the joint offsets,
        // the same at every state (a viewer moves the parts, it does not resize them).
        let extent = robot
            .joints
            .iter()
            .map(|j| Vector3::from(j.origin.xyz).norm())
            .sum::<f64>()
            .max(0.05);
        let r = 0.006 * extent;
        let mut scene = Scene::default();
        for j in &robot.joints {
            scene.parts.push(Part::rod(
                poses[j.parent].1,
                poses[j.child].1,
                r,
                colors::LINK,
            ));
        }
        for &ji in &self.cfg.joints {
            let j = &robot.joints[ji];
            let (rot, pos) = &poses[j.child];
            let axis = rot * Vector3::from(j.axis);
            scene.parts.push(Part::joint(*pos, axis, 2.5 * r, 6.0 * r));
        }
        for (l, link) in robot.links.iter().enumerate() {
            let (rot, pos) = &poses[l];
            for v in &link.visuals {
                let vr = rot * rpy_matrix(v.origin.rpy);
                let vp = pos + rot * Vector3::from(v.origin.xyz);
                let (shape, size) = match &v.geometry {
                    Geometry::Box { size } => (Shape::Box, *size),
                    Geometry::Cylinder { radius, length } => {
                        (Shape::Cylinder, [2.0 * radius, 2.0 * radius, *length])
                    }
                    Geometry::Sphere { radius } => (Shape::Sphere, [2.0 * radius; 3]),
                    // The viewer reads binary and ASCII STL; other mesh formats (DAE) are
                    // drawn as the skeleton only.
                    Geometry::Mesh { file, scale }
                        if file.to_ascii_lowercase().ends_with(".stl") =>
                    {
                        (Shape::Mesh(file.clone()), *scale)
                    }
                    Geometry::Mesh { .. } => continue,
                };
                let color = v
                    .rgba
                    .map(|c| [0, 1, 2].map(|k| (c[k].clamp(0.0, 1.0) * 255.0).round() as u8))
                    .unwrap_or([170, 170, 180]);
                scene.parts.push(Part::placed(shape, vp, &vr, size, color));
            }
        }
        for (l, _) in &self.cfg.frames {
            let (rot, pos) = &poses[*l];
            scene.parts.push(Part::axes(*pos, rot, 10.0 * r));
        }
        scene
    }

    fn scene_outputs(&self) -> Vec<usize> {
        let l = self.l;
        let mut v: Vec<usize> = l.q.iter().map(|o| o.0).collect();
        if let Some(r) = &l.root {
            v.extend(r.p.iter().chain(&r.quat).map(|o| o.0));
        }
        v
    }

    fn state_from_outputs(&mut self, y: &[f64], x: &mut [f64]) -> Result<(), String> {
        let l = self.l;
        let jq = match &l.root {
            Some(r) => {
                for c in 0..3 {
                    x[c] = y[r.p[c].0];
                }
                for c in 0..4 {
                    x[3 + c] = y[r.quat[c].0];
                }
                7
            }
            None => 0,
        };
        for (i, o) in l.q.iter().enumerate() {
            x[jq + i] = y[o.0];
        }
        Ok(())
    }

    fn sketch(&mut self, x: &[f64]) -> Sketch {
        let q = &x[..self.cfg.nq()];
        self.f.tree.forward_kinematics(q, &mut self.f.data);
        let robot = &self.cfg.robot;
        let mut sketch = Sketch::default();
        for j in &robot.joints {
            let (_, a) = self.f.tree.link_pose(&self.f.data, j.parent);
            let (_, b) = self.f.tree.link_pose(&self.f.data, j.child);
            sketch.polylines.push(vec![a.into(), b.into()]);
            sketch.dots.push(b.into());
        }
        sketch
    }
}

impl<T: Real> Engine<T> {
    fn new(tree: KinematicTree<T>) -> Self {
        Engine {
            data: TreeData::new(&tree),
            tau: vec![T::zero(); tree.nv()],
            qdot: vec![T::zero(); tree.nq()],
            tree,
        }
    }

    #[allow(clippy::too_many_arguments)]
    fn derivatives(
        &mut self,
        cfg: &TreeConfig,
        l: &TreeLayout,
        drives: &[JointDrive],
        stops: &[EndStops],
        x: &[T],
        u: &[T],
        dx: &mut [T],
    ) -> Result<(), String> {
        let (nq, nv) = (cfg.nq(), cfg.nv());
        let (q, rest) = x.split_at(nq);
        let v = &rest[..nv];
        let (dissipated, work) = self.efforts(drives, stops, l, q, v, u);
        let qdd = self
            .tree
            .aba(q, v, &self.tau, &mut self.data)
            .map_err(|e| e.to_string())?;
        dx[nq..nq + nv].copy_from_slice(qdd);
        self.tree.q_dot(q, v, &mut self.qdot);
        dx[..nq].copy_from_slice(&self.qdot);
        dx[nq + nv] = dissipated;
        dx[nq + nv + 1] = work;
        Ok(())
    }

    #[allow(clippy::too_many_arguments)]
    fn outputs(
        &mut self,
        cfg: &TreeConfig,
        l: &TreeLayout,
        drives: &[JointDrive],
        stops: &[EndStops],
        x: &[T],
        u: &[T],
        y: &mut [T],
    ) -> Result<(), String> {
        let (nq, nv) = (cfg.nq(), cfg.nv());
        let (q, rest) = x.split_at(nq);
        let v = &rest[..nv];
        let (_, power) = self.efforts(drives, stops, l, q, v, u);
        let (jq, jv) = l.joint_offsets();
        {
            let qdd = self
                .tree
                .aba(q, v, &self.tau, &mut self.data)
                .map_err(|e| e.to_string())?;
            for i in 0..cfg.joints.len() {
                y[l.q[i].0] = q[jq + i];
                y[l.qd[i].0] = v[jv + i];
                y[l.qdd[i].0] = qdd[jv + i];
            }
        }
        if let Some(r) = &l.root {
            for c in 0..3 {
                y[r.p[c].0] = q[c];
                y[r.v[c].0] = v[c];
                y[r.w[c].0] = v[3 + c];
            }
            for c in 0..4 {
                y[r.quat[c].0] = q[3 + c];
            }
        }
        self.tree.forward_kinematics(q, &mut self.data);
        for f in &l.frames {
            let (rot, pos) = self.tree.link_pose(&self.data, f.link);
            for c in 0..3 {
                y[f.p[c].0] = pos[c];
            }
            for (c, val) in super::quaternion_wxyz(&rot).into_iter().enumerate() {
                y[f.quat[c].0] = val;
            }
        }
        y[l.energy.kinetic.0] = self.tree.kinetic_energy(q, v, &mut self.data);
        let springs = stops
            .iter()
            .enumerate()
            .fold(T::zero(), |e, (i, s)| e + s.potential(q[jq + i]));
        y[l.energy.potential.0] = self.tree.potential_energy(q, &mut self.data) + springs;
        y[l.energy.dissipated.0] = x[nq + nv];
        y[l.energy.input.0] = x[nq + nv + 1];
        y[l.power.0] = power;
        Ok(())
    }

    /// Fills `self.tau` with the joint efforts after friction and the range stops (zero for
    /// the free root) and returns (dissipated power, input power).
    fn efforts(
        &mut self,
        drives: &[JointDrive],
        stops: &[EndStops],
        l: &TreeLayout,
        q: &[T],
        v: &[T],
        u: &[T],
    ) -> (T, T) {
        let (jq, jv) = l.joint_offsets();
        self.tau[..jv].fill(T::zero());
        let (mut dissipated, mut work) = (T::zero(), T::zero());
        for (i, (d, stop)) in drives.iter().zip(stops).enumerate() {
            let (qi, qd) = (q[jq + i], v[jv + i]);
            let t = u[l.tau[i].0];
            let f = d.friction(qd, FRICTION_VELOCITY);
            self.tau[jv + i] = t - f;
            dissipated += f * qd;
            if stop.stiffness != 0.0 {
                self.tau[jv + i] += stop.force(qi, qd);
                dissipated += stop.dissipation(qi, qd);
            }
            work += t * qd;
        }
        (dissipated, work)
    }
}

/// The Jacobians of a fixed-root tree robot's `f(x, u)` (state `[q, v, E_dissipated,
/// W_input]`) and `g(x, u)` with respect to `(x, u)`, analytical: q̈ = ABA(q, v, τ(q, v, u))
/// with τ = u − friction(v) + stops(q, v) differentiated by the chain rule through
/// `KinematicTree::aba_derivatives` (Carpentier & Mansard 2018) and the per-joint scalar
/// derivatives of friction and stops (one `Dual64` each, on the branch active at the point,
/// as forward-mode duals of the whole model give); the frames' poses by the joints' world
/// motion subspaces, the energies by `KinematicTree::energy_gradients`. Cached per point:
/// the key is the exact bits of `x` and `u` (the model has no other mutable input; a
/// parameter change rebuilds the model).
struct StateJacobian {
    deriv: AbaDerivatives,
    valid: bool,
    key_x: Vec<u64>,
    key_u: Vec<u64>,
    /// Row-major nx × (nx + nu) and ny × (nx + nu).
    j: Vec<f64>,
    jy: Vec<f64>,
    nx: usize,
    nu: usize,
    ny: usize,
    tau: Vec<f64>,
    /// ∂τ_i/∂q_i, ∂τ_i/∂v_i of the joint efforts (friction, stops).
    dtau_dq: Vec<f64>,
    dtau_dv: Vec<f64>,
    /// ∂T/∂q, ∂T/∂v, ∂V/∂q.
    dt_dq: Vec<f64>,
    dt_dv: Vec<f64>,
    dv_dq: Vec<f64>,
}

impl StateJacobian {
    /// Sized for the state; the inputs' and outputs' parts on the first `update`.
    fn new(tree: &KinematicTree<f64>, nx: usize) -> Self {
        let n = tree.nv();
        StateJacobian {
            deriv: AbaDerivatives::new(tree),
            valid: false,
            key_x: vec![0; nx],
            key_u: Vec::new(),
            j: Vec::new(),
            jy: Vec::new(),
            nx,
            nu: 0,
            ny: 0,
            tau: vec![0.0; n],
            dtau_dq: vec![0.0; n],
            dtau_dv: vec![0.0; n],
            dt_dq: vec![0.0; n],
            dt_dv: vec![0.0; n],
            dv_dq: vec![0.0; n],
        }
    }

    /// Recomputes the Jacobians unless they are those of exactly this (x, u).
    #[allow(clippy::too_many_arguments)]
    fn update(
        &mut self,
        tree: &KinematicTree<f64>,
        l: &TreeLayout,
        drives: &[JointDrive],
        stops: &[EndStops],
        x: &[f64],
        u: &[f64],
        ny: usize,
    ) -> Result<(), String> {
        let same = |key: &[u64], v: &[f64]| key.iter().zip(v).all(|(k, v)| *k == v.to_bits());
        if self.valid && same(&self.key_x, x) && same(&self.key_u, u) {
            return Ok(());
        }
        self.valid = false;
        if self.nu != u.len() || self.ny != ny || self.j.is_empty() {
            self.nu = u.len();
            self.ny = ny;
            self.key_u.resize(self.nu, 0);
            self.j.resize(self.nx * (self.nx + self.nu), 0.0);
            self.jy.resize(ny * (self.nx + self.nu), 0.0);
        }
        let n = tree.nv();
        let (nx, w) = (self.nx, self.nx + self.nu);
        let (q, v) = (&x[..n], &x[n..2 * n]);
        let d = |a: f64| Dual64::new(a, 1.0);
        let c = Dual64::from;
        self.j.fill(0.0);
        self.jy.fill(0.0);
        let jy = &mut self.jy;
        // Rows of E_dissipated and W_input: Σ f(qd) qd + stop dissipation, Σ τ qd; the
        // power output is the latter.
        let (re, rw) = (2 * n * w, (2 * n + 1) * w);
        let (rp, rv) = (l.power.0 * w, l.energy.potential.0 * w);
        for (i, (dr, stop)) in drives.iter().zip(stops).enumerate() {
            let (qi, qd, ui) = (q[i], v[i], l.tau[i].0);
            let t = u[ui];
            let f = dr.friction(d(qd), FRICTION_VELOCITY);
            let (mut tq, mut tv) = (0.0, -f.eps);
            self.tau[i] = t - f.re;
            // d(f qd)/d qd.
            let mut de_v = f.eps * qd + f.re;
            let mut de_q = 0.0;
            if stop.stiffness != 0.0 {
                self.tau[i] += stop.force(qi, qd);
                tq = stop.force(d(qi), c(qd)).eps;
                tv += stop.force(c(qi), d(qd)).eps;
                de_q += stop.dissipation(d(qi), c(qd)).eps;
                de_v += stop.dissipation(c(qi), d(qd)).eps;
            }
            self.dtau_dq[i] = tq;
            self.dtau_dv[i] = tv;
            self.j[re + i] = de_q;
            self.j[re + n + i] = de_v;
            self.j[rw + n + i] = t;
            self.j[rw + nx + ui] = qd;
            jy[rp + n + i] = t;
            jy[rp + nx + ui] = qd;
            // The stops' springs in energy.potential.
            jy[rv + i] = stop.potential(d(qi)).eps;
            jy[l.q[i].0 * w + i] = 1.0;
            jy[l.qd[i].0 * w + n + i] = 1.0;
        }
        jy[l.energy.dissipated.0 * w + 2 * n] = 1.0;
        jy[l.energy.input.0 * w + 2 * n + 1] = 1.0;
        tree.aba_derivatives(q, v, &self.tau, &mut self.deriv)
            .map_err(|e| e.to_string())?;
        let (aq, av, minv) = (
            self.deriv.dqdd_dq(),
            self.deriv.dqdd_dv(),
            self.deriv.dqdd_dtau(),
        );
        for i in 0..n {
            // dq/dt = v (fixed root).
            self.j[i * w + n + i] = 1.0;
            let r = (n + i) * w;
            for k in 0..n {
                let m = minv[(i, k)];
                self.j[r + k] = aq[(i, k)] + m * self.dtau_dq[k];
                self.j[r + n + k] = av[(i, k)] + m * self.dtau_dv[k];
                self.j[r + nx + l.tau[k].0] = m;
            }
            let o = l.qdd[i].0 * w;
            jy[o..o + w].copy_from_slice(&self.j[r..r + w]);
        }
        tree.energy_gradients(
            &self.deriv,
            v,
            &mut self.dt_dq,
            &mut self.dt_dv,
            &mut self.dv_dq,
        );
        let rk = l.energy.kinetic.0 * w;
        for i in 0..n {
            jy[rk + i] = self.dt_dq[i];
            jy[rk + n + i] = self.dt_dv[i];
            jy[rv + i] += self.dv_dq[i];
        }
        for f in &l.frames {
            let (rot, _) = tree.link_pose_derivatives(&self.deriv, f.link, |_, _, _| {});
            let [qw, qx, qy, qz] = super::quaternion_wxyz(&rot);
            let qv = Vector3::new(qx, qy, qz);
            tree.link_pose_derivatives(&self.deriv, f.link, |k, dw, dp| {
                for cc in 0..3 {
                    jy[f.p[cc].0 * w + k] = dp[cc];
                }
                // d quat = ½ (0, ∂ω) ⊗ quat (∂ω in the world frame).
                let dv = (dw * qw + dw.cross(&qv)) * 0.5;
                jy[f.quat[0].0 * w + k] = -0.5 * dw.dot(&qv);
                for cc in 0..3 {
                    jy[f.quat[cc + 1].0 * w + k] = dv[cc];
                }
            });
        }
        for (k, a) in self.key_x.iter_mut().zip(x) {
            *k = a.to_bits();
        }
        for (k, a) in self.key_u.iter_mut().zip(u) {
            *k = a.to_bits();
        }
        self.valid = true;
        Ok(())
    }

    /// dx = J (sx, su), dy = J_y (sx, su).
    fn apply(&self, sx: &[f64], su: &[f64], dx: &mut [f64], dy: &mut [f64]) {
        let w = self.nx + self.nu;
        let rows = |j: &[f64], out: &mut [f64]| {
            for (r, o) in out.iter_mut().enumerate() {
                let row = &j[r * w..(r + 1) * w];
                *o = row[..self.nx]
                    .iter()
                    .zip(sx)
                    .map(|(a, b)| a * b)
                    .sum::<f64>()
                    + row[self.nx..]
                        .iter()
                        .zip(su)
                        .map(|(a, b)| a * b)
                        .sum::<f64>();
            }
        };
        rows(&self.j, dx);
        rows(&self.jy, dy);
    }
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// The model's part of `documentation/index.html`: joints, bodies, frames, conventions.
fn documentation(cfg: &TreeConfig) -> String {
    let robot = &cfg.robot;
    let mut joints = String::new();
    for (i, &ji) in cfg.joints.iter().enumerate() {
        let j = &robot.joints[ji];
        let limits = match (j.kind, j.limit) {
            (JointKind::Continuous, _) | (_, None) => "none".to_string(),
            (_, Some(l)) => format!(
                "[{}, {}], effort {}, velocity {}",
                l.lower, l.upper, l.effort, l.velocity
            ),
        };
        let mimic = j
            .mimic
            .as_ref()
            .map(|m| {
                format!(
                    " (mimics '{}' in the URDF; independent here)",
                    escape(&m.joint)
                )
            })
            .unwrap_or_default();
        joints.push_str(&format!(
            "<tr><td>{}</td><td>{}{mimic}</td><td>{:?}</td><td>{:?}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            i + 1,
            escape(&j.name),
            j.kind,
            j.axis,
            escape(&robot.links[j.parent].name),
            escape(&robot.links[j.child].name),
            limits
        ));
    }
    let mut bodies = String::new();
    for (k, &li) in cfg.bodies.iter().enumerate() {
        let link = &robot.links[li];
        let m = link.inertial.map(|i| i.mass).unwrap_or(0.0);
        bodies.push_str(&format!(
            "<tr><td>link[{}]</td><td>{}</td><td>{m}</td></tr>\n",
            k + 1,
            escape(&link.name)
        ));
    }
    let frames: Vec<String> = cfg
        .frames
        .iter()
        .map(|(l, id)| {
            format!(
                "<code>frame.{id}</code> = link '{}'",
                escape(&robot.links[*l].name)
            )
        })
        .collect();
    let root = match robot.root {
        RootJoint::Fixed => "The root link is fixed to the world.".to_string(),
        RootJoint::Free => "The root link floats freely (6 degrees of freedom): position <code>root.p</code>, \
            attitude quaternion <code>root.quat</code> (w, x, y, z; root to world), linear and angular velocity \
            <code>root.v</code>, <code>root.w</code> in the root body frame, as Pinocchio's FreeFlyer joint. The \
            quaternion is part of the state and is renormalised after every accepted solver step."
            .to_string(),
    };
    format!(
        r#"<h2>Robot '{name}'</h2>
<p>Generated by <code>robofmu</code> from <code>{source}</code>. The binary reads the robot from
<code>resources/model.json</code> (the canonical description; the GUID hashes it) and the original file is kept
beside it. Rigid-body dynamics on the kinematic tree (Featherstone's articulated-body algorithm), fixed joints
merged into their parent body as Pinocchio does; joints are numbered in Pinocchio's order
(<code>buildModelFromUrdf</code>: depth first, the children of a link by joint name).</p>
<p>{root}</p>
<p>Joint efforts <code>tau[i]</code> (N·m, N for prismatic joints) drive the joints against friction
<code>joint[i].viscous·qd + joint[i].coulomb·tanh(qd/0.001)</code>; <code>joint[i].armature</code> adds rotor
inertia. Gravity <code>g</code> acts along world −z. Position limits are listed below; each revolute or prismatic
joint with a range has parameters <code>joint[i].q_min</code>, <code>joint[i].q_max</code> (start: the URDF
limits) and mechanical stops beyond them — a Hunt–Crossley spring–damper, torque
<code>max(k δ + d δ δ̇, 0)</code> for a penetration δ — with <code>stop.stiffness</code>,
<code>stop.damping</code> (revolute joints) and <code>stop.linear.stiffness</code>, <code>stop.linear.damping</code>
(prismatic joints). The stops are <b>off by default</b> (stiffness 0), so that the free dynamics equal
Pinocchio's; set a stiffness to turn them on (e.g. 1e4 N·m/rad with 1e5 N·m·s/rad² for an arm of a few kg).
Effort limits are only reported, not applied: saturate in the controller. Energy balance:
<code>energy.kinetic + energy.potential + energy.dissipated − energy.input</code> stays constant (the stops'
springs count in <code>energy.potential</code>, their dampers in <code>energy.dissipated</code>).</p>
<p>{derivatives}</p>
<h3>Joints</h3>
<table><tr><th>i</th><th>joint</th><th>type</th><th>axis (joint frame)</th><th>parent</th><th>child</th><th>limits</th></tr>
{joints}</table>
<h3>Bodies with mass parameters</h3>
<table><tr><th>parameter</th><th>link</th><th>mass (kg)</th></tr>
{bodies}</table>
<h3>Output frames</h3>
<p>{frames}. Link names that are not identifiers are mapped: every character other than a letter, digit or
<code>_</code> becomes <code>_</code>, a leading digit gets a <code>_</code> before it, a repeated name gets
<code>_2</code>, <code>_3</code>, ….</p>
"#,
        name = escape(&robot.name),
        source = escape(&robot.source),
        frames = frames.join("; "),
        derivatives = match robot.root {
            RootJoint::Fixed => {
                "<code>fmi2GetDirectionalDerivative</code> is exact: the Jacobian of the state \
                 derivatives with respect to states and inputs is computed analytically once per \
                 point (the derivatives of RNEA of Carpentier &amp; Mansard, RSS 2018, through \
                 M<sup>−1</sup>, friction and stops by the chain rule) and each seed is answered \
                 as J·s; the outputs' Jacobian (frame poses, energies, power) is computed \
                 with it."
            }
            RootJoint::Free => {
                "<code>fmi2GetDirectionalDerivative</code> is exact: the equations are evaluated \
                 in forward-mode dual numbers along each seed (the free base's quaternion state \
                 has no analytical path)."
            }
        },
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cosim::interface::Slot;
    use crate::cosim::Described;
    use crate::dynamics::serial_chain::test_support::Rng;

    /// example-robot-data's URDFs, from the Pinocchio wheel of the repository's venv
    /// (packaging/setup-env.sh), as tests/python/test_urdf_robots.py reads them.
    fn urdf(rel: &str) -> RobotDescription {
        let path = format!(
            "{}/.venv/lib/python3.11/site-packages/cmeel.prefix/share/example-robot-data/robots/{rel}",
            env!("CARGO_MANIFEST_DIR")
        );
        let text = std::fs::read_to_string(&path)
            .unwrap_or_else(|e| panic!("{path}: {e} (run packaging/setup-env.sh)"));
        crate::robot_import::urdf::read(&text, rel, RootJoint::Fixed)
            .unwrap()
            .0
    }

    /// The seed of column `c` of ∂(der(x), y)/∂(x, u): e_c over the states, then the inputs.
    fn unit_seed(c: usize, sx: &mut [f64], su: &mut [f64]) {
        sx.fill(0.0);
        su.fill(0.0);
        if c < sx.len() {
            sx[c] = 1.0;
        } else {
            su[c - sx.len()] = 1.0;
        }
    }

    /// fmi2GetDirectionalDerivative's analytical path (Jacobian cached per point, J·s)
    /// against the forward-mode dual path of the same model (`jacobian: None`), every column
    /// of (x, u), at 1,000 random states per robot, with viscous and Coulomb friction,
    /// armature and the range stops on (states beyond the range, so both stop branches are
    /// met). Both are exact up to rounding along different recursions; ∂q̈ goes through
    /// M⁻¹, whose condition number (up to ~1e3 here) scales the rounding: 1e-12 of each
    /// row's scale.
    #[test]
    fn analytic_jacobian_equals_the_dual_path_with_friction_armature_and_stops() {
        let robots = [
            (
                "zoro1",
                crate::robot_import::dh::read(
                    include_str!("../../examples/dh/zoro1.toml"),
                    "zoro1.toml",
                )
                .unwrap(),
            ),
            ("ur5", urdf("ur_description/urdf/ur5_robot.urdf")),
            ("panda", urdf("panda_description/urdf/panda.urdf")),
        ];
        let mut rng = Rng(1313);
        for (name, desc) in robots {
            let d: &'static Described<TreeRobot> = Box::leak(Box::new(Described::new(
                TreeConfig::new(desc),
                name,
                name,
                "test",
            )));
            let iface = &d.interface;
            let mut values = iface.start_values();
            let n = d.config.joints.len();
            let mut set = |name: &str, v: f64| {
                let vr = iface
                    .value_reference(name)
                    .unwrap_or_else(|| panic!("{name}"));
                match iface.variables[vr as usize].slot {
                    Slot::RealParam(i) => values.real[i] = v,
                    s => panic!("{name} is {s:?}"),
                }
            };
            for i in 1..=n {
                set(&format!("joint[{i}].viscous"), 0.1 * i as f64);
                set(&format!("joint[{i}].coulomb"), 0.3);
                set(&format!("joint[{i}].armature"), 0.01 * i as f64);
                // Ranges the random states leave often (UR5's are ±2π).
                if iface
                    .value_reference(&format!("joint[{i}].q_min"))
                    .is_some()
                {
                    set(&format!("joint[{i}].q_min"), -1.5);
                    set(&format!("joint[{i}].q_max"), 1.5);
                }
            }
            let mut stops = 0;
            for prefix in ["stop.", "stop.linear."] {
                if iface
                    .value_reference(&format!("{prefix}stiffness"))
                    .is_some()
                {
                    set(&format!("{prefix}stiffness"), 200.0);
                    set(&format!("{prefix}damping"), 5.0);
                    stops += 1;
                }
            }
            let p = Parameters {
                real: &values.real,
                int: &values.int,
                boolean: &values.boolean,
            };
            let mut ana = TreeRobot::build(&d.config, &d.layout, &p).unwrap();
            let mut dual = TreeRobot::build(&d.config, &d.layout, &p).unwrap();
            assert!(ana.jacobian.is_some(), "{name}: fixed root, analytic path");
            dual.jacobian = None;
            let (nx, nu, ny) = (ana.state_len(), iface.n_inputs, iface.n_outputs);
            assert_eq!(nx, 2 * n + 2);
            let mut x = vec![0.0; nx];
            let mut u = vec![0.0; nu];
            let (mut sx, mut su) = (vec![0.0; nx], vec![0.0; nu]);
            let (mut dxa, mut dya) = (vec![0.0; nx], vec![0.0; ny]);
            let (mut dxd, mut dyd) = (vec![0.0; nx], vec![0.0; ny]);
            // Per state: the whole Jacobian both ways, row scales, worst difference.
            let mut worst = 0.0f64;
            let mut stop_active = 0;
            for _ in 0..1000 {
                for (i, xi) in x.iter_mut().enumerate() {
                    *xi = if i < n {
                        rng.uniform(-3.3, 3.3)
                    } else {
                        rng.uniform(-3.0, 3.0)
                    };
                }
                // Slow joints too, inside the Coulomb regularisation.
                x[n] = rng.uniform(-2e-3, 2e-3);
                for ui in &mut u {
                    *ui = rng.uniform(-5.0, 5.0);
                }
                stop_active += ana
                    .stops
                    .iter()
                    .enumerate()
                    .filter(|(i, s)| s.stiffness != 0.0 && (x[*i] < s.lower || x[*i] > s.upper))
                    .count();
                let mut ja = vec![vec![0.0; nx + ny]; nx + nu];
                let mut jd = ja.clone();
                for c in 0..nx + nu {
                    unit_seed(c, &mut sx, &mut su);
                    ana.directional_derivative(0.0, &x, &u, &sx, &su, &mut dxa, &mut dya)
                        .unwrap();
                    dual.directional_derivative(0.0, &x, &u, &sx, &su, &mut dxd, &mut dyd)
                        .unwrap();
                    ja[c] = dxa.iter().chain(&dya).copied().collect();
                    jd[c] = dxd.iter().chain(&dyd).copied().collect();
                }
                for r in 0..nx + ny {
                    let scale = jd.iter().fold(1.0f64, |m, col| m.max(col[r].abs()));
                    for c in 0..nx + nu {
                        worst = worst.max((ja[c][r] - jd[c][r]).abs() / scale);
                    }
                }
            }
            eprintln!(
                "{name}: analytic vs dual directional derivatives, 1000 states, \
                 {stop_active} active stops: {worst:e}"
            );
            assert!(
                stops == 0 || stop_active > 100,
                "{name}: stops rarely active"
            );
            assert!(worst < 1e-12, "{name}: {worst:e}");
        }
    }

    /// A timing, not a check (the test above is): µs per full Jacobian of (der(x), y) with
    /// respect to (x, u) through the `Model` hook, one seed per column as an importer asks,
    /// at 200 points, analytical path against the dual path. Run with `--ignored --nocapture`.
    #[test]
    #[ignore]
    fn fmu_jacobian_timing() {
        for (name, rel) in [
            ("ur5", "ur_description/urdf/ur5_robot.urdf"),
            ("panda", "panda_description/urdf/panda.urdf"),
        ] {
            let d: &'static Described<TreeRobot> = Box::leak(Box::new(Described::new(
                TreeConfig::new(urdf(rel)),
                name,
                name,
                "test",
            )));
            let iface = &d.interface;
            let values = iface.start_values();
            let p = Parameters {
                real: &values.real,
                int: &values.int,
                boolean: &values.boolean,
            };
            let mut ana = TreeRobot::build(&d.config, &d.layout, &p).unwrap();
            let mut dual = TreeRobot::build(&d.config, &d.layout, &p).unwrap();
            dual.jacobian = None;
            let (nx, nu, ny) = (ana.state_len(), iface.n_inputs, iface.n_outputs);
            let mut u = vec![0.3; nu];
            let (mut sx, mut su) = (vec![0.0; nx], vec![0.0; nu]);
            let (mut dx, mut dy) = (vec![0.0; nx], vec![0.0; ny]);
            for (how, m) in [("analytical", &mut ana), ("duals", &mut dual)] {
                let t = std::time::Instant::now();
                for k in 0..200 {
                    let x: Vec<f64> = (0..nx).map(|i| ((k * 7 + i) as f64).sin()).collect();
                    u[0] = k as f64 * 0.01;
                    for c in 0..nx + nu {
                        unit_seed(c, &mut sx, &mut su);
                        m.directional_derivative(0.0, &x, &u, &sx, &su, &mut dx, &mut dy)
                            .unwrap();
                    }
                }
                let us = t.elapsed().as_secs_f64() / 200.0 * 1e6;
                eprintln!(
                    "{name} {how}: {us:.1} µs per full Jacobian ({} columns)",
                    nx + nu
                );
            }
        }
    }
}
