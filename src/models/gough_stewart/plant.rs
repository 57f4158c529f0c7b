//! The `GoughStewart` FMU: the platform's state, inputs, outputs and drawing.

use super::params::{GsRobotParams, LEG_SIGNALS};
use crate::cosim::interface::{
    InputRef, InterfaceBuilder, OutputRef, ParamRef, Parameters, StateRef,
};
use crate::cosim::scene::{colors, Part};
use crate::cosim::{Model, Scene, Shape, Sketch};
use crate::dynamics::gough_stewart::{
    home_pose, pack_state, renormalise, unpack_state, GoughStewart, GoughStewartParams,
    GsWorkspace, Pose, Twist, LEGS, STATE_LEN,
};
use crate::dynamics::spatial::{cst, Real};
use crate::models::ports::{
    components, declare_array, declare_as, declare_leg_signals, of_state, outputs, Quantity, Role,
    RPY, WXYZ, XYZ,
};
use crate::models::stop_params::{StopKind, StopParams};
use nalgebra::Vector3;
use num_dual::Dual64;

/// Default spring of the leg stops (N/m): a leg pressed by the whole robot's weight
/// (about 250 N) goes 0.25 mm into its stop.
const STOP_STIFFNESS: f64 = 1.0e6;
/// Default Hunt–Crossley damper of the leg stops (N·s/m²): pressed in by 0.25 mm it damps like
/// 2500 N·s/m, a damping ratio about 0.8 for the 2.5 kg leg and its share of the platform on
/// the 1e6 N/m spring (2 ζ √(k m)).
const STOP_DAMPING: f64 = 1.0e7;

/// Default range of the legs' passive joints (deg from the home direction; the legs of the
/// tests' and demos' motions stay within 15°).
const JOINT_ANGLE_DEG: f64 = 30.0;
/// Default spring of the joint stops (N·m/rad).
const JOINT_STOP_STIFFNESS: f64 = 1.0e4;
/// Default Hunt–Crossley damper of the joint stops (N·m·s/rad²): 200 N·m·s/rad at 0.01 rad.
const JOINT_STOP_DAMPING: f64 = 2.0e4;

/// Handles of every variable of the `GoughStewart` FMU.
pub struct GsLayout {
    robot: GsRobotParams,
    stops: StopParams,
    joint_angle: ParamRef,
    joint_stops: StopParams,
    pose0_p: [ParamRef; 3],
    pose0_rpy: [ParamRef; 3],
    twist0_v: [ParamRef; 3],
    twist0_w: [ParamRef; 3],
    f: [InputRef; LEGS],
    pose_p: [OutputRef; 3],
    pose_quat: [OutputRef; 4],
    pose_rpy: [OutputRef; 3],
    twist_v: [OutputRef; 3],
    twist_w: [OutputRef; 3],
    accel_v: [OutputRef; 3],
    accel_w: [OutputRef; 3],
    leg_q: [OutputRef; LEGS],
    leg_qd: [OutputRef; LEGS],
    leg_u: [[OutputRef; 3]; LEGS],
    leg_ud: [[OutputRef; 3]; LEGS],
    condition: OutputRef,
    kinetic: OutputRef,
    potential: OutputRef,
    dissipated: OutputRef,
    input_work: OutputRef,
    power: OutputRef,
}

/// The `GoughStewart` FMU model.
pub struct GoughStewartFmu {
    model: GoughStewart,
    ws: GsWorkspace,
    /// The same scratch in dual numbers, for the directional derivatives.
    dual: GsWorkspace<Dual64>,
    l: &'static GsLayout,
    pose0: Pose,
    twist0: Twist,
}

fn split<T: Real>(x: &[T]) -> [T; STATE_LEN] {
    std::array::from_fn(|k| x[k])
}

fn forces<T: Real>(l: &GsLayout, u: &[T]) -> [T; LEGS] {
    std::array::from_fn(|i| u[l.f[i].0])
}

/// `f(x, u)`, in any scalar (f64 to simulate, dual numbers for the directional derivatives).
fn derivatives_of<T: Real>(
    model: &GoughStewart,
    l: &GsLayout,
    ws: &mut GsWorkspace<T>,
    x: &[T],
    u: &[T],
    dx: &mut [T],
) -> Result<(), String> {
    let xs = split(x);
    let f = forces(l, u);
    let mut d = [T::zero(); STATE_LEN];
    // Trial stages may step outside the stroke; accepted states are checked in accept_state.
    model
        .derivatives_unchecked(ws, &xs, &f, &mut d)
        .map_err(|e| e.to_string())?;
    dx[..STATE_LEN].copy_from_slice(&d);
    dx[STATE_LEN] = model.friction_power(ws) + model.stop_dissipation(ws);
    dx[STATE_LEN + 1] = GoughStewart::actuator_power(ws, &f);
    Ok(())
}

