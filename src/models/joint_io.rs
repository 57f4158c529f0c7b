//! Joint-space signals shared by the controller and inverse-dynamics FMUs: arrays of N real
//! inputs with angle units, read back as vectors.

use crate::cosim::interface::{InputRef, InterfaceBuilder};
use nalgebra::SVector;

/// N real inputs `name[1..N]` of time-derivative order `order` of an angle (0: rad, 1: rad/s,
/// 2: rad/s²).
pub fn joint_inputs<const N: usize>(
    b: &mut InterfaceBuilder,
    name: &str,
    order: usize,
    what: &str,
) -> [InputRef; N] {
    let (unit, display) = [("rad", "deg"), ("rad/s", "deg/s"), ("rad/s2", "deg/s2")][order];
    std::array::from_fn(|i| {
        b.real(
            format!("{name}[{}]", i + 1),
            format!("{what} of joint {}", i + 1),
        )
        .unit(unit)
        .display(display)
        .input()
    })
}

/// The values of inputs `r` in `u`.
pub fn vector<const N: usize>(u: &[f64], r: &[InputRef; N]) -> SVector<f64, N> {
    SVector::from_fn(|i, _| u[r[i].0])
}
