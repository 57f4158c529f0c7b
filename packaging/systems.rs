//! `packaging systems`: the co-simulation systems of the control FMUs as SSP 1.0 archives
//! (System Structure and Parameterization; `.ssp` = zip of `SystemStructure.ssd` and
//! `resources/<Id>.fmu`), assembled from `dist/*.fmu`:
//!
//! - `Zoro1_PID.ssp`: QuinticTrajectory6 → PID6 → Zoro1 → PID6 (q, q̇ fed back);
//! - `Zoro1_ComputedTorque.ssp`: QuinticTrajectory6 → ComputedTorqueZoro1 → Zoro1 → back;
//! - `RRR_PID.ssp`, `RRR_ComputedTorque.ssp`: the same with the 3-joint FMUs;
//! - `GoughStewart_SensorCT.ssp`, `Quattro_SensorCT.ssp`: a Cartesian quintic move →
//!   sensor-based computed torque (the parallel-manipulator paper, eq. 54) → robot, the leg variables fed back;
//!   `GoughStewart_ComputedTorque.ssp`, `Quattro_ComputedTorque.ssp`: the same with exact
//!   pose feedback (eq. 53). 1.5 s (1 s move, 0.5 s hold);
//! - `MobileFlex2_PID.ssp`: QuinticTrajectory3 → PID3 → MobileFlex2 (joints 1, 2) with
//!   constant wheel torques, at a 0.1 ms step (see [`MOBILE_FLEX2`]). 3 s;
//! - `MobileFlex3_PID.ssp`: the same with MobileFlex3 (joints 1–3, with motor armature) at
//!   1 ms. Both start the arm at rest in its static deflection.
//!
//! The reference move is every joint 0 → 60° in 1.5 s from t = 0 (the motor-sizing move of
//! `packaging/motor_sizing.py`), then 1 s of hold. Parameter values that differ from the FMU
//! defaults are bound inline (`ssd:ParameterBindings` with an `ssv:ParameterSet` named
//! `initial`, which libcosim applies by default and ecos by name). The default experiment
//! (0 → 2.5 s, OSP fixed-step annotation with 1 ms base step, and OMSimulator's fixed-step
//! master annotation on the system at the same step) is what the tests run.

use robofmu::fmi2::catalog::FmuEntry;
use std::io::Write;
use std::path::{Path, PathBuf};

/// The reference move of every system: joint angle (rad) at the end, duration (s).
pub const MOVE_END: f64 = std::f64::consts::FRAC_PI_3;
pub const MOVE_TIME: f64 = 1.5;
pub const STOP_TIME: f64 = 2.5;
pub const STEP: f64 = 1e-3;
/// The relative tolerance OMSimulator is told to pass to the FMUs: their default
/// `solver.rel_tol`, which applies in the other masters.
pub const OMS_RELATIVE_TOLERANCE: f64 = 1e-6;

// Public for benches/real_time.rs, which closes MobileFlex2_PID in process from this design.
pub struct Component {
    pub name: &'static str,
    pub fmu: &'static str,
    pub parameters: Vec<(String, f64)>,
    /// Boolean parameters (`ssv:Boolean`).
    pub booleans: Vec<(String, bool)>,
}

