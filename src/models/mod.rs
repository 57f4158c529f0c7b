//! One module per FMU: which parameters, inputs, states and outputs it has and how they map
//! onto a dynamics engine. Knows nothing of the C ABI.

pub mod computed_torque;
pub mod generated;
pub mod gough_stewart;
pub mod inverse_dynamics;
pub mod joint_io;
pub mod mobile_flex;
pub mod parallel_control;
pub mod pid;
pub mod ports;
pub mod quattro;
pub mod rrr_arm;
pub mod serial_arm;
pub mod stop_params;
pub mod trajectory;
pub mod tree_robot;
pub mod zoro1;

use crate::cosim::ModelEntry;
use crate::cosim::Stateless;
use crate::dynamics::arms::{
    rrr_arm, zoro1, zoro1_default, RrrParams, RRR_TORQUE_LIMITS, ZORO1_TORQUE_LIMITS,
};
use crate::dynamics::spatial::Real;
use nalgebra::{Matrix3, Rotation3, UnitQuaternion};

/// Documentation fragment shared by every mobile-manipulator FMU.
pub const MOBILE_FLEX_DOC: &str = include_str!("doc/mobile_flex.html");

/// The catalog entry of a mobile-manipulator FMU with identifier `id` and configuration
/// `cfg` (shipped or generated: one path for both, so their descriptions agree).
pub fn mobile_flex_entry(id: &str, cfg: mobile_flex::FlexConfig) -> ModelEntry {
    mobile_flex_entry_with_identity(id, cfg, &[])
}

/// As [`mobile_flex_entry`], for a generated FMU whose resource description is `identity`.
pub fn mobile_flex_entry_with_identity(
    id: &str,
    cfg: mobile_flex::FlexConfig,
    identity: &[u8],
) -> ModelEntry {
    let n = cfg.links.len();
    let description = format!(
        "{n} viscoelastic Timoshenko links ({} assumed modes) on a differential-drive mobile \
         base (Korayem & Shafei, Gibbs-Appell), torque-driven",
        cfg.total_modes()
    );
    ModelEntry::with_identity::<mobile_flex::MobileFlex>(
        cfg,
        id,
        &description,
        MOBILE_FLEX_DOC,
        identity,
    )
}

/// Parses `<ModelIdentifier>:<spec>`.
pub fn parse_mobile_flex_spec(s: &str) -> Result<(String, mobile_flex::FlexConfig), String> {
    let (id, spec) = s
        .split_once(':')
        .ok_or_else(|| format!("'{s}': expected <ModelIdentifier>:<mode counts>"))?;
    check_model_identifier(id)?;
    Ok((id.to_string(), mobile_flex::FlexConfig::parse(spec)?))
}

/// A model identifier must be a C identifier (FMI 2.0 §2.2.1: it names the binary and
/// prefixes its functions): a letter followed by letters, digits or _.
pub fn check_model_identifier(id: &str) -> Result<(), String> {
    let id_ok = id.chars().next().is_some_and(|c| c.is_ascii_alphabetic())
        && id.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
    if id_ok {
        Ok(())
    } else {
        Err(format!(
            "model identifier '{id}' must be a letter followed by letters, digits or _"
        ))
    }
}

/// Unit quaternion (w, x, y, z) with w >= 0 of a rotation matrix.
pub(crate) fn quaternion_wxyz<T: Real>(rot: &Matrix3<T>) -> [T; 4] {
    let r3 = Rotation3::from_matrix_unchecked(*rot);
    let mut quat = UnitQuaternion::from_rotation_matrix(&r3);
    if quat.w < T::zero() {
        quat = UnitQuaternion::new_unchecked(-quat.into_inner());
    }
    let q = quat.into_inner();
    [q.w, q.i, q.j, q.k]
}
use parallel_control::{ComputedTorque, Feedback, InverseDynamics};

