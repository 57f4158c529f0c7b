//! robofmu: robot dynamics as FMI 2.0 Co-Simulation and Model Exchange FMUs.
//!
//! Layers, each knowing only the one below: [`fmi2`] (C ABI, state machine, XML) →
//! [`cosim`] (driver, solvers, variables) → [`models`] (one module per FMU) →
//! [`dynamics`] (robotics); [`view`] (3D pages of runs) sits above the models and the catalog.

pub mod control;
pub mod cosim;
pub mod dynamics;
pub mod fmi2;
pub mod fmu_archive;
pub mod models;
pub mod robot_import;
pub mod view;

use std::sync::OnceLock;

/// The generated FMU with `guid` whose resources are in `folder` (see
/// [`models::generated`]); built once per process and GUID.
pub fn generated_entry(
    folder: &std::path::Path,
    guid: &str,
) -> Result<&'static fmi2::catalog::FmuEntry, String> {
    models::generated::load(folder, guid)
}

/// The FMUs of this binary, built once per process.
pub fn catalog() -> &'static [fmi2::catalog::FmuEntry] {
    static CATALOG: OnceLock<Vec<fmi2::catalog::FmuEntry>> = OnceLock::new();
    CATALOG.get_or_init(models::all)
}
