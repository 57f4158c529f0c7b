//! One module per FMU: which parameters, inputs, states and outputs it has and how they map
//! onto a dynamics engine. Knows nothing of the C ABI.

pub mod gough_stewart;
pub mod parallel_control;
pub mod ports;
pub mod quattro;
pub mod rrr_arm;
pub mod serial_arm;
pub mod zoro1;

use crate::fmi2::catalog::FmuEntry;
use parallel_control::{ComputedTorque, Feedback, InverseDynamics};

/// Every FMU this crate builds, in the order `packaging` writes them.
pub fn all() -> Vec<FmuEntry> {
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
