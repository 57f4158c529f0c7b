//! The Gough–Stewart platform's parameters and leg signals, declared once for the plant FMU
//! and the controller FMUs.

use crate::cosim::interface::{InterfaceBuilder, ParamRef, Parameters};
use crate::dynamics::gough_stewart::{GoughStewart, GoughStewartParams, LEGS};
use crate::models::ports::{declare, declare_array, starting_at, LegPorts, Quantity, Role, XYZ};

/// Handles of the robot parameters (doc/models.md §3 names).
pub struct GsRobotParams {
    base_radius: ParamRef,
    platform_radius: ParamRef,
    base_angle: [ParamRef; LEGS],
    platform_angle: [ParamRef; LEGS],
    platform_mass: ParamRef,
    platform_inertia: [ParamRef; 6],
    lower_mass: ParamRef,
    lower_com: ParamRef,
    lower_inertia: ParamRef,
    upper_mass: ParamRef,
    upper_com: ParamRef,
    upper_inertia: ParamRef,
    q_min: ParamRef,
    q_max: ParamRef,
    g: ParamRef,
    viscous: [ParamRef; LEGS],
    coulomb: [ParamRef; LEGS],
    friction_velocity: ParamRef,
    condition_limit: ParamRef,
}

const INERTIA: [&str; 6] = ["xx", "yy", "zz", "xy", "xz", "yz"];

