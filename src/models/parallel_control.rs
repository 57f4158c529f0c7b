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

use super::ports::{declare, declare_array, input_at, HomeSignals, Port, Quantity, Role, XYZ};
use crate::cosim::interface::{InputRef, InterfaceBuilder, OutputRef, ParamRef, Parameters};
use crate::cosim::{Sketch, StatelessModel};
use crate::dynamics::spatial::{cst, Real};
use nalgebra::{UnitQuaternion, Vector3};
use num_dual::Dual64;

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

    /// How its pose, twist and reference are named and described on the wire.
    const WIRE: WireFormat;
    /// Its signals at home (the start values of the controllers' inputs).
    fn home() -> &'static HomeSignals;
    /// The leg sensor signals, in the order [`Self::estimate`] reads them.
    fn declare_leg_inputs(b: &mut InterfaceBuilder) -> Vec<InputRef>;
    /// The actuator outputs (DOF), fed by `inputs`.
    fn declare_actuators(b: &mut InterfaceBuilder, inputs: &[InputRef]) -> Vec<OutputRef>;

    /// Actuator forces for the twist rate `acc` at `(pose, twist)`, in f64 or in dual numbers
    /// (the same equations, a workspace per scalar: exact directional derivatives).
    fn inverse_dynamics<T: Scalar>(
        &mut self,
        pose: &[T],
        twist: &[T],
        acc: &[T],
        out: &mut [T],
    ) -> Result<(), String>;
    /// The robot at its home pose, for the controller's `model.png`.
    fn sketch(&mut self) -> Sketch;
    /// Pose and twist from the leg signals (the parallel-manipulator paper, eq. 56 and its time derivative).
    fn estimate<T: Scalar>(
        &mut self,
        legs: &[T],
        pose: &mut [T],
        twist: &mut [T],
    ) -> Result<(), String>;
    /// Whether [`Self::estimate`] differentiates in dual numbers (the sensor-based law then
    /// provides directional derivatives).
    const DUAL_ESTIMATE: bool;
    /// Desired pose, twist and twist rate from reference coordinates and their rates.
    fn reference<T: Scalar>(
        r: &[T],
        rd: &[T],
        rdd: &[T],
        pose: &mut [T],
        twist: &mut [T],
        acc: &mut [T],
    );
    /// For each angular coordinate k of the twist rate, the orientation coordinates of the
    /// reference whose second rates enter the desired angular acceleration (Gough–Stewart:
    /// ω̇ = φ̈ a + θ̈ b + ψ̈ e_z with b_z = 0 and (e_z)_x = (e_z)_y = 0; Quattro: the yaw's).
    const ANGULAR_ACCELERATION_FROM: &'static [&'static [usize]];
    /// Pose error `e(X_d, X)` (DOF numbers: position, then orientation as a rotation vector
    /// or yaw difference), in dual numbers differentiable at a zero error too (where
    /// tracking is perfect, the usual point of a linearisation).
    fn pose_error<T: Scalar>(desired: &[T], actual: &[T], e: &mut [T]);
}

/// The scalars the controllers evaluate in: f64 (values) and [`Dual64`] (exact directional
/// derivatives). The few operations whose f64 form must stay as it was (bit for bit) and
/// whose dual form differs for differentiability are methods here.
pub trait Scalar: Real {
    /// The value (the real part).
    fn re(self) -> f64;
    /// This scalar's member of a pair of workspaces.
    fn ws<F: Family>(w: &mut PerScalar<F>) -> &mut F::Of<Self>;
    /// The rotation vector of a unit quaternion, as nalgebra's `scaled_axis` gives it.
    fn rotation_vector(q: &UnitQuaternion<Self>) -> Vector3<Self>;
    /// An angle wrapped to [−π, π).
    fn wrap_angle(x: Self) -> Self;
}

/// A type generic in the scalar (a workspace, buffers), as a family: `Of<f64>`, `Of<Dual64>`.
pub trait Family {
    type Of<T: Real>;
}