pub struct System {
    pub name: &'static str,
    pub description: &'static str,
    pub stop_time: f64,
    /// Communication step of the default experiment (s).
    pub step: f64,
    pub components: Vec<Component>,
    /// (from component, from variable, to component, to variable)
    pub connections: Vec<(&'static str, String, &'static str, String)>,
    /// Unconnected outputs listed as connectors all the same, so that every master records
    /// them (fmpy's SSP master records connectors only): (component, variable).
    pub observed: Vec<(&'static str, String)>,
}

/// Connections of `n` joint signals `from.var[i] → to.var2[i]`.
fn joints(
    n: usize,
    from: &'static str,
    var: &str,
    to: &'static str,
    var2: &str,
) -> Vec<(&'static str, String, &'static str, String)> {
    (1..=n)
        .map(|i| (from, format!("{var}[{i}]"), to, format!("{var2}[{i}]")))
        .collect()
}

fn trajectory(n: usize) -> Component {
    let mut parameters: Vec<(String, f64)> =
        (1..=n).map(|i| (format!("q_end[{i}]"), MOVE_END)).collect();
    parameters.push(("move_time".into(), MOVE_TIME));
    Component {
        name: "trajectory",
        fmu: if n == 3 {
            "QuinticTrajectory3"
        } else {
            "QuinticTrajectory6"
        },
        parameters,
        booleans: vec![],
    }
}

fn closed_loop(
    name: &'static str,
    description: &'static str,
    n: usize,
    controller: &'static str,
    robot: &'static str,
    feedforward_acceleration: bool,
) -> System {
    let mut connections = joints(n, "trajectory", "q_ref", "controller", "q_ref");
    connections.extend(joints(n, "trajectory", "qd_ref", "controller", "qd_ref"));
    if feedforward_acceleration {
        connections.extend(joints(n, "trajectory", "qdd_ref", "controller", "qdd_ref"));
    }
    connections.extend(joints(n, "robot", "q", "controller", "q"));
    connections.extend(joints(n, "robot", "qd", "controller", "qd"));
    connections.extend(joints(n, "controller", "tau", "robot", "tau"));
    System {
        name,
        description,
        stop_time: STOP_TIME,
        step: STEP,
        observed: vec![],
        components: vec![
            trajectory(n),
            Component {
                name: "controller",
                fmu: controller,
                parameters: vec![],
                booleans: vec![],
            },
            Component {
                name: "robot",
                fmu: robot,
                parameters: vec![],
                booleans: vec![],
            },
        ],
        connections,
    }
}

/// The parallel-robot systems (the parallel-manipulator paper, §4): a Cartesian quintic move
/// (QuinticTrajectory6 for the Gough–Stewart's p + rpy, QuinticTrajectory4 for the Quattro's
/// p + θ) → controller → robot, with the robot's leg variables (SensorCT…, eq. 54) or its
/// exact pose and twist (ComputedTorque…, eq. 53) fed back.
pub const PARALLEL_MOVE_TIME: f64 = 1.0;
pub const PARALLEL_STOP_TIME: f64 = 1.5;

/// Start and end of the Cartesian move of each parallel robot, in reference coordinates.
pub fn parallel_move(robot: &str) -> (Vec<f64>, Vec<f64>) {
    if robot == "GoughStewart" {
        (
            vec![0.0, 0.0, 0.6, 0.0, 0.0, 0.0],
            vec![0.03, -0.02, 0.64, 0.05, -0.04, 0.08],
        )
    } else {
        let z = robofmu::dynamics::quattro::Quattro::new(Default::default())
            .map(|m| m.home_height())
            .unwrap_or(f64::NAN);
        (vec![0.0, 0.0, z, 0.0], vec![0.05, -0.04, z + 0.05, 0.3])
    }
}

fn parallel_loop(
    robot: &'static str,
    controller: &'static str,
    sensing: bool,
    description: &'static str,
) -> System {
    let gs = robot == "GoughStewart";
    let n = if gs { 6 } else { 4 };
    let (start, end) = parallel_move(robot);
    let mut parameters: Vec<(String, f64)> = Vec::new();
    for i in 0..n {
        parameters.push((format!("q_start[{}]", i + 1), start[i]));
        parameters.push((format!("q_end[{}]", i + 1), end[i]));
    }
    parameters.push(("move_time".into(), PARALLEL_MOVE_TIME));
    // Reference channel i → controller coordinate (p[1..3], then rpy[1..3] or theta).
    let coordinate = |i: usize, d: &str| -> String {
        if i < 3 {
            format!("ref.p{d}[{}]", i + 1)
        } else if gs {
            format!("ref.rpy{d}[{}]", i - 2)
        } else {
            format!("ref.theta{d}")
        }
    };
    let mut connections = Vec::new();
    for (out, d) in [("q_ref", ""), ("qd_ref", "d"), ("qdd_ref", "dd")] {
        for i in 0..n {
            connections.push((
                "trajectory",
                format!("{out}[{}]", i + 1),
                "controller",
                coordinate(i, d),
            ));
        }
    }
    let measured: Vec<String> = match (gs, sensing) {
        (true, true) => (1..=6)
            .flat_map(|i| {
                let mut v = vec![format!("leg[{i}].q"), format!("leg[{i}].qd")];
                v.extend((1..=3).map(|k| format!("leg[{i}].u[{k}]")));
                v.extend((1..=3).map(|k| format!("leg[{i}].ud[{k}]")));
                v
            })
            .collect(),
        (false, true) => (1..=4)
            .flat_map(|i| {
                let mut v = vec![format!("q[{i}]"), format!("qd[{i}]")];
                v.extend((1..=3).map(|k| format!("forearm[{i}].x[{k}]")));
                v.extend((1..=3).map(|k| format!("forearm[{i}].xd[{k}]")));
                v
            })
            .collect(),
        (true, false) => {
            let mut v: Vec<String> = (1..=3).map(|k| format!("pose.p[{k}]")).collect();
            v.extend((1..=4).map(|k| format!("pose.quat[{k}]")));
            v.extend((1..=3).map(|k| format!("twist.v[{k}]")));
            v.extend((1..=3).map(|k| format!("twist.w[{k}]")));
            v
        }
        (false, false) => {
            let mut v: Vec<String> = (1..=3).map(|k| format!("pose.p[{k}]")).collect();
            v.push("pose.theta".into());
            v.extend((1..=3).map(|k| format!("twist.v[{k}]")));
            v.push("twist.wz".into());
            v
        }
    };
    connections.extend(
        measured
            .into_iter()
            .map(|m| ("robot", m.clone(), "controller", m)),
    );
    // The robot's pose is recorded in every system (connected only with exact feedback).
    let pose: Vec<String> = if gs {
        let mut v: Vec<String> = (1..=3).map(|k| format!("pose.p[{k}]")).collect();
        v.extend((1..=4).map(|k| format!("pose.quat[{k}]")));
        v
    } else {
        let mut v: Vec<String> = (1..=3).map(|k| format!("pose.p[{k}]")).collect();
        v.push("pose.theta".into());
        v
    };
    let observed = pose
        .into_iter()
        .filter(|p| {
            !connections
                .iter()
                .any(|(c, v, _, _)| *c == "robot" && v == p)
        })
        .map(|p| ("robot", p))
        .collect();
    let act = if gs { "f" } else { "tau" };
    connections.extend(joints(n, "controller", act, "robot", act));
    System {
        name: Box::leak(
            format!(
                "{robot}_{}",
                if sensing {
                    "SensorCT"
                } else {
                    "ComputedTorque"
                }
            )
            .into_boxed_str(),
        ),
        description,
        stop_time: PARALLEL_STOP_TIME,
        step: STEP,
        observed,
        components: vec![
            Component {
                name: "trajectory",
                fmu: if gs {
                    "QuinticTrajectory6"
                } else {
                    "QuinticTrajectory4"
                },
                parameters,
                booleans: vec![],
            },
            Component {
                name: "controller",
                fmu: controller,
                parameters: vec![],
                booleans: vec![],
            },
            Component {
                name: "robot",
                fmu: robot,
                parameters: vec![],
                booleans: vec![],
            },
        ],
        connections,
    }
}

/// The flexible mobile manipulators (Korayem & Shafei) under joint PID: constant wheel
/// torques (N·m), stop time (s).
pub const MOBILE_FLEX_WHEEL_TORQUE: f64 = 0.2;
pub const MOBILE_FLEX_STOP_TIME: f64 = 3.0;

/// One flexible arm's PID system: the arm, its joints' reference moves and loop design.
pub struct FlexArm {
    /// The robot FMU, the parameters it is built from, and its system's name and description.
    pub fmu: &'static str,
    pub params: fn() -> robofmu::dynamics::flexible::MobileManipulatorParams,
    pub system: &'static str,
    pub description: &'static str,
    /// The joints' angles at the end of the quintic move (rad), from 0 in `MOVE_TIME`.
    pub q_end: &'static [f64],
    /// Per joint, (J, ω): three poles at −ω on the rigid joint inertia J (kg·m²).
    pub poles: &'static [(f64, f64)],
    /// The motors' reflected rotor inertia `joint[i].armature` (kg·m²), the same on every
    /// joint; 0: the paper's arm.
    pub armature: f64,
    /// Communication step of the system's default experiment (s).
    pub step: f64,
    /// The modal amplitudes the system records: each link's first mode in its plane of
    /// bending under gravity.
    pub bending: &'static [&'static str],
}

