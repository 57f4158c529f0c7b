//! Rigid kinematic trees of any size, described at run time (URDF, DH tables): see
//! [`description`] for the data a generated FMU carries.

pub mod description;