/// `g(x, u)`, in any scalar.
fn outputs_of<T: Real>(
    model: &GoughStewart,
    l: &GsLayout,
    ws: &mut GsWorkspace<T>,
    x: &[T],
    u: &[T],
    y: &mut [T],
) -> Result<(), String> {
    let xs = split(x);
    let f = forces(l, u);
    let (pose, twist) = unpack_state(&xs).map_err(|e| e.to_string())?;
    let acc = model
        .forward_dynamics_unchecked(ws, &pose, &twist, &f)
        .map_err(|e| e.to_string())?;
    // Condition number of the same kinematics (the stroke is reported, not refused, here).
    let _ = model.check_domain(ws);
    // The state's own quaternion (renormalised on every accepted step, not here), so
    // that its norm shows what the integration does; sign chosen with w >= 0.
    let sign = if x[3] < T::zero() { -1.0 } else { 1.0 };
    let quat = nalgebra::Quaternion::new(x[3], x[4], x[5], x[6]) * cst::<T>(sign);
    let rpy = pose.rpy();
    for k in 0..3 {
        y[l.pose_p[k].0] = pose.position[k];
        y[l.pose_rpy[k].0] = rpy[k];
        y[l.twist_v[k].0] = twist.v[k];
        y[l.twist_w[k].0] = twist.w[k];
        y[l.accel_v[k].0] = acc.v[k];
        y[l.accel_w[k].0] = acc.w[k];
    }
    for (k, v) in [quat.w, quat.i, quat.j, quat.k].into_iter().enumerate() {
        y[l.pose_quat[k].0] = v;
    }
    for (i, leg) in ws.legs().iter().enumerate() {
        y[l.leg_q[i].0] = leg.q;
        y[l.leg_qd[i].0] = leg.qd;
        for k in 0..3 {
            y[l.leg_u[i][k].0] = leg.u[k];
            y[l.leg_ud[i][k].0] = leg.ud[k];
        }
    }
    y[l.condition.0] = ws.condition_number();
    y[l.power.0] = GoughStewart::actuator_power(ws, &f);
    let e = model.energies(ws, &pose, &twist);
    // energies() refuses poses outside the stroke; outputs of such a state (only ever the
    // trial of a discarded step) still report the kinematics.
    let e = match e {
        Ok(e) => e,
        Err(_) => {
            model
                .inverse_kinematics_unchecked(ws, &pose, &twist)
                .map_err(|e| e.to_string())?;
            Default::default()
        }
    };
    y[l.kinetic.0] = e.kinetic();
    y[l.potential.0] = e.potential();
    y[l.dissipated.0] = x[STATE_LEN];
    y[l.input_work.0] = x[STATE_LEN + 1];
    Ok(())
}

impl Model for GoughStewartFmu {
    type Config = ();
    type Layout = GsLayout;

