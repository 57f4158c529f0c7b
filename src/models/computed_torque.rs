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
use crate::cosim::interface::{BoolParamRef, InputRef, InterfaceBuilder, OutputRef, Parameters};
use crate::cosim::param_table::ParamTable;
use crate::cosim::StatelessModel;
use crate::dynamics::serial_chain::{ChainData, SerialChain};
use crate::dynamics::spatial::Real;
use num_dual::Dual64;

/// Handles of the computed-torque FMU's variables.
pub struct ComputedTorqueLayout<A: ArmKind<N>, const N: usize> {
    arm: ArmParameters<A, N>,
    gains: ParamTable<LawParameters<N>>,
    limit: BoolParamRef,
    q_ref: [InputRef; N],
    qd_ref: [InputRef; N],
    qdd_ref: [InputRef; N],
    q: [InputRef; N],
    qd: [InputRef; N],
    tau: [OutputRef; N],
    e: [OutputRef; N],
}

/// The law's real parameters as the FMU declares them (kp, kd, then tau_max after
/// `limit_torque`).
#[derive(Clone)]
struct LawParameters<const N: usize> {
    kp: [f64; N],
    kd: [f64; N],
    tau_max: [f64; N],
}

/// The controller: its own chain (Â, ĥ), the law and a workspace.
/// Workspaces in f64 (outputs) and in dual numbers (exact directional derivatives).
pub struct ComputedTorqueController<A: ArmKind<N>, const N: usize> {
    chain: SerialChain<N>,
    data: ChainData<N>,
    dual: ChainData<N, Dual64>,
    law: ComputedTorque<N>,
    l: &'static ComputedTorqueLayout<A, N>,
}

impl<A: ArmKind<N>, const N: usize> ComputedTorqueController<A, N> {
    /// The law's torques and the tracking errors, generic in the scalar.
    fn evaluate<T: Real>(
        chain: &SerialChain<N>,
        law: &ComputedTorque<N>,
        l: &ComputedTorqueLayout<A, N>,
        data: &mut ChainData<N, T>,
        u: &[T],
        y: &mut [T],
    ) {
        let x = Tracking {
            q_ref: vector(u, &l.q_ref),
            qd_ref: vector(u, &l.qd_ref),
            qdd_ref: vector(u, &l.qdd_ref),
            q: vector(u, &l.q),
            qd: vector(u, &l.qd),
        };
        let tau = law.torque(chain, data, &x);
        for i in 0..N {
            y[l.tau[i].0] = tau[i];
            y[l.e[i].0] = x.q_ref[i] - x.q[i];
        }
    }
}

impl<A: ArmKind<N>, const N: usize> StatelessModel for ComputedTorqueController<A, N> {
    type Config = ();
    type Layout = ComputedTorqueLayout<A, N>;

    fn declare(_: &(), b: &mut InterfaceBuilder) -> Self::Layout {
        let arm = ArmParameters::declare(b);
        let (kp, kd) = ComputedTorque::<N>::critically_damped_gains(DEFAULT_BANDWIDTH);
        let mut gains = ParamTable::with_defaults(LawParameters {
            kp,
            kd,
            tau_max: A::TORQUE_LIMITS,
        });
        let law = "in u = qdd_ref + Kd ed + Kp e";
        gains.array(
            b,
            "kp[{}]",
            |i| format!("position gain of joint {} (Kp {law})", i + 1),
            |d, _| d.unit("1/s2").min(0.0),
            |g| &mut g.kp,
        );
        gains.array(
            b,
            "kd[{}]",
            |i| format!("rate gain of joint {} (Kd {law})", i + 1),
            |d, _| d.unit("1/s").min(0.0),
            |g| &mut g.kd,
        );
        let limit = b.boolean_parameter(
            "limit_torque",
            "clamp the output torques to +-tau_max",
            true,
        );
        gains.array(
            b,
            "tau_max[{}]",
            |i| format!("motor torque limit of joint {} (> 0)", i + 1),
            |d, _| Quantity::Torque.apply(d).min(0.0),
            |g| &mut g.tau_max,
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
            gains,
            limit,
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
        let g = l.gains.values(p);
        let limits = p.boolean(l.limit).then_some(g.tau_max);
        let law = ComputedTorque::new(g.kp, g.kd, limits).map_err(|e| e.to_string())?;
        Ok(ComputedTorqueController {
            chain,
            data: ChainData::new(),
            dual: ChainData::new(),
            law,
            l,
        })
    }

    fn outputs(&mut self, _t: f64, u: &[f64], y: &mut [f64]) -> Result<(), String> {
        Self::evaluate(&self.chain, &self.law, self.l, &mut self.data, u, y);
        Ok(())
    }

    fn provides_directional_derivative(_: &()) -> bool {
        true
    }

    fn dual_outputs(&mut self, _t: f64, u: &[Dual64], y: &mut [Dual64]) -> Result<(), String> {
        Self::evaluate(&self.chain, &self.law, self.l, &mut self.dual, u, y);
        Ok(())
    }
}