/// MobileFlex2: three poles at −ω on the rigid joint inertias of the extended arm
/// (J1 ≈ 0.48, J2 ≈ 0.085 kg·m²). ω1 = 3 rad/s: the rate of link 1's bending shows in
/// qd[1], and a stiffer joint-1 loop excites it.
pub const MOBILE_FLEX2: FlexArm = FlexArm {
    fmu: "MobileFlex2",
    params: robofmu::dynamics::flexible::MobileManipulatorParams::mobile_flex2,
    system: "MobileFlex2_PID",
    description: "Two viscoelastic links on a differential-drive base (Korayem & Shafei) under joint PID: from their static deflection, joints 1 and 2 follow a quintic move to 0.5 and 0.4 rad in 1.5 s while constant wheel torques of 0.2 N.m drive the base",
    q_end: &[0.5, 0.4],
    poles: &[(0.48, 3.0), (0.085, 5.0)],
    armature: 0.0,
    // 0.1 ms, not 1 ms: a flexible link's effective inertia at high frequency, 1/(I⁻¹)_ii, is
    // 0.7 % (joint 1) and 1.6 % (joint 2) of the rigid one, so a rate gain kd designed on the
    // rigid inertia gives kd·h/J_eff ≈ 1 at h = 1 ms: with the one step of delay of a Jacobi
    // master that loop is at its sampled stability limit, and it diverges. At 0.1 ms the
    // ratio is ≈ 0.1 (tests/python/test_mobile_flex.py measures J_eff through the FMU).
    step: 1e-4,
    bending: &["link[1].bending_y.delta[1]", "link[2].bending_y.delta[1]"],
};

