//! The Gough–Stewart platform's parameters and leg signals, declared once for the plant FMU
//! and the controller FMUs.

use crate::cosim::interface::{InterfaceBuilder, Parameters};
use crate::cosim::param_table::kind::{angle, inertia, length, mass};
use crate::cosim::param_table::ParamTable;
use crate::dynamics::gough_stewart::{GoughStewart, GoughStewartParams, LEGS};
use crate::models::ports::{gravity, LegSignals, Quantity};

/// The robot parameters (doc/models.md §3 names), each declared once from the field of
/// [`GoughStewartParams`] that holds it.
pub struct GsRobotParams(ParamTable<GoughStewartParams>);

const INERTIA: [&str; 6] = ["xx", "yy", "zz", "xy", "xz", "yz"];

impl GsRobotParams {
    /// Declares the robot parameters with the doc/models.md §3 defaults.
    pub fn declare(b: &mut InterfaceBuilder) -> Self {
        let mut t = ParamTable::<GoughStewartParams>::new();
        t.real(
            b,
            "base.radius",
            "radius Rb of the circle of base joints A_i",
            length,
            |p| &mut p.base_radius,
        );
        t.real(
            b,
            "platform.radius",
            "radius Rp of the circle of platform joints B_i (platform frame)",
            length,
            |p| &mut p.platform_radius,
        );
        t.array(
            b,
            "base.angle[{}]",
            |i| {
                format!(
                    "polar angle a_{0} of base joint A_{0} = Rb (cos a, sin a, 0)",
                    i + 1
                )
            },
            |d, _| angle(d),
            |p| &mut p.base_angles,
        );
        t.array(
            b,
            "platform.angle[{}]",
            |i| {
                format!(
                    "polar angle b_{0} of platform joint B_{0} = Rp (cos b, sin b, 0)",
                    i + 1
                )
            },
            |d, _| angle(d),
            |p| &mut p.platform_angles,
        );
        t.real(
            b,
            "platform.mass",
            "platform mass, centre of mass at the platform frame origin",
            mass,
            |p| &mut p.platform_mass,
        );
        t.array(
            b,
            "platform.inertia[{}]",
            |k| {
                format!(
                    "platform inertia I{} about its centre of mass, platform axes",
                    INERTIA[k]
                )
            },
            // The products of inertia may be negative, the moments not.
            |d, k| if k < 3 { inertia(d) } else { d.unit("kg.m2") },
            |p| &mut p.platform_inertia,
        );
        t.real(
            b,
            "leg.lower.mass",
            "mass m_b of the lower (cylinder) body of each leg",
            mass,
            |p| &mut p.lower_mass,
        );
        t.real(
            b,
            "leg.lower.com",
            "l_b: centre of the lower body at A_i + l_b u_i (the parallel-manipulator paper, eq. 2)",
            length,
            |p| &mut p.lower_com,
        );
        t.real(
            b,
            "leg.lower.inertia",
            "transverse inertia of the lower body about its centre (no spin inertia, eq. 9)",
            inertia,
            |p| &mut p.lower_inertia,
        );
        t.real(
            b,
            "leg.upper.mass",
            "mass m_h of the upper (rod) body of each leg",
            mass,
            |p| &mut p.upper_mass,
        );
        t.real(
            b,
            "leg.upper.com",
            "l_h: centre of the upper body at B_i - l_h u_i (the parallel-manipulator paper, eq. 3)",
            length,
            |p| &mut p.upper_com,
        );
        t.real(
            b,
            "leg.upper.inertia",
            "transverse inertia of the upper body about its centre (no spin inertia, eq. 9)",
            inertia,
            |p| &mut p.upper_inertia,
        );
        t.real(
            b,
            "leg.q_min",
            "shortest leg length (stroke): the robot's lower stop sits here",
            length,
            |p| &mut p.q_min,
        );
        t.real(
            b,
            "leg.q_max",
            "longest leg length (stroke): the robot's upper stop sits here",
            length,
            |p| &mut p.q_max,
        );
        gravity(&mut t, b, |p| &mut p.g);
        t.array(
            b,
            "joint[{}].viscous",
            |i| {
                format!(
                    "viscous friction of prismatic actuator {} (force -c qd along the leg)",
                    i + 1
                )
            },
            |d, _| d.unit("N.s/m").min(0.0),
            |p| &mut p.viscous,
        );
        t.array(
            b,
            "joint[{}].coulomb",
            |i| {
                format!(
                    "Coulomb friction of prismatic actuator {}, c tanh(qd / friction_velocity)",
                    i + 1
                )
            },
            |d, _| d.unit("N").min(0.0),
            |p| &mut p.coulomb,
        );
        t.real(
            b,
            "friction_velocity",
            "leg rate at which Coulomb friction reaches tanh(1) = 76 % of its value",
            |d| d.unit("m/s").min(1e-12),
            |p| &mut p.friction_velocity,
        );
        t.real(
            b,
            "condition_limit",
            "largest Frobenius condition number of the inverse kinematic Jacobian; beyond it \
             the pose counts as singular (fmi2Discard); 13.9 at home",
            |d| d.unit("1").min(1.0),
            |p| &mut p.condition_limit,
        );
        GsRobotParams(t)
    }

    /// The parameter values as the dynamics expects them.
    pub fn values(&self, p: &Parameters) -> GoughStewartParams {
        GoughStewartParams {
            // The stops are the robot FMU's own parameters (`GsLayout`); the controllers'
            // models act inside the stroke and have none.
            stop_stiffness: 0.0,
            stop_damping: 0.0,
            joint_stop_stiffness: 0.0,
            joint_stop_damping: 0.0,
            ..self.0.values(p)
        }
    }

    /// Builds the model, refusing illegal values with name, value and rule.
    pub fn build(&self, p: &Parameters) -> Result<GoughStewart, String> {
        GoughStewart::new(self.values(p)).map_err(|e| e.to_string())
    }
}

/// The leg sensor signals `leg[i].q`, `leg[i].qd`, `leg[i].u[1..3]`, `leg[i].ud[1..3]`
/// (outputs of the robot, inputs of the sensor-based controller).
pub const LEG_SIGNALS: LegSignals<LEGS> = LegSignals {
    q: (
        "leg[{}].q",
        "length q_{} of leg {} (A_i to B_i)",
        Quantity::Length,
    ),
    qd: (
        "leg[{}].qd",
        "rate of leg length {} (the parallel-manipulator paper, eq. 16)",
        Quantity::Velocity,
    ),
    direction: (
        "leg[{}].u",
        "unit direction u_{} of leg {} (A_i to B_i, world),",
    ),
    direction_rate: (
        "leg[{}].ud",
        "rate of the direction of leg {} (the parallel-manipulator paper, eq. 17),",
    ),
};
