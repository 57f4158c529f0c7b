//! `PID3`, `PID6`: independent-joint PID controllers under motor torque limits, with
//! back-calculation anti-windup and a bumpless start (the law: [`crate::control::pid`]).
//! The continuous state is the integral term of every joint, in N·m.

use super::ports::{joint_array, joint_inputs, tracking_errors, Quantity};
use crate::control::pid::{design_inertias, JointPid, PidGains};
use crate::control::DEFAULT_BANDWIDTH;
use crate::cosim::interface::{
    InputRef, InterfaceBuilder, OutputRef, ParamRef, Parameters, StateRef,
};
use crate::cosim::param_table::ParamTable;
use crate::cosim::Model;
use crate::dynamics::serial_chain::SerialChain;
use crate::dynamics::spatial::Real;
use num_dual::Dual64;

/// Handles of the PID FMU's variables.
pub struct PidLayout<const N: usize> {
    /// kp, ki, kd, tau_max and tracking_time of every joint, declared from [`PidGains`].
    gains: ParamTable<[PidGains; N]>,
    tau0: [ParamRef; N],
    q_ref: [InputRef; N],
    qd_ref: [InputRef; N],
    q: [InputRef; N],
    qd: [InputRef; N],
    tau_ff: [InputRef; N],
    tau: [OutputRef; N],
    e: [OutputRef; N],
}

/// N joint PIDs; state: the integral terms I[1..N] (N·m).
pub struct Pid<const N: usize> {
    joints: [JointPid; N],
    tau0: [f64; N],
    l: &'static PidLayout<N>,
}

/// Default gains for the joints of `chain` (an arm with its default parameters): the triple
/// pole at −[`DEFAULT_BANDWIDTH`] of [`PidGains::triple_pole`] for the inertias of
/// [`design_inertias`], rounded to two significant digits; limits `tau_max`.
pub fn default_gains<const N: usize>(chain: &SerialChain<N>, tau_max: [f64; N]) -> [PidGains; N] {
    let j = design_inertias(chain);
    std::array::from_fn(|i| PidGains::triple_pole(j[i], DEFAULT_BANDWIDTH, tau_max[i]).rounded(2))
}

impl<const N: usize> Pid<N> {
    fn errors<T: Real>(&self, u: &[T], i: usize) -> (T, T) {
        let l = self.l;
        (
            u[l.q_ref[i].0] - u[l.q[i].0],
            u[l.qd_ref[i].0] - u[l.qd[i].0],
        )
    }

    /// `f`: the integrators' rates.
    fn rates<T: Real>(&self, x: &[T], u: &[T], dx: &mut [T]) {
        for i in 0..N {
            let (e, v) = self.command(u, x[i], i);
            dx[i] = self.joints[i].integral_rate(e, v);
        }
    }

    /// `g`: the saturated torques and the tracking errors.
    fn torques<T: Real>(&self, x: &[T], u: &[T], y: &mut [T]) {
        for i in 0..N {
            let (e, v) = self.command(u, x[i], i);
            y[self.l.tau[i].0] = self.joints[i].saturate(v);
            y[self.l.e[i].0] = e;
        }
    }

    /// Unsaturated command of joint i.
    fn command<T: Real>(&self, u: &[T], integral: T, i: usize) -> (T, T) {
        let (e, ed) = self.errors(u, i);
        (
            e,
            self.joints[i].command(e, ed, integral, u[self.l.tau_ff[i].0]),
        )
    }
}

impl<const N: usize> Model for Pid<N> {
    type Config = [PidGains; N];
    type Layout = PidLayout<N>;

