//! The `Quattro` FMU: the robot's state, inputs, outputs and drawing.

use super::params::{QuattroRobotParams, LEGS, LEG_SIGNALS, STATE};
use crate::cosim::interface::{
    CalcRef, InputRef, InterfaceBuilder, OutputRef, ParamRef, Parameters, StateRef,
};
use crate::cosim::scene::{colors, Part};
use crate::cosim::{Model, Scene, Shape, Sketch};
use crate::dynamics::quattro::{
    pose_twist_to_state, state_to_pose_twist, Pose, Quattro, QuattroError, QuattroParams,
    QuattroWorkspace, Twist,
};
use crate::dynamics::spatial::Real;
use crate::models::ports::{
    components, declare, declare_array, declare_as, declare_leg_signals, of_state, outputs,
    Quantity, Role, XYZ,
};
use crate::models::stop_params::{StopKind, StopParams};
use nalgebra::Vector3;
use num_dual::Dual64;

/// Handles of every variable of the `Quattro` FMU.
pub struct QuattroLayout {
    robot: QuattroRobotParams,
    stop_lower: ParamRef,
    stop_upper: ParamRef,
    stops: StopParams,
    pose0_p: [ParamRef; 3],
    pose0_theta: ParamRef,
    twist0_v: [ParamRef; 3],
    twist0_wz: ParamRef,
    home_z: CalcRef,
    tau: [InputRef; LEGS],
    pose_p: [OutputRef; 3],
    pose_theta: OutputRef,
    twist_v: [OutputRef; 3],
    twist_wz: OutputRef,
    accel_v: [OutputRef; 3],
    accel_wz: OutputRef,
    q: [OutputRef; LEGS],
    qd: [OutputRef; LEGS],
    forearm_x: [[OutputRef; 3]; LEGS],
    forearm_xd: [[OutputRef; 3]; LEGS],
    arm_x: [[OutputRef; 3]; LEGS],
    arm_xd: [[OutputRef; 3]; LEGS],
    leg_singularity: [OutputRef; LEGS],
    parallel_singularity: OutputRef,
    kinetic: OutputRef,
    potential: OutputRef,
    dissipated: OutputRef,
    input_work: OutputRef,
    power: OutputRef,
}

/// Default arm range (deg): the stops sit at these arm angles (home is 30°).
const STOP_LOWER_DEG: f64 = -40.0;
const STOP_UPPER_DEG: f64 = 80.0;
/// Default spring of the arm stops (N·m/rad).
const STOP_STIFFNESS: f64 = 1.0e4;
/// Default Hunt–Crossley damper of the arm stops (N·m·s/rad²): 30 N·m·s/rad at 0.3 mrad, the
/// penetration of an arm carrying its share of the robot's weight (~3 N·m).
const STOP_DAMPING: f64 = 1.0e5;

/// Serial-singularity tolerance of the model evaluated in trial stages (see `build`).
const SERIAL_TOL_TRIAL: f64 = 1e-12;

/// The `Quattro` FMU model.
pub struct QuattroFmu {
    /// The robot with `singularity.serial_tol` replaced by [`SERIAL_TOL_TRIAL`].
    model: Quattro,
    /// `singularity.serial_tol`, applied in `accept_state` and at initialisation.
    serial_tol: f64,
    ws: QuattroWorkspace,
    /// The same scratch in dual numbers, for the directional derivatives.
    dual: QuattroWorkspace<Dual64>,
    l: &'static QuattroLayout,
    pose0: Pose,
    twist0: Twist,
}

fn split<T: Real>(x: &[T]) -> (Pose<T>, Twist<T>) {
    state_to_pose_twist(&std::array::from_fn(|k| x[k]))
}

fn torques<T: Real>(l: &QuattroLayout, u: &[T]) -> [T; LEGS] {
    std::array::from_fn(|i| u[l.tau[i].0])
}

