//! Quintic (fifth-order polynomial) point-to-point trajectories, the ZORO-1 paper, §2.4.
//!
//! One segment per channel: θ(τ) = s0 + s1 τ + … + s5 τ⁵ for τ = t − t_start in [0, T],
//! meeting position, rate and acceleration at both ends. Before `t_start` the segment holds
//! its start state, after `t_start + T` its end state, so the outputs are continuous in time
//! (the rate and acceleration held are the boundary values given, zero for a rest-to-rest
//! move).
//!
//! The ZORO-1 paper prints the coefficients with extraction typos. Written out (h = θf − θ0,
//! T = t_f, v = θ̇, a = θ̈), the six boundary conditions give s0 = θ0, s1 = v0, s2 = a0/2
//! (s2 is missing from the print) and the 3×3 system
//!
//! ```text
//!     s3 T³ +  s4 T⁴ +  s5 T⁵ = h − v0 T − a0 T²/2
//!   3 s3 T² + 4 s4 T³ + 5 s5 T⁴ = vf − v0 − a0 T
//!   6 s3 T + 12 s4 T² + 20 s5 T³ = af − a0
//! ```
//!
//! whose solution is
//!
//! ```text
//!   s3 = [ 20 h − (8 vf + 12 v0) T − (3 a0 − af) T² ] / (2 T³)
//!   s4 = [−30 h + (14 vf + 16 v0) T + (3 a0 − 2 af) T² ] / (2 T⁴)
//!   s5 = [ 12 h − 6 (vf + v0) T − (a0 − af) T² ] / (2 T⁵)
//! ```
//!
//! Against the print: s3 lost the minus sign and the 8 before θ̇f ("20(θf−θ0)(θ̇θf+12θ̇t)");
//! s4 writes θe for θf; s5 lost the minus before (θ̈0 − θ̈f), writes θ̇t for θ̇0 and θf for
//! θ̈f, and its denominator "²t_f⁵" is 2 t_f⁵. `coefficients_solve_the_boundary_system`
//! checks the solution by substitution.

use super::{require, InvalidParameter};

/// Position, rate and acceleration of one channel at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PathPoint {
    pub q: f64,
    pub qd: f64,
    pub qdd: f64,
}

/// One quintic segment of one channel.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Quintic {
    t_start: f64,
    duration: f64,
    start: PathPoint,
    end: PathPoint,
    /// s0..s5 in powers of τ = t − t_start (seconds).
    s: [f64; 6],
}

impl Quintic {
    /// The segment from `start` at `t_start` to `end` at `t_start + duration`. Rules: every
    /// number finite, `duration > 0`. `channel` (1-based) names the boundary values in errors
    /// (`q_end[2]`); `t_start` and `move_time` are named as such.
    pub fn new(
        channel: usize,
        t_start: f64,
        duration: f64,
        start: PathPoint,
        end: PathPoint,
    ) -> Result<Self, InvalidParameter> {
        require(|| "t_start".into(), t_start, true, "must be finite")?;
        require(
            || "move_time".into(),
            duration,
            duration > 0.0,
            "must be finite and > 0",
        )?;
        for (field, v) in [
            ("q_start", start.q),
            ("qd_start", start.qd),
            ("qdd_start", start.qdd),
            ("q_end", end.q),
            ("qd_end", end.qd),
            ("qdd_end", end.qdd),
        ] {
            require(|| format!("{field}[{channel}]"), v, true, "must be finite")?;
        }
        let t = duration;
        let h = end.q - start.q;
        let (v0, vf, a0, af) = (start.qd, end.qd, start.qdd, end.qdd);
        let s = [
            start.q,
            v0,
            0.5 * a0,
            (20.0 * h - (8.0 * vf + 12.0 * v0) * t - (3.0 * a0 - af) * t * t) / (2.0 * t.powi(3)),
            (-30.0 * h + (14.0 * vf + 16.0 * v0) * t + (3.0 * a0 - 2.0 * af) * t * t)
                / (2.0 * t.powi(4)),
            (12.0 * h - 6.0 * (vf + v0) * t - (a0 - af) * t * t) / (2.0 * t.powi(5)),
        ];
        Ok(Quintic {
            t_start,
            duration,
            start,
            end,
            s,
        })
    }

    /// s0..s5 in powers of τ = t − t_start.
    pub fn coefficients(&self) -> [f64; 6] {
        self.s
    }

