//! The Quattro's parameters and leg signals, declared once for the plant FMU and the
//! controller FMUs.

use crate::cosim::interface::{IntParamRef, InterfaceBuilder, Parameters, RealDecl};
use crate::cosim::param_table::kind::{angle, inertia, mass};
use crate::cosim::param_table::ParamTable;
use crate::dynamics::quattro::{ElbowBranch, Quattro, QuattroParams};
use crate::models::ports::{gravity, LegSignals, Quantity};

pub(super) const LEGS: usize = 4;
pub(super) const STATE: usize = 8;

pub(super) const ELBOW: &[(&str, &str)] = &[
    (
        "out",
        "elbow outside, y_p . x_a > 0 (the home configuration, arms at 30 deg)",
    ),
    ("in", "elbow folded inwards, y_p . x_a < 0"),
];

/// The robot parameters (doc/models.md §4 names), each declared once from the field of
/// [`QuattroParams`] that holds it, and the elbow branches.
pub struct QuattroRobotParams {
    table: ParamTable<QuattroParams>,
    elbow: [IntParamRef; LEGS],
}

/// m, not negative.
fn size(d: RealDecl<'_>) -> RealDecl<'_> {
    d.unit("m").min(0.0)
}

impl QuattroRobotParams {
    /// Declares the robot parameters with the doc/models.md §4 defaults.
    pub fn declare(b: &mut InterfaceBuilder) -> Self {
        let mut t = ParamTable::<QuattroParams>::new();
        t.real(
            b,
            "base.radius",
            "radius Rb of the circle of actuator pivots P_i",
            size,
            |p| &mut p.base_radius,
        );
        t.array(
            b,
            "base.angle[{}]",
            |i| {
                format!(
                    "polar angle psi_{0} of pivot P_{0} = Rb (cos psi, sin psi, 0)",
                    i + 1
                )
            },
            |d, _| angle(d),
            |p| &mut p.base_angle,
        );
        t.real(
            b,
            "arm.length",
            "arm length l (pivot to elbow)",
            size,
            |p| &mut p.arm_length,
        );
        t.real(
            b,
            "forearm.length",
            "forearm (parallelogram) length L",
            size,
            |p| &mut p.forearm_length,
        );
        t.real(
            b,
            "nacelle.h",
            "distance h between the rotating nacelle joints along x_e",
            size,
            |p| &mut p.nacelle_h,
        );
        t.real(
            b,
            "nacelle.w",
            "lateral offset w of the nacelle joints, c_i = (0, s_i w, 0)",
            size,
            |p| &mut p.nacelle_w,
        );
        t.real(b, "arm.mass", "arm mass, centre at l/2", mass, |p| {
            &mut p.arm_mass
        });
        t.real(
            b,
            "arm.inertia",
            "arm inertia about its centre, about the actuator axis direction",
            inertia,
            |p| &mut p.arm_inertia,
        );
        t.real(
            b,
            "forearm.mass",
            "forearm mass (both bars), centre at L/2",
            mass,
            |p| &mut p.forearm_mass,
        );
        t.real(
            b,
            "forearm.inertia",
            "transverse inertia of the forearm about its centre",
            inertia,
            |p| &mut p.forearm_inertia,
        );
        t.real(
            b,
            "nacelle.mass",
            "translating nacelle mass at t_e",
            mass,
            |p| &mut p.nacelle_mass,
        );
        t.real(
            b,
            "nacelle.inertia",
            "inertia of the rotating nacelle parts about z (lumped eqs. 29-30, 49)",
            inertia,
            |p| &mut p.nacelle_inertia,
        );
        t.real(
            b,
            "payload.mass",
            "payload, a point mass at t_e",
            mass,
            |p| &mut p.payload_mass,
        );
        gravity(&mut t, b, |p| &mut p.g);
        t.array(
            b,
            "joint[{}].armature",
            |i| format!("rotor inertia reflected of actuator {}", i + 1),
            |d, _| d.unit("kg.m2").min(0.0),
            |p| &mut p.armature,
        );
        t.array(
            b,
            "joint[{}].viscous",
            |i| format!("viscous friction coefficient of actuator {}", i + 1),
            |d, _| d.unit("N.m.s/rad").min(0.0),
            |p| &mut p.viscous,
        );
        t.array(
            b,
            "joint[{}].coulomb",
            |i| {
                format!(
                    "Coulomb friction torque, c tanh(qd / friction_velocity), of actuator {}",
                    i + 1
                )
            },
            |d, _| d.unit("N.m").min(0.0),
            |p| &mut p.coulomb,
        );
        t.real(
            b,
            "friction_velocity",
            "joint rate at which Coulomb friction reaches tanh(1) = 76 % of its value",
            |d| d.unit("rad/s").min(1e-12),
            |p| &mut p.friction_velocity,
        );
        let elbow = std::array::from_fn(|i| {
            b.enumeration_parameter(
                &format!("leg[{}].elbow", i + 1),
                &format!("inverse kinematic branch of leg {}", i + 1),
                "ElbowBranch",
                ELBOW,
                1,
            )
        });
        t.real(
            b,
            "singularity.serial_tol",
            "a leg is singular (the parallel-manipulator paper, eq. 38, fmi2Discard) when |y_p . x_a| falls below this",
            |d| d.unit("1").min(0.0).max(1.0),
            |p| &mut p.serial_singularity_tol,
        );
        t.real(
            b,
            "singularity.parallel_tol",
            "the mechanism is singular (fmi2Discard) when |det| of the leg direction matrix falls below this",
            |d| d.unit("1").min(0.0).max(1.0),
            |p| &mut p.parallel_singularity_tol,
        );
        QuattroRobotParams { table: t, elbow }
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
            // The stops are the robot FMU's own parameters (`QuattroLayout`); the controllers'
            // models act inside the arm range and have none.
            stop_stiffness: 0.0,
            stop_damping: 0.0,
            branch,
            ..self.table.values(p)
        })
    }

    /// Builds the model, refusing illegal values with name, value and rule.
    pub fn build(&self, p: &Parameters) -> Result<Quattro, String> {
        Quattro::new(self.values(p)?).map_err(|e| e.to_string())
    }
}

/// The leg sensor signals `q[i]`, `qd[i]`, `forearm[i].x[1..3]`, `forearm[i].xd[1..3]`
/// (outputs of the robot, inputs of the sensor-based controller).
pub const LEG_SIGNALS: LegSignals<LEGS> = LegSignals {
    q: (
        "q[{}]",
        "angle q_{} of actuated arm {} (0 horizontal, positive down)",
        Quantity::Angle,
    ),
    qd: ("qd[{}]", "rate of arm {}", Quantity::AngularVelocity),
    direction: (
        "forearm[{}].x",
        "unit direction x_a{} of forearm {} (elbow to nacelle, world),",
    ),
    direction_rate: (
        "forearm[{}].xd",
        "rate of the direction of forearm {} (the parallel-manipulator paper, eq. 39),",
    ),
};