/// `f(x, u)`, in any scalar (f64 to simulate, dual numbers for the directional derivatives).
fn derivatives_of<T: Real>(
    model: &Quattro,
    l: &QuattroLayout,
    ws: &mut QuattroWorkspace<T>,
    x: &[T],
    u: &[T],
    dx: &mut [T],
) -> Result<(), String> {
    let xs: [T; STATE] = std::array::from_fn(|k| x[k]);
    let tau = torques(l, u);
    let mut d = [T::zero(); STATE];
    model
        .derivatives(ws, &xs, &tau, &mut d)
        .map_err(|e| e.to_string())?;
    dx[..STATE].copy_from_slice(&d);
    dx[STATE] = friction_power(ws) + model.stop_dissipation(ws);
    dx[STATE + 1] = model.actuator_power(ws, &tau);
    Ok(())
}

/// Power of the actuator friction `Σ τ_f,i q̇_i` (W) at the workspace's rates.
fn friction_power<T: Real>(ws: &QuattroWorkspace<T>) -> T {
    crate::dynamics::quattro::sum((0..LEGS).map(|i| ws.friction()[i] * ws.leg(i).qd))
}

/// `g(x, u)`, in any scalar.
fn outputs_of<T: Real>(
    model: &Quattro,
    l: &QuattroLayout,
    ws: &mut QuattroWorkspace<T>,
    x: &[T],
    u: &[T],
    y: &mut [T],
) -> Result<(), String> {
    let (pose, twist) = split(x);
    let tau = torques(l, u);
    let acc = model
        .forward_dynamics(ws, &pose, &twist, &tau)
        .map_err(|e| e.to_string())?;
    for k in 0..3 {
        y[l.pose_p[k].0] = pose.t[k];
        y[l.twist_v[k].0] = twist.v[k];
        y[l.accel_v[k].0] = acc.v[k];
    }
    y[l.pose_theta.0] = pose.theta;
    y[l.twist_wz.0] = twist.wz;
    y[l.accel_wz.0] = acc.wz;
    for i in 0..LEGS {
        let leg = ws.leg(i);
        y[l.q[i].0] = leg.q;
        y[l.qd[i].0] = leg.qd;
        for k in 0..3 {
            y[l.forearm_x[i][k].0] = leg.forearm_dir[k];
            y[l.forearm_xd[i][k].0] = leg.forearm_dir_rate[k];
            y[l.arm_x[i][k].0] = leg.arm_dir[k];
            y[l.arm_xd[i][k].0] = leg.arm_dir_rate[k];
        }
        y[l.leg_singularity[i].0] = leg.singularity_measure;
    }
    y[l.parallel_singularity.0] = ws.parallel_measure();
    y[l.power.0] = model.actuator_power(ws, &tau);
    let e = model
        .energies(ws, &pose, &twist)
        .map_err(|e| e.to_string())?;
    y[l.kinetic.0] = e.kinetic();
    y[l.potential.0] = e.potential();
    y[l.dissipated.0] = x[STATE];
    y[l.input_work.0] = x[STATE + 1];
    Ok(())
}

impl QuattroFmu {
    /// Inverse kinematics at (pose, twist) with the user's serial tolerance (the parallel-manipulator paper, eq. 38) and
    /// the parallel-singularity check.
    fn check_regular(&mut self, pose: &Pose, twist: &Twist) -> Result<(), QuattroError> {
        self.model.velocity_kinematics(&mut self.ws, pose, twist)?;
        for i in 0..LEGS {
            let measure = self.ws.leg(i).singularity_measure;
            if measure.abs() < self.serial_tol {
                return Err(QuattroError::SerialSingularity {
                    leg: i + 1,
                    measure,
                    tol: self.serial_tol,
                });
            }
        }
        self.model.check_parallel(&self.ws)
    }
}

impl Model for QuattroFmu {
    type Config = ();
    type Layout = QuattroLayout;

