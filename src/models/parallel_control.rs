//! Controller FMUs for the parallel robots (the parallel-manipulator paper, §4), written once for any robot that
//! implements [`CartesianRobot`]:
//!
//! - [`InverseDynamics`]: pose, twist, twist rate in → actuator forces out, `Γ = J⁻ᵀ(A ẍ + b)`
//!   (the inverse dynamic model, eq. 50 in Cartesian form).
//! - [`ComputedTorque`] with [`Feedback::ExactPose`]: Cartesian computed torque (eq. 53)
//!   `Γ = Â(X) u + ĥ(X, Ẋ)` with `u = ẍ_d + K_d (ẋ_d − ẋ) + K_p e(X_d, X)` and the measured
//!   pose and twist as inputs.
//! - [`ComputedTorque`] with [`Feedback::LegSensors`]: the parallel-manipulator paper's sensor-based computed torque
//!   (eq. 54): the redundant leg variables are the measurement, pose and twist follow from the
//!   eq. (56) estimators by linear algebra, then the same law.
//!
//! Every controller is stateless (no continuous states): its outputs depend directly on its
//! inputs and are declared so. The robot parameters are the robot FMU's own declaration
//! (same names and defaults), so a controller's model can be set to an estimate of the robot.

use super::ports::{Port, Quantity};
use crate::cosim::interface::{InputRef, InterfaceBuilder, OutputRef, ParamRef, Parameters};
use crate::cosim::{Sketch, StatelessModel};

/// What a robot gives the generic controllers: its parameters, its wire format (names of
/// pose, twist, reference and leg variables) and its control mathematics (which lives in
/// `crate::dynamics`). Slices on the hot path have the lengths the constants state.
pub trait CartesianRobot: Sized + Send + 'static {
    /// Degrees of freedom = actuators (6 Gough–Stewart, 4 Quattro).
    const DOF: usize;
    /// Numbers in a pose on the wire (Gough–Stewart p + quat = 7, Quattro p + θ = 4).
    const POSE_LEN: usize;
    type Handles: Send + Sync + 'static;

    fn declare_params(b: &mut InterfaceBuilder) -> Self::Handles;
    fn build(h: &Self::Handles, p: &Parameters) -> Result<Self, String>;

    /// Pose variables `{prefix}.p[1..3]` and the orientation, POSE_LEN of them.
    fn declare_pose(b: &mut InterfaceBuilder, prefix: &str, role: super::ports::Role) -> Vec<Port>;
    /// Twist (or twist-rate when `rate`) variables `{prefix}.v[1..3]` and the angular part,
    /// DOF of them.
    fn declare_twist(
        b: &mut InterfaceBuilder,
        prefix: &str,
        rate: bool,
        role: super::ports::Role,
    ) -> Vec<Port>;
    /// Reference inputs: coordinates, their rates and second rates (DOF each).
    fn declare_reference(b: &mut InterfaceBuilder) -> [Vec<InputRef>; 3];
    /// The leg sensor signals, in the order [`Self::estimate`] reads them.
    fn declare_leg_inputs(b: &mut InterfaceBuilder) -> Vec<InputRef>;
    /// The actuator outputs (DOF), fed by `inputs`.
    fn declare_actuators(b: &mut InterfaceBuilder, inputs: &[InputRef]) -> Vec<OutputRef>;

    /// Actuator forces for the twist rate `acc` at `(pose, twist)`.
    fn inverse_dynamics(
        &mut self,
        pose: &[f64],
        twist: &[f64],
        acc: &[f64],
        out: &mut [f64],
    ) -> Result<(), String>;
    /// The robot at its home pose, for the controller's `model.png`.
    fn sketch(&mut self) -> Sketch;
    /// Pose and twist from the leg signals (the parallel-manipulator paper, eq. 56 and its time derivative).
    fn estimate(&mut self, legs: &[f64], pose: &mut [f64], twist: &mut [f64])
        -> Result<(), String>;
    /// Desired pose, twist and twist rate from reference coordinates and their rates.
    fn reference(
        r: &[f64],
        rd: &[f64],
        rdd: &[f64],
        pose: &mut [f64],
        twist: &mut [f64],
        acc: &mut [f64],
    );
    /// Pose error `e(X_d, X)` (DOF numbers: position, then orientation as a rotation vector
    /// or yaw difference).
    fn pose_error(desired: &[f64], actual: &[f64], e: &mut [f64]);
}

