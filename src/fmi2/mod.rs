//! FMI 2.0 Co-Simulation and Model Exchange: the C types of the standard, one generic export
//! layer for every model (state machines, logging, value-reference dispatch, FMU state), and
//! the modelDescription.xml writer. Knows nothing of robots: it serves any [`crate::cosim::Unit`].
#![allow(non_upper_case_globals)]

pub mod catalog;
pub mod description_files;
pub mod export;
pub mod instance;
pub mod logger;
pub mod machine;
pub mod model_description;
pub mod resources;
pub mod state_format;
pub mod types;

/// The reviewed `modelDescription/*.xml` files, embedded by `build.rs`.
pub mod checked_in {
    include!(concat!(env!("OUT_DIR"), "/checked_in.rs"));

    pub fn find(model_identifier: &str) -> Option<&'static str> {
        DESCRIPTIONS
            .iter()
            .find(|(id, _)| *id == model_identifier)
            .map(|(_, xml)| *xml)
    }
}