/// One `F::Of<T>` per scalar, picked by [`Scalar::ws`].
pub struct PerScalar<F: Family> {
    pub f64: F::Of<f64>,
    pub dual: F::Of<Dual64>,
}

fn wrap_f64(x: f64) -> f64 {
    let pi = std::f64::consts::PI;
    (x + pi).rem_euclid(2.0 * pi) - pi
}

impl Scalar for f64 {
    fn re(self) -> f64 {
        self
    }
    fn ws<F: Family>(w: &mut PerScalar<F>) -> &mut F::Of<f64> {
        &mut w.f64
    }
    fn rotation_vector(q: &UnitQuaternion<f64>) -> Vector3<f64> {
        // nalgebra's own (2 acos(|w|) about the normalised axis): the f64 outputs as they were.
        q.scaled_axis()
    }
    fn wrap_angle(x: f64) -> f64 {
        wrap_f64(x)
    }
}

impl Scalar for Dual64 {
    fn re(self) -> f64 {
        self.re
    }
    fn ws<F: Family>(w: &mut PerScalar<F>) -> &mut F::Of<Dual64> {
        &mut w.dual
    }
    /// `scaled_axis`, `2 acos(|w|) sign(w) v / |v|`, written as
    /// `sign(w) v · 2 atan2(|v|, |w|) / |v|`, which differentiates everywhere: at `|v| = 0` the
    /// factor is its limit `2 / |w|` (the next term is O(|v|²), so the first derivative is
    /// exact). Not used for f64: its rounding differs from nalgebra's in the last bits.
    fn rotation_vector(q: &UnitQuaternion<Dual64>) -> Vector3<Dual64> {
        let q = q.quaternion();
        let (w, v) = if q.w < Dual64::from(0.0) {
            (-q.w, -q.imag())
        } else {
            (q.w, q.imag())
        };
        let n2 = v.norm_squared();
        let factor = if n2.re == 0.0 {
            Dual64::from(2.0) / w
        } else {
            let n = nalgebra::ComplexField::sqrt(n2);
            nalgebra::RealField::atan2(n, w) * 2.0 / n
        };
        v * factor
    }
    /// The wrap adds a multiple of 2π, a constant: the derivative is the difference's. Not
    /// used for f64: `x + (wrapped − x)` may differ from `wrapped` in the last bit.
    fn wrap_angle(x: Dual64) -> Dual64 {
        x + (wrap_f64(x.re) - x.re)
    }
}

/// A signal of the wire format: `name[1..]` with `labels` as components, described
/// "`what` label", or, with no labels, one variable `name` described `what`.
pub struct Signal {
    pub name: &'static str,
    pub what: &'static str,
    pub labels: &'static [&'static str],
}

impl Signal {
    fn declare(
        &self,
        b: &mut InterfaceBuilder,
        name: &str,
        what: &str,
        q: Quantity,
        role: Role,
    ) -> Vec<Port> {
        if self.labels.is_empty() {
            return vec![declare(b, name.into(), what.into(), q, role)];
        }
        (0..self.labels.len())
            .map(|i| {
                let role = match role {
                    Role::InputAt(start) => Role::InputAt(&start[i..]),
                    r => r,
                };
                let (n, label) = (i + 1, self.labels[i]);
                declare(
                    b,
                    format!("{name}[{n}]"),
                    format!("{what} {label}"),
                    q,
                    role,
                )
            })
            .collect()
    }
}