/// Every FMU this crate builds, in the order `packaging` writes them.
pub fn all() -> Vec<ModelEntry> {
    // The default parameter sets are valid (tested in dynamics::arms); the PID defaults are
    // designed on them.
    let rrr = rrr_arm(&RrrParams::default()).expect("default R-R-R parameters");
    let zoro = zoro1(&zoro1_default()).expect("default ZORO-1 parameters");
    let trajectory_doc = include_str!("doc/trajectory.html");
    vec![
        ModelEntry::new::<rrr_arm::RrrArm>(
            (),
            "RRRArm",
            "3-DOF R-R-R arm with point masses (Parekh, Lagrange-Euler), torque-driven",
            include_str!("doc/rrr_arm.html"),
        ),
        ModelEntry::new::<zoro1::Zoro1>(
            (),
            "Zoro1",
            "ZORO-1 6-DOF serial arm, modified DH (the ZORO-1 paper), torque-driven",
            include_str!("doc/zoro1.html"),
        ),
        ModelEntry::new::<Stateless<trajectory::QuinticTrajectory<3>>>(
            (),
            "QuinticTrajectory3",
            "quintic point-to-point reference for 3 channels (the ZORO-1 paper, section 2.4)",
            trajectory_doc,
        ),
        ModelEntry::new::<Stateless<trajectory::QuinticTrajectory<4>>>(
            (),
            "QuinticTrajectory4",
            "quintic point-to-point reference for 4 channels (the ZORO-1 paper, section 2.4)",
            trajectory_doc,
        ),
        ModelEntry::new::<Stateless<trajectory::QuinticTrajectory<6>>>(
            (),
            "QuinticTrajectory6",
            "quintic point-to-point reference for 6 channels (the ZORO-1 paper, section 2.4)",
            trajectory_doc,
        ),
        ModelEntry::new::<pid::Pid<3>>(
            pid::default_gains(&rrr, RRR_TORQUE_LIMITS),
            "PID3",
            "3-joint PID under motor torque limits, back-calculation anti-windup, bumpless start; defaults for the R-R-R arm",
            include_str!("doc/pid.html"),
        ),
        ModelEntry::new::<pid::Pid<6>>(
            pid::default_gains(&zoro, ZORO1_TORQUE_LIMITS),
            "PID6",
            "6-joint PID under motor torque limits, back-calculation anti-windup, bumpless start; defaults for ZORO-1",
            include_str!("doc/pid.html"),
        ),
        ModelEntry::new::<Stateless<computed_torque::ComputedTorqueController<rrr_arm::Rrr, 3>>>(
            (),
            "ComputedTorqueRRR",
            "joint-space computed-torque controller of the R-R-R arm with its own arm model (the parallel-manipulator paper, eqs. 50-52)",
            include_str!("doc/computed_torque.html"),
        ),
        ModelEntry::new::<Stateless<computed_torque::ComputedTorqueController<zoro1::Zoro, 6>>>(
            (),
            "ComputedTorqueZoro1",
            "joint-space computed-torque controller of ZORO-1 with its own arm model (the parallel-manipulator paper, eqs. 50-52)",
            include_str!("doc/computed_torque.html"),
        ),
        ModelEntry::new::<Stateless<inverse_dynamics::InverseDynamics<rrr_arm::Rrr, 3>>>(
            (),
            "InverseDynamicsRRR",
            "inverse dynamics (recursive Newton-Euler) of the R-R-R arm: joint torques and their gravity part",
            include_str!("doc/inverse_dynamics.html"),
        ),
        ModelEntry::new::<Stateless<inverse_dynamics::InverseDynamics<zoro1::Zoro, 6>>>(
            (),
            "InverseDynamicsZoro1",
            "inverse dynamics (recursive Newton-Euler) of ZORO-1: joint torques and their gravity part",
            include_str!("doc/inverse_dynamics.html"),
        ),
        ModelEntry::new::<gough_stewart::GoughStewartFmu>(
            (),
            "GoughStewart",
            "Gough-Stewart 6-UPS platform (the parallel-manipulator paper, §3.1), Cartesian state, leg-force driven",
            include_str!("doc/gough_stewart.html"),
        ),
        ModelEntry::new::<quattro::QuattroFmu>(
            (),
            "Quattro",
            "Quattro 4-RPa parallel robot (the parallel-manipulator paper, §3.2), Cartesian state, torque-driven",
            include_str!("doc/quattro.html"),
        ),
        ModelEntry::new::<Stateless<InverseDynamics<gough_stewart::GsController>>>(
            (),
            "InverseDynamicsGoughStewart",
            "Gough-Stewart inverse dynamics (the parallel-manipulator paper, eqs. 1, 13-26): pose, twist, twist rate to leg forces",
            include_str!("doc/parallel_control.html"),
        ),
        ModelEntry::new::<Stateless<ComputedTorque<gough_stewart::GsController>>>(
            Feedback::ExactPose,
            "ComputedTorqueGoughStewart",
            "Gough-Stewart Cartesian computed-torque controller with pose feedback (the parallel-manipulator paper, eq. 53)",
            include_str!("doc/parallel_control.html"),
        ),
        ModelEntry::new::<Stateless<ComputedTorque<gough_stewart::GsController>>>(
            Feedback::LegSensors,
            "SensorCTGoughStewart",
            "Gough-Stewart sensor-based computed torque on leg directions and lengths (the parallel-manipulator paper, eqs. 54, 56)",
            include_str!("doc/parallel_control.html"),
        ),
        ModelEntry::new::<Stateless<InverseDynamics<quattro::QuattroController>>>(
            (),
            "InverseDynamicsQuattro",
            "Quattro inverse dynamics (the parallel-manipulator paper, eqs. 27-49): pose, twist, twist rate to actuator torques",
            include_str!("doc/parallel_control.html"),
        ),
        ModelEntry::new::<Stateless<ComputedTorque<quattro::QuattroController>>>(
            Feedback::ExactPose,
            "ComputedTorqueQuattro",
            "Quattro Cartesian computed-torque controller with pose feedback (the parallel-manipulator paper, eq. 53)",
            include_str!("doc/parallel_control.html"),
        ),
        ModelEntry::new::<Stateless<ComputedTorque<quattro::QuattroController>>>(
            Feedback::LegSensors,
            "SensorCTQuattro",
            "Quattro sensor-based computed torque on forearm directions and arm angles (the parallel-manipulator paper, eqs. 54, 56)",
            include_str!("doc/parallel_control.html"),
        ),
        mobile_flex_entry("MobileFlex2", mobile_flex::FlexConfig::mobile_flex2()),
        mobile_flex_entry("MobileFlex3", mobile_flex::FlexConfig::mobile_flex3()),
    ]
}

