//! Mechanical end stops of one joint coordinate: a stiff unilateral spring–damper that acts
//! only while the coordinate is beyond its range `[lower, upper]`, so that a robot left alone
//! comes to rest on its stops instead of leaving its workspace.
//!
//! The contact law is Hunt & Crossley's ("Coefficient of restitution interpreted as damping in
//! vibroimpact") with a linear spring: with penetration `δ ≥ 0` (how far the coordinate is
//! beyond the nearer limit) and its rate `δ̇`, the stop pushes back with
//! `F = max(k δ + d δ δ̇, 0)`. The damping grows with the penetration, so the force is
//! continuous when contact begins (a linear damper `d δ̇` would jump there, which an adaptive
//! solver can only resolve with ever smaller steps), and the clamp keeps it from pulling at
//! separation. The spring stores `½ k δ²`; the rest of the stop's power, `(F − k δ) δ̇`, is
//! dissipated and is never negative (`d δ δ̇²` while the damper pushes, `k δ |δ̇|` while the
//! clamp holds `F` at 0), so `T + V + ½ k δ² + E_dissipated − W_input` stays constant.

use crate::dynamics::spatial::{cst, Real};

/// The stops of one coordinate. `stiffness = 0` means no stops.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EndStops {
    /// Lower end of the free range.
    pub lower: f64,
    /// Upper end of the free range.
    pub upper: f64,
    /// Spring constant k (N/m or N·m/rad), ≥ 0.
    pub stiffness: f64,
    /// Hunt–Crossley damping constant d (N·s/m² or N·m·s/rad²), ≥ 0: the damper's force is
    /// `d δ δ̇`.
    pub damping: f64,
}

impl EndStops {
    /// `(δ, sign)`: penetration (≥ 0) and the direction in which the stop pushes (+1 at the
    /// lower stop, −1 at the upper one, 0 inside the range). Generic in the scalar, so that
    /// dual numbers carry the derivative of the active branch.
    fn penetration<T: Real>(&self, q: T) -> (T, f64) {
        if self.stiffness == 0.0 {
            (T::zero(), 0.0)
        } else if q < cst(self.lower) {
            (cst::<T>(self.lower) - q, 1.0)
        } else if q > cst(self.upper) {
            (q - cst(self.upper), -1.0)
        } else {
            (T::zero(), 0.0)
        }
    }

    /// Generalized force of the stop on the coordinate (along +q) at position `q`, rate `qd`.
    #[inline]
    pub fn force<T: Real>(&self, q: T, qd: T) -> T {
        let (delta, sign) = self.penetration(q);
        if sign == 0.0 {
            return T::zero();
        }
        // The operations in the order of the f64 original, so that f64 results stay bit for bit.
        let delta_rate = cst::<T>(-sign) * qd;
        let push = cst::<T>(self.stiffness) * delta + cst::<T>(self.damping) * delta * delta_rate;
        // The clamp: a stop pushes, never pulls.
        if push > T::zero() {
            cst::<T>(sign) * push
        } else {
            T::zero()
        }
    }

    /// Energy stored in the stop's spring, `½ k δ²`.
    pub fn potential<T: Real>(&self, q: T) -> T {
        let (delta, _) = self.penetration(q);
        cst::<T>(0.5 * self.stiffness) * delta * delta
    }

    /// Power dissipated by the stop (≥ 0): its power on the joint minus the rate of its
    /// spring energy.
    #[inline]
    pub fn dissipation<T: Real>(&self, q: T, qd: T) -> T {
        let (delta, sign) = self.penetration(q);
        if sign == 0.0 {
            return T::zero();
        }
        let delta_rate = cst::<T>(-sign) * qd;
        let push = cst::<T>(sign) * self.force(q, qd);
        (push - cst::<T>(self.stiffness) * delta) * delta_rate
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const STOPS: EndStops = EndStops {
        lower: -1.0,
        upper: 2.0,
        stiffness: 1e4,
        damping: 50.0,
    };

    #[test]
    fn free_inside_the_range_and_off_without_stiffness() {
        for q in [-1.0, 0.0, 1.5, 2.0] {
            assert_eq!(STOPS.force(q, 3.0), 0.0);
            assert_eq!(STOPS.potential(q), 0.0);
            assert_eq!(STOPS.dissipation(q, 3.0), 0.0);
        }
        let off = EndStops {
            stiffness: 0.0,
            ..STOPS
        };
        assert_eq!(off.force(5.0, 1.0), 0.0);
        assert_eq!(off.potential(-5.0), 0.0);
    }

    #[test]
    fn pushes_back_never_pulls_and_dissipates_nothing_negative() {
        // Upper stop, moving in: spring plus damper (δ = 2.01 − 2 to rounding).
        let close = |a: f64, b: f64| (a - b).abs() < 1e-9 * b.abs();
        assert!(close(
            STOPS.force(2.01, 0.5),
            -(1e4 * 0.01 + 50.0 * 0.01 * 0.5)
        ));
        // Lower stop, moving in (qd < 0).
        assert!(close(
            STOPS.force(-1.02, -0.1),
            1e4 * 0.02 + 50.0 * 0.02 * 0.1
        ));
        // Continuous where contact begins, whatever the rate.
        assert!(STOPS.force(2.0f64 + 1e-12, 100.0).abs() < 1e-7);
        // Leaving fast: the damper would pull; the force is clamped at 0.
        assert_eq!(STOPS.force(2.001, -1e3), 0.0);
        for q in [-1.3f64, -1.0001, 2.0001, 2.4] {
            for qd in [-1e3, -20.0, -0.3, 0.0, 0.3, 20.0] {
                let d = STOPS.dissipation(q, qd);
                assert!(d >= 0.0, "dissipation {d} at q = {q}, qd = {qd}");
                // Power balance: force·qd = −d/dt(½ k δ²) − dissipation.
                let h = 1e-7;
                let dv = (STOPS.potential(q + h * qd) - STOPS.potential(q - h * qd)) / (2.0 * h);
                let balance = STOPS.force(q, qd) * qd + dv + d;
                assert!(balance.abs() < 1e-5 * (1.0 + d), "{balance} at {q}, {qd}");
            }
        }
    }

    #[test]
    fn dual_numbers_carry_the_derivative_of_the_active_branch() {
        use num_dual::Dual64;
        // Upper stop, pressed in at rate 0.5: F = −(k δ + d δ δ̇) with δ = q − 2, δ̇ = qd.
        let (q, qd) = (2.01, 0.5);
        let dq = STOPS.force(Dual64::new(q, 1.0), Dual64::from(qd)).eps;
        let dqd = STOPS.force(Dual64::from(q), Dual64::new(qd, 1.0)).eps;
        let close = |a: f64, b: f64| (a - b).abs() < 1e-9 * b.abs();
        assert!(close(dq, -(1e4 + 50.0 * qd)), "{dq}");
        assert!(close(dqd, -(50.0 * 0.01)), "{dqd}");
        // Inside the range and on the clamped branch: no force, no derivative.
        assert_eq!(
            STOPS
                .force(Dual64::new(0.5, 1.0), Dual64::new(1.0, 1.0))
                .eps,
            0.0
        );
        assert_eq!(
            STOPS
                .force(Dual64::new(2.001, 1.0), Dual64::new(-1e3, 1.0))
                .eps,
            0.0
        );
        let dv = STOPS.potential(Dual64::new(-1.02, 1.0)).eps;
        assert!(close(dv, -1e4 * 0.02), "{dv}");
    }
}