/// How a robot's Cartesian coordinates appear on the wire: the position `p` (x, y, z in
/// every robot), then the orientation, in poses, twists and references alike.
pub struct WireFormat {
    /// The moving body ("platform", "nacelle").
    pub body: &'static str,
    /// What the position of a pose is ("platform position (world)").
    pub position: &'static str,
    /// What the position of a reference is ("platform position", after "desired").
    pub reference_position: &'static str,
    /// The orientation of a pose (Gough–Stewart: the quaternion; Quattro: the yaw) and its
    /// kind; `what` follows the body's name.
    pub orientation: (Signal, Quantity),
    /// The angular part of a twist (Gough–Stewart: w; Quattro: wz); `what` follows the body's
    /// name.
    pub angular: Signal,
    /// The orientation coordinates of a reference (Gough–Stewart: roll, pitch, yaw; Quattro:
    /// the yaw), angles; `what` follows "desired" and the body's name.
    pub reference: Signal,
}

/// Pose variables `{prefix}.p[1..3]` and the orientation, POSE_LEN of them; inputs start at home.
fn declare_pose<R: CartesianRobot>(
    b: &mut InterfaceBuilder,
    prefix: &str,
    role: Role,
) -> Vec<Port> {
    let (w, home) = (&R::WIRE, &R::home().pose);
    let p = input_at(role, home);
    let mut v = declare_array(
        b,
        &format!("{prefix}.p"),
        w.position,
        XYZ,
        Quantity::Length,
        p,
    )
    .to_vec();
    let (o, kind) = &w.orientation;
    let what = format!("{} {}", w.body, o.what);
    v.extend(o.declare(
        b,
        &format!("{prefix}.{}", o.name),
        &what,
        *kind,
        input_at(role, &home[3..]),
    ));
    v
}

/// Twist (or twist-rate when `rate`) variables `{prefix}.v[1..3]` and the angular part, DOF of
/// them.
fn declare_twist<R: CartesianRobot>(
    b: &mut InterfaceBuilder,
    prefix: &str,
    rate: bool,
    role: Role,
) -> Vec<Port> {
    let w = &R::WIRE;
    let (lin, ang, what) = if rate {
        (
            Quantity::Acceleration,
            Quantity::AngularAcceleration,
            format!("rate of the {}", w.body),
        )
    } else {
        (
            Quantity::Velocity,
            Quantity::AngularVelocity,
            w.body.to_string(),
        )
    };
    let v_what = format!("{what} velocity (world)");
    let mut v = declare_array(b, &format!("{prefix}.v"), &v_what, XYZ, lin, role).to_vec();
    let a = &w.angular;
    v.extend(a.declare(
        b,
        &format!("{prefix}.{}", a.name),
        &format!("{what} {}", a.what),
        ang,
        role,
    ));
    v
}

/// Reference inputs `ref.p`, `ref.pd`, `ref.pdd` and the orientation coordinates with their
/// rates (DOF each); the coordinates start at home, their rates at rest.
fn declare_reference<R: CartesianRobot>(b: &mut InterfaceBuilder) -> [Vec<InputRef>; 3] {
    let (w, home) = (&R::WIRE, &R::home().reference);
    let r = &w.reference;
    let mut q = (Quantity::Length, Quantity::Angle);
    std::array::from_fn(|k| {
        let (suffix, what) = [
            ("", ""),
            ("d", "rate of the "),
            ("dd", "second rate of the "),
        ][k];
        let (i, j) = if k == 0 {
            (Role::InputAt(home), Role::InputAt(&home[3..]))
        } else {
            (Role::Input, Role::Input)
        };
        let mut v = declare_array(
            b,
            &format!("ref.p{suffix}"),
            &format!("{what}desired {}", w.reference_position),
            XYZ,
            q.0,
            i,
        )
        .to_vec();
        let name = format!("ref.{}{suffix}", r.name);
        v.extend(r.declare(
            b,
            &name,
            &format!("{what}desired {} {}", w.body, r.what),
            q.1,
            j,
        ));
        q = (q.0.rate(), q.1.rate());
        ins(v)
    })
}