/// Declares `n` continuous states `state.{name}[1..n]` (in state-vector order) with the unit
/// of the state and of its derivative.
pub(crate) fn states(
    b: &mut crate::cosim::InterfaceBuilder,
    name: &str,
    n: usize,
    what: &str,
    unit: &'static str,
    derivative_unit: &'static str,
) -> Vec<crate::cosim::interface::StateRef> {
    (1..=n)
        .map(|i| {
            b.state(
                &format!("{name}[{i}]"),
                what,
                Some(unit),
                Some(derivative_unit),
            )
        })
        .collect()
}

/// The last two states of every robot FMU, `energy.dissipated` and `energy.input`, whose
/// rates are the friction power (depending on `friction_deps`) and the actuator power
/// (depending on `work_deps` and the actuator inputs).
pub(crate) fn energy_states(
    b: &mut crate::cosim::InterfaceBuilder,
    friction_deps: &[crate::cosim::interface::StateRef],
    work_deps: &[crate::cosim::interface::StateRef],
    actuators: &[crate::cosim::interface::InputRef],
) -> [crate::cosim::interface::StateRef; 2] {
    let diss = b.state("energy.dissipated", "friction work", Some("J"), Some("W"));
    let work = b.state("energy.input", "actuator work", Some("J"), Some("W"));
    b.derivative_depends(diss, friction_deps, &[]);
    b.derivative_depends(work, work_deps, actuators);
    [diss, work]
}
