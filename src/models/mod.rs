//! One module per FMU: which parameters, inputs, states and outputs it has and how they map
//! onto a dynamics engine. Knows nothing of the C ABI.

pub mod computed_torque;
pub mod inverse_dynamics;
pub mod joint_io;
pub mod pid;
pub mod rrr_arm;
pub mod serial_arm;
pub mod trajectory;
pub mod zoro1;

use crate::dynamics::arms::{
    rrr_arm, zoro1, zoro1_default, RrrParams, RRR_TORQUE_LIMITS, ZORO1_TORQUE_LIMITS,
};
use crate::fmi2::catalog::FmuEntry;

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
    ]
}