    fn declare(_: &(), b: &mut InterfaceBuilder) -> QuattroLayout {
        let robot = QuattroRobotParams::declare(b);
        let d = QuattroParams::default();
        let mut arm_limit = |name: &str, what: &str, deg: f64| {
            b.real(
                name,
                format!("{what} of every arm's range: beyond it the arm presses into its stop"),
            )
            .angle()
            .start(deg.to_radians())
            .parameter()
        };
        let stop_lower = arm_limit(
            "stop.q_min",
            "smallest arm angle (arm raised)",
            STOP_LOWER_DEG,
        );
        let stop_upper = arm_limit(
            "stop.q_max",
            "largest arm angle (arm lowered)",
            STOP_UPPER_DEG,
        );
        let stops = StopParams::declare(
            b,
            "stop.",
            "every arm",
            "stop.q_min or stop.q_max",
            StopKind::Rotational,
            (STOP_STIFFNESS, STOP_DAMPING),
        );
        let default_robot = Quattro::new(d).ok();
        let home = default_robot
            .as_ref()
            .map(|m| m.home_pose().t)
            .unwrap_or_default();
        // Inputs start at the torques that hold the default robot at home, so that an
        // unconnected robot hovers there before it settles on its stops.
        let hold = default_robot
            .as_ref()
            .and_then(|m| {
                let mut ws = m.workspace();
                m.static_torques(&mut ws, &m.home_pose()).ok()
            })
            .unwrap_or([0.0; LEGS]);
        let pose0_p = components(
            b,
            "pose0.p",
            "initial nacelle point t_e, {} (world); the default is home (see home.z)",
            XYZ,
            |i, d| d.unit("m").start(home[i]).parameter(),
        );
        let pose0_theta = b
            .real("pose0.theta", "initial nacelle yaw")
            .angle()
            .start(0.0)
            .parameter();
        let twist0_v = components(
            b,
            "twist0.v",
            "initial nacelle velocity {} (world)",
            XYZ,
            |_, d| d.unit("m/s").start(0.0).parameter(),
        );
        let twist0_wz = b
            .real("twist0.wz", "initial nacelle yaw rate")
            .unit("rad/s")
            .display("deg/s")
            .start(0.0)
            .parameter();
        let home_z = b
            .real("home.z", "home height z_h: the nacelle height at which every arm sits at q = 30 deg (theta = 0)")
            .unit("m")
            .calculated();
        let tau: [InputRef; LEGS] = b.real_array(
            "tau",
            "torque of actuator {} (positive turns the arm down); starts at the torque \
                     that holds the default robot at home",
            |i, d| d.unit("N.m").start(hold[i]).input(),
        );
        // Model Exchange state [t, theta, v, thetad, energies]: t' = v, theta' = thetad, and
        // the accelerations from the whole pose and twist.
        let st = crate::models::states(b, "t", 3, "nacelle point", "m", "m/s");
        let stheta = crate::models::states(b, "theta", 1, "nacelle rotation", "rad", "rad/s");
        let sv = crate::models::states(b, "v", 3, "nacelle velocity", "m/s", "m/s2");
        let sthetad =
            crate::models::states(b, "thetad", 1, "nacelle rotation rate", "rad/s", "rad/s2");
        let all: Vec<StateRef> = [&st, &stheta, &sv, &sthetad]
            .into_iter()
            .flatten()
            .copied()
            .collect();
        for (p, v) in st.iter().chain(&stheta).zip(sv.iter().chain(&sthetad)) {
            b.derivative_depends(*p, &[*v], &[]);
            b.derivative_depends(*v, &all, &tau);
        }
        let [dissipated_state, input_state] = crate::models::energy_states(b, &all, &all, &tau);
        // Each output lists the states it is a function of (its ModelStructure entry): the
        // pose's own coordinates, arm angles and directions from the pose, their rates and the
        // energies from pose and twist.
        let pose: Vec<StateRef> = st.iter().chain(&stheta).copied().collect();
        let (o, rates) = (Role::OutputOf(&pose, &[]), Role::OutputOf(&all, &[]));
        let fed = Role::OutputOf(&all, &tau);
        let pose_p = components(b, "pose.p", "nacelle point t_e (world) {}", XYZ, |k, d| {
            declare_as(d, Quantity::Length, of_state(&st, k)).output()
        });
        let pose_theta = declare(
            b,
            "pose.theta".into(),
            "nacelle yaw theta, x_e = (cos, sin, 0)".into(),
            Quantity::Angle,
            of_state(&stheta, 0),
        )
        .output();
        let twist_v = components(b, "twist.v", "nacelle velocity (world) {}", XYZ, |k, d| {
            declare_as(d, Quantity::Velocity, of_state(&sv, k)).output()
        });
        let twist_wz = declare(
            b,
            "twist.wz".into(),
            "nacelle yaw rate".into(),
            Quantity::AngularVelocity,
            of_state(&sthetad, 0),
        )
        .output();
        let accel_v = outputs(declare_array(
            b,
            "twist_dot.v",
            "nacelle acceleration (world)",
            XYZ,
            Quantity::Acceleration,
            fed,
        ));
        let accel_wz = declare(
            b,
            "twist_dot.wz".into(),
            "nacelle yaw acceleration".into(),
            Quantity::AngularAcceleration,
            fed,
        )
        .output();
        let (q, qd, fx, fxd) = declare_leg_signals(b, &LEG_SIGNALS, (o, rates), None);
        let arm_x = std::array::from_fn(|i| {
            outputs(declare_array(
                b,
                &format!("arm[{}].x", i + 1),
                &format!(
                    "unit direction x_p{} of arm {} (pivot to elbow, world),",
                    i + 1,
                    i + 1
                ),
                XYZ,
                Quantity::Dimensionless,
                o,
            ))
        });
        let arm_xd = std::array::from_fn(|i| {
            outputs(declare_array(
                b,
                &format!("arm[{}].xd", i + 1),
                &format!("rate of the direction of arm {},", i + 1),
                XYZ,
                Quantity::PerSecond,
                rates,
            ))
        });
        let leg_singularity = std::array::from_fn(|i| {
            b.real(
                format!("leg[{}].singularity", i + 1),
                format!(
                    "y_p . x_a of leg {} (the parallel-manipulator paper, eq. 38): 0 at a serial singularity",
                    i + 1
                ),
            )
            .unit("1")
            .of_states(&pose)
            .output()
        });
        let parallel_singularity = b
            .real(
                "parallel.singularity",
                "det of the leg direction matrix: 0 at a parallel singularity",
            )
            .unit("1")
            .of_states(&pose)
            .output();
        let kinetic = b
            .real(
                "energy.kinetic",
                "kinetic energy of arms, forearms and nacelle",
            )
            .unit("J")
            .of_states(&all)
            .output();
        let potential = b
            .real(
                "energy.potential",
                "gravitational potential energy (zero at z = 0) plus the energy in the stops' \
                 springs",
            )
            .unit("J")
            .of_states(&pose)
            .output();
        let dissipated = b
            .real(
                "energy.dissipated",
                "energy dissipated by joint friction and the stops' dampers since the start",
            )
            .unit("J")
            .of_states(&[dissipated_state])
            .output();
        let input_work = b
            .real(
                "energy.input",
                "work done by the actuator torques since the start",
            )
            .unit("J")
            .of_states(&[input_state])
            .output();
        let power = b
            .real(
                "power.input",
                "power of the actuator torques, sum tau_i qd_i",
            )
            .unit("W")
            .of_states(&all)
            .output_fed_by(&tau);
        QuattroLayout {
            robot,
            stop_lower,
            stop_upper,
            stops,
            pose0_p,
            pose0_theta,
            twist0_v,
            twist0_wz,
            home_z,
            tau,
            pose_p,
            pose_theta,
            twist_v,
            twist_wz,
            accel_v,
            accel_wz,
            q: outputs(q),
            qd: outputs(qd),
            forearm_x: fx.map(outputs),
            forearm_xd: fxd.map(outputs),
            arm_x,
            arm_xd,
            leg_singularity,
            parallel_singularity,
            kinetic,
            potential,
            dissipated,
            input_work,
            power,
        }
    }