/// MobileFlex3: joint 1 turns the arm about the vertical (J1 ≈ 1.40 kg·m² extended), joints
/// 2 and 3 are MobileFlex2's two (the same links), with its poles; J includes the armature
/// of 0.05 kg·m² per joint, a geared motor's reflected rotor inertia.
pub const MOBILE_FLEX3: FlexArm = FlexArm {
    fmu: "MobileFlex3",
    params: robofmu::dynamics::flexible::MobileManipulatorParams::mobile_flex3,
    system: "MobileFlex3_PID",
    description: "Three viscoelastic links with bending, axial and torsional modes on a differential-drive base (Korayem & Shafei) under joint PID: from their static deflection, joints 1 to 3 follow a quintic move to 0.5, 0.5 and 0.4 rad in 1.5 s while constant wheel torques of 0.2 N.m drive the base",
    q_end: &[0.5, 0.5, 0.4],
    poles: &[(1.45, 3.0), (0.53, 3.0), (0.135, 5.0)],
    armature: 0.05,
    // 1 ms: the armature bounds the effective inertia a torque step meets from below (without
    // it, 1/(I⁻¹)_ii is 1e-4 to 7e-4 of the rigid one here: the torsion of link 1 and the axial
    // and second bending modes), and kd·h/J_eff ≤ 0.26 at 1 ms (tests/python/test_mobile_flex.py).
    step: 1e-3,
    // Link 1 stands on the vertical joint 1 and bends about its z axis under the outer links.
    bending: &[
        "link[1].bending_z.delta[1]",
        "link[2].bending_y.delta[1]",
        "link[3].bending_y.delta[1]",
    ],
};

/// The joint PIDs' gains of `arm`: torque limit 20 N·m.
pub fn mobile_flex_pid_gains(arm: &FlexArm) -> Vec<robofmu::control::pid::PidGains> {
    arm.poles
        .iter()
        .map(|&(j, w)| robofmu::control::pid::PidGains::triple_pole(j, w, 20.0))
        .collect()
}

/// The joint torques that hold `arm` at rest at q = 0 in its static deflection (the start
/// of its system, `model.start_at_static_deflection`): the joint rows of the inverse
/// dynamics there. The PIDs start from them (their bumpless `tau0`) instead of letting the
/// arm drop while the integral builds up.
pub fn mobile_flex_holding_torques(arm: &FlexArm) -> Result<Vec<f64>, String> {
    use robofmu::dynamics::flexible::{static_deflection, MobileManipulator};
    let mut params = (arm.params)();
    for link in &mut params.links {
        link.armature = arm.armature;
    }
    let model = MobileManipulator::new(params).map_err(|e| e.to_string())?;
    let lay = model.layout();
    let mut ws = model.workspace();
    let mut theta = vec![0.0; lay.theta];
    let rest = vec![0.0; lay.quasi];
    static_deflection::solve(&model, &mut ws, &mut theta, &rest).map_err(|e| e.to_string())?;
    let mut load = vec![0.0; lay.quasi];
    model
        .inverse_dynamics(&mut ws, &theta, &rest, &rest, &mut load)
        .map_err(|e| e.to_string())?;
    // q_i is the first entry of link i's block.
    Ok(model.links().iter().map(|l| load[l.offset()]).collect())
}