    fn declare(defaults: &[PidGains; N], b: &mut InterfaceBuilder) -> PidLayout<N> {
        // Each gain an array over the joints (kp[1..N], then ki[1..N], ...), held by a
        // field of the joint's PidGains; the defaults start every one.
        let mut gains = ParamTable::with_defaults(*defaults);
        type Field = fn(&mut PidGains) -> &mut f64;
        let fields: [(&str, &'static str, &str, Field); 5] = [
            ("kp", "N.m/rad", "proportional gain", |g| &mut g.kp),
            ("ki", "N.m/(rad.s)", "integral gain", |g| &mut g.ki),
            (
                "kd",
                "N.m.s/rad",
                "derivative gain (on the measured rate error)",
                |g| &mut g.kd,
            ),
            (
                "tau_max",
                "N.m",
                "motor torque limit, > 0; tau is clamped to +-tau_max",
                |g| &mut g.tau_max,
            ),
            (
                "tracking_time",
                "s",
                "back-calculation anti-windup time constant, > 0: dI/dt = ki e + (tau - v)/tracking_time",
                |g| &mut g.tracking_time,
            ),
        ];
        for (name, unit, what, field) in fields {
            for i in 0..N {
                gains.real(
                    b,
                    &format!("{name}[{}]", i + 1),
                    &format!("joint {}: {what}", i + 1),
                    |d| d.unit(unit).min(0.0),
                    move |g: &mut [PidGains; N]| field(&mut g[i]),
                );
            }
        }
        let tau0 = joint_array(
            b,
            "tau0",
            "torque of joint {} before the controller starts: the integrator starts at \
             tau0 - kp e0 - kd ed0 so that the first feedback torque is tau0 (bumpless start)",
            Quantity::Torque,
            |_, d| d.start(0.0).parameter(),
        );
        let q_ref = joint_inputs(b, "q_ref", Quantity::Angle, "reference angle");
        let qd_ref = joint_inputs(b, "qd_ref", Quantity::AngularVelocity, "reference rate");
        let q = joint_inputs(b, "q", Quantity::Angle, "measured angle");
        let qd = joint_inputs(b, "qd", Quantity::AngularVelocity, "measured rate");
        let tau_ff: [InputRef; N] = joint_array(
            b,
            "tau_ff",
            "feed-forward torque of joint {} (e.g. gravity), added before the limit",
            Quantity::Torque,
            |_, d| d.input(),
        );
        // The integrator state of each joint; its rate depends on that joint's signals only.
        let integral: [StateRef; N] = std::array::from_fn(|i| {
            let name = format!("integral[{}]", i + 1);
            let what = format!("integral term I of joint {}", i + 1);
            let s = b.state(&name, what, Some("N.m"), Some("N.m/s"));
            b.derivative_depends(s, &[s], &[q_ref[i], qd_ref[i], q[i], qd[i], tau_ff[i]]);
            s
        });
        // Joint i's torque depends on joint i's inputs only: no false algebraic loops
        // between joints.
        let tau = joint_array(
            b,
            "tau",
            "motor torque of joint {}, clamp(kp e + kd ed + I + tau_ff, +-tau_max)",
            Quantity::Torque,
            |i, d| {
                d.of_states(&[integral[i]])
                    .output_fed_by(&[q_ref[i], qd_ref[i], q[i], qd[i], tau_ff[i]])
            },
        );
        let e = tracking_errors(b, &q_ref, &q, Some(&[]));
        b.default_experiment(2.0, 1e-3);
        PidLayout {
            gains,
            tau0,
            q_ref,
            qd_ref,
            q,
            qd,
            tau_ff,
            tau,
            e,
        }
    }

    fn build(
        _: &'static [PidGains; N],
        l: &'static PidLayout<N>,
        p: &Parameters,
    ) -> Result<Self, String> {
        let mut joints = Vec::with_capacity(N);
        for (i, g) in l.gains.values(p).into_iter().enumerate() {
            joints.push(JointPid::new(i + 1, g).map_err(|e| e.to_string())?);
        }
        Ok(Pid {
            joints: joints.try_into().map_err(|_| "joint count".to_string())?,
            tau0: p.reals(&l.tau0),
            l,
        })
    }

    fn state_len(&self) -> usize {
        N
    }

    fn initial_state(&mut self, x: &mut [f64]) -> Result<(), String> {
        x.copy_from_slice(&self.tau0);
        Ok(())
    }

    fn initial_state_from_inputs(
        &mut self,
        _t: f64,
        u: &[f64],
        x: &mut [f64],
    ) -> Result<(), String> {
        for (i, xi) in x.iter_mut().enumerate() {
            let (e, ed) = self.errors(u, i);
            *xi = self.joints[i].bumpless_integral(e, ed, self.tau0[i]);
        }
        Ok(())
    }

    fn derivatives(&mut self, _t: f64, x: &[f64], u: &[f64], dx: &mut [f64]) -> Result<(), String> {
        self.rates(x, u, dx);
        Ok(())
    }

    fn outputs(&mut self, _t: f64, x: &[f64], u: &[f64], y: &mut [f64]) -> Result<(), String> {
        self.torques(x, u, y);
        Ok(())
    }

    fn provides_directional_derivative(_: &[PidGains; N]) -> bool {
        true
    }

    fn dual_equations(
        &mut self,
        _t: f64,
        x: &[Dual64],
        u: &[Dual64],
        dx: &mut [Dual64],
        dy: &mut [Dual64],
    ) -> Result<(), String> {
        self.rates(x, u, dx);
        self.torques(x, u, dy);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cosim::{Described, Driven, Unit};

    /// The integrator is set from the inputs while initialising (bumpless), and only then:
    /// an input change after fmi2ExitInitializationMode moves the output by kp Δe with the
    /// integral kept.
    #[test]
    fn bumpless_initial_integral_is_taken_once_at_initialisation() {
        let g = PidGains {
            kp: 10.0,
            ki: 5.0,
            kd: 1.0,
            tau_max: 100.0,
            tracking_time: 0.1,
        };
        let d: &'static Described<Pid<3>> =
            Box::leak(Box::new(Described::new([g; 3], "PID3", "PID3", "")));
        let vr = |n: &str| d.interface.value_reference(n).unwrap() as usize;
        let mut u = Driven::new(d);
        u.setup_experiment(None, 0.0, None);
        u.set_real(vr("tau0[1]"), 2.0).unwrap();
        u.set_real(vr("q_ref[1]"), 0.3).unwrap();
        // Outputs read during initialisation already see the bumpless integral …
        assert!((u.get_real(vr("tau[1]")).unwrap() - 2.0).abs() < 1e-15);
        u.set_real(vr("qd_ref[1]"), -0.5).unwrap();
        assert!((u.get_real(vr("tau[1]")).unwrap() - 2.0).abs() < 1e-15);
        u.exit_initialization().unwrap();
        assert!((u.get_real(vr("tau[1]")).unwrap() - 2.0).abs() < 1e-15);
        // … and after it an input change is a proportional step, not a new start.
        u.set_real(vr("q_ref[1]"), 0.4).unwrap();
        assert!((u.get_real(vr("tau[1]")).unwrap() - 3.0).abs() < 1e-14);
    }

    /// The default gains of the shipped PIDs follow the triple-pole rule on the design
    /// inertias (to the 2-digit rounding).
    #[test]
    fn default_gains_follow_the_design_rule() {
        use crate::dynamics::arms::{zoro1, zoro1_default, ZORO1_TORQUE_LIMITS};
        let chain = zoro1(&zoro1_default()).unwrap();
        let gains = default_gains(&chain, ZORO1_TORQUE_LIMITS);
        let j = design_inertias(&chain);
        for i in 0..6 {
            let w = DEFAULT_BANDWIDTH;
            assert!((gains[i].kp / (3.0 * j[i] * w * w) - 1.0).abs() < 0.05);
            assert!((gains[i].ki / (j[i] * w.powi(3)) - 1.0).abs() < 0.05);
            assert!((gains[i].kd / (3.0 * j[i] * w) - 1.0).abs() < 0.05);
            assert_eq!(gains[i].tau_max, ZORO1_TORQUE_LIMITS[i]);
        }
    }
}
