//! robofmu: robot dynamics as FMI 2.0 Co-Simulation FMUs.
//!
//! Layers, each knowing only the one below: [`fmi2`] (C ABI, state machine, XML) →
//! [`cosim`] (driver, solvers, variables) → [`models`] (one module per FMU) →
//! [`dynamics`] (robotics); [`view`] (3D pages of runs) sits above the models and the catalog.

pub mod control;
pub mod cosim;
pub mod dynamics;
pub mod fmi2;
pub mod models;
pub mod view;

use std::sync::OnceLock;

/// The FMUs of this binary, built once per process.
pub fn catalog() -> &'static [fmi2::catalog::FmuEntry] {
    static CATALOG: OnceLock<Vec<fmi2::catalog::FmuEntry>> = OnceLock::new();
    CATALOG.get_or_init(models::all)
}
