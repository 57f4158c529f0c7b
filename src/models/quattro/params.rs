//! The Quattro's parameters and leg signals, declared once for the plant FMU and the
//! controller FMUs.

use crate::cosim::interface::{IntParamRef, InterfaceBuilder, ParamRef, Parameters};
use crate::dynamics::quattro::{ElbowBranch, Quattro, QuattroParams};
use crate::models::ports::{declare, declare_array, starting_at, LegPorts, Quantity, Role, XYZ};

pub(super) const LEGS: usize = 4;
pub(super) const STATE: usize = 8;

pub(super) const ELBOW: &[(&str, &str)] = &[
    (
        "out",
        "elbow outside, y_p . x_a > 0 (the home configuration, arms at 30 deg)",
    ),
    ("in", "elbow folded inwards, y_p . x_a < 0"),
];

/// Handles of the robot parameters (doc/models.md §4 names).
pub struct QuattroRobotParams {
    base_radius: ParamRef,
    base_angle: [ParamRef; LEGS],
    arm_length: ParamRef,
    forearm_length: ParamRef,
    nacelle_h: ParamRef,
    nacelle_w: ParamRef,
    arm_mass: ParamRef,
    arm_inertia: ParamRef,
    forearm_mass: ParamRef,
    forearm_inertia: ParamRef,
    nacelle_mass: ParamRef,
    nacelle_inertia: ParamRef,
    payload_mass: ParamRef,
    g: ParamRef,
    armature: [ParamRef; LEGS],
    viscous: [ParamRef; LEGS],
    coulomb: [ParamRef; LEGS],
    friction_velocity: ParamRef,
    elbow: [IntParamRef; LEGS],
    serial_tol: ParamRef,
    parallel_tol: ParamRef,
}

impl QuattroRobotParams {
    /// Declares the robot parameters with the doc/models.md §4 defaults.
    pub fn declare(b: &mut InterfaceBuilder) -> Self {
        let d = QuattroParams::default();
        let len = |b: &mut InterfaceBuilder, name: &str, what: &str, v: f64| {
            b.real(name, what).unit("m").min(0.0).start(v).parameter()
        };
        let mass = |b: &mut InterfaceBuilder, name: &str, what: &str, v: f64| {
            b.real(name, what).unit("kg").min(0.0).start(v).parameter()
        };
        let inertia = |b: &mut InterfaceBuilder, name: &str, what: &str, v: f64| {
            b.real(name, what)
                .unit("kg.m2")
                .min(0.0)
                .start(v)
                .parameter()
        };
        let joint = |b: &mut InterfaceBuilder,
                     field: &str,
                     unit: &'static str,
                     what: &str,
                     v: &[f64; LEGS]| {
            let r: [ParamRef; LEGS] = std::array::from_fn(|i| {
                b.real(
                    format!("joint[{}].{field}", i + 1),
                    format!("{what} of actuator {}", i + 1),
                )
                .unit(unit)
                .min(0.0)
                .start(v[i])
                .parameter()
            });
            r
        };
        let base_radius = len(
            b,
            "base.radius",
            "radius Rb of the circle of actuator pivots P_i",
            d.base_radius,
        );
        let base_angle = std::array::from_fn(|i| {
            b.real(
                format!("base.angle[{}]", i + 1),
                format!(
                    "polar angle psi_{} of pivot P_{} = Rb (cos psi, sin psi, 0)",
                    i + 1,
                    i + 1
                ),
            )
            .angle()
            .start(d.base_angle[i])
            .parameter()
        });
        let arm_length = len(
            b,
            "arm.length",
            "arm length l (pivot to elbow)",
            d.arm_length,
        );
        let forearm_length = len(
            b,
            "forearm.length",
            "forearm (parallelogram) length L",
            d.forearm_length,
        );
        let nacelle_h = len(
            b,
            "nacelle.h",
            "distance h between the rotating nacelle joints along x_e",
            d.nacelle_h,
        );
        let nacelle_w = len(
            b,
            "nacelle.w",
            "lateral offset w of the nacelle joints, c_i = (0, s_i w, 0)",
            d.nacelle_w,
        );
        let arm_mass = mass(b, "arm.mass", "arm mass, centre at l/2", d.arm_mass);
        let arm_inertia = inertia(
            b,
            "arm.inertia",
            "arm inertia about its centre, about the actuator axis direction",
            d.arm_inertia,
        );
        let forearm_mass = mass(
            b,
            "forearm.mass",
            "forearm mass (both bars), centre at L/2",
            d.forearm_mass,
        );
        let forearm_inertia = inertia(
            b,
            "forearm.inertia",
            "transverse inertia of the forearm about its centre",
            d.forearm_inertia,
        );
        let nacelle_mass = mass(
            b,
            "nacelle.mass",
            "translating nacelle mass at t_e",
            d.nacelle_mass,
        );
        let nacelle_inertia = inertia(
            b,
            "nacelle.inertia",
            "inertia of the rotating nacelle parts about z (lumped eqs. 29-30, 49)",
            d.nacelle_inertia,
        );
        let payload_mass = mass(
            b,
            "payload.mass",
            "payload, a point mass at t_e",
            d.payload_mass,
        );
        let g = b
            .real(
                "g",
                "gravitational acceleration, along -z of the world frame",
            )
            .unit("m/s2")
            .min(0.0)
            .start(d.g)
            .parameter();
        let armature = joint(
            b,
            "armature",
            "kg.m2",
            "rotor inertia reflected",
            &d.armature,
        );
        let viscous = joint(
            b,
            "viscous",
            "N.m.s/rad",
            "viscous friction coefficient",
            &d.viscous,
        );
        let coulomb = joint(
            b,
            "coulomb",
            "N.m",
            "Coulomb friction torque, c tanh(qd / friction_velocity),",
            &d.coulomb,
        );
        let friction_velocity = b
            .real(
                "friction_velocity",
                "joint rate at which Coulomb friction reaches tanh(1) = 76 % of its value",
            )
            .unit("rad/s")
            .min(1e-12)
            .start(d.friction_velocity)
            .parameter();
        let elbow = std::array::from_fn(|i| {
            b.enumeration_parameter(
                &format!("leg[{}].elbow", i + 1),
                &format!("inverse kinematic branch of leg {}", i + 1),
                "ElbowBranch",
                ELBOW,
                1,
            )
        });
        let serial_tol = b
            .real(
                "singularity.serial_tol",
                "a leg is singular (the parallel-manipulator paper, eq. 38, fmi2Discard) when |y_p . x_a| falls below this",
            )
            .unit("1")
            .min(0.0)
            .max(1.0)
            .start(d.serial_singularity_tol)
            .parameter();
        let parallel_tol = b
            .real(
                "singularity.parallel_tol",
                "the mechanism is singular (fmi2Discard) when |det| of the leg direction matrix falls below this",
            )
            .unit("1")
            .min(0.0)
            .max(1.0)
            .start(d.parallel_singularity_tol)
            .parameter();
        QuattroRobotParams {
            base_radius,
            base_angle,
            arm_length,
            forearm_length,
            nacelle_h,
            nacelle_w,
            arm_mass,
            arm_inertia,
            forearm_mass,
            forearm_inertia,
            nacelle_mass,
            nacelle_inertia,
            payload_mass,
            g,
            armature,
            viscous,
            coulomb,
            friction_velocity,
            elbow,
            serial_tol,
            parallel_tol,
        }
    }