    fn build(_: &'static (), l: &'static QuattroLayout, p: &Parameters) -> Result<Self, String> {
        let (stop_stiffness, stop_damping) = l.stops.values(p);
        let model = Quattro::new(QuattroParams {
            stop_lower: p.real(l.stop_lower),
            stop_upper: p.real(l.stop_upper),
            stop_stiffness,
            stop_damping,
            ..l.robot.values(p)?
        })
        .map_err(|e| e.to_string())?;
        // The integrated model refuses only legs that are singular to rounding, so that trial
        // stages near the user's tolerance are evaluated; accept_state applies the tolerance
        // to accepted states (a clean fmi2Discard at the last good point, not a step-size
        // underflow).
        let serial_tol = model.params().serial_singularity_tol;
        let integrated = Quattro::new(QuattroParams {
            serial_singularity_tol: SERIAL_TOL_TRIAL,
            ..model.params().clone()
        })
        .map_err(|e| e.to_string())?;
        let ws = model.workspace();
        Ok(QuattroFmu {
            model: integrated,
            serial_tol,
            ws,
            dual: QuattroWorkspace::default(),
            l,
            pose0: Pose {
                t: Vector3::from(p.reals(&l.pose0_p)),
                theta: p.real(l.pose0_theta),
            },
            twist0: Twist {
                v: Vector3::from(p.reals(&l.twist0_v)),
                wz: p.real(l.twist0_wz),
            },
        })
    }

