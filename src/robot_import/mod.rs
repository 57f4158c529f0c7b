//! Readers that turn a user's robot file into the canonical
//! [`RobotDescription`](crate::dynamics::kinematic_tree::description::RobotDescription):
//! URDF ([`urdf`]) and DH tables in TOML ([`dh`]). They know files and their formats,
//! nothing of FMI.

pub mod dh;
pub mod urdf;

use std::fmt;

/// What is wrong with an input file, and where.
#[derive(Debug, Clone, PartialEq)]
pub struct ImportError {
    /// The file (as the user named it).
    pub source: String,
    /// 1-based line of the offending element, when known.
    pub line: Option<u32>,
    pub message: String,
}

impl fmt::Display for ImportError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.line {
            Some(l) => write!(f, "{}:{l}: {}", self.source, self.message),
            None => write!(f, "{}: {}", self.source, self.message),
        }
    }
}

impl std::error::Error for ImportError {}