pub fn mobile_flex_pid(arm: &FlexArm) -> Result<System, String> {
    let n = arm.q_end.len();
    let mut trajectory: Vec<(String, f64)> = arm
        .q_end
        .iter()
        .enumerate()
        .map(|(i, q)| (format!("q_end[{}]", i + 1), *q))
        .collect();
    trajectory.push(("move_time".into(), MOVE_TIME));
    let hold = mobile_flex_holding_torques(arm)?;
    let mut controller = Vec::new();
    for (i, g) in mobile_flex_pid_gains(arm).iter().enumerate() {
        let j = i + 1;
        controller.extend([
            (format!("kp[{j}]"), g.kp),
            (format!("ki[{j}]"), g.ki),
            (format!("kd[{j}]"), g.kd),
            (format!("tau_max[{j}]"), g.tau_max),
            (format!("tracking_time[{j}]"), g.tracking_time),
            (format!("tau0[{j}]"), hold[i]),
        ]);
    }
    // PID3 and QuinticTrajectory3 serve the joints; a third channel MobileFlex2 lacks stays
    // unconnected.
    let mut connections = joints(n, "trajectory", "q_ref", "controller", "q_ref");
    connections.extend(joints(n, "trajectory", "qd_ref", "controller", "qd_ref"));
    connections.extend(joints(n, "robot", "q", "controller", "q"));
    connections.extend(joints(n, "robot", "qd", "controller", "qd"));
    connections.extend(joints(n, "controller", "tau", "robot", "tau"));
    let mut observed: Vec<(&'static str, String)> = ["base.x", "base.y", "base.phi"]
        .iter()
        .map(|v| ("robot", v.to_string()))
        .collect();
    observed.extend((1..=3).map(|k| ("robot", format!("ee.p[{k}]"))));
    observed.extend((1..=3).map(|k| ("robot", format!("ee.p_rigid[{k}]"))));
    observed.extend(arm.bending.iter().map(|v| ("robot", v.to_string())));
    Ok(System {
        name: arm.system,
        description: arm.description,
        stop_time: MOBILE_FLEX_STOP_TIME,
        step: arm.step,
        components: vec![
            Component {
                name: "trajectory",
                fmu: "QuinticTrajectory3",
                parameters: trajectory,
                booleans: vec![],
            },
            Component {
                name: "controller",
                fmu: "PID3",
                parameters: controller,
                booleans: vec![],
            },
            Component {
                name: "robot",
                fmu: arm.fmu,
                parameters: [
                    ("tauR".into(), MOBILE_FLEX_WHEEL_TORQUE),
                    ("tauL".into(), MOBILE_FLEX_WHEEL_TORQUE),
                ]
                .into_iter()
                .chain(
                    (1..=n)
                        .filter(|_| arm.armature != 0.0)
                        .map(|i| (format!("joint[{i}].armature"), arm.armature)),
                )
                .collect(),
                booleans: vec![("model.start_at_static_deflection".into(), true)],
            },
        ],
        connections,
        observed,
    })
}

fn systems() -> Result<Vec<System>, String> {
    Ok(vec![
        mobile_flex_pid(&MOBILE_FLEX2)?,
        mobile_flex_pid(&MOBILE_FLEX3)?,
        parallel_loop(
            "GoughStewart",
            "SensorCTGoughStewart",
            true,
            "Gough-Stewart platform tracking a Cartesian quintic move (3-4 cm, 3-5 deg in 1 s) under sensor-based computed torque on leg directions and lengths (the parallel-manipulator paper, eqs. 54, 56)",
        ),
        parallel_loop(
            "GoughStewart",
            "ComputedTorqueGoughStewart",
            false,
            "Gough-Stewart platform tracking a Cartesian quintic move (3-4 cm, 3-5 deg in 1 s) under Cartesian computed torque with exact pose feedback (the parallel-manipulator paper, eq. 53)",
        ),
        parallel_loop(
            "Quattro",
            "SensorCTQuattro",
            true,
            "Quattro tracking a Cartesian quintic move (4-5 cm, 17 deg of yaw in 1 s) under sensor-based computed torque on forearm directions and arm angles (the parallel-manipulator paper, eqs. 54, 56)",
        ),
        parallel_loop(
            "Quattro",
            "ComputedTorqueQuattro",
            false,
            "Quattro tracking a Cartesian quintic move (4-5 cm, 17 deg of yaw in 1 s) under Cartesian computed torque with exact pose feedback (the parallel-manipulator paper, eq. 53)",
        ),
        closed_loop(
            "Zoro1_PID",
            "ZORO-1 tracking a quintic move of every joint (0 to 60 deg in 1.5 s) under independent-joint PID with the ZORO-1 paper's torque limits",
            6,
            "PID6",
            "Zoro1",
            false,
        ),
        closed_loop(
            "Zoro1_ComputedTorque",
            "ZORO-1 tracking a quintic move of every joint (0 to 60 deg in 1.5 s) under joint-space computed torque (the parallel-manipulator paper, eqs. 50-52)",
            6,
            "ComputedTorqueZoro1",
            "Zoro1",
            true,
        ),
        closed_loop(
            "RRR_PID",
            "R-R-R arm tracking a quintic move of every joint (0 to 60 deg in 1.5 s) under independent-joint PID",
            3,
            "PID3",
            "RRRArm",
            false,
        ),
        closed_loop(
            "RRR_ComputedTorque",
            "R-R-R arm tracking a quintic move of every joint (0 to 60 deg in 1.5 s) under joint-space computed torque (the parallel-manipulator paper, eqs. 50-52)",
            3,
            "ComputedTorqueRRR",
            "RRRArm",
            true,
        ),
    ])
}

/// A real number as xs:double: shortest text that round-trips.
fn num(v: f64) -> String {
    format!("{v:?}")
}

fn ssd(sys: &System, catalog: &[FmuEntry]) -> Result<String, String> {
    let mut x = String::new();
    x.push_str(&format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" xmlns:osp="http://opensimulationplatform.com/SSP/OSPAnnotations" xmlns:oms="https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd" version="1.0" name="{name}" generationTool="robofmu packaging systems">
  <ssd:System name="{name}" description="{desc}">
    <ssd:Elements>
"#,
        name = sys.name,
        // An attribute value: "Korayem & Shafei" must not end the document.
        desc = quick_xml::escape::escape(sys.description)
    ));
    for c in &sys.components {
        let entry = catalog
            .iter()
            .find(|e| e.interface.model_identifier == c.fmu)
            .ok_or_else(|| format!("{}: no FMU {} in the catalog", sys.name, c.fmu))?;
        let iface = entry.interface;
        x.push_str(&format!(
            "      <ssd:Component name=\"{}\" type=\"application/x-fmu-sharedlibrary\" source=\"resources/{}.fmu\">\n        <ssd:Connectors>\n",
            c.name, c.fmu
        ));
        // Every connected variable of this component, in the order of the FMU's variables.
        for v in &iface.variables {
            let used = sys.connections.iter().any(|(fc, fv, tc, tv)| {
                (*fc == c.name && *fv == v.name) || (*tc == c.name && *tv == v.name)
            }) || sys
                .observed
                .iter()
                .any(|(oc, ov)| *oc == c.name && *ov == v.name);
            if !used {
                continue;
            }
            let kind = match v.causality {
                robofmu::cosim::interface::Causality::Input => "input",
                robofmu::cosim::interface::Causality::Output => "output",
                other => {
                    return Err(format!(
                        "{}.{} has causality {other:?} and cannot be connected",
                        c.name, v.name
                    ))
                }
            };
            x.push_str(&format!("          <ssd:Connector name=\"{}\" kind=\"{kind}\"><ssc:Real/></ssd:Connector>\n", v.name));
        }
        x.push_str("        </ssd:Connectors>\n");
        if !c.parameters.is_empty() || !c.booleans.is_empty() {
            x.push_str("        <ssd:ParameterBindings>\n          <ssd:ParameterBinding>\n            <ssd:ParameterValues>\n              <ssv:ParameterSet version=\"1.0\" name=\"initial\">\n                <ssv:Parameters>\n");
            let values = c
                .parameters
                .iter()
                .map(|(p, v)| (p, format!("Real value=\"{}\"", num(*v))));
            let switches = c
                .booleans
                .iter()
                .map(|(p, v)| (p, format!("Boolean value=\"{v}\"")));
            for (p, value) in values.chain(switches) {
                if iface.value_reference(p).is_none() {
                    return Err(format!("{}: {} has no parameter {p}", sys.name, c.fmu));
                }
                x.push_str(&format!("                  <ssv:Parameter name=\"{p}\"><ssv:{value}/></ssv:Parameter>\n"));
            }
            x.push_str("                </ssv:Parameters>\n              </ssv:ParameterSet>\n            </ssd:ParameterValues>\n          </ssd:ParameterBinding>\n        </ssd:ParameterBindings>\n");
        }
        x.push_str("      </ssd:Component>\n");
    }
    x.push_str("    </ssd:Elements>\n    <ssd:Connections>\n");
    for (fc, fv, tc, tv) in &sys.connections {
        x.push_str(&format!(
            "      <ssd:Connection startElement=\"{fc}\" startConnector=\"{fv}\" endElement=\"{tc}\" endConnector=\"{tv}\"/>\n"
        ));
    }
    // OMSimulator imports a system only with its own master annotation (without it:
    // "[NewSystem] internal error"); "oms-ma" is its fixed-step master, at the same step. It
    // passes the annotation's relative tolerance to fmi2SetupExperiment (0 when absent, which
    // the FMUs refuse): the FMUs' default solver.rel_tol, which the other masters (no tolerance
    // given) leave in force, so that all integrate alike.
    x.push_str(&format!(
        r#"    </ssd:Connections>
    <ssd:Annotations>
      <ssc:Annotation type="org.openmodelica">
        <oms:Annotations>
          <oms:SimulationInformation>
            <oms:FixedStepMaster description="oms-ma" stepSize="{step}" relativeTolerance="{tol}"/>
          </oms:SimulationInformation>
        </oms:Annotations>
      </ssc:Annotation>
    </ssd:Annotations>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="{stop}">
    <ssd:Annotations>
      <ssc:Annotation type="com.opensimulationplatform">
        <osp:Algorithm><osp:FixedStepAlgorithm baseStepSize="{step}"/></osp:Algorithm>
      </ssc:Annotation>
    </ssd:Annotations>
  </ssd:DefaultExperiment>
</ssd:SystemStructureDescription>
"#,
        stop = num(sys.stop_time),
        step = num(sys.step),
        tol = num(OMS_RELATIVE_TOLERANCE)
    ));
    Ok(x)
}

