//! Joint-space signals shared by the controller and inverse-dynamics FMUs, read back as
//! vectors (they are declared by [`super::ports::joint_inputs`]).

use crate::cosim::interface::InputRef;
use crate::dynamics::spatial::Real;
use nalgebra::SVector;

/// The values of inputs `r` in `u` (f64, or dual numbers seeded with a direction).
pub fn vector<T: Real, const N: usize>(u: &[T], r: &[InputRef; N]) -> SVector<T, N> {
    SVector::from_fn(|i, _| u[r[i].0])
}
