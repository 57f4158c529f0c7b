//! Independent-joint PID under a motor torque limit (the ZORO-1 paper, §3.2: "PID based controller …
//! with considering limitations in motor torques").
//!
//! Per joint, with e = q_ref − q and ė = q̇_ref − q̇ (the rate error comes from the measured
//! rate, no numerical differentiation):
//!
//! ```text
//!   v = kp e + kd ė + I + τ_ff          unsaturated command
//!   τ = clamp(v, −τ_max, τ_max)         motor torque limit
//!   dI/dt = ki e + (τ − v) / T_t        back-calculation anti-windup
//! ```
//!
//! The integral term I is kept in torque units (it is the state of the FMU). Anti-windup is
//! back-calculation (Åström & Hägglund, Advanced PID Control, §3.5), not conditional
//! integration: while the limit is active the term (τ − v)/T_t pulls I back so that v stays
//! near the limit, with time constant T_t; when the limit is not active it vanishes. Unlike
//! switching the integrator off (conditional integration), this right-hand side is continuous
//! in the state and the inputs, which the adaptive ODE solver inside fmi2DoStep needs: a
//! switched one makes it reject step after step around the switching surface.
//!
//! Bumpless start: a PID started with I = 0 jumps to kp e0 + kd ė0 + τ_ff at its first output.
//! Instead I starts at I0 = τ0 − kp e0 − kd ė0 with e0, ė0 from the inputs present at the end
//! of initialisation, so the first feedback torque is exactly τ0 (the torque the actuator
//! applied before the controller took over, default 0) and the output continues from there.
//! An initial error is then removed by the integral, not by a step.

use super::{require, InvalidParameter};
use crate::dynamics::serial_chain::{ChainData, SerialChain};
use crate::dynamics::spatial::{cst, Real};
use nalgebra::SVector;

/// Gains, limit and anti-windup time of one joint (SI: N·m/rad, N·m/(rad·s), N·m·s/rad,
/// N·m, s).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PidGains {
    pub kp: f64,
    pub ki: f64,
    pub kd: f64,
    pub tau_max: f64,
    pub tracking_time: f64,
}

impl PidGains {
    /// Gains that place the three closed-loop poles of a joint of inertia `inertia` at −ω:
    /// J s³ + kd s² + kp s + ki = J (s + ω)³, i.e. kp = 3Jω², ki = Jω³, kd = 3Jω. The tracking
    /// time is Åström & Hägglund's T_t = √(T_i T_d) with T_i = kp/ki, T_d = kd/kp, here 3/ω.
    pub fn triple_pole(inertia: f64, omega: f64, tau_max: f64) -> Self {
        PidGains {
            kp: 3.0 * inertia * omega * omega,
            ki: inertia * omega.powi(3),
            kd: 3.0 * inertia * omega,
            tau_max,
            tracking_time: 3.0 / omega,
        }
    }

    /// The gains rounded to `digits` significant digits (for readable default values).
    pub fn rounded(self, digits: i32) -> Self {
        let r = |x: f64| {
            if x == 0.0 || !x.is_finite() {
                return x;
            }
            let e = 10f64.powi(digits - 1 - x.abs().log10().floor() as i32);
            (x * e).round() / e
        };
        PidGains {
            kp: r(self.kp),
            ki: r(self.ki),
            kd: r(self.kd),
            tau_max: self.tau_max,
            tracking_time: r(self.tracking_time),
        }
    }
}

/// The joint inertias a PID is designed for: per joint, the geometric mean √(min · max) of
/// M_ii(q) over the grid q_j ∈ {−90°, −45°, 0°, 45°, 90°} of the outward joints (M_ii
/// depends on q_{i+1}..q_N only, so q_1..q_i stay 0). With gains designed for J_i the actual
/// inertia is r J_i with r within [1/√R, √R], R = max/min; the triple-pole loop
/// r s³ + 3ω s² + 3ω² s + ω³ stays stable for r < 9 (Routh), i.e. for R < 81, with the
/// design damping at r = 1.
pub fn design_inertias<const N: usize>(chain: &SerialChain<N>) -> [f64; N] {
    const GRID: [f64; 5] = [-90.0, -45.0, 0.0, 45.0, 90.0];
    let mut lo = [f64::INFINITY; N];
    let mut hi = [0.0f64; N];
    let mut data = ChainData::new();
    let points = GRID.len().pow(N.saturating_sub(1) as u32);
    for mut k in 0..points {
        let mut q = SVector::<f64, N>::zeros();
        for qj in q.iter_mut().skip(1) {
            *qj = GRID[k % GRID.len()].to_radians();
            k /= GRID.len();
        }
        let m = chain.mass_matrix(&q, &mut data);
        for i in 0..N {
            lo[i] = lo[i].min(m[(i, i)]);
            hi[i] = hi[i].max(m[(i, i)]);
        }
    }
    std::array::from_fn(|i| (lo[i] * hi[i]).sqrt())
}

/// The PID law of one joint.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointPid {
    g: PidGains,
}

