//! The Gough–Stewart platform as the generic Cartesian controllers see it
//! (`crate::models::parallel_control`).

use super::params::{GsRobotParams, LEG_SIGNALS};
use super::plant::sketch_platform;
use crate::cosim::interface::{InputRef, InterfaceBuilder, OutputRef, Parameters};
use crate::cosim::Sketch;
use crate::dynamics::gough_stewart::{
    home_pose, rpy_motion, GoughStewart, GsWorkspace, Pose, Twist, LEGS,
};
use crate::models::parallel_control::CartesianRobot;
use crate::models::ports::{
    declare_array, declare_leg_signals, input_at, inputs, HomeSignals, Port, Quantity, Role, RPY,
    WXYZ, XYZ,
};
use nalgebra::Vector3;

/// Home signals of the default platform (start values of the controllers' inputs).
static HOME_SIGNALS: std::sync::LazyLock<HomeSignals> = std::sync::LazyLock::new(|| {
    let m = GoughStewart::default();
    let mut ws = GsWorkspace::new();
    let home = home_pose();
    let mut legs = vec![0.0; 8 * LEGS];
    if m.inverse_kinematics(&mut ws, &home, &Twist::zero()).is_ok() {
        for (i, l) in ws.legs().iter().enumerate() {
            legs[i] = l.q;
            legs[2 * LEGS + 3 * i..2 * LEGS + 3 * i + 3].copy_from_slice(l.u.as_slice());
        }
    }
    let mut pose = vec![0.0; 7];
    write_pose(&home, &mut pose);
    let mut reference = vec![0.0; 6];
    reference[..3].copy_from_slice(home.position.as_slice());
    HomeSignals {
        pose,
        reference,
        legs,
    }
});

/// The Gough–Stewart platform as the generic controllers see it (`crate::models::parallel_control`).
pub struct GsController {
    model: GoughStewart,
    ws: GsWorkspace,
}

fn pose_from(s: &[f64]) -> Result<Pose, String> {
    let q = nalgebra::Quaternion::new(s[3], s[4], s[5], s[6]);
    let n = q.norm();
    if !(n.is_finite() && n > 0.5) {
        return Err(format!(
            "pose.quat has norm {n}: it must be a unit quaternion (w, x, y, z)"
        ));
    }
    Ok(Pose::new(
        Vector3::new(s[0], s[1], s[2]),
        nalgebra::UnitQuaternion::new_normalize(q),
    ))
}

fn write_pose(pose: &Pose, out: &mut [f64]) {
    let mut q = *pose.orientation.quaternion();
    if q.w < 0.0 {
        q = -q;
    }
    out[..3].copy_from_slice(pose.position.as_slice());
    out[3..7].copy_from_slice(&[q.w, q.i, q.j, q.k]);
}

fn twist_from(s: &[f64]) -> Twist {
    Twist::new(
        Vector3::new(s[0], s[1], s[2]),
        Vector3::new(s[3], s[4], s[5]),
    )
}

fn write_twist(t: &Twist, out: &mut [f64]) {
    out[..3].copy_from_slice(t.v.as_slice());
    out[3..6].copy_from_slice(t.w.as_slice());
}

impl CartesianRobot for GsController {
    const DOF: usize = 6;
    const POSE_LEN: usize = 7;
    type Handles = GsRobotParams;

    fn declare_params(b: &mut InterfaceBuilder) -> GsRobotParams {
        GsRobotParams::declare(b)
    }

    fn build(h: &GsRobotParams, p: &Parameters) -> Result<Self, String> {
        Ok(GsController {
            model: h.build(p)?,
            ws: GsWorkspace::new(),
        })
    }

    fn declare_pose(b: &mut InterfaceBuilder, prefix: &str, role: Role) -> Vec<Port> {
        let home = &HOME_SIGNALS.pose;
        let mut v = declare_array(
            b,
            &format!("{prefix}.p"),
            "platform position (world)",
            XYZ,
            Quantity::Length,
            input_at(role, home),
        )
        .to_vec();
        v.extend(declare_array(
            b,
            &format!("{prefix}.quat"),
            "platform orientation quaternion (platform to world)",
            WXYZ,
            Quantity::Dimensionless,
            input_at(role, &home[3..]),
        ));
        v
    }

    fn declare_twist(b: &mut InterfaceBuilder, prefix: &str, rate: bool, role: Role) -> Vec<Port> {
        let (lin, ang, what) = if rate {
            (
                Quantity::Acceleration,
                Quantity::AngularAcceleration,
                "rate of the platform",
            )
        } else {
            (Quantity::Velocity, Quantity::AngularVelocity, "platform")
        };
        let mut v = declare_array(
            b,
            &format!("{prefix}.v"),
            &format!("{what} velocity (world)"),
            XYZ,
            lin,
            role,
        )
        .to_vec();
        v.extend(declare_array(
            b,
            &format!("{prefix}.w"),
            &format!("{what} angular velocity (world)"),
            XYZ,
            ang,
            role,
        ));
        v
    }

