//! The Quattro as the generic Cartesian controllers see it
//! (`crate::models::parallel_control`).

use super::params::{QuattroRobotParams, LEGS, LEG_SIGNALS};
use super::plant::sketch_quattro;
use crate::cosim::interface::{InputRef, InterfaceBuilder, OutputRef, Parameters};
use crate::cosim::Sketch;
use crate::dynamics::quattro::{
    LegMeasurements, Pose, Quattro, QuattroParams, QuattroWorkspace, Twist,
};
use crate::dynamics::spatial::Real;
use crate::models::parallel_control::{
    CartesianRobot, Family, PerScalar, Scalar, Signal, WireFormat,
};
use crate::models::ports::{declare_leg_signals, HomeSignals, Quantity, Role};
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
    /// A workspace in f64 and one in dual numbers (exact directional derivatives).
    ws: PerScalar<QuattroWorkspaceOf>,
}

/// [`QuattroWorkspace`] as a [`Family`].
struct QuattroWorkspaceOf;
impl Family for QuattroWorkspaceOf {
    type Of<T: Real> = QuattroWorkspace<T>;
}

fn pose_from<T: Real>(s: &[T]) -> Pose<T> {
    Pose {
        t: Vector3::new(s[0], s[1], s[2]),
        theta: s[3],
    }
}

fn twist_from<T: Real>(s: &[T]) -> Twist<T> {
    Twist {
        v: Vector3::new(s[0], s[1], s[2]),
        wz: s[3],
    }
}

fn write4<T: Real>(v: &Vector3<T>, a: T, out: &mut [T]) {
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
        Ok(QuattroController {
            model,
            ws: PerScalar {
                f64: ws,
                dual: QuattroWorkspace::default(),
            },
        })
    }

    const WIRE: WireFormat = WireFormat {
        body: "nacelle",
        position: "nacelle point t_e (world)",
        reference_position: "nacelle point",
        orientation: (
            Signal {
                name: "theta",
                what: "yaw",
                labels: &[],
            },
            Quantity::Angle,
        ),
        angular: Signal {
            name: "wz",
            what: "yaw rate",
            labels: &[],
        },
        reference: Signal {
            name: "theta",
            what: "yaw",
            labels: &[],
        },
    };

    fn home() -> &'static HomeSignals {
        &HOME_SIGNALS
    }

    fn declare_leg_inputs(b: &mut InterfaceBuilder) -> Vec<InputRef> {
        let (q, qd, x, xd) = declare_leg_signals(
            b,
            &LEG_SIGNALS,
            (Role::Input, Role::Input),
            Some(&HOME_SIGNALS.legs),
        );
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

    fn inverse_dynamics<T: Scalar>(
        &mut self,
        pose: &[T],
        twist: &[T],
        acc: &[T],
        out: &mut [T],
    ) -> Result<(), String> {
        let tau = self
            .model
            .inverse_dynamics(
                T::ws(&mut self.ws),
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
        sketch_quattro(&self.model, &mut self.ws.f64, &home, &Twist::ZERO)
    }

    fn estimate<T: Scalar>(
        &mut self,
        legs: &[T],
        pose: &mut [T],
        twist: &mut [T],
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

    fn reference<T: Scalar>(
        r: &[T],
        rd: &[T],
        rdd: &[T],
        pose: &mut [T],
        twist: &mut [T],
        acc: &mut [T],
    ) {
        pose.copy_from_slice(r);
        twist.copy_from_slice(rd);
        acc.copy_from_slice(rdd);
    }

    const DUAL_ESTIMATE: bool = true;
    const ANGULAR_ACCELERATION_FROM: &'static [&'static [usize]] = &[&[0]];

    /// The position difference and the yaw difference wrapped to [−π, π)
    /// ([`Scalar::wrap_angle`]).
    fn pose_error<T: Scalar>(desired: &[T], actual: &[T], e: &mut [T]) {
        for k in 0..3 {
            e[k] = desired[k] - actual[k];
        }
        e[3] = T::wrap_angle(desired[3] - actual[3]);
    }
}
