//! Joint-space signals shared by the controller and inverse-dynamics FMUs, read back as
//! vectors (they are declared by [`super::ports::joint_inputs`]).

use crate::cosim::interface::InputRef;
use nalgebra::SVector;

/// The values of inputs `r` in `u`.
pub fn vector<const N: usize>(u: &[f64], r: &[InputRef; N]) -> SVector<f64, N> {
    SVector::from_fn(|i, _| u[r[i].0])
}