/// Every listed input is exactly 0: the master has not delivered a measurement yet (fmpy's
/// SSP master starts every connector at 0 and steps once before it propagates values).
/// The controllers then command zero actuator forces instead of refusing the degenerate
/// "measurement" (a zero quaternion, zero leg directions); any other input is evaluated.
fn not_yet_measured(u: &[f64], refs: &[InputRef]) -> bool {
    !refs.is_empty() && refs.iter().all(|r| u[r.0] == 0.0)
}

fn zero_outputs(y: &mut [f64], outs: &[&[OutputRef]]) {
    for o in outs.iter().flat_map(|o| o.iter()) {
        y[o.0] = 0.0;
    }
}

fn read(u: &[f64], refs: &[InputRef], out: &mut [f64]) {
    for (o, r) in out.iter_mut().zip(refs) {
        *o = u[r.0];
    }
}

fn ins(p: Vec<Port>) -> Vec<InputRef> {
    p.into_iter().map(Port::input).collect()
}

fn outs(p: Vec<Port>) -> Vec<OutputRef> {
    p.into_iter().map(Port::output).collect()
}

// ------------------------------------------------------------------ inverse dynamics

/// Handles of an [`InverseDynamics`] FMU.
pub struct IdLayout<H> {
    robot: H,
    pose: Vec<InputRef>,
    twist: Vec<InputRef>,
    accel: Vec<InputRef>,
    actuators: Vec<OutputRef>,
}

/// The inverse dynamic model as an FMU: no state, actuator forces fed by every input.
pub struct InverseDynamics<R: CartesianRobot> {
    robot: R,
    l: &'static IdLayout<R::Handles>,
    scratch: Scratch,
}

/// Buffers reused at every evaluation (sized once in `build`).
struct Scratch {
    pose: Vec<f64>,
    twist: Vec<f64>,
    accel: Vec<f64>,
    out: Vec<f64>,
    legs: Vec<f64>,
    r: [Vec<f64>; 3],
    pose_d: Vec<f64>,
    twist_d: Vec<f64>,
    accel_d: Vec<f64>,
    err: Vec<f64>,
}

impl Scratch {
    fn new<R: CartesianRobot>(n_legs: usize) -> Self {
        let v = |n| vec![0.0; n];
        Scratch {
            pose: v(R::POSE_LEN),
            twist: v(R::DOF),
            accel: v(R::DOF),
            out: v(R::DOF),
            legs: v(n_legs),
            r: [v(R::DOF), v(R::DOF), v(R::DOF)],
            pose_d: v(R::POSE_LEN),
            twist_d: v(R::DOF),
            accel_d: v(R::DOF),
            err: v(R::DOF),
        }
    }
}

impl<R: CartesianRobot> StatelessModel for InverseDynamics<R> {
    type Config = ();
    type Layout = IdLayout<R::Handles>;

    fn declare(_: &(), b: &mut InterfaceBuilder) -> Self::Layout {
        let robot = R::declare_params(b);
        let role = super::ports::Role::Input;
        let pose = ins(R::declare_pose(b, "pose", role));
        let twist = ins(R::declare_twist(b, "twist", false, role));
        let accel = ins(R::declare_twist(b, "twist_dot", true, role));
        let all: Vec<InputRef> = pose.iter().chain(&twist).chain(&accel).copied().collect();
        let actuators = R::declare_actuators(b, &all);
        IdLayout {
            robot,
            pose,
            twist,
            accel,
            actuators,
        }
    }

    fn build(_: &'static (), l: &'static Self::Layout, p: &Parameters) -> Result<Self, String> {
        Ok(InverseDynamics {
            robot: R::build(&l.robot, p)?,
            l,
            scratch: Scratch::new::<R>(0),
        })
    }

    fn sketch(&mut self) -> Sketch {
        self.robot.sketch()
    }

