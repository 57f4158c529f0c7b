//! The settable spring and damper of a robot FMU's mechanical stops
//! ([`crate::dynamics::end_stop`]), declared alike for every robot that has them.

use crate::cosim::interface::{InterfaceBuilder, ParamRef, Parameters};

/// Handles of one family of stops: `<name>stiffness`, `<name>damping`.
pub struct StopParams {
    stiffness: ParamRef,
    damping: ParamRef,
}

/// Whether the stops act on a length (N/m) or an angle (N·m/rad).
#[derive(Clone, Copy)]
pub enum StopKind {
    Linear,
    Rotational,
}

impl StopParams {
    /// Declares `<prefix>stiffness` and `<prefix>damping` for the stops of `what` (e.g.
    /// "the legs' stroke", beyond `range`), with default values `(k, d)`.
    pub fn declare(
        b: &mut InterfaceBuilder,
        prefix: &str,
        what: &str,
        range: &str,
        kind: StopKind,
        (k, d): (f64, f64),
    ) -> Self {
        let (spring, damper, push) = match kind {
            StopKind::Linear => ("N/m", "N.s/m2", "force"),
            StopKind::Rotational => ("N.m/rad", "N.m.s/rad2", "torque"),
        };
        let stiffness = b
            .real(
                format!("{prefix}stiffness"),
                format!(
                    "spring of the mechanical stops of {what} ({push} k delta beyond {range}); \
                     0 removes them"
                ),
            )
            .unit(spring)
            .min(0.0)
            .start(k)
            .parameter();
        let damping = b
            .real(
                format!("{prefix}damping"),
                format!(
                    "Hunt-Crossley damper of the stops of {what}: {push} d delta delta_dot while \
                     pressed in by delta (the stop pushes, never pulls)"
                ),
            )
            .unit(damper)
            .min(0.0)
            .start(d)
            .parameter();
        StopParams { stiffness, damping }
    }

    /// `(stiffness, damping)` as set.
    pub fn values(&self, p: &Parameters) -> (f64, f64) {
        (p.real(self.stiffness), p.real(self.damping))
    }
}