    fn declare_reference(b: &mut InterfaceBuilder) -> [Vec<InputRef>; 3] {
        let home = &HOME_SIGNALS.reference;
        let mut out: [Vec<InputRef>; 3] = Default::default();
        let names = [
            ("p", "rpy", ""),
            ("pd", "rpyd", "rate of the "),
            ("pdd", "rpydd", "second rate of the "),
        ];
        let mut q = (Quantity::Length, Quantity::Angle);
        for (k, (p, r, what)) in names.iter().enumerate() {
            // The coordinates start at home, their rates at rest.
            let (i, j) = if k == 0 {
                (Role::InputAt(home), Role::InputAt(&home[3..]))
            } else {
                (Role::Input, Role::Input)
            };
            out[k] = inputs(declare_array(
                b,
                &format!("ref.{p}"),
                &format!("{what}desired platform position"),
                XYZ,
                q.0,
                i,
            ))
            .to_vec();
            out[k].extend(inputs(declare_array(
                b,
                &format!("ref.{r}"),
                &format!("{what}desired platform orientation, R = Rz(yaw) Ry(pitch) Rx(roll):"),
                RPY,
                q.1,
                j,
            )));
            q = (q.0.rate(), q.1.rate());
        }
        out
    }

    fn declare_leg_inputs(b: &mut InterfaceBuilder) -> Vec<InputRef> {
        let (q, qd, u, ud) =
            declare_leg_signals(b, &LEG_SIGNALS, Role::Input, Some(&HOME_SIGNALS.legs));
        q.iter()
            .chain(&qd)
            .chain(u.iter().flatten())
            .chain(ud.iter().flatten())
            .map(|p| p.input())
            .collect()
    }

    fn declare_actuators(b: &mut InterfaceBuilder, inputs: &[InputRef]) -> Vec<OutputRef> {
        (1..=LEGS)
            .map(|i| {
                b.real(
                    format!("f[{i}]"),
                    format!("force command for prismatic actuator {i} (positive extends)"),
                )
                .unit("N")
                .output_fed_by(inputs)
            })
            .collect()
    }

    fn inverse_dynamics(
        &mut self,
        pose: &[f64],
        twist: &[f64],
        acc: &[f64],
        out: &mut [f64],
    ) -> Result<(), String> {
        let f = self
            .model
            .inverse_dynamics(
                &mut self.ws,
                &pose_from(pose)?,
                &twist_from(twist),
                &twist_from(acc),
            )
            .map_err(|e| e.to_string())?;
        out.copy_from_slice(&f);
        Ok(())
    }

    fn sketch(&mut self) -> Sketch {
        sketch_platform(&self.model, &home_pose())
    }

    fn estimate(
        &mut self,
        legs: &[f64],
        pose: &mut [f64],
        twist: &mut [f64],
    ) -> Result<(), String> {
        let q: [f64; LEGS] = std::array::from_fn(|i| legs[i]);
        let qd: [f64; LEGS] = std::array::from_fn(|i| legs[LEGS + i]);
        let vec = |base: usize, i: usize| {
            Vector3::new(
                legs[base + 3 * i],
                legs[base + 3 * i + 1],
                legs[base + 3 * i + 2],
            )
        };
        let u: [Vector3<f64>; LEGS] = std::array::from_fn(|i| vec(2 * LEGS, i));
        let ud: [Vector3<f64>; LEGS] = std::array::from_fn(|i| vec(5 * LEGS, i));
        // the parallel-manipulator paper, eq. (56): pose from the leg pairs, then its time derivative for the twist.
        let p = self
            .model
            .estimate_pose_from_legs(&u, &q)
            .map_err(|e| e.to_string())?;
        let t = self
            .model
            .estimate_twist(&p, &u, &q, &ud, &qd)
            .map_err(|e| e.to_string())?;
        write_pose(&p, pose);
        write_twist(&t, twist);
        Ok(())
    }

    fn reference(
        r: &[f64],
        rd: &[f64],
        rdd: &[f64],
        pose: &mut [f64],
        twist: &mut [f64],
        acc: &mut [f64],
    ) {
        let v = |s: &[f64], k: usize| Vector3::new(s[k], s[k + 1], s[k + 2]);
        let (q, w, wd) = rpy_motion(&v(r, 3), &v(rd, 3), &v(rdd, 3));
        write_pose(&Pose::new(v(r, 0), q), pose);
        write_twist(&Twist::new(v(rd, 0), w), twist);
        write_twist(&Twist::new(v(rdd, 0), wd), acc);
    }

    fn pose_error(desired: &[f64], actual: &[f64], e: &mut [f64]) {
        // Both come from write_pose/pose_from, so they are unit quaternions (or the
        // measurement was refused before).
        let (Ok(d), Ok(a)) = (pose_from(desired), pose_from(actual)) else {
            e.fill(f64::NAN);
            return;
        };
        let et = d.position - a.position;
        let er = (d.orientation * a.orientation.inverse()).scaled_axis();
        e[..3].copy_from_slice(et.as_slice());
        e[3..6].copy_from_slice(er.as_slice());
    }
}
