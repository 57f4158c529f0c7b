//! `InverseDynamicsRRR`, `InverseDynamicsZoro1`: the joint torques that produce a given
//! motion, τ = M(q) q̈ + h(q, q̇) by recursive Newton–Euler (friction and armature included),
//! and the gravity part g(q) — the ZORO-1 paper, §3.1 uses this for motor sizing, Parekh for
//! feed-forward. The arm parameters are declared by the same [`ArmParameters`] as the robot
//! FMU. No continuous state.

use super::joint_io::vector;
use super::ports::{joint_array, joint_inputs, Quantity};
use super::serial_arm::{ArmKind, ArmParameters};
use crate::cosim::interface::{InputRef, InterfaceBuilder, OutputRef, Parameters};
use crate::cosim::StatelessModel;
use crate::dynamics::serial_chain::{ChainData, SerialChain};
use crate::dynamics::spatial::Real;
use num_dual::Dual64;

/// Handles of the inverse-dynamics FMU's variables.
pub struct InverseDynamicsLayout<A: ArmKind<N>, const N: usize> {
    arm: ArmParameters<A, N>,
    q: [InputRef; N],
    qd: [InputRef; N],
    qdd: [InputRef; N],
    tau: [OutputRef; N],
    tau_gravity: [OutputRef; N],
}

/// The chain and its workspaces in f64 (outputs) and in dual numbers (exact directional
/// derivatives).
pub struct InverseDynamics<A: ArmKind<N>, const N: usize> {
    chain: SerialChain<N>,
    data: ChainData<N>,
    dual: ChainData<N, Dual64>,
    l: &'static InverseDynamicsLayout<A, N>,
}

impl<A: ArmKind<N>, const N: usize> InverseDynamics<A, N> {
    /// τ = RNEA(q, qd, qdd) and g(q) = RNEA(q, 0, 0), generic in the scalar.
    fn evaluate<T: Real>(
        chain: &SerialChain<N>,
        l: &InverseDynamicsLayout<A, N>,
        data: &mut ChainData<N, T>,
        u: &[T],
        y: &mut [T],
    ) {
        let (q, qd, qdd) = (vector(u, &l.q), vector(u, &l.qd), vector(u, &l.qdd));
        let tau = chain.rnea(&q, &qd, &qdd, data);
        let g = chain.gravity_torques(&q, data);
        for i in 0..N {
            y[l.tau[i].0] = tau[i];
            y[l.tau_gravity[i].0] = g[i];
        }
    }
}

impl<A: ArmKind<N>, const N: usize> StatelessModel for InverseDynamics<A, N> {
    type Config = ();
    type Layout = InverseDynamicsLayout<A, N>;

    fn declare(_: &(), b: &mut InterfaceBuilder) -> Self::Layout {
        let arm = ArmParameters::declare(b);
        let q = joint_inputs(b, "q", Quantity::Angle, "angle");
        let qd = joint_inputs(b, "qd", Quantity::AngularVelocity, "rate");
        let qdd = joint_inputs(b, "qdd", Quantity::AngularAcceleration, "acceleration");
        // Joint 1 of every arm turns about the world vertical, the axis of gravity: M, h and
        // g are invariant under q[1] (as the robot FMU's accelerations, serial_arm.rs), so no
        // torque depends on it, for any parameter values. Every other dependency exists for
        // some parameters (ZORO-1's q[6] only with link 6 off its axis, say).
        let all: Vec<InputRef> = [&q[1..], &qd[..], &qdd[..]].concat();
        let tau = joint_array(
            b,
            "tau",
            "torque of joint {} that produces qdd at (q, qd): M(q) qdd + h(q, qd), friction included",
            Quantity::Torque,
            |_, d| d.output_fed_by(&all),
        );
        let tau_gravity = joint_array(
            b,
            "tau_gravity",
            "gravity part g(q) of the torque of joint {}",
            Quantity::Torque,
            |_, d| d.output_fed_by(&q[1..]),
        );
        b.default_experiment(2.0, 1e-3);
        InverseDynamicsLayout {
            arm,
            q,
            qd,
            qdd,
            tau,
            tau_gravity,
        }
    }

    fn build(_: &'static (), l: &'static Self::Layout, p: &Parameters) -> Result<Self, String> {
        Ok(InverseDynamics {
            chain: l.arm.chain(p)?,
            data: ChainData::new(),
            dual: ChainData::new(),
            l,
        })
    }

    fn outputs(&mut self, _t: f64, u: &[f64], y: &mut [f64]) -> Result<(), String> {
        Self::evaluate(&self.chain, self.l, &mut self.data, u, y);
        Ok(())
    }

    fn provides_directional_derivative(_: &()) -> bool {
        true
    }

    fn dual_outputs(&mut self, _t: f64, u: &[Dual64], y: &mut [Dual64]) -> Result<(), String> {
        Self::evaluate(&self.chain, self.l, &mut self.dual, u, y);
        Ok(())
    }
}