    fn declare(_: &(), b: &mut InterfaceBuilder) -> GsLayout {
        let robot = GsRobotParams::declare(b);
        let stops = StopParams::declare(
            b,
            "stop.",
            "every leg's stroke",
            "leg.q_min or leg.q_max; without them leaving the stroke is fmi2Discard",
            StopKind::Linear,
            (STOP_STIFFNESS, STOP_DAMPING),
        );
        let joint_angle = b
            .real(
                "stop.joint_angle",
                "range of every leg's passive joints: the largest angle between a leg and its \
                 direction at home; beyond it the joint presses into its stop",
            )
            .angle()
            .start(JOINT_ANGLE_DEG.to_radians())
            .parameter();
        let joint_stops = StopParams::declare(
            b,
            "stop.joint_",
            "the legs' passive joints",
            "stop.joint_angle",
            StopKind::Rotational,
            (JOINT_STOP_STIFFNESS, JOINT_STOP_DAMPING),
        );
        let home = home_pose();
        let pose0_p = components(
            b,
            "pose0.p",
            "initial platform position {} (world)",
            XYZ,
            |i, d| d.unit("m").start(home.position[i]).parameter(),
        );
        let pose0_rpy = components(
            b,
            "pose0.rpy",
            "initial platform {}, R = Rz(yaw) Ry(pitch) Rx(roll)",
            RPY,
            |_, d| d.angle().start(0.0).parameter(),
        );
        let twist0_v = components(
            b,
            "twist0.v",
            "initial platform velocity {} (world)",
            XYZ,
            |_, d| d.unit("m/s").start(0.0).parameter(),
        );
        let twist0_w = components(
            b,
            "twist0.w",
            "initial platform angular velocity {} (world)",
            XYZ,
            |_, d| d.unit("rad/s").display("deg/s").start(0.0).parameter(),
        );
        // Inputs start at the forces that hold the default robot at its home pose, so that an
        // unconnected platform hovers instead of falling out of its stroke.
        let hold = {
            let robot = crate::dynamics::gough_stewart::GoughStewart::default();
            let mut ws = crate::dynamics::gough_stewart::GsWorkspace::new();
            robot
                .static_forces(&mut ws, &crate::dynamics::gough_stewart::home_pose())
                .unwrap_or([0.0; LEGS])
        };
        let f: [InputRef; LEGS] = b.real_array(
            "f",
            "force of prismatic actuator {} (positive extends the leg); starts at the \
                     force that holds the default platform at home",
            |i, d| d.unit("N").start(hold[i]).input(),
        );
        // Model Exchange state [p, quat(w,x,y,z), v, w, energies]: p' = v,
        // quat' = ½ (0, w) ⊗ quat, and the twist rate from the whole pose and twist.
        let sp = crate::models::states(b, "p", 3, "platform position", "m", "m/s");
        let squat = crate::models::states(b, "quat", 4, "platform quaternion", "1", "1/s");
        let sv = crate::models::states(b, "v", 3, "platform velocity", "m/s", "m/s2");
        let sw = crate::models::states(b, "w", 3, "platform angular velocity", "rad/s", "rad/s2");
        let all: Vec<StateRef> = [&sp, &squat, &sv, &sw]
            .into_iter()
            .flatten()
            .copied()
            .collect();
        for i in 0..3 {
            b.derivative_depends(sp[i], &[sv[i]], &[]);
        }
        // (0, w) ⊗ quat: each component's rate is bilinear in w and the other three.
        for &s in &squat {
            let deps: Vec<StateRef> = squat
                .iter()
                .filter(|&&o| o != s)
                .chain(&sw)
                .copied()
                .collect();
            b.derivative_depends(s, &deps, &[]);
        }
        for &s in sv.iter().chain(&sw) {
            b.derivative_depends(s, &all, &f);
        }
        let [dissipated_state, input_state] = crate::models::energy_states(b, &all, &all, &f);
        // Each output lists the states it is a function of (its ModelStructure entry): the
        // pose's own coordinates, the normalised quaternion behind rpy, leg lengths and
        // directions from the pose, their rates and the energies from pose and twist.
        let pose: Vec<StateRef> = sp.iter().chain(&squat).copied().collect();
        let pose_p = components(b, "pose.p", "platform position (world) {}", XYZ, |k, d| {
            declare_as(d, Quantity::Length, of_state(&sp, k)).output()
        });
        // w >= 0 flips the sign of all four with w's: piecewise, so ∂ is that of the own
        // component (the flip at w = 0 is a jump of the output, not a slope).
        let pose_quat = components(
            b,
            "pose.quat",
            "platform orientation quaternion (platform to world, w >= 0) {}",
            WXYZ,
            |k, d| declare_as(d, Quantity::Dimensionless, of_state(&squat, k)).output(),
        );
        let pose_rpy = outputs(declare_array(
            b,
            "pose.rpy",
            "platform orientation, R = Rz(yaw) Ry(pitch) Rx(roll):",
            RPY,
            Quantity::Angle,
            Role::OutputOf(&squat, &[]),
        ));
        let twist_v = components(b, "twist.v", "platform velocity (world) {}", XYZ, |k, d| {
            declare_as(d, Quantity::Velocity, of_state(&sv, k)).output()
        });
        let twist_w = components(
            b,
            "twist.w",
            "platform angular velocity (world) {}",
            XYZ,
            |k, d| declare_as(d, Quantity::AngularVelocity, of_state(&sw, k)).output(),
        );
        let fed = Role::OutputOf(&all, &f);
        let accel_v = outputs(declare_array(
            b,
            "twist_dot.v",
            "platform acceleration (world)",
            XYZ,
            Quantity::Acceleration,
            fed,
        ));
        let accel_w = outputs(declare_array(
            b,
            "twist_dot.w",
            "platform angular acceleration (world)",
            XYZ,
            Quantity::AngularAcceleration,
            fed,
        ));
        let (q, qd, u, ud) = declare_leg_signals(
            b,
            &LEG_SIGNALS,
            (Role::OutputOf(&pose, &[]), Role::OutputOf(&all, &[])),
            None,
        );
        let condition = b
            .real(
                "jacobian.condition",
                "Frobenius condition number of the inverse kinematic Jacobian (checked against condition_limit)",
            )
            .unit("1")
            .of_states(&pose)
            .output();
        let kinetic = b
            .real("energy.kinetic", "kinetic energy of platform and legs")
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
                "energy dissipated by actuator friction and the stops' dampers since the start",
            )
            .unit("J")
            .of_states(&[dissipated_state])
            .output();
        let input_work = b
            .real(
                "energy.input",
                "work done by the leg forces since the start",
            )
            .unit("J")
            .of_states(&[input_state])
            .output();
        let power = b
            .real("power.input", "power of the leg forces, sum f_i qd_i")
            .unit("W")
            .of_states(&all)
            .output_fed_by(&f);
        GsLayout {
            robot,
            stops,
            joint_angle,
            joint_stops,
            pose0_p,
            pose0_rpy,
            twist0_v,
            twist0_w,
            f,
            pose_p,
            pose_quat,
            pose_rpy,
            twist_v,
            twist_w,
            accel_v,
            accel_w,
            leg_q: outputs(q),
            leg_qd: outputs(qd),
            leg_u: u.map(outputs),
            leg_ud: ud.map(outputs),
            condition,
            kinetic,
            potential,
            dissipated,
            input_work,
            power,
        }
    }

    fn build(_: &'static (), l: &'static GsLayout, p: &Parameters) -> Result<Self, String> {
        let (stop_stiffness, stop_damping) = l.stops.values(p);
        let (joint_stop_stiffness, joint_stop_damping) = l.joint_stops.values(p);
        let model = GoughStewart::new(GoughStewartParams {
            stop_stiffness,
            stop_damping,
            joint_angle_max: p.real(l.joint_angle),
            joint_stop_stiffness,
            joint_stop_damping,
            ..l.robot.values(p)
        })
        .map_err(|e| e.to_string())?;
        let v3 = |r: &[ParamRef; 3]| Vector3::from(p.reals(r));
        Ok(GoughStewartFmu {
            model,
            ws: GsWorkspace::new(),
            dual: GsWorkspace::default(),
            l,
            pose0: Pose::from_rpy(v3(&l.pose0_p), v3(&l.pose0_rpy)),
            twist0: Twist::new(v3(&l.twist0_v), v3(&l.twist0_w)),
        })
    }

    fn state_len(&self) -> usize {
        STATE_LEN + 2
    }

    fn initial_state(&mut self, x: &mut [f64]) -> Result<(), String> {
        self.model
            .inverse_kinematics(&mut self.ws, &self.pose0, &self.twist0)
            .and_then(|_| self.model.check_within_stroke_of(&self.ws))
            .map_err(|e| {
                format!("initial pose (pose0.p, pose0.rpy) is outside the workspace: {e}")
            })?;
        x[..STATE_LEN].copy_from_slice(&pack_state(&self.pose0, &self.twist0));
        x[STATE_LEN] = 0.0;
        x[STATE_LEN + 1] = 0.0;
        Ok(())
    }

    #[inline]
    fn derivatives(&mut self, _t: f64, x: &[f64], u: &[f64], dx: &mut [f64]) -> Result<(), String> {
        derivatives_of(&self.model, self.l, &mut self.ws, x, u, dx)
    }

    fn provides_directional_derivative(_: &()) -> bool {
        true
    }

    /// Forward mode through the same `f` and `g` (the quaternion normalisation, the stops on
    /// their active branch, the Cholesky solve all differentiate exactly).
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
        let mut xs = split(x);
        renormalise(&mut xs).map_err(|e| e.to_string())?;
        let changed = xs[3..7] != x[3..7];
        x[3..7].copy_from_slice(&xs[3..7]);
        let (pose, twist) = unpack_state(&xs).map_err(|e| e.to_string())?;
        self.model
            .inverse_kinematics(&mut self.ws, &pose, &twist)
            .map_err(|e| format!("the platform left its workspace: {e}"))?;
        Ok(changed)
    }

    fn outputs(&mut self, _t: f64, x: &[f64], u: &[f64], y: &mut [f64]) -> Result<(), String> {
        outputs_of(&self.model, self.l, &mut self.ws, x, u, y)
    }

    fn sketch(&mut self, x: &[f64]) -> Sketch {
        match unpack_state(&split(x)) {
            Ok((pose, _)) => sketch_platform(&self.model, &pose),
            Err(_) => Sketch::default(),
        }
    }

    fn scene(&mut self, x: &[f64]) -> Scene {
        // A state whose quaternion is not unit (never one the FMU reached) is drawn unit.
        let xs = split(x);
        let q = nalgebra::Quaternion::new(xs[3], xs[4], xs[5], xs[6]);
        let pose = Pose::new(
            Vector3::new(xs[0], xs[1], xs[2]),
            nalgebra::UnitQuaternion::try_new(q, 1e-12)
                .unwrap_or_else(nalgebra::UnitQuaternion::identity),
        );
        scene_platform(&self.model, &pose)
    }

    fn scene_outputs(&self) -> Vec<usize> {
        let l = self.l;
        l.pose_p.iter().chain(&l.pose_quat).map(|r| r.0).collect()
    }

    fn state_from_outputs(&mut self, y: &[f64], x: &mut [f64]) -> Result<(), String> {
        for (k, r) in self.scene_outputs().into_iter().enumerate() {
            x[k] = y[r];
        }
        Ok(())
    }
}

