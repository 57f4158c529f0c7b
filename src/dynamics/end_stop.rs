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
    /// lower stop, −1 at the upper one, 0 inside the range).
    fn penetration(&self, q: f64) -> (f64, f64) {
        if self.stiffness == 0.0 {
            (0.0, 0.0)
        } else if q < self.lower {
            (self.lower - q, 1.0)
        } else if q > self.upper {
            (q - self.upper, -1.0)
        } else {
            (0.0, 0.0)
        }
    }

    /// Generalized force of the stop on the coordinate (along +q) at position `q`, rate `qd`.
    #[inline]
    pub fn force(&self, q: f64, qd: f64) -> f64 {
        let (delta, sign) = self.penetration(q);
        if sign == 0.0 {
            return 0.0;
        }
        let delta_rate = -sign * qd;
        sign * (self.stiffness * delta + self.damping * delta * delta_rate).max(0.0)
    }

    /// Energy stored in the stop's spring, `½ k δ²`.
    pub fn potential(&self, q: f64) -> f64 {
        let (delta, _) = self.penetration(q);
        0.5 * self.stiffness * delta * delta
    }

    /// Power dissipated by the stop (≥ 0): its power on the joint minus the rate of its
    /// spring energy.
    #[inline]
    pub fn dissipation(&self, q: f64, qd: f64) -> f64 {
        let (delta, sign) = self.penetration(q);
        if sign == 0.0 {
            return 0.0;
        }
        let delta_rate = -sign * qd;
        let push = sign * self.force(q, qd);
        (push - self.stiffness * delta) * delta_rate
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
        assert!(STOPS.force(2.0 + 1e-12, 100.0).abs() < 1e-7);
        // Leaving fast: the damper would pull; the force is clamped at 0.
        assert_eq!(STOPS.force(2.001, -1e3), 0.0);
        for q in [-1.3, -1.0001, 2.0001, 2.4] {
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
}
