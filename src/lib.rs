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

use fmi2::catalog::{FmuEntry, Source};
use fmi2::types::{fmi2Boolean, fmi2CallbackFunctions, fmi2Component, fmi2String, fmi2Type};
use std::sync::OnceLock;

/// The FMUs of this binary, built once per process.
pub fn catalog() -> &'static [FmuEntry] {
    static CATALOG: OnceLock<Vec<FmuEntry>> = OnceLock::new();
    CATALOG.get_or_init(|| models::all().into_iter().map(FmuEntry::from).collect())
}

/// The generated FMU with `guid` whose resources are in `folder` (see
/// [`models::generated`]); built once per process and GUID.
pub fn generated_entry(folder: &std::path::Path, guid: &str) -> Result<&'static FmuEntry, String> {
    fmi2::catalog::generated(guid, || models::generated::read(folder, guid))
}

/// The one C entry point that needs the models: it hands their catalog to the FMI layer,
/// which knows none of them (every other `fmi2*` function is in [`fmi2::export`]).
#[no_mangle]
#[allow(non_snake_case, clippy::missing_safety_doc)]
pub unsafe extern "C" fn fmi2Instantiate(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    const SOURCE: Source = Source {
        shipped: catalog,
        generated: generated_entry,
    };
    fmi2::export::instantiate(
        &SOURCE,
        instanceName,
        fmuType,
        fmuGUID,
        fmuResourceLocation,
        functions,
        visible,
        loggingOn,
    )
}