    fn outputs(&mut self, _t: f64, u: &[f64], y: &mut [f64]) -> Result<(), String> {
        let (l, s) = (self.l, &mut self.scratch);
        if not_yet_measured(u, &l.pose) {
            zero_outputs(y, &[&l.actuators]);
            return Ok(());
        }
        read(u, &l.pose, &mut s.pose);
        read(u, &l.twist, &mut s.twist);
        read(u, &l.accel, &mut s.accel);
        self.robot
            .inverse_dynamics(&s.pose, &s.twist, &s.accel, &mut s.out)?;
        for (o, v) in l.actuators.iter().zip(&s.out) {
            y[o.0] = *v;
        }
        Ok(())
    }
}

// ------------------------------------------------------------------ computed torque

/// What a computed-torque controller measures.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Feedback {
    /// The exact pose and twist of the end effector (eq. 53).
    ExactPose,
    /// The redundant leg variables, pose and twist estimated by eq. (56) (eq. 54).
    LegSensors,
}

/// Handles of a [`ComputedTorque`] FMU.
pub struct CtLayout<H> {
    robot: H,
    omega: Vec<ParamRef>,
    zeta: Vec<ParamRef>,
    reference: [Vec<InputRef>; 3],
    /// ExactPose: measured pose and twist.
    pose: Vec<InputRef>,
    twist: Vec<InputRef>,
    /// LegSensors: the leg signals, and the estimate as outputs.
    legs: Vec<InputRef>,
    est_pose: Vec<OutputRef>,
    est_twist: Vec<OutputRef>,
    actuators: Vec<OutputRef>,
    error: Vec<OutputRef>,
    command: Vec<OutputRef>,
}

/// Cartesian or sensor-based computed torque as an FMU (see the module comment).
pub struct ComputedTorque<R: CartesianRobot> {
    robot: R,
    feedback: Feedback,
    l: &'static CtLayout<R::Handles>,
    kp: Vec<f64>,
    kd: Vec<f64>,
    scratch: Scratch,
}

impl<R: CartesianRobot> StatelessModel for ComputedTorque<R> {
    type Config = Feedback;
    type Layout = CtLayout<R::Handles>;

    fn declare(feedback: &Feedback, b: &mut InterfaceBuilder) -> Self::Layout {
        let robot = R::declare_params(b);
        let omega = (1..=R::DOF)
            .map(|i| {
                b.real(
                    format!("gain.omega[{i}]"),
                    format!(
                        "natural frequency of the closed loop on Cartesian coordinate {i} (kp = omega^2)"
                    ),
                )
                .unit("rad/s")
                .min(0.0)
                .start(20.0)
                .parameter()
            })
            .collect();
        let zeta = (1..=R::DOF)
            .map(|i| {
                b.real(
                    format!("gain.zeta[{i}]"),
                    format!("damping ratio on Cartesian coordinate {i} (kd = 2 zeta omega)"),
                )
                .unit("1")
                .min(0.0)
                .start(1.0)
                .parameter()
            })
            .collect();
        let reference = R::declare_reference(b);
        let role = super::ports::Role::Input;
        let (pose, twist, legs) = match feedback {
            Feedback::ExactPose => (
                ins(R::declare_pose(b, "pose", role)),
                ins(R::declare_twist(b, "twist", false, role)),
                Vec::new(),
            ),
            Feedback::LegSensors => (Vec::new(), Vec::new(), R::declare_leg_inputs(b)),
        };
        let measured: Vec<InputRef> = pose.iter().chain(&twist).chain(&legs).copied().collect();
        let all: Vec<InputRef> = reference
            .iter()
            .flatten()
            .chain(&measured)
            .copied()
            .collect();
        let (est_pose, est_twist) = match feedback {
            Feedback::ExactPose => (Vec::new(), Vec::new()),
            Feedback::LegSensors => {
                let fed = super::ports::Role::OutputFedBy(&legs);
                (
                    outs(R::declare_pose(b, "est.pose", fed)),
                    outs(R::declare_twist(b, "est.twist", false, fed)),
                )
            }
        };
        let actuators = R::declare_actuators(b, &all);
        let fed_pose: Vec<InputRef> = reference[0].iter().chain(&measured).copied().collect();
        // Both robots order their Cartesian coordinates as position (3), then orientation.
        let kind = |i: usize| {
            if i <= 3 {
                Quantity::Length
            } else {
                Quantity::Angle
            }
        };
        let error = (1..=R::DOF)
            .map(|i| {
                let what = if i <= 3 {
                    "position"
                } else {
                    "orientation (rotation vector, world, or yaw)"
                };
                kind(i)
                    .apply(b.real(
                        format!("error[{i}]"),
                        format!("tracking error e_{i} = X_d - X, {what}"),
                    ))
                    .output_fed_by(&fed_pose)
            })
            .collect();
        let command = (1..=R::DOF)
            .map(|i| {
                kind(i)
                    .rate()
                    .rate()
                    .apply(b.real(
                        format!("u[{i}]"),
                        format!("auxiliary control u_{i}: the commanded twist rate (eq. 51)"),
                    ))
                    .output_fed_by(&all)
            })
            .collect();
        CtLayout {
            robot,
            omega,
            zeta,
            reference,
            pose,
            twist,
            legs,
            est_pose,
            est_twist,
            actuators,
            error,
            command,
        }
    }

