//! Generated FMUs: the manifest `resources/model.json` that `robofmu urdf|dh|flex` writes and
//! the shipped binary reads at fmi2Instantiate, and the catalog entry it describes. No
//! compiler is involved: generating an FMU is writing a zip with this manifest in it.
//!
//! The GUID hashes the interface and the manifest's bytes (see
//! [`ModelEntry::with_identity`]), so resources that do not belong to a GUID are refused.

use super::tree_robot;
use crate::cosim::ModelEntry;
use crate::dynamics::kinematic_tree::description::RobotDescription;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// File name of the manifest under `resources/`.
pub const MANIFEST: &str = "model.json";

/// Version of the manifest format; a binary refuses any other.
pub const MANIFEST_FORMAT: u32 = 1;

/// What a generated FMU is.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Manifest {
    pub format: u32,
    pub model_identifier: String,
    #[serde(flatten)]
    pub model: GeneratedModel,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum GeneratedModel {
    /// A rigid robot from a URDF or a DH table.
    KinematicTree { robot: RobotDescription },
    /// A flexible mobile manipulator: mode counts per link (`FlexConfig::spec` form).
    MobileFlex { spec: String },
}

impl Manifest {
    /// The canonical bytes written to `resources/model.json` (and hashed into the GUID).
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut b = serde_json::to_vec_pretty(self).expect("a manifest serialises");
        b.push(b'\n');
        b
    }
}

/// The model described by manifest bytes.
pub fn entry(bytes: &[u8]) -> Result<ModelEntry, String> {
    let m: Manifest = serde_json::from_slice(bytes)
        .map_err(|e| format!("{MANIFEST} is not a robofmu manifest: {e}"))?;
    if m.format != MANIFEST_FORMAT {
        return Err(format!(
            "{MANIFEST} has format {}, this binary reads format {MANIFEST_FORMAT}",
            m.format
        ));
    }
    super::check_model_identifier(&m.model_identifier)?;
    match m.model {
        GeneratedModel::KinematicTree { robot } => {
            tree_robot::entry(&m.model_identifier, robot, bytes)
        }
        GeneratedModel::MobileFlex { spec } => {
            let cfg = super::mobile_flex::FlexConfig::parse(&spec)?;
            Ok(super::mobile_flex_entry_with_identity(
                &m.model_identifier,
                cfg,
                bytes,
            ))
        }
    }
}

/// The model of the generated FMU with `guid` whose resources are in `folder` (the FMI layer
/// checks that it has this GUID).
pub fn read(folder: &Path, guid: &str) -> Result<ModelEntry, String> {
    let path = folder.join(MANIFEST);
    let bytes = std::fs::read(&path).map_err(|e| {
        format!(
            "the GUID {guid} is not one of the shipped FMUs of this binary, and {} cannot be read ({e})",
            path.display()
        )
    })?;
    entry(&bytes).map_err(|e| format!("{}: {e}", path.display()))
}