/// Every listed input is exactly 0: the master has not delivered a measurement yet (fmpy's
/// SSP master starts every connector at 0 and steps once before it propagates values).
/// The controllers then command zero actuator forces instead of refusing the degenerate
/// "measurement" (a zero quaternion, zero leg directions); any other input is evaluated.
/// In dual numbers the test is on the values, and the outputs are the constant 0, derivative 0.
fn not_yet_measured<T: Scalar>(u: &[T], refs: &[InputRef]) -> bool {
    !refs.is_empty() && refs.iter().all(|r| u[r.0].re() == 0.0)
}

fn zero_outputs<T: Scalar>(y: &mut [T], outs: &[&[OutputRef]]) {
    for o in outs.iter().flat_map(|o| o.iter()) {
        y[o.0] = T::zero();
    }
}

fn read<T: Copy>(u: &[T], refs: &[InputRef], out: &mut [T]) {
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
    /// Buffers in f64 and in dual numbers (directional derivatives).
    scratch: PerScalar<ScratchOf>,
}

/// Buffers reused at every evaluation (sized once in `build`).
struct Scratch<T = f64> {
    pose: Vec<T>,
    twist: Vec<T>,
    accel: Vec<T>,
    out: Vec<T>,
    legs: Vec<T>,
    r: [Vec<T>; 3],
    pose_d: Vec<T>,
    twist_d: Vec<T>,
    accel_d: Vec<T>,
    err: Vec<T>,
}

/// [`Scratch`] as a [`Family`].
struct ScratchOf;
impl Family for ScratchOf {
    type Of<T: Real> = Scratch<T>;
}

fn scratch<R: CartesianRobot>(n_legs: usize) -> PerScalar<ScratchOf> {
    PerScalar {
        f64: Scratch::new::<R>(n_legs),
        dual: Scratch::new::<R>(n_legs),
    }
}

impl<T: Copy + From<f64>> Scratch<T> {
    fn new<R: CartesianRobot>(n_legs: usize) -> Self {
        let v = |n| vec![T::from(0.0); n];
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
        let pose = ins(declare_pose::<R>(b, "pose", role));
        let twist = ins(declare_twist::<R>(b, "twist", false, role));
        let accel = ins(declare_twist::<R>(b, "twist_dot", true, role));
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
            scratch: scratch::<R>(0),
        })
    }

    fn sketch(&mut self) -> Sketch {
        self.robot.sketch()
    }

    fn outputs(&mut self, _t: f64, u: &[f64], y: &mut [f64]) -> Result<(), String> {
        self.evaluate(u, y)
    }

    fn provides_directional_derivative(_: &()) -> bool {
        true
    }

    /// The same evaluation in dual numbers.
    fn dual_outputs(&mut self, _t: f64, u: &[Dual64], y: &mut [Dual64]) -> Result<(), String> {
        self.evaluate(u, y)
    }
}