    fn state_len(&self) -> usize {
        STATE + 2
    }

    fn calculated(&self, c: &mut [f64]) {
        c[self.l.home_z.0] = self.model.home_height();
    }

    fn initial_state(&mut self, x: &mut [f64]) -> Result<(), String> {
        let (pose0, twist0) = (self.pose0, self.twist0);
        self.check_regular(&pose0, &twist0).map_err(|e| {
            format!("initial pose (pose0.p, pose0.theta) is outside the workspace: {e}")
        })?;
        // An initial pose cannot start pressed into an arm stop.
        let (lo, hi) = (
            self.model.params().stop_lower,
            self.model.params().stop_upper,
        );
        for i in 0..LEGS {
            let q = self.ws.leg(i).q;
            if !(lo..=hi).contains(&q) {
                return Err(format!(
                    "initial pose (pose0.p, pose0.theta) is outside the workspace: arm {} at \
                     q = {q} rad must lie in its range [stop.q_min, stop.q_max] = [{lo}, {hi}] rad",
                    i + 1
                ));
            }
        }
        x[..STATE].copy_from_slice(&pose_twist_to_state(&self.pose0, &self.twist0));
        x[STATE] = 0.0;
        x[STATE + 1] = 0.0;
        Ok(())
    }

    #[inline]
    fn derivatives(&mut self, _t: f64, x: &[f64], u: &[f64], dx: &mut [f64]) -> Result<(), String> {
        derivatives_of(&self.model, self.l, &mut self.ws, x, u, dx)
    }

    fn provides_directional_derivative(_: &()) -> bool {
        true
    }

    /// Forward mode through the same `f` and `g` (the closed-form leg inverse kinematics,
    /// the stops on their active branch and the Cholesky solve differentiate exactly).
    fn dual_equations(
        &mut self,
        _t: f64,
        x: &[Dual64],
        u: &[Dual64],
        dx: &mut [Dual64],
        dy: &mut [Dual64],
    ) -> Result<(), String> {
        derivatives_of(&self.model, self.l, &mut self.dual, x, u, dx)?;
        outputs_of(&self.model, self.l, &mut self.dual, x, u, dy)
    }

    fn accept_state(&mut self, x: &mut [f64]) -> Result<bool, String> {
        let (pose, twist) = split(x);
        self.check_regular(&pose, &twist)
            .map_err(|e| format!("the nacelle reached a singularity or left the workspace: {e}"))?;
        Ok(false)
    }

    fn outputs(&mut self, _t: f64, x: &[f64], u: &[f64], y: &mut [f64]) -> Result<(), String> {
        outputs_of(&self.model, self.l, &mut self.ws, x, u, y)
    }

    fn sketch(&mut self, x: &[f64]) -> Sketch {
        let (pose, twist) = split(x);
        sketch_quattro(&self.model, &mut self.ws, &pose, &twist)
    }

    fn scene(&mut self, x: &[f64]) -> Scene {
        let (pose, _) = split(x);
        scene_quattro(&self.model, &mut self.ws, &pose)
    }

    fn scene_outputs(&self) -> Vec<usize> {
        let l = self.l;
        l.pose_p
            .iter()
            .chain(std::iter::once(&l.pose_theta))
            .map(|r| r.0)
            .collect()
    }

