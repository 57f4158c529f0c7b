//! Rigid kinematic trees of any size, described at run time (URDF, DH tables): see
//! [`description`] for the data a generated FMU carries, [`KinematicTree`] for the model
//! built from it (validation, merged fixed joints) and [`TreeData`] for the workspace of its
//! evaluations (kinematics, RNEA, CRBA, ABA, energies), none of which allocates.
//!
//! Model/data split as in Pinocchio; spatial algebra in 3×3 blocks in local body frames whose
//! z axis is the joint axis, as in `crate::dynamics::serial_chain`; generic over the scalar
//! so that dual numbers give exact derivatives.

mod algorithms;
mod derivatives;
pub mod description;
mod model;
#[cfg(test)]
mod tests;

pub use crate::dynamics::spatial::Real;
pub use algorithms::TreeData;
pub use derivatives::AbaDerivatives;
pub use model::{pose_frame, rotation_rpy, BodyMotion, KinematicTree, TreeError, ROOT_JOINT_NAME};
