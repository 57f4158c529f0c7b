//! Declaration helpers for the vector-valued variables the parallel-robot FMUs share
//! (positions, quaternions, twists): one place that spells their names, units and
//! descriptions, so that a robot's outputs and a controller's inputs match by name.

use crate::cosim::interface::{
    InputRef, InterfaceBuilder, OutputRef, ParamRef, RealDecl, StateRef,
};
use crate::cosim::param_table::ParamTable;

pub const XYZ: [&str; 3] = ["x", "y", "z"];
pub const WXYZ: [&str; 4] = ["w", "x", "y", "z"];
pub const RPY: [&str; 3] = ["roll (about x)", "pitch (about y)", "yaw (about z)"];

/// Physical kind of a real variable: sets its unit.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quantity {
    Length,
    Velocity,
    Acceleration,
    Angle,
    AngularVelocity,
    AngularAcceleration,
    Dimensionless,
    PerSecond,
    Force,
    Torque,
}

impl Quantity {
    pub fn apply<'a>(self, d: RealDecl<'a>) -> RealDecl<'a> {
        match self {
            Quantity::Length => d.unit("m"),
            Quantity::Velocity => d.unit("m/s"),
            Quantity::Acceleration => d.unit("m/s2"),
            Quantity::Angle => d.angle(),
            Quantity::AngularVelocity => d.unit("rad/s").display("deg/s"),
            Quantity::AngularAcceleration => d.unit("rad/s2").display("deg/s2"),
            Quantity::Dimensionless => d.unit("1"),
            Quantity::PerSecond => d.unit("1/s"),
            Quantity::Force => d.unit("N"),
            Quantity::Torque => d.unit("N.m"),
        }
    }

    /// The kind of the time derivative.
    pub fn rate(self) -> Quantity {
        match self {
            Quantity::Length => Quantity::Velocity,
            Quantity::Velocity => Quantity::Acceleration,
            Quantity::Angle => Quantity::AngularVelocity,
            Quantity::AngularVelocity => Quantity::AngularAcceleration,
            Quantity::Dimensionless => Quantity::PerSecond,
            other => other,
        }
    }
}

/// How a declared variable is finished.
#[derive(Clone, Copy)]
pub enum Role<'a> {
    Input,
    /// An input with these start values (one per declared element): a controller's inputs
    /// start at the robot's home signals, so that an importer that reads outputs before it
    /// connects anything (libcosim does, in initialisation mode) gets sensible values.
    InputAt(&'a [f64]),
    /// An output of a model with states: it depends on these states, and directly on these
    /// inputs (its ModelStructure entry).
    OutputOf(&'a [StateRef], &'a [InputRef]),
    /// An output of a stateless model, depending directly on these inputs.
    OutputFedBy(&'a [InputRef]),
}

/// A variable handle of either kind, as returned by [`declare`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Port {
    In(InputRef),
    Out(OutputRef),
}

impl Port {
    pub fn input(self) -> InputRef {
        match self {
            Port::In(r) => r,
            Port::Out(_) => panic!("port declared as an output"),
        }
    }
    pub fn output(self) -> OutputRef {
        match self {
            Port::Out(r) => r,
            Port::In(_) => panic!("port declared as an input"),
        }
    }
}

/// An output that is a function of the state `s[k]` alone (a pose or twist coordinate).
pub fn of_state(s: &[StateRef], k: usize) -> Role<'_> {
    Role::OutputOf(std::slice::from_ref(&s[k]), &[])
}

/// Finishes the declaration `d` as a variable of kind `q` in `role`.
pub fn declare_as<'a>(d: RealDecl<'a>, q: Quantity, role: Role) -> Port {
    let d = q.apply(d);
    match role {
        Role::Input => Port::In(d.input()),
        Role::InputAt(start) => Port::In(d.start(start[0]).input()),
        Role::OutputOf(states, inputs) => Port::Out(d.of_states(states).output_fed_by(inputs)),
        Role::OutputFedBy(inputs) => Port::Out(d.output_fed_by(inputs)),
    }
}

/// Declares one real variable `name` of kind `q` with description `what`.
pub fn declare(
    b: &mut InterfaceBuilder,
    name: String,
    what: String,
    q: Quantity,
    role: Role,
) -> Port {
    declare_as(b.real(name, what), q, role)
}