/// Writes `<out>/<name>.ssp` for every system, taking the FMUs from `dist`.
pub fn write_all(dist: &Path, out: &Path, catalog: &[FmuEntry]) -> Result<Vec<PathBuf>, String> {
    std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let mut written = Vec::new();
    for sys in systems()? {
        let xml = ssd(&sys, catalog)?;
        let path = out.join(format!("{}.ssp", sys.name));
        let file = std::fs::File::create(&path).map_err(|e| format!("{}: {e}", path.display()))?;
        let mut zip = zip::ZipWriter::new(file);
        let opts = zip::write::SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Deflated)
            .unix_permissions(0o644);
        let mut add =
            |name: &str, data: &[u8], method: zip::CompressionMethod| -> Result<(), String> {
                zip.start_file(name, opts.compression_method(method))
                    .map_err(|e| format!("{name}: {e}"))?;
                zip.write_all(data).map_err(|e| format!("{name}: {e}"))
            };
        add(
            "SystemStructure.ssd",
            xml.as_bytes(),
            zip::CompressionMethod::Deflated,
        )?;
        let mut fmus: Vec<&str> = sys.components.iter().map(|c| c.fmu).collect();
        fmus.dedup();
        for fmu in fmus {
            let src = dist.join(format!("{fmu}.fmu"));
            let bytes = std::fs::read(&src)
                .map_err(|e| format!("{}: {e} (run `packaging build` first)", src.display()))?;
            // Already compressed: store.
            add(
                &format!("resources/{fmu}.fmu"),
                &bytes,
                zip::CompressionMethod::Stored,
            )?;
        }
        zip.finish()
            .map_err(|e| format!("{}: {e}", path.display()))?;
        written.push(path);
    }
    Ok(written)
}