    /// The parameter values as the dynamics expects them.
    pub fn values(&self, p: &Parameters) -> Result<QuattroParams, String> {
        let mut branch = [ElbowBranch::Out; LEGS];
        for (i, b) in branch.iter_mut().enumerate() {
            *b = match p.int(self.elbow[i]) {
                1 => ElbowBranch::Out,
                2 => ElbowBranch::In,
                v => {
                    return Err(format!(
                        "leg[{}].elbow = {v} must be 1 (out) or 2 (in)",
                        i + 1
                    ))
                }
            };
        }
        Ok(QuattroParams {
            base_radius: p.real(self.base_radius),
            base_angle: p.reals(&self.base_angle),
            arm_length: p.real(self.arm_length),
            forearm_length: p.real(self.forearm_length),
            nacelle_h: p.real(self.nacelle_h),
            nacelle_w: p.real(self.nacelle_w),
            arm_mass: p.real(self.arm_mass),
            arm_inertia: p.real(self.arm_inertia),
            forearm_mass: p.real(self.forearm_mass),
            forearm_inertia: p.real(self.forearm_inertia),
            nacelle_mass: p.real(self.nacelle_mass),
            nacelle_inertia: p.real(self.nacelle_inertia),
            payload_mass: p.real(self.payload_mass),
            g: p.real(self.g),
            armature: p.reals(&self.armature),
            viscous: p.reals(&self.viscous),
            coulomb: p.reals(&self.coulomb),
            friction_velocity: p.real(self.friction_velocity),
            // The stops are the robot FMU's own parameters (`QuattroLayout`); the controllers'
            // models act inside the arm range and have none.
            stop_lower: QuattroParams::default().stop_lower,
            stop_upper: QuattroParams::default().stop_upper,
            stop_stiffness: 0.0,
            stop_damping: 0.0,
            branch,
            serial_singularity_tol: p.real(self.serial_tol),
            parallel_singularity_tol: p.real(self.parallel_tol),
        })
    }

    /// Builds the model, refusing illegal values with name, value and rule.
    pub fn build(&self, p: &Parameters) -> Result<Quattro, String> {
        Quattro::new(self.values(p)?).map_err(|e| e.to_string())
    }
}

/// Declares the leg sensor signals `q[i]`, `qd[i]`, `forearm[i].x[1..3]`,
/// `forearm[i].xd[1..3]` (outputs of the robot, inputs of the sensor-based controller).
pub fn declare_leg_signals<'a>(
    b: &mut InterfaceBuilder,
    role: Role<'a>,
    home: Option<&'a [f64]>,
) -> LegPorts<LEGS> {
    let q = std::array::from_fn(|i| {
        declare(
            b,
            format!("q[{}]", i + 1),
            format!(
                "angle q_{} of actuated arm {} (0 horizontal, positive down)",
                i + 1,
                i + 1
            ),
            Quantity::Angle,
            starting_at(role, home, i),
        )
    });
    let qd = std::array::from_fn(|i| {
        declare(
            b,
            format!("qd[{}]", i + 1),
            format!("rate of arm {}", i + 1),
            Quantity::AngularVelocity,
            starting_at(role, home, LEGS + i),
        )
    });
    let x = std::array::from_fn(|i| {
        declare_array(
            b,
            &format!("forearm[{}].x", i + 1),
            &format!(
                "unit direction x_a{} of forearm {} (elbow to nacelle, world),",
                i + 1,
                i + 1
            ),
            XYZ,
            Quantity::Dimensionless,
            starting_at(role, home, 2 * LEGS + 3 * i),
        )
    });
    let xd = std::array::from_fn(|i| {
        declare_array(
            b,
            &format!("forearm[{}].xd", i + 1),
            &format!(
                "rate of the direction of forearm {} (the parallel-manipulator paper, eq. 39),",
                i + 1
            ),
            XYZ,
            Quantity::PerSecond,
            starting_at(role, home, 5 * LEGS + 3 * i),
        )
    });
    (q, qd, x, xd)
}
