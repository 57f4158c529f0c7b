//! One module per FMU: which parameters, inputs, states and outputs it has and how they map
//! onto a dynamics engine. Knows nothing of the C ABI.

pub mod rrr_arm;
pub mod serial_arm;
pub mod zoro1;

use crate::fmi2::catalog::FmuEntry;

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
    ]
}
