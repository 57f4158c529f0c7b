//! `ComputedTorqueRRR`, `ComputedTorqueZoro1`: joint-space computed-torque controllers
//! (the parallel-manipulator paper, eqs. (50)–(52); the law: [`crate::control::computed_torque`]). Each carries its
//! own model of the arm, declared by the same [`ArmParameters`] as the robot FMU (same names
//! and defaults), so the controller's estimate Â, ĥ can be set apart from the robot it
//! drives. No continuous state.

use super::joint_io::{joint_inputs, vector};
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
        let kp = std::array::from_fn(|i| {
            b.real(
                format!("kp[{}]", i + 1),
                format!(
                    "position gain of joint {} (Kp in u = qdd_ref + Kd ed + Kp e)",
                    i + 1
                ),
            )
            .unit("1/s2")
            .min(0.0)
            .start(kp0[i])
            .parameter()
        });
        let kd = std::array::from_fn(|i| {
            b.real(
                format!("kd[{}]", i + 1),
                format!(
                    "rate gain of joint {} (Kd in u = qdd_ref + Kd ed + Kp e)",
                    i + 1
                ),
            )
            .unit("1/s")
            .min(0.0)
            .start(kd0[i])
            .parameter()
        });
        let limit = b.boolean_parameter(
            "limit_torque",
            "clamp the output torques to +-tau_max",
            true,
        );
        let tau_max = std::array::from_fn(|i| {
            b.real(
                format!("tau_max[{}]", i + 1),
                format!("motor torque limit of joint {} (> 0)", i + 1),
            )
            .unit("N.m")
            .min(0.0)
            .start(A::TORQUE_LIMITS[i])
            .parameter()
        });
        let q_ref = joint_inputs(b, "q_ref", 0, "reference angle");
        let qd_ref = joint_inputs(b, "qd_ref", 1, "reference rate");
        let qdd_ref = joint_inputs(b, "qdd_ref", 2, "reference acceleration");
        let q = joint_inputs(b, "q", 0, "measured angle");
        let qd = joint_inputs(b, "qd", 1, "measured rate");
        let all: Vec<InputRef> = [q_ref, qd_ref, qdd_ref, q, qd].concat();
        let tau = std::array::from_fn(|i| {
            b.real(
                format!("tau[{}]", i + 1),
                format!(
                    "motor torque of joint {}: (M(q) u + h(q, qd))_{}, clamped when limit_torque",
                    i + 1,
                    i + 1
                ),
            )
            .unit("N.m")
            .output_fed_by(&all)
        });
        let e = std::array::from_fn(|i| {
            b.real(
                format!("e[{}]", i + 1),
                format!("tracking error q_ref - q of joint {}", i + 1),
            )
            .angle()
            .output_fed_by(&[q_ref[i], q[i]])
        });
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
