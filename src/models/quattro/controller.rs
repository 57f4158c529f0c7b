//! The Quattro as the generic Cartesian controllers see it
//! (`crate::models::parallel_control`).

use super::params::{QuattroRobotParams, LEGS, LEG_SIGNALS};
use super::plant::sketch_quattro;
use crate::cosim::interface::{InputRef, InterfaceBuilder, OutputRef, Parameters};
use crate::cosim::Sketch;
use crate::dynamics::quattro::{
    LegMeasurements, Pose, Quattro, QuattroParams, QuattroWorkspace, Twist,
};
use crate::models::parallel_control::CartesianRobot;
use crate::models::ports::{
    declare, declare_array, declare_leg_signals, input_at, inputs, HomeSignals, Port, Quantity,
    Role, XYZ,
};
use nalgebra::Vector3;

/// Home signals of the default Quattro (start values of the controllers' inputs).
static HOME_SIGNALS: std::sync::LazyLock<HomeSignals> = std::sync::LazyLock::new(|| {
    let mut legs = vec![0.0; 8 * LEGS];
    let mut pose = vec![0.0; 4];
    if let Ok(m) = Quattro::new(QuattroParams::default()) {
        let mut ws = m.workspace();
        let home = m.home_pose();
        write4(&home.t, home.theta, &mut pose);
        if m.velocity_kinematics(&mut ws, &home, &Twist::ZERO).is_ok() {
            for i in 0..LEGS {
                let l = ws.leg(i);
                legs[i] = l.q;
                legs[2 * LEGS + 3 * i..2 * LEGS + 3 * i + 3]
                    .copy_from_slice(l.forearm_dir.as_slice());
            }
        }
    }
    HomeSignals {
        reference: pose.clone(),
        pose,
        legs,
    }
});

/// The Quattro as the generic controllers see it (`crate::models::parallel_control`).
pub struct QuattroController {
    model: Quattro,
    ws: QuattroWorkspace,
}

fn pose_from(s: &[f64]) -> Pose {
    Pose {
        t: Vector3::new(s[0], s[1], s[2]),
        theta: s[3],
    }
}

fn twist_from(s: &[f64]) -> Twist {
    Twist {
        v: Vector3::new(s[0], s[1], s[2]),
        wz: s[3],
    }
}

fn write4(v: &Vector3<f64>, a: f64, out: &mut [f64]) {
    out[..3].copy_from_slice(v.as_slice());
    out[3] = a;
}

impl CartesianRobot for QuattroController {
    const DOF: usize = 4;
    const POSE_LEN: usize = 4;
    type Handles = QuattroRobotParams;

    fn declare_params(b: &mut InterfaceBuilder) -> QuattroRobotParams {
        QuattroRobotParams::declare(b)
    }

    fn build(h: &QuattroRobotParams, p: &Parameters) -> Result<Self, String> {
        let model = h.build(p)?;
        let ws = model.workspace();
        Ok(QuattroController { model, ws })
    }

    fn declare_pose(b: &mut InterfaceBuilder, prefix: &str, role: Role) -> Vec<Port> {
        let home = &HOME_SIGNALS.pose;
        let mut v = declare_array(
            b,
            &format!("{prefix}.p"),
            "nacelle point t_e (world)",
            XYZ,
            Quantity::Length,
            input_at(role, home),
        )
        .to_vec();
        v.push(declare(
            b,
            format!("{prefix}.theta"),
            "nacelle yaw".into(),
            Quantity::Angle,
            role,
        ));
        v
    }