    fn state_from_outputs(&mut self, y: &[f64], x: &mut [f64]) -> Result<(), String> {
        for (k, r) in self.scene_outputs().into_iter().enumerate() {
            x[k] = y[r];
        }
        Ok(())
    }
}

/// Base plate, each actuator as a cylinder along its axis with its arm, each forearm as the
/// two bars of its parallelogram, the nacelle through its four joints and its frame's axes.
/// A pose outside the workspace draws the arms at rest along their pivots (same parts).
fn scene_quattro(model: &Quattro, ws: &mut QuattroWorkspace, pose: &Pose) -> Scene {
    let p = model.params();
    let reachable = model.inverse_kinematics(ws, pose).is_ok();
    let pivots: Vec<Vector3<f64>> = (0..LEGS).map(|i| model.base_pivot(i)).collect();
    let c = pivots.iter().sum::<Vector3<f64>>() / LEGS as f64;
    let rad = pivots.iter().map(|q| (q - c).norm()).fold(0.0, f64::max);
    let r = 0.02 * p.arm_length.max(p.forearm_length);
    let mut scene = Scene::default();
    scene.parts.push(Part::placed(
        Shape::Cylinder,
        c + Vector3::z() * (2.0 * r),
        &nalgebra::Matrix3::identity(),
        [2.4 * rad, 2.4 * rad, 2.0 * r],
        colors::BASE,
    ));
    let mut joints = Vec::new();
    for (i, &pivot) in pivots.iter().enumerate() {
        let axis = model.actuator_axis(i);
        let (elbow, b) = if reachable {
            let leg = ws.leg(i);
            (pivot + leg.arm_dir * p.arm_length, leg.nacelle_joint)
        } else {
            (pivot, pivot)
        };
        joints.push(b);
        scene.parts.push(Part::joint(pivot, axis, 2.0 * r, 5.0 * r));
        scene.parts.push(Part::rod(pivot, elbow, r, colors::LINK));
        scene
            .parts
            .push(Part::sphere(elbow, 1.5 * r, colors::JOINT));
        let w = axis * (2.0 * r);
        for side in [-1.0, 1.0] {
            scene.parts.push(Part::rod(
                elbow + side * w,
                b + side * w,
                0.6 * r,
                colors::LEG,
            ));
        }
    }
    let order = [0, 1, 2, 3, 0];
    let outline: Vec<Vector3<f64>> = order.iter().map(|&k| joints[k]).collect();
    scene.tube(&outline, 1.5 * r, colors::PLATFORM);
    let rot = nalgebra::Rotation3::from_axis_angle(&Vector3::z_axis(), pose.theta).into_inner();
    scene
        .parts
        .push(Part::sphere(pose.t, 2.0 * r, colors::TOOL));
    scene
        .parts
        .push(Part::axes(pose.t, &rot, 0.5 * p.arm_length));
    scene
}

/// Base, arms, forearms and nacelle at (pose, twist) (the FMUs' `model.png`).
pub(super) fn sketch_quattro(
    model: &Quattro,
    ws: &mut QuattroWorkspace,
    pose: &Pose,
    twist: &Twist,
) -> Sketch {
    if model.velocity_kinematics(ws, pose, twist).is_err() {
        return Sketch::default();
    }
    let p = model.params();
    let mut polylines = Vec::new();
    let mut dots = Vec::new();
    let mut base: Vec<[f64; 3]> = (0..LEGS).map(|i| model.base_pivot(i).into()).collect();
    base.push(base[0]);
    polylines.push(base);
    let mut nacelle = Vec::new();
    for i in 0..LEGS {
        let leg = ws.leg(i);
        let pivot = model.base_pivot(i);
        let elbow = pivot + leg.arm_dir * p.arm_length;
        polylines.push(vec![pivot.into(), elbow.into(), leg.nacelle_joint.into()]);
        dots.push(elbow.into());
        nacelle.push(leg.nacelle_joint.into());
    }
    // Nacelle outline through the four joints (legs 1, 2 on +x, 3, 4 on −x).
    let order = [0, 1, 2, 3, 0];
    polylines.push(order.iter().map(|&k| nacelle[k]).collect());
    dots.push(pose.t.into());
    Sketch { polylines, dots }
}
