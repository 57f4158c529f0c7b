//! Robot control, knowing nothing of FMI: quintic reference trajectories (the ZORO-1 paper, §2.4),
//! joint PID under motor torque limits (the ZORO-1 paper, §3.2), and computed-torque control on a
//! serial chain (the parallel-manipulator paper, eqs. (50)–(52)). Inverse dynamics itself is
//! [`SerialChain::rnea`](crate::dynamics::serial_chain::SerialChain::rnea).

pub mod computed_torque;
pub mod pid;
pub mod quintic;

use std::fmt;

/// Closed-loop bandwidth ω (rad/s) the default gains of the controller FMUs are designed for:
/// PID poles at −ω (triple), computed-torque error poles at −ω (double). Chosen for 1 ms
/// communication steps under a Jacobi master: the loop then holds two steps of transport
/// delay plus half a step of zero-order hold, 2.5 ms; the PID's gain crossover sits near 3ω =
/// 60 rad/s, where 2.5 ms costs 0.15 rad (9°) of phase margin, which keeps the designed
/// damping. Twice the bandwidth would cost 17° and amplify the step-to-step torque ripple.
pub const DEFAULT_BANDWIDTH: f64 = 20.0;

/// A controller or trajectory parameter that breaks its rule; `name` is the FMI-style name
/// (`kp[2]`, `move_time`), as in [`ChainError`](crate::dynamics::serial_chain::ChainError).
#[derive(Clone, Debug, PartialEq)]
pub struct InvalidParameter {
    pub name: String,
    pub value: f64,
    pub rule: &'static str,
}

impl fmt::Display for InvalidParameter {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} = {} {}", self.name, self.value, self.rule)
    }
}

impl std::error::Error for InvalidParameter {}

/// `Ok` when `value` is finite and `ok`, else the error naming `name`.
pub(crate) fn require(
    name: impl FnOnce() -> String,
    value: f64,
    ok: bool,
    rule: &'static str,
) -> Result<(), InvalidParameter> {
    if value.is_finite() && ok {
        Ok(())
    } else {
        Err(InvalidParameter {
            name: name(),
            value,
            rule,
        })
    }
}