impl JointPid {
    /// Rules: kp, ki, kd >= 0, tau_max > 0, tracking_time > 0, all finite. `joint` (1-based)
    /// names the parameter in errors (`tau_max[2]`).
    pub fn new(joint: usize, g: PidGains) -> Result<Self, InvalidParameter> {
        for (field, v) in [("kp", g.kp), ("ki", g.ki), ("kd", g.kd)] {
            require(
                || format!("{field}[{joint}]"),
                v,
                v >= 0.0,
                "must be finite and >= 0",
            )?;
        }
        require(
            || format!("tau_max[{joint}]"),
            g.tau_max,
            g.tau_max > 0.0,
            "must be finite and > 0",
        )?;
        require(
            || format!("tracking_time[{joint}]"),
            g.tracking_time,
            g.tracking_time > 0.0,
            "must be finite and > 0",
        )?;
        Ok(JointPid { g })
    }

    pub fn gains(&self) -> &PidGains {
        &self.g
    }

    /// Unsaturated command v = kp e + kd ė + I + τ_ff.
    #[inline]
    pub fn command<T: Real>(&self, e: T, ed: T, integral: T, feedforward: T) -> T {
        e * cst::<T>(self.g.kp) + ed * cst::<T>(self.g.kd) + integral + feedforward
    }

    /// The motor torque: v clamped to ±tau_max (its derivative is the active branch's:
    /// 1 inside the limits, 0 at a limit).
    #[inline]
    pub fn saturate<T: Real>(&self, v: T) -> T {
        let m = cst::<T>(self.g.tau_max);
        if v > m {
            m
        } else if v < -m {
            -m
        } else {
            v
        }
    }

    /// dI/dt = ki e + (sat(v) − v)/T_t (back-calculation).
    #[inline]
    pub fn integral_rate<T: Real>(&self, e: T, v: T) -> T {
        e * cst::<T>(self.g.ki) + (self.saturate(v) - v) / cst::<T>(self.g.tracking_time)
    }

    /// I0 such that the first feedback torque kp e0 + kd ė0 + I0 equals `tau0`.
    pub fn bumpless_integral(&self, e0: f64, ed0: f64, tau0: f64) -> f64 {
        tau0 - self.g.kp * e0 - self.g.kd * ed0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pid() -> JointPid {
        JointPid::new(
            1,
            PidGains {
                kp: 100.0,
                ki: 50.0,
                kd: 10.0,
                tau_max: 5.0,
                tracking_time: 0.1,
            },
        )
        .unwrap()
    }

    #[test]
    fn saturation_and_back_calculation() {
        let p = pid();
        let v = p.command(0.1_f64, -0.2, 1.0, 0.5);
        assert!((v - (10.0 - 2.0 + 1.0 + 0.5)).abs() < 1e-15);
        assert_eq!(p.saturate(v), 5.0);
        assert_eq!(p.saturate(-v), -5.0);
        // Inside the limit: plain integration; beyond it, pulled back by (τ − v)/T_t.
        assert!((p.integral_rate(0.01_f64, 1.0) - 0.5).abs() < 1e-15);
        assert!((p.integral_rate(0.1, v) - (5.0 + (5.0 - v) / 0.1)).abs() < 1e-12);
    }

    /// The first output with the bumpless integral is tau0 (plus the feed-forward).
    #[test]
    fn bumpless_start_gives_tau0() {
        let p = pid();
        let (e0, ed0) = (0.03, -0.4);
        let i0 = p.bumpless_integral(e0, ed0, 1.25);
        assert!((p.command(e0, ed0, i0, 0.0) - 1.25).abs() < 1e-15);
        assert!((p.command(e0, ed0, i0, 0.7) - 1.95).abs() < 1e-15);
    }

    /// J (s + ω)³ expanded: the gains of `triple_pole` are its coefficients.
    #[test]
    fn triple_pole_places_the_poles() {
        let (j, w) = (0.02, 20.0);
        let g = PidGains::triple_pole(j, w, 1.0);
        // The characteristic polynomial J s³ + kd s² + kp s + ki at s = −ω and its first two
        // derivatives vanish (triple root).
        let s = -w;
        let p0 = j * s.powi(3) + g.kd * s * s + g.kp * s + g.ki;
        let p1 = 3.0 * j * s * s + 2.0 * g.kd * s + g.kp;
        let p2 = 6.0 * j * s + 2.0 * g.kd;
        assert!(
            p0.abs() < 1e-9 && p1.abs() < 1e-9 && p2.abs() < 1e-12,
            "{p0} {p1} {p2}"
        );
        let r = PidGains::triple_pole(0.012345, 20.0, 1.0).rounded(2);
        assert_eq!((r.kp, r.ki, r.kd), (15.0, 99.0, 0.74));
    }

    #[test]
    fn illegal_gains_are_refused_with_names() {
        let mut g = *pid().gains();
        g.tau_max = -1.0;
        assert_eq!(
            JointPid::new(4, g).unwrap_err().to_string(),
            "tau_max[4] = -1 must be finite and > 0"
        );
        let mut g = *pid().gains();
        g.kd = f64::NAN;
        assert_eq!(
            JointPid::new(2, g).unwrap_err().to_string(),
            "kd[2] = NaN must be finite and >= 0"
        );
    }
}