/// `name[1..N]` with component labels `labels` (e.g. [`XYZ`]): described by `what` with `{}`
/// standing for the label; `finish` ends component `i`'s (0-based) declaration.
pub fn components<T, const N: usize>(
    b: &mut InterfaceBuilder,
    name: &str,
    what: &str,
    labels: [&str; N],
    mut finish: impl FnMut(usize, RealDecl<'_>) -> T,
) -> [T; N] {
    std::array::from_fn(|i| {
        let d = b.real(format!("{name}[{}]", i + 1), what.replace("{}", labels[i]));
        finish(i, d)
    })
}

/// `name[1..N]` with component labels `labels` (e.g. [`XYZ`]): description
/// `"{what} {label}"`.
pub fn declare_array<const N: usize>(
    b: &mut InterfaceBuilder,
    name: &str,
    what: &str,
    labels: [&str; N],
    q: Quantity,
    role: Role,
) -> [Port; N] {
    components(b, name, &format!("{what} {{}}"), labels, |i, d| {
        let role = match role {
            Role::InputAt(start) => Role::InputAt(&start[i..]),
            r => r,
        };
        declare_as(d, q, role)
    })
}

pub fn inputs<const N: usize>(p: [Port; N]) -> [InputRef; N] {
    p.map(Port::input)
}

pub fn outputs<const N: usize>(p: [Port; N]) -> [OutputRef; N] {
    p.map(Port::output)
}

/// A joint-space array `name[1..N]` of kind `q`, one variable per joint, described by `what`
/// with `{}` standing for the joint number; `finish` ends joint `i`'s (0-based) declaration.
pub fn joint_array<T, const N: usize>(
    b: &mut InterfaceBuilder,
    name: &str,
    what: &str,
    q: Quantity,
    mut finish: impl FnMut(usize, RealDecl<'_>) -> T,
) -> [T; N] {
    b.real_array(name, what, |i, d| finish(i, q.apply(d)))
}

/// Joint inputs `name[1..N]` of kind `q` (measured or reference angles, rates, accelerations,
/// torques), described "`what` of joint i".
pub fn joint_inputs<const N: usize>(
    b: &mut InterfaceBuilder,
    name: &str,
    q: Quantity,
    what: &str,
) -> [InputRef; N] {
    joint_array(b, name, &format!("{what} of joint {{}}"), q, |_, d| {
        d.input()
    })
}

/// The tracking errors `e[i] = q_ref[i] - q[i]` of a joint controller; each depends on its
/// joint's two inputs only, and on `states` when given.
pub fn tracking_errors<const N: usize>(
    b: &mut InterfaceBuilder,
    q_ref: &[InputRef; N],
    q: &[InputRef; N],
    states: Option<&[StateRef]>,
) -> [OutputRef; N] {
    let what = "tracking error q_ref - q of joint {}";
    joint_array(b, "e", what, Quantity::Angle, |i, d| {
        let d = match states {
            Some(s) => d.of_states(s),
            None => d,
        };
        d.output_fed_by(&[q_ref[i], q[i]])
    })
}

/// The initial joint angles `q0[i]` and rates `qd0[i]` of a serial arm, at rest at zero by
/// default.
pub fn initial_joint_state<const N: usize>(
    b: &mut InterfaceBuilder,
) -> ([ParamRef; N], [ParamRef; N]) {
    let mut at_zero = |name: &str, what: &str, q: Quantity| {
        joint_array(b, name, what, q, |_, d| d.start(0.0).parameter())
    };
    (
        at_zero("q0", "initial angle of joint {}", Quantity::Angle),
        at_zero("qd0", "initial rate of joint {}", Quantity::AngularVelocity),
    )
}

/// Per-leg scalar and vector signals `(a[i], ȧ[i], x[i][1..3], ẋ[i][1..3])` of a parallel
/// robot's legs (Gough–Stewart: lengths and directions; Quattro: arm angles and forearm
/// directions).
pub type LegPorts<const N: usize> = ([Port; N], [Port; N], [[Port; 3]; N], [[Port; 3]; N]);

/// How a parallel robot names its leg signals: per leg a length or an angle `q`, its rate
/// `qd`, a unit direction and its rate. Each is (name, description); `{}` in either stands for
/// the 1-based leg number.
pub struct LegSignals<const N: usize> {
    pub q: (&'static str, &'static str, Quantity),
    pub qd: (&'static str, &'static str, Quantity),
    pub direction: (&'static str, &'static str),
    pub direction_rate: (&'static str, &'static str),
}

/// Declares the leg signals of `N` legs (outputs of the robot, inputs of the sensor-based
/// controller, which start at `home` when it is given: q, qd, directions, their rates); the
/// coordinates q and directions get `role`, their rates `rate_role` (a robot's coordinates
/// depend on its pose, their rates on its twist too).
pub fn declare_leg_signals<'a, const N: usize>(
    b: &mut InterfaceBuilder,
    signals: &LegSignals<N>,
    (role, rate_role): (Role<'a>, Role<'a>),
    home: Option<&'a [f64]>,
) -> LegPorts<N> {
    let leg = |pattern: &str, i: usize| pattern.replace("{}", &(i + 1).to_string());
    let scalar =
        |b: &mut InterfaceBuilder, (name, what, kind): (&str, &str, Quantity), role, at| {
            std::array::from_fn(|i| {
                declare(
                    b,
                    leg(name, i),
                    leg(what, i),
                    kind,
                    starting_at(role, home, at + i),
                )
            })
        };
    let vector = |b: &mut InterfaceBuilder, (name, what): (&str, &str), kind, role, at| {
        std::array::from_fn(|i| {
            let role = starting_at(role, home, at + 3 * i);
            declare_array(b, &leg(name, i), &leg(what, i), XYZ, kind, role)
        })
    };
    let q = scalar(b, signals.q, role, 0);
    let qd = scalar(b, signals.qd, rate_role, N);
    let u = vector(b, signals.direction, Quantity::Dimensionless, role, 2 * N);
    let ud = vector(
        b,
        signals.direction_rate,
        Quantity::PerSecond,
        rate_role,
        5 * N,
    );
    (q, qd, u, ud)
}

/// `role`, or an input starting at `home[offset..]` when the home signals are given.
pub fn starting_at<'a>(role: Role<'a>, home: Option<&'a [f64]>, offset: usize) -> Role<'a> {
    match home {
        Some(h) => Role::InputAt(&h[offset..]),
        None => role,
    }
}

/// A robot's signals at its home pose with the default parameters, at rest: the start
/// values of the controllers' inputs.
pub struct HomeSignals {
    /// Pose on the wire (Gough–Stewart p + quat, Quattro p + θ).
    pub pose: Vec<f64>,
    /// Reference coordinates (Gough–Stewart p + rpy, Quattro p + θ).
    pub reference: Vec<f64>,
    /// Leg signals in the order of the sensor-based controller's inputs.
    pub legs: Vec<f64>,
}

/// Inputs start at `home` (the robot's home signals); outputs are left alone.
pub fn input_at<'a>(role: Role<'a>, home: &'a [f64]) -> Role<'a> {
    match role {
        Role::Input => Role::InputAt(home),
        r => r,
    }
}

/// The states each energy output depends on (its ModelStructure entry): the coordinates
/// and rates the kinetic and potential energies are functions of, and the two integral
/// states.
pub struct EnergyStates<'a> {
    pub kinetic: &'a [StateRef],
    pub potential: &'a [StateRef],
    pub dissipated: StateRef,
    pub input: StateRef,
}