impl GsRobotParams {
    /// Declares the robot parameters with the doc/models.md §3 defaults.
    pub fn declare(b: &mut InterfaceBuilder) -> Self {
        let d = GoughStewartParams::default();
        let len = |b: &mut InterfaceBuilder, name: &str, what: &str, v: f64| {
            b.real(name, what).unit("m").start(v).parameter()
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
        let base_radius = len(
            b,
            "base.radius",
            "radius Rb of the circle of base joints A_i",
            d.base_radius,
        );
        let platform_radius = len(
            b,
            "platform.radius",
            "radius Rp of the circle of platform joints B_i (platform frame)",
            d.platform_radius,
        );
        let base_angle = std::array::from_fn(|i| {
            b.real(
                format!("base.angle[{}]", i + 1),
                format!(
                    "polar angle a_{} of base joint A_{} = Rb (cos a, sin a, 0)",
                    i + 1,
                    i + 1
                ),
            )
            .angle()
            .start(d.base_angles[i])
            .parameter()
        });
        let platform_angle = std::array::from_fn(|i| {
            b.real(
                format!("platform.angle[{}]", i + 1),
                format!(
                    "polar angle b_{} of platform joint B_{} = Rp (cos b, sin b, 0)",
                    i + 1,
                    i + 1
                ),
            )
            .angle()
            .start(d.platform_angles[i])
            .parameter()
        });
        let platform_mass = mass(
            b,
            "platform.mass",
            "platform mass, centre of mass at the platform frame origin",
            d.platform_mass,
        );
        let platform_inertia = std::array::from_fn(|k| {
            let r = b
                .real(
                    format!("platform.inertia[{}]", k + 1),
                    format!(
                        "platform inertia I{} about its centre of mass, platform axes",
                        INERTIA[k]
                    ),
                )
                .unit("kg.m2")
                .start(d.platform_inertia[k]);
            if k < 3 { r.min(0.0) } else { r }.parameter()
        });
        let lower_mass = mass(
            b,
            "leg.lower.mass",
            "mass m_b of the lower (cylinder) body of each leg",
            d.lower_mass,
        );
        let lower_com = len(
            b,
            "leg.lower.com",
            "l_b: centre of the lower body at A_i + l_b u_i (the parallel-manipulator paper, eq. 2)",
            d.lower_com,
        );
        let lower_inertia = inertia(
            b,
            "leg.lower.inertia",
            "transverse inertia of the lower body about its centre (no spin inertia, eq. 9)",
            d.lower_inertia,
        );
        let upper_mass = mass(
            b,
            "leg.upper.mass",
            "mass m_h of the upper (rod) body of each leg",
            d.upper_mass,
        );
        let upper_com = len(
            b,
            "leg.upper.com",
            "l_h: centre of the upper body at B_i - l_h u_i (the parallel-manipulator paper, eq. 3)",
            d.upper_com,
        );
        let upper_inertia = inertia(
            b,
            "leg.upper.inertia",
            "transverse inertia of the upper body about its centre (no spin inertia, eq. 9)",
            d.upper_inertia,
        );
        let q_min = len(
            b,
            "leg.q_min",
            "shortest leg length (stroke): the robot's lower stop sits here",
            d.q_min,
        );
        let q_max = len(
            b,
            "leg.q_max",
            "longest leg length (stroke): the robot's upper stop sits here",
            d.q_max,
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
        let viscous = std::array::from_fn(|i| {
            b.real(
                format!("joint[{}].viscous", i + 1),
                format!(
                    "viscous friction of prismatic actuator {} (force -c qd along the leg)",
                    i + 1
                ),
            )
            .unit("N.s/m")
            .min(0.0)
            .start(d.viscous[i])
            .parameter()
        });
        let coulomb = std::array::from_fn(|i| {
            b.real(
                format!("joint[{}].coulomb", i + 1),
                format!(
                    "Coulomb friction of prismatic actuator {}, c tanh(qd / friction_velocity)",
                    i + 1
                ),
            )
            .unit("N")
            .min(0.0)
            .start(d.coulomb[i])
            .parameter()
        });
        let friction_velocity = b
            .real(
                "friction_velocity",
                "leg rate at which Coulomb friction reaches tanh(1) = 76 % of its value",
            )
            .unit("m/s")
            .min(1e-12)
            .start(d.friction_velocity)
            .parameter();
        let condition_limit = b
            .real(
                "condition_limit",
                "largest Frobenius condition number of the inverse kinematic Jacobian; beyond it \
                 the pose counts as singular (fmi2Discard); 13.9 at home",
            )
            .unit("1")
            .min(1.0)
            .start(d.condition_limit)
            .parameter();
        GsRobotParams {
            base_radius,
            platform_radius,
            base_angle,
            platform_angle,
            platform_mass,
            platform_inertia,
            lower_mass,
            lower_com,
            lower_inertia,
            upper_mass,
            upper_com,
            upper_inertia,
            q_min,
            q_max,
            g,
            viscous,
            coulomb,
            friction_velocity,
            condition_limit,
        }
    }

    /// The parameter values as the dynamics expects them.
    pub fn values(&self, p: &Parameters) -> GoughStewartParams {
        GoughStewartParams {
            base_radius: p.real(self.base_radius),
            platform_radius: p.real(self.platform_radius),
            base_angles: p.reals(&self.base_angle),
            platform_angles: p.reals(&self.platform_angle),
            platform_mass: p.real(self.platform_mass),
            platform_inertia: p.reals(&self.platform_inertia),
            lower_mass: p.real(self.lower_mass),
            lower_com: p.real(self.lower_com),
            lower_inertia: p.real(self.lower_inertia),
            upper_mass: p.real(self.upper_mass),
            upper_com: p.real(self.upper_com),
            upper_inertia: p.real(self.upper_inertia),
            q_min: p.real(self.q_min),
            q_max: p.real(self.q_max),
            // The stops are the robot FMU's own parameters (`GsLayout`); the controllers'
            // models act inside the stroke and have none.
            stop_stiffness: 0.0,
            stop_damping: 0.0,
            joint_angle_max: GoughStewartParams::default().joint_angle_max,
            joint_stop_stiffness: 0.0,
            joint_stop_damping: 0.0,
            g: p.real(self.g),
            viscous: p.reals(&self.viscous),
            coulomb: p.reals(&self.coulomb),
            friction_velocity: p.real(self.friction_velocity),
            condition_limit: p.real(self.condition_limit),
        }
    }

    /// Builds the model, refusing illegal values with name, value and rule.
    pub fn build(&self, p: &Parameters) -> Result<GoughStewart, String> {
        GoughStewart::new(self.values(p)).map_err(|e| e.to_string())
    }
}

/// Declares the leg sensor signals `leg[i].q`, `leg[i].qd`, `leg[i].u[1..3]`,
/// `leg[i].ud[1..3]` (outputs of the robot, inputs of the sensor-based controller).
pub fn declare_leg_signals<'a>(
    b: &mut InterfaceBuilder,
    role: Role<'a>,
    home: Option<&'a [f64]>,
) -> LegPorts<LEGS> {
    let q = std::array::from_fn(|i| {
        declare(
            b,
            format!("leg[{}].q", i + 1),
            format!("length q_{} of leg {} (A_i to B_i)", i + 1, i + 1),
            Quantity::Length,
            starting_at(role, home, i),
        )
    });
    let qd = std::array::from_fn(|i| {
        declare(
            b,
            format!("leg[{}].qd", i + 1),
            format!(
                "rate of leg length {} (the parallel-manipulator paper, eq. 16)",
                i + 1
            ),
            Quantity::Velocity,
            starting_at(role, home, LEGS + i),
        )
    });
    let u = std::array::from_fn(|i| {
        declare_array(
            b,
            &format!("leg[{}].u", i + 1),
            &format!(
                "unit direction u_{} of leg {} (A_i to B_i, world),",
                i + 1,
                i + 1
            ),
            XYZ,
            Quantity::Dimensionless,
            starting_at(role, home, 2 * LEGS + 3 * i),
        )
    });
    let ud = std::array::from_fn(|i| {
        declare_array(
            b,
            &format!("leg[{}].ud", i + 1),
            &format!(
                "rate of the direction of leg {} (the parallel-manipulator paper, eq. 17),",
                i + 1
            ),
            XYZ,
            Quantity::PerSecond,
            starting_at(role, home, 5 * LEGS + 3 * i),
        )
    });
    (q, qd, u, ud)
}