    fn declare_twist(b: &mut InterfaceBuilder, prefix: &str, rate: bool, role: Role) -> Vec<Port> {
        let (lin, ang, what) = if rate {
            (
                Quantity::Acceleration,
                Quantity::AngularAcceleration,
                "rate of the nacelle",
            )
        } else {
            (Quantity::Velocity, Quantity::AngularVelocity, "nacelle")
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
        v.push(declare(
            b,
            format!("{prefix}.wz"),
            format!("{what} yaw rate"),
            ang,
            role,
        ));
        v
    }

    fn declare_reference(b: &mut InterfaceBuilder) -> [Vec<InputRef>; 3] {
        let home = &HOME_SIGNALS.reference;
        let mut out: [Vec<InputRef>; 3] = Default::default();
        let names = [
            ("p", "theta", ""),
            ("pd", "thetad", "rate of the "),
            ("pdd", "thetadd", "second rate of the "),
        ];
        let mut q = (Quantity::Length, Quantity::Angle);
        for (k, (p, th, what)) in names.iter().enumerate() {
            // The coordinates start at home, their rates at rest.
            let (i, j) = if k == 0 {
                (Role::InputAt(home), Role::InputAt(&home[3..]))
            } else {
                (Role::Input, Role::Input)
            };
            out[k] = inputs(declare_array(
                b,
                &format!("ref.{p}"),
                &format!("{what}desired nacelle point"),
                XYZ,
                q.0,
                i,
            ))
            .to_vec();
            out[k].push(
                declare(
                    b,
                    format!("ref.{th}"),
                    format!("{what}desired nacelle yaw"),
                    q.1,
                    j,
                )
                .input(),
            );
            q = (q.0.rate(), q.1.rate());
        }
        out
    }

    fn declare_leg_inputs(b: &mut InterfaceBuilder) -> Vec<InputRef> {
        let (q, qd, x, xd) =
            declare_leg_signals(b, &LEG_SIGNALS, Role::Input, Some(&HOME_SIGNALS.legs));
        q.iter()
            .chain(&qd)
            .chain(x.iter().flatten())
            .chain(xd.iter().flatten())
            .map(|p| p.input())
            .collect()
    }

    fn declare_actuators(b: &mut InterfaceBuilder, inputs: &[InputRef]) -> Vec<OutputRef> {
        (1..=LEGS)
            .map(|i| {
                b.real(
                    format!("tau[{i}]"),
                    format!("torque command for actuator {i} (positive turns the arm down)"),
                )
                .unit("N.m")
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
        let tau = self
            .model
            .inverse_dynamics(
                &mut self.ws,
                &pose_from(pose),
                &twist_from(twist),
                &twist_from(acc),
            )
            .map_err(|e| e.to_string())?;
        out.copy_from_slice(&tau);
        Ok(())
    }

    fn sketch(&mut self) -> Sketch {
        let home = self.model.home_pose();
        sketch_quattro(&self.model, &mut self.ws, &home, &Twist::ZERO)
    }

    fn estimate(
        &mut self,
        legs: &[f64],
        pose: &mut [f64],
        twist: &mut [f64],
    ) -> Result<(), String> {
        let vec = |base: usize, i: usize| {
            Vector3::new(
                legs[base + 3 * i],
                legs[base + 3 * i + 1],
                legs[base + 3 * i + 2],
            )
        };
        let meas = LegMeasurements {
            q: std::array::from_fn(|i| legs[i]),
            qd: std::array::from_fn(|i| legs[LEGS + i]),
            forearm_dir: std::array::from_fn(|i| vec(2 * LEGS, i)),
            forearm_dir_rate: std::array::from_fn(|i| vec(5 * LEGS, i)),
        };
        // the parallel-manipulator paper, eq. (56) and its time derivative, linear least squares.
        let est = self
            .model
            .estimate_state(&meas)
            .map_err(|e| e.to_string())?;
        write4(&est.pose.t, est.pose.theta, pose);
        write4(&est.twist.v, est.twist.wz, twist);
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
        pose.copy_from_slice(r);
        twist.copy_from_slice(rd);
        acc.copy_from_slice(rdd);
    }

    fn pose_error(desired: &[f64], actual: &[f64], e: &mut [f64]) {
        for k in 0..3 {
            e[k] = desired[k] - actual[k];
        }
        // Yaw difference wrapped to [−π, π).
        let pi = std::f64::consts::PI;
        e[3] = (desired[3] - actual[3] + pi).rem_euclid(2.0 * pi) - pi;
    }
}
