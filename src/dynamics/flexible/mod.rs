//! n viscoelastic Timoshenko links on a differential-drive mobile base (Korayem & Shafei,
//! Korayem & Shafei): clamped-free Timoshenko modes, their integrals, and the Gibbs–Appell
//! recursion in quasi-velocities (q̇_i, δ̇_ij, v_A, φ̇).
//!
//! Layering: pure dynamics, no FMI. Model/data split: [`MobileManipulator`] is immutable
//! (geometry, mode integrals computed once), [`Workspace`] is the mutable scratch reused at
//! every evaluation.

pub mod gibbs_appell;
pub mod link_modes;
pub mod mobile_manipulator;
pub mod mode_integrals;
pub mod natural_frequencies;
pub mod op_count;
pub mod quadrature;
pub mod quasi_static;
pub mod rod;
pub mod section;
pub mod static_deflection;
pub mod timoshenko;

#[cfg(test)]
mod mobile_manipulator_tests;
#[cfg(test)]
mod op_count_tests;
#[cfg(test)]
mod paper_inertia;

pub use mobile_manipulator::{
    BendingBasis, LinkParams, MobileManipulator, MobileManipulatorParams, ModeCounts,
    PlatformParams, Pose, StateLayout, Workspace,
};
pub use quasi_static::QuasiStatic;

use std::fmt;

/// Errors of the flexible-link dynamics: bad parameters at construction, and states or
/// configurations that cannot be evaluated (never a panic, never a NaN).
#[derive(Clone, Debug, PartialEq)]
pub enum FlexError {
    /// A parameter violates its rule; the message names the parameter, the value and the rule.
    InvalidParameter(String),
    /// The frequency equation could not be solved as asked (e.g. root not bracketed).
    ModeSolve(String),
    /// A state value, input or intermediate result is NaN or infinite.
    NonFinite(String),
    /// The inertia matrix is not positive definite at this state.
    SingularInertia(String),
    /// A slice passed in has the wrong length.
    Dimension(String),
}

impl fmt::Display for FlexError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            FlexError::InvalidParameter(m) => write!(f, "invalid parameter: {m}"),
            FlexError::ModeSolve(m) => write!(f, "mode computation failed: {m}"),
            FlexError::NonFinite(m) => write!(f, "non-finite value: {m}"),
            FlexError::SingularInertia(m) => write!(f, "singular inertia matrix: {m}"),
            FlexError::Dimension(m) => write!(f, "dimension mismatch: {m}"),
        }
    }
}

impl std::error::Error for FlexError {}

/// Checks `value > 0` and finite; the error names the parameter.
pub(crate) fn require_positive(name: &str, value: f64) -> Result<(), FlexError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(FlexError::InvalidParameter(format!(
            "{name} = {value} must be finite and > 0"
        )))
    }
}

/// Checks `value >= 0` and finite; the error names the parameter.
pub(crate) fn require_non_negative(name: &str, value: f64) -> Result<(), FlexError> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(FlexError::InvalidParameter(format!(
            "{name} = {value} must be finite and >= 0"
        )))
    }
}