    fn build(
        feedback: &'static Feedback,
        l: &'static Self::Layout,
        p: &Parameters,
    ) -> Result<Self, String> {
        let omega: Vec<f64> = l.omega.iter().map(|&r| p.real(r)).collect();
        let zeta: Vec<f64> = l.zeta.iter().map(|&r| p.real(r)).collect();
        for (i, (&w, &z)) in omega.iter().zip(&zeta).enumerate() {
            if !(w.is_finite() && w > 0.0) {
                return Err(format!(
                    "gain.omega[{}] = {w} must be finite and > 0",
                    i + 1
                ));
            }
            if !(z.is_finite() && z >= 0.0) {
                return Err(format!(
                    "gain.zeta[{}] = {z} must be finite and >= 0",
                    i + 1
                ));
            }
        }
        Ok(ComputedTorque {
            robot: R::build(&l.robot, p)?,
            feedback: *feedback,
            l,
            kp: omega.iter().map(|w| w * w).collect(),
            kd: omega.iter().zip(&zeta).map(|(w, z)| 2.0 * z * w).collect(),
            scratch: Scratch::new::<R>(l.legs.len()),
        })
    }

    fn sketch(&mut self) -> Sketch {
        self.robot.sketch()
    }

    fn outputs(&mut self, _t: f64, u: &[f64], y: &mut [f64]) -> Result<(), String> {
        let (l, s) = (self.l, &mut self.scratch);
        if not_yet_measured(u, &l.pose) || not_yet_measured(u, &l.legs) {
            zero_outputs(
                y,
                &[
                    &l.actuators,
                    &l.error,
                    &l.command,
                    &l.est_pose,
                    &l.est_twist,
                ],
            );
            return Ok(());
        }
        for k in 0..3 {
            read(u, &l.reference[k], &mut s.r[k]);
        }
        R::reference(
            &s.r[0],
            &s.r[1],
            &s.r[2],
            &mut s.pose_d,
            &mut s.twist_d,
            &mut s.accel_d,
        );
        match self.feedback {
            Feedback::ExactPose => {
                read(u, &l.pose, &mut s.pose);
                read(u, &l.twist, &mut s.twist);
            }
            Feedback::LegSensors => {
                read(u, &l.legs, &mut s.legs);
                self.robot
                    .estimate(&s.legs, &mut s.pose, &mut s.twist)
                    .map_err(|e| format!("cannot estimate the pose from the leg signals: {e}"))?;
                for (o, v) in l.est_pose.iter().zip(&s.pose) {
                    y[o.0] = *v;
                }
                for (o, v) in l.est_twist.iter().zip(&s.twist) {
                    y[o.0] = *v;
                }
            }
        }
        R::pose_error(&s.pose_d, &s.pose, &mut s.err);
        // the parallel-manipulator paper, eq. (51)-(52): u = ẍ_d + K_d (ẋ_d − ẋ) + K_p e, a PD + feed-forward on the
        // linearised, decoupled closed loop ẍ = u.
        for k in 0..R::DOF {
            s.accel[k] =
                s.accel_d[k] + self.kd[k] * (s.twist_d[k] - s.twist[k]) + self.kp[k] * s.err[k];
            y[l.error[k].0] = s.err[k];
            y[l.command[k].0] = s.accel[k];
        }
        self.robot
            .inverse_dynamics(&s.pose, &s.twist, &s.accel, &mut s.out)?;
        for (o, v) in l.actuators.iter().zip(&s.out) {
            y[o.0] = *v;
        }
        Ok(())
    }
}
