//! The Gough–Stewart platform as the generic Cartesian controllers see it
//! (`crate::models::parallel_control`).

use super::params::{GsRobotParams, LEG_SIGNALS};
use super::plant::sketch_platform;
use crate::cosim::interface::{InputRef, InterfaceBuilder, OutputRef, Parameters};
use crate::cosim::Sketch;
use crate::dynamics::gough_stewart::{
    home_pose, rpy_motion, GoughStewart, GsWorkspace, Pose, Twist, LEGS,
};
use crate::dynamics::spatial::{cst, Real};
use crate::models::parallel_control::{
    CartesianRobot, Family, PerScalar, Scalar, Signal, WireFormat,
};
use crate::models::ports::{declare_leg_signals, HomeSignals, Quantity, Role, RPY, WXYZ, XYZ};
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
    /// A workspace in f64 and one in dual numbers (exact directional derivatives).
    ws: PerScalar<GsWorkspaceOf>,
}

/// [`GsWorkspace`] as a [`Family`].
struct GsWorkspaceOf;
impl Family for GsWorkspaceOf {
    type Of<T: Real> = GsWorkspace<T>;
}

/// The check is on the values; the normalisation differentiates exactly.
fn pose_from<T: Scalar>(s: &[T]) -> Result<Pose<T>, String> {
    let n = nalgebra::Quaternion::new(s[3].re(), s[4].re(), s[5].re(), s[6].re()).norm();
    if !(n.is_finite() && n > 0.5) {
        return Err(format!(
            "pose.quat has norm {n}: it must be a unit quaternion (w, x, y, z)"
        ));
    }
    let q = nalgebra::Quaternion::new(s[3], s[4], s[5], s[6]);
    Ok(Pose::new(
        Vector3::new(s[0], s[1], s[2]),
        nalgebra::UnitQuaternion::new_normalize(q),
    ))
}

fn write_pose<T: Real>(pose: &Pose<T>, out: &mut [T]) {
    let mut q = *pose.orientation.quaternion();
    if q.w < T::zero() {
        q = -q;
    }
    out[..3].copy_from_slice(pose.position.as_slice());
    out[3..7].copy_from_slice(&[q.w, q.i, q.j, q.k]);
}

fn twist_from<T: Real>(s: &[T]) -> Twist<T> {
    Twist::new(
        Vector3::new(s[0], s[1], s[2]),
        Vector3::new(s[3], s[4], s[5]),
    )
}

fn write_twist<T: Real>(t: &Twist<T>, out: &mut [T]) {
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
            ws: PerScalar {
                f64: GsWorkspace::new(),
                dual: GsWorkspace::default(),
            },
        })
    }

    const WIRE: WireFormat = WireFormat {
        body: "platform",
        position: "platform position (world)",
        reference_position: "platform position",
        orientation: (
            Signal {
                name: "quat",
                what: "orientation quaternion (platform to world)",
                labels: &WXYZ,
            },
            Quantity::Dimensionless,
        ),
        angular: Signal {
            name: "w",
            what: "angular velocity (world)",
            labels: &XYZ,
        },
        reference: Signal {
            name: "rpy",
            what: "orientation, R = Rz(yaw) Ry(pitch) Rx(roll):",
            labels: &RPY,
        },
    };

    fn home() -> &'static HomeSignals {
        &HOME_SIGNALS
    }

    fn declare_leg_inputs(b: &mut InterfaceBuilder) -> Vec<InputRef> {
        let (q, qd, u, ud) = declare_leg_signals(
            b,
            &LEG_SIGNALS,
            (Role::Input, Role::Input),
            Some(&HOME_SIGNALS.legs),
        );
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

    fn inverse_dynamics<T: Scalar>(
        &mut self,
        pose: &[T],
        twist: &[T],
        acc: &[T],
        out: &mut [T],
    ) -> Result<(), String> {
        let f = self
            .model
            .inverse_dynamics(
                T::ws(&mut self.ws),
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

    fn estimate<T: Scalar>(
        &mut self,
        legs: &[T],
        pose: &mut [T],
        twist: &mut [T],
    ) -> Result<(), String> {
        let q: [T; LEGS] = std::array::from_fn(|i| legs[i]);
        let qd: [T; LEGS] = std::array::from_fn(|i| legs[LEGS + i]);
        let vec = |base: usize, i: usize| {
            Vector3::new(
                legs[base + 3 * i],
                legs[base + 3 * i + 1],
                legs[base + 3 * i + 2],
            )
        };
        let u: [Vector3<T>; LEGS] = std::array::from_fn(|i| vec(2 * LEGS, i));
        let ud: [Vector3<T>; LEGS] = std::array::from_fn(|i| vec(5 * LEGS, i));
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

    fn reference<T: Scalar>(
        r: &[T],
        rd: &[T],
        rdd: &[T],
        pose: &mut [T],
        twist: &mut [T],
        acc: &mut [T],
    ) {
        let v = |s: &[T], k: usize| Vector3::new(s[k], s[k + 1], s[k + 2]);
        let (q, w, wd) = rpy_motion(&v(r, 3), &v(rd, 3), &v(rdd, 3));
        write_pose(&Pose::new(v(r, 0), q), pose);
        write_twist(&Twist::new(v(rd, 0), w), twist);
        write_twist(&Twist::new(v(rdd, 0), wd), acc);
    }

    const DUAL_ESTIMATE: bool = true;
    const ANGULAR_ACCELERATION_FROM: &'static [&'static [usize]] = &[&[0, 1], &[0, 1], &[0, 2]];

    /// The position difference and the rotation vector of `R_d Rᵀ` ([`Scalar::rotation_vector`]).
    fn pose_error<T: Scalar>(desired: &[T], actual: &[T], e: &mut [T]) {
        // Both come from write_pose/pose_from, so they are unit quaternions (or the
        // measurement was refused before).
        let (Ok(d), Ok(a)) = (pose_from(desired), pose_from(actual)) else {
            e.fill(cst(f64::NAN));
            return;
        };
        let et = d.position - a.position;
        let er = T::rotation_vector(&(d.orientation * a.orientation.inverse()));
        e[..3].copy_from_slice(et.as_slice());
        e[3..6].copy_from_slice(er.as_slice());
    }
}