/// Base and platform plates, each leg as a cylinder (fixed length) with its piston sliding
/// out of it, universal joints at the base and spherical joints at the platform, and the
/// platform frame's axes.
fn scene_platform(model: &GoughStewart, pose: &Pose) -> Scene {
    let rot = pose.orientation.to_rotation_matrix().into_inner();
    let a = model.base_points();
    let b_local = model.platform_points();
    let b: Vec<Vector3<f64>> = b_local.iter().map(|p| rot * p + pose.position).collect();
    let home = home_pose();
    let home_rot = home.orientation.to_rotation_matrix();
    let home_leg = (0..LEGS)
        .map(|i| (home_rot * b_local[i] + home.position - a[i]).norm())
        .fold(f64::MAX, f64::min);
    let plate = |pts: &[Vector3<f64>]| {
        let c = pts.iter().sum::<Vector3<f64>>() / pts.len() as f64;
        let r = pts.iter().map(|p| (p - c).norm()).fold(0.0, f64::max);
        (c, r)
    };
    let (ca, ra) = plate(a);
    let (cb, rb) = plate(b_local);
    let t = 0.04 * ra.max(rb);
    let mut scene = Scene::default();
    scene.parts.push(Part::placed(
        Shape::Cylinder,
        ca - Vector3::z() * t,
        &nalgebra::Matrix3::identity(),
        [2.2 * ra, 2.2 * ra, t],
        colors::BASE,
    ));
    scene.parts.push(Part::placed(
        Shape::Cylinder,
        rot * (cb + Vector3::z() * t) + pose.position,
        &rot,
        [2.2 * rb, 2.2 * rb, t],
        colors::PLATFORM,
    ));
    let r = 0.03 * ra;
    for i in 0..LEGS {
        let dir = (b[i] - a[i]).normalize();
        let sleeve_end = a[i] + dir * (0.55 * home_leg);
        scene
            .parts
            .push(Part::rod(a[i], sleeve_end, 1.6 * r, colors::LEG));
        scene.parts.push(Part::rod(a[i], b[i], r, colors::BASE));
        scene.parts.push(Part::sphere(a[i], 2.0 * r, colors::JOINT));
        scene.parts.push(Part::sphere(b[i], 2.0 * r, colors::JOINT));
    }
    scene
        .parts
        .push(Part::axes(pose.position, &rot, 0.6 * rb.max(1e-3)));
    scene
}

/// Base and platform hexagons and the six legs at `pose` (the FMUs' `model.png`).
pub(super) fn sketch_platform(model: &GoughStewart, pose: &Pose) -> Sketch {
    let rot = pose.orientation.to_rotation_matrix();
    let a = model.base_points();
    let bp: Vec<[f64; 3]> = model
        .platform_points()
        .iter()
        .map(|b| (rot * b + pose.position).into())
        .collect();
    let mut base: Vec<[f64; 3]> = a.iter().map(|p| (*p).into()).collect();
    base.push(base[0]);
    let mut plat = bp.clone();
    plat.push(plat[0]);
    let mut polylines = vec![base, plat];
    for i in 0..LEGS {
        polylines.push(vec![a[i].into(), bp[i]]);
    }
    Sketch {
        polylines,
        dots: vec![pose.position.into()],
    }
}