/// The energy-balance outputs of a joint-driven robot: `kinetic + potential + dissipated −
/// input` stays constant, which makes the balance observable from outside the FMU.
pub struct EnergyOutputs {
    pub kinetic: OutputRef,
    pub potential: OutputRef,
    pub dissipated: OutputRef,
    pub input: OutputRef,
}

impl EnergyOutputs {
    pub fn declare(b: &mut InterfaceBuilder, of: EnergyStates) -> Self {
        let mut energy = |name: &str, what: &str, states: &[StateRef]| {
            b.real(name, what).unit("J").of_states(states).output()
        };
        EnergyOutputs {
            kinetic: energy(
                "energy.kinetic",
                "kinetic energy, rotors included",
                of.kinetic,
            ),
            potential: energy(
                "energy.potential",
                "gravitational potential energy",
                of.potential,
            ),
            dissipated: energy(
                "energy.dissipated",
                "energy dissipated by joint friction since the start",
                &[of.dissipated],
            ),
            input: energy(
                "energy.input",
                "work done by the joint torques since the start",
                &[of.input],
            ),
        }
    }
}

/// The gravity parameter `g` (m/s², along −z of the world frame) of a robot's parameter table.
pub fn gravity<P: Default + Send + Sync + 'static>(
    t: &mut ParamTable<P>,
    b: &mut InterfaceBuilder,
    field: fn(&mut P) -> &mut f64,
) -> ParamRef {
    t.real(
        b,
        "g",
        "gravitational acceleration, along -z of the world frame",
        |d| d.unit("m/s2").min(0.0),
        field,
    )
}
