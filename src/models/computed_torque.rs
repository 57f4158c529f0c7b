//! `ComputedTorqueRRR`, `ComputedTorqueZoro1`: joint-space computed-torque controllers
//! (the parallel-manipulator paper, eqs. (50)–(52); the law: [`crate::control::computed_torque`]). Each carries its
//! own model of the arm, declared by the same [`ArmParameters`] as the robot FMU (same names
//! and defaults), so the controller's estimate Â, ĥ can be set apart from the robot it
//! drives. No continuous state.

use super::joint_io::vector;
use super::ports::{joint_array, joint_inputs, tracking_errors, Quantity};
use super::serial_arm::{ArmKind, ArmParameters};
use crate::control::computed_torque::{ComputedTorque, Tracking};
use crate::control::DEFAULT_BANDWIDTH;
use crate::cosim::interface::{
    BoolParamRef, InputRef, InterfaceBuilder, OutputRef, ParamRef, Parameters,
};
use crate::cosim::StatelessModel;
use crate::dynamics::serial_chain::{ChainData, SerialChain};

/// Handles of the computed-torque FMU's variables.
pub struct ComputedTorqueLayout<A: ArmKind<N>, const N: usize> {
    arm: ArmParameters<A, N>,
    kp: [ParamRef; N],
    kd: [ParamRef; N],
    limit: BoolParamRef,
    tau_max: [ParamRef; N],
    q_ref: [InputRef; N],
    qd_ref: [InputRef; N],
    qdd_ref: [InputRef; N],
    q: [InputRef; N],
    qd: [InputRef; N],
    tau: [OutputRef; N],
    e: [OutputRef; N],
}

/// The controller: its own chain (Â, ĥ), the law and a workspace.
pub struct ComputedTorqueController<A: ArmKind<N>, const N: usize> {
    chain: SerialChain<N>,
    data: ChainData<N>,
    law: ComputedTorque<N>,
    l: &'static ComputedTorqueLayout<A, N>,
}

impl<A: ArmKind<N>, const N: usize> StatelessModel for ComputedTorqueController<A, N> {
    type Config = ();
    type Layout = ComputedTorqueLayout<A, N>;

    fn declare(_: &(), b: &mut InterfaceBuilder) -> Self::Layout {
        let arm = ArmParameters::declare(b);
        let (kp0, kd0) = ComputedTorque::<N>::critically_damped_gains(DEFAULT_BANDWIDTH);
        let mut gain = |name, what, unit, start: [f64; N]| {
            b.real_array(name, what, |i, d| {
                d.unit(unit).min(0.0).start(start[i]).parameter()
            })
        };
        let kp = gain(
            "kp",
            "position gain of joint {} (Kp in u = qdd_ref + Kd ed + Kp e)",
            "1/s2",
            kp0,
        );
        let kd = gain(
            "kd",
            "rate gain of joint {} (Kd in u = qdd_ref + Kd ed + Kp e)",
            "1/s",
            kd0,
        );
        let limit = b.boolean_parameter(
            "limit_torque",
            "clamp the output torques to +-tau_max",
            true,
        );
        let tau_max = joint_array(
            b,
            "tau_max",
            "motor torque limit of joint {} (> 0)",
            Quantity::Torque,
            |i, d| d.min(0.0).start(A::TORQUE_LIMITS[i]).parameter(),
        );
        let q_ref = joint_inputs(b, "q_ref", Quantity::Angle, "reference angle");
        let qd_ref = joint_inputs(b, "qd_ref", Quantity::AngularVelocity, "reference rate");
        let qdd_ref = joint_inputs(
            b,
            "qdd_ref",
            Quantity::AngularAcceleration,
            "reference acceleration",
        );
        let q = joint_inputs(b, "q", Quantity::Angle, "measured angle");
        let qd = joint_inputs(b, "qd", Quantity::AngularVelocity, "measured rate");
        let all: Vec<InputRef> = [q_ref, qd_ref, qdd_ref, q, qd].concat();
        let tau = joint_array(
            b,
            "tau",
            "motor torque of joint {}: (M(q) u + h(q, qd))_{}, clamped when limit_torque",
            Quantity::Torque,
            |_, d| d.output_fed_by(&all),
        );
        let e = tracking_errors(b, &q_ref, &q, None);
        b.default_experiment(2.0, 1e-3);
        ComputedTorqueLayout {
            arm,
            kp,
            kd,
            limit,
            tau_max,
            q_ref,
            qd_ref,
            qdd_ref,
            q,
            qd,
            tau,
            e,
        }
    }

    fn build(_: &'static (), l: &'static Self::Layout, p: &Parameters) -> Result<Self, String> {
        let chain = l.arm.chain(p)?;
        let limits = p.boolean(l.limit).then(|| p.reals(&l.tau_max));
        let law = ComputedTorque::new(p.reals(&l.kp), p.reals(&l.kd), limits)
            .map_err(|e| e.to_string())?;
        Ok(ComputedTorqueController {
            chain,
            data: ChainData::new(),
            law,
            l,
        })
    }

    fn outputs(&mut self, _t: f64, u: &[f64], y: &mut [f64]) -> Result<(), String> {
        let l = self.l;
        let x = Tracking {
            q_ref: vector(u, &l.q_ref),
            qd_ref: vector(u, &l.qd_ref),
            qdd_ref: vector(u, &l.qdd_ref),
            q: vector(u, &l.q),
            qd: vector(u, &l.qd),
        };
        let tau = self.law.torque(&self.chain, &mut self.data, &x);
        for i in 0..N {
            y[l.tau[i].0] = tau[i];
            y[l.e[i].0] = x.q_ref[i] - x.q[i];
        }
        Ok(())
    }
}