impl<R: CartesianRobot> InverseDynamics<R> {
    /// The outputs in f64 or in dual numbers.
    fn evaluate<T: Scalar>(&mut self, u: &[T], y: &mut [T]) -> Result<(), String> {
        let (l, s) = (self.l, T::ws(&mut self.scratch));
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
    /// Buffers in f64 and in dual numbers (directional derivatives).
    scratch: PerScalar<ScratchOf>,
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
        let reference = declare_reference::<R>(b);
        let role = super::ports::Role::Input;
        let (pose, twist, legs) = match feedback {
            Feedback::ExactPose => (
                ins(declare_pose::<R>(b, "pose", role)),
                ins(declare_twist::<R>(b, "twist", false, role)),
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
        // From leg sensors the estimated pose mixes every leg's lengths q and directions u
        // (eq. 56; not their rates, layout of ports::declare_leg_signals: q, qd, u, ud), the
        // estimated twist every leg signal.
        let n = legs.len() / 8;
        let leg_pose: Vec<InputRef> = legs
            .iter()
            .enumerate()
            .filter(|(i, _)| *i < n || (2 * n..5 * n).contains(i))
            .map(|(_, r)| *r)
            .collect();
        let (est_pose, est_twist) = match feedback {
            Feedback::ExactPose => (Vec::new(), Vec::new()),
            Feedback::LegSensors => (
                outs(declare_pose::<R>(
                    b,
                    "est.pose",
                    super::ports::Role::OutputFedBy(&leg_pose),
                )),
                outs(declare_twist::<R>(
                    b,
                    "est.twist",
                    false,
                    super::ports::Role::OutputFedBy(&legs),
                )),
            ),
        };
        let actuators = R::declare_actuators(b, &all);
        // The true structure of the error and the command, coordinate by coordinate: position k
        // of the error compares ref.p[k] with the measured position k; an orientation error
        // compares the whole orientations; u_k adds that coordinate's reference rates and
        // measured rate (from leg sensors: the estimate's dependencies above).
        let coordinate = |v: &[InputRef], k: usize, angular_len: usize| -> Vec<InputRef> {
            if k < 3 {
                vec![v[k]]
            } else {
                v[v.len() - angular_len..].to_vec()
            }
        };
        let n_ang = R::DOF - 3;
        let pose_part = |k: usize| -> Vec<InputRef> {
            match feedback {
                Feedback::ExactPose => coordinate(&pose, k, R::POSE_LEN - 3),
                Feedback::LegSensors => leg_pose.clone(),
            }
        };
        let rate_part = |k: usize| -> Vec<InputRef> {
            match feedback {
                Feedback::ExactPose => vec![twist[k]],
                Feedback::LegSensors => legs.clone(),
            }
        };
        let error_deps = |k: usize| -> Vec<InputRef> {
            let mut d = coordinate(&reference[0], k, n_ang);
            d.extend(pose_part(k));
            d
        };
        let command_deps = |k: usize| -> Vec<InputRef> {
            let mut d = error_deps(k);
            if k < 3 {
                d.push(reference[1][k]);
                d.push(reference[2][k]);
            } else {
                // ω_d and ω̇_d mix the orientation coordinates and their rates.
                d.extend_from_slice(&reference[1][3..]);
                let from = R::ANGULAR_ACCELERATION_FROM[k - 3];
                d.extend(from.iter().map(|&j| reference[2][3 + j]));
            }
            d.extend(rate_part(k));
            d
        };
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
                    .output_fed_by(&error_deps(i - 1))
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
                    .output_fed_by(&command_deps(i - 1))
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
            scratch: scratch::<R>(l.legs.len()),
        })
    }

    fn sketch(&mut self) -> Sketch {
        self.robot.sketch()
    }

    fn outputs(&mut self, _t: f64, u: &[f64], y: &mut [f64]) -> Result<(), String> {
        self.evaluate(u, y)
    }

    /// The Cartesian law (measured pose and twist) provides them, and so does the
    /// sensor-based one where the robot's eq. (56) estimators are generic in the scalar
    /// (both robots').
    fn provides_directional_derivative(feedback: &Feedback) -> bool {
        *feedback == Feedback::ExactPose || R::DUAL_ESTIMATE
    }

    /// [`Self::outputs`] in dual numbers: reference, pose error, the PD + feed-forward (gains
    /// constant) and the inverse dynamics.
    fn dual_outputs(&mut self, _t: f64, u: &[Dual64], y: &mut [Dual64]) -> Result<(), String> {
        if !Self::provides_directional_derivative(&self.feedback) {
            return Err("this law provides no directional derivatives".into());
        }
        self.evaluate(u, y)
    }
}

impl<R: CartesianRobot> ComputedTorque<R> {
    /// The outputs in f64 or in dual numbers.
    fn evaluate<T: Scalar>(&mut self, u: &[T], y: &mut [T]) -> Result<(), String> {
        let (l, s) = (self.l, T::ws(&mut self.scratch));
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
            let (kd, kp) = (cst::<T>(self.kd[k]), cst::<T>(self.kp[k]));
            s.accel[k] = s.accel_d[k] + kd * (s.twist_d[k] - s.twist[k]) + kp * s.err[k];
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