    pub fn t_end(&self) -> f64 {
        self.t_start + self.duration
    }

    /// Position, rate and acceleration at time `t`; the boundary states held outside the move.
    pub fn eval(&self, t: f64) -> PathPoint {
        let tau = t - self.t_start;
        if tau <= 0.0 {
            return self.start;
        }
        if tau >= self.duration {
            return self.end;
        }
        let s = &self.s;
        // Horner in τ for the polynomial and its two derivatives.
        let q = s[0] + tau * (s[1] + tau * (s[2] + tau * (s[3] + tau * (s[4] + tau * s[5]))));
        let qd =
            s[1] + tau * (2.0 * s[2] + tau * (3.0 * s[3] + tau * (4.0 * s[4] + tau * 5.0 * s[5])));
        let qdd = 2.0 * s[2] + tau * (6.0 * s[3] + tau * (12.0 * s[4] + tau * 20.0 * s[5]));
        PathPoint { q, qd, qdd }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pp(q: f64, qd: f64, qdd: f64) -> PathPoint {
        PathPoint { q, qd, qdd }
    }

    /// Substituting the coefficients into the six boundary equations leaves residuals at
    /// rounding level (1e-12 relative to the largest term), for rest-to-rest and for moves
    /// with non-zero boundary rates and accelerations.
    #[test]
    fn coefficients_solve_the_boundary_system() {
        let cases = [
            (
                0.0,
                1.5,
                pp(0.0, 0.0, 0.0),
                pp(1.0471975511965976, 0.0, 0.0),
            ),
            (0.3, 0.7, pp(-0.4, 1.2, -3.0), pp(2.0, -0.5, 4.0)),
            (-1.0, 4.0, pp(5.0, -2.0, 0.5), pp(-3.0, 0.25, -1.5)),
        ];
        for (t0, tf, a, b) in cases {
            let seg = Quintic::new(1, t0, tf, a, b).unwrap();
            let s = seg.coefficients();
            let poly = |x: f64| -> PathPoint {
                let mut p = PathPoint::default();
                for (k, c) in s.iter().enumerate() {
                    let kf = k as f64;
                    p.q += c * x.powi(k as i32);
                    if k >= 1 {
                        p.qd += kf * c * x.powi(k as i32 - 1);
                    }
                    if k >= 2 {
                        p.qdd += kf * (kf - 1.0) * c * x.powi(k as i32 - 2);
                    }
                }
                p
            };
            let scale = s
                .iter()
                .enumerate()
                .map(|(k, c)| (c * tf.powi(k as i32)).abs())
                .fold(1.0, f64::max);
            for (got, want) in [(poly(0.0), a), (poly(tf), b)] {
                for (g, w, div) in [
                    (got.q, want.q, 1.0),
                    (got.qd, want.qd, tf),
                    (got.qdd, want.qdd, tf * tf),
                ] {
                    assert!(((g - w) * div).abs() < 1e-12 * scale, "{g} vs {w}");
                }
            }
        }
    }

    /// Rest to rest, the quintic is the minimum-jerk profile h (10 u³ − 15 u⁴ + 6 u⁵).
    #[test]
    fn rest_to_rest_is_minimum_jerk() {
        let seg = Quintic::new(1, 0.5, 2.0, pp(0.2, 0.0, 0.0), pp(1.2, 0.0, 0.0)).unwrap();
        for k in 0..=100 {
            let t = 0.5 + 2.0 * k as f64 / 100.0;
            let u = (t - 0.5) / 2.0;
            let want = 0.2 + (10.0 * u.powi(3) - 15.0 * u.powi(4) + 6.0 * u.powi(5));
            assert!((seg.eval(t).q - want).abs() < 1e-14);
        }
        assert_eq!(seg.eval(0.0), pp(0.2, 0.0, 0.0));
        assert_eq!(seg.eval(10.0), pp(1.2, 0.0, 0.0));
    }

    #[test]
    fn illegal_segments_are_refused_with_names() {
        let z = PathPoint::default();
        assert_eq!(
            Quintic::new(1, 0.0, 0.0, z, z).unwrap_err().to_string(),
            "move_time = 0 must be finite and > 0"
        );
        let bad = pp(f64::NAN, 0.0, 0.0);
        assert_eq!(
            Quintic::new(3, 0.0, 1.0, z, bad).unwrap_err().to_string(),
            "q_end[3] = NaN must be finite"
        );
    }
}
