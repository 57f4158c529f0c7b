//! One module per FMU: which parameters, inputs, states and outputs it has and how they map
//! onto a dynamics engine. Knows nothing of the C ABI.

pub mod computed_torque;
pub mod gough_stewart;
pub mod inverse_dynamics;
pub mod joint_io;
pub mod parallel_control;
pub mod pid;
pub mod ports;
pub mod quattro;
pub mod rrr_arm;
pub mod serial_arm;
pub mod trajectory;
pub mod zoro1;

use crate::dynamics::arms::{
    rrr_arm, zoro1, zoro1_default, RrrParams, RRR_TORQUE_LIMITS, ZORO1_TORQUE_LIMITS,
};
use crate::fmi2::catalog::FmuEntry;
use parallel_control::{ComputedTorque, Feedback, InverseDynamics};

/// Every FMU this crate builds, in the order `packaging` writes them.
pub fn all() -> Vec<FmuEntry> {
    // The default parameter sets are valid (tested in dynamics::arms); the PID defaults are
    // designed on them.
    let rrr = rrr_arm(&RrrParams::default()).expect("default R-R-R parameters");
    let zoro = zoro1(&zoro1_default()).expect("default ZORO-1 parameters");
    let trajectory_doc = include_str!("doc/trajectory.html");
    vec![
        FmuEntry::new::<rrr_arm::RrrArm>(
            (),
            "RRRArm",
            "3-DOF R-R-R arm with point masses (seed 003, Lagrange-Euler), torque-driven",
            include_str!("doc/rrr_arm.html"),
        ),
        FmuEntry::new::<zoro1::Zoro1>(
            (),
            "Zoro1",
            "ZORO-1 6-DOF serial arm, modified DH (seed 004), torque-driven",
            include_str!("doc/zoro1.html"),
        ),
        FmuEntry::new::<trajectory::QuinticTrajectory<3>>(
            (),
            "QuinticTrajectory3",
            "quintic point-to-point reference for 3 channels (seed 004 section 2.4)",
            trajectory_doc,
        ),
        FmuEntry::new::<trajectory::QuinticTrajectory<4>>(
            (),
            "QuinticTrajectory4",
            "quintic point-to-point reference for 4 channels (seed 004 section 2.4)",
            trajectory_doc,
        ),
        FmuEntry::new::<trajectory::QuinticTrajectory<6>>(
            (),
            "QuinticTrajectory6",
            "quintic point-to-point reference for 6 channels (seed 004 section 2.4)",
            trajectory_doc,
        ),
        FmuEntry::new::<pid::Pid<3>>(
            pid::default_gains(&rrr, RRR_TORQUE_LIMITS),
            "PID3",
            "3-joint PID under motor torque limits, back-calculation anti-windup, bumpless start; defaults for the R-R-R arm",
            include_str!("doc/pid.html"),
        ),
        FmuEntry::new::<pid::Pid<6>>(
            pid::default_gains(&zoro, ZORO1_TORQUE_LIMITS),
            "PID6",
            "6-joint PID under motor torque limits, back-calculation anti-windup, bumpless start; defaults for ZORO-1",
            include_str!("doc/pid.html"),
        ),
        FmuEntry::new::<computed_torque::ComputedTorqueController<rrr_arm::Rrr, 3>>(
            (),
            "ComputedTorqueRRR",
            "joint-space computed-torque controller of the R-R-R arm with its own arm model (seed 002, eqs. 50-52)",
            include_str!("doc/computed_torque.html"),
        ),
        FmuEntry::new::<computed_torque::ComputedTorqueController<zoro1::Zoro, 6>>(
            (),
            "ComputedTorqueZoro1",
            "joint-space computed-torque controller of ZORO-1 with its own arm model (seed 002, eqs. 50-52)",
            include_str!("doc/computed_torque.html"),
        ),
        FmuEntry::new::<inverse_dynamics::InverseDynamics<rrr_arm::Rrr, 3>>(
            (),
            "InverseDynamicsRRR",
            "inverse dynamics (recursive Newton-Euler) of the R-R-R arm: joint torques and their gravity part",
            include_str!("doc/inverse_dynamics.html"),
        ),
        FmuEntry::new::<inverse_dynamics::InverseDynamics<zoro1::Zoro, 6>>(
            (),
            "InverseDynamicsZoro1",
            "inverse dynamics (recursive Newton-Euler) of ZORO-1: joint torques and their gravity part",
            include_str!("doc/inverse_dynamics.html"),
        ),
        FmuEntry::new::<gough_stewart::GoughStewartFmu>(
            (),
            "GoughStewart",
            "Gough-Stewart 6-UPS platform (seed 002 §3.1), Cartesian state, leg-force driven",
            include_str!("doc/gough_stewart.html"),
        ),
        FmuEntry::new::<quattro::QuattroFmu>(
            (),
            "Quattro",
            "Quattro 4-RPa parallel robot (seed 002 §3.2), Cartesian state, torque-driven",
            include_str!("doc/quattro.html"),
        ),
        FmuEntry::new::<InverseDynamics<gough_stewart::GsController>>(
            (),
            "InverseDynamicsGoughStewart",
            "Gough-Stewart inverse dynamics (seed 002 eqs. 1, 13-26): pose, twist, twist rate to leg forces",
            include_str!("doc/parallel_control.html"),
        ),
        FmuEntry::new::<ComputedTorque<gough_stewart::GsController>>(
            Feedback::ExactPose,
            "ComputedTorqueGoughStewart",
            "Gough-Stewart Cartesian computed-torque controller with pose feedback (seed 002 eq. 53)",
            include_str!("doc/parallel_control.html"),
        ),
        FmuEntry::new::<ComputedTorque<gough_stewart::GsController>>(
            Feedback::LegSensors,
            "SensorCTGoughStewart",
            "Gough-Stewart sensor-based computed torque on leg directions and lengths (seed 002 eqs. 54, 56)",
            include_str!("doc/parallel_control.html"),
        ),
        FmuEntry::new::<InverseDynamics<quattro::QuattroController>>(
            (),
            "InverseDynamicsQuattro",
            "Quattro inverse dynamics (seed 002 eqs. 27-49): pose, twist, twist rate to actuator torques",
            include_str!("doc/parallel_control.html"),
        ),
        FmuEntry::new::<ComputedTorque<quattro::QuattroController>>(
            Feedback::ExactPose,
            "ComputedTorqueQuattro",
            "Quattro Cartesian computed-torque controller with pose feedback (seed 002 eq. 53)",
            include_str!("doc/parallel_control.html"),
        ),
        FmuEntry::new::<ComputedTorque<quattro::QuattroController>>(
            Feedback::LegSensors,
            "SensorCTQuattro",
            "Quattro sensor-based computed torque on forearm directions and arm angles (seed 002 eqs. 54, 56)",
            include_str!("doc/parallel_control.html"),
        ),
    ]
}
