//! DH tables (TOML) → [`RobotDescription`]: a serial arm of revolute and prismatic joints in
//! the standard or the modified (Craig) convention, with per-link mass, centre of mass and
//! inertia, joint friction and armature, gravity, and a tool frame that may carry a payload.
//!
//! Each DH row becomes a joint about (or along) z of its joint frame:
//! - modified: `T = Rx(α_{i−1})·Tx(a_{i−1})·Rz(θ_i)·Tz(d_i)`, so the joint origin is
//!   `Rx(α)·Tx(a)·Rz(θ_offset)·Tz(d)` and link i's frame is DH frame i;
//! - standard: `T = Rz(θ_i)·Tz(d_i)·Tx(a_i)·Rx(α_i)`: the joint moves first, so link i's
//!   frame is taken right after the motion and `B_i = Rz(θ_offset)·Tz(d)·Tx(a)·Rx(α)`
//!   (revolute; `Tz(d)·Tx(a)·Rx(α)` with `Rz(θ_offset)` in the joint origin for prismatic)
//!   moves into the next joint's origin; link data given in DH frame i are carried into the
//!   link frame through `B_i`.
//!
//! A fixed joint `tool` ends the chain at DH frame n (times the optional `[tool]` pose) and
//! carries the `[tool]` payload as a point mass; it is an output frame.

use super::urdf::{check_inertia, rpy_matrix};
use super::ImportError;
use crate::dynamics::kinematic_tree::description::{
    inertia_components, inertia_matrix, Inertial, Joint, JointKind, Limit, Link, Pose,
    RobotDescription, RootJoint, FORMAT_VERSION,
};
use nalgebra::{Matrix3, Rotation3, Vector3};
use serde::Deserialize;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Table {
    /// Robot name (and the FMU's default model identifier).
    name: String,
    convention: Convention,
    /// Unit of alpha, theta and joint limits of revolute rows: "rad" (default) or "deg".
    #[serde(default)]
    angles: AngleUnit,
    /// m/s², along −z of frame 0.
    #[serde(default = "standard_gravity")]
    gravity: f64,
    row: Vec<Row>,
    #[serde(default)]
    tool: Option<Tool>,
}

fn standard_gravity() -> f64 {
    9.81
}

#[derive(Debug, Deserialize, Clone, Copy, PartialEq)]
#[serde(rename_all = "lowercase")]
enum Convention {
    Standard,
    Modified,
}

#[derive(Debug, Deserialize, Clone, Copy, PartialEq, Default)]
#[serde(rename_all = "lowercase")]
enum AngleUnit {
    #[default]
    Rad,
    Deg,
}

#[derive(Debug, Deserialize, Clone, Copy, PartialEq, Default)]
#[serde(rename_all = "lowercase")]
enum RowJoint {
    #[default]
    Revolute,
    Prismatic,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Row {
    #[serde(default)]
    joint: RowJoint,
    alpha: f64,
    a: f64,
    d: f64,
    #[serde(default)]
    theta: f64,
    mass: f64,
    #[serde(default)]
    com: [f64; 3],
    /// `[ixx, ixy, ixz, iyy, iyz, izz]` about the centre of mass, DH frame i axes.
    #[serde(default)]
    inertia: [f64; 6],
    #[serde(default)]
    viscous: f64,
    #[serde(default)]
    coulomb: f64,
    #[serde(default)]
    armature: f64,
    #[serde(default)]
    limit: Option<RowLimit>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RowLimit {
    lower: f64,
    upper: f64,
    #[serde(default)]
    effort: f64,
    #[serde(default)]
    velocity: f64,
}

#[derive(Debug, Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct Tool {
    #[serde(default)]
    xyz: [f64; 3],
    #[serde(default)]
    rpy: [f64; 3],
    /// Payload point mass at the tool frame's origin, kg.
    #[serde(default)]
    mass: f64,
}

fn pose_of(rot: &Matrix3<f64>, pos: &Vector3<f64>) -> Pose {
    let (r, p, y) = Rotation3::from_matrix_unchecked(*rot).euler_angles();
    Pose {
        xyz: [pos.x, pos.y, pos.z],
        rpy: [r, p, y],
    }
}

/// A rigid transform as (rotation, translation).
#[derive(Clone, Copy)]
struct Rigid {
    rot: Matrix3<f64>,
    pos: Vector3<f64>,
}

impl Rigid {
    const IDENTITY: Rigid = Rigid {
        rot: Matrix3::new(1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0),
        pos: Vector3::new(0.0, 0.0, 0.0),
    };
    fn rot_x(a: f64) -> Self {
        Rigid {
            rot: *Rotation3::from_axis_angle(&Vector3::x_axis(), a).matrix(),
            pos: Vector3::zeros(),
        }
    }
    fn rot_z(a: f64) -> Self {
        Rigid {
            rot: *Rotation3::from_axis_angle(&Vector3::z_axis(), a).matrix(),
            pos: Vector3::zeros(),
        }
    }
    fn trans(x: f64, z: f64) -> Self {
        Rigid {
            rot: Matrix3::identity(),
            pos: Vector3::new(x, 0.0, z),
        }
    }
    fn then(&self, b: &Rigid) -> Rigid {
        Rigid {
            rot: self.rot * b.rot,
            pos: self.pos + self.rot * b.pos,
        }
    }
    fn pose(&self) -> Pose {
        pose_of(&self.rot, &self.pos)
    }
}

/// Reads a DH table; `source` names it in messages.
pub fn read(text: &str, source: &str) -> Result<RobotDescription, ImportError> {
    let err = |line: Option<u32>, message: String| ImportError {
        source: source.to_string(),
        line,
        message,
    };
    let table: Table = toml::from_str(text).map_err(|e| {
        let line = e
            .span()
            .map(|s| text[..s.start.min(text.len())].matches('\n').count() as u32 + 1);
        err(line, e.message().to_string())
    })?;
    if table.row.is_empty() {
        return Err(err(None, "the table has no [[row]]".into()));
    }
    let angle = match table.angles {
        AngleUnit::Rad => 1.0,
        AngleUnit::Deg => std::f64::consts::PI / 180.0,
    };
    let finite = |what: String, v: f64| -> Result<(), ImportError> {
        if v.is_finite() {
            Ok(())
        } else {
            Err(err(None, format!("{what} = {v}: must be finite")))
        }
    };
    finite("gravity".into(), table.gravity)?;
    if table.gravity < 0.0 {
        return Err(err(
            None,
            format!(
                "gravity = {}: must be >= 0 (it points along −z)",
                table.gravity
            ),
        ));
    }
    let mut links = vec![Link {
        name: "base".into(),
        inertial: None,
        visuals: vec![],
    }];
    let mut joints = Vec::new();
    // Transform from the previous link frame to the next joint's origin (standard DH).
    let mut carry = Rigid::IDENTITY;
    for (k, row) in table.row.iter().enumerate() {
        let i = k + 1;
        let at = |field: &str| format!("row {i} ({field})");
        for (f, v) in [
            ("alpha", row.alpha),
            ("a", row.a),
            ("d", row.d),
            ("theta", row.theta),
            ("mass", row.mass),
            ("viscous", row.viscous),
            ("coulomb", row.coulomb),
            ("armature", row.armature),
        ] {
            finite(at(f), v)?;
        }
        for v in row.com.iter().chain(&row.inertia) {
            finite(at("com/inertia"), *v)?;
        }
        for (f, v) in [
            ("mass", row.mass),
            ("viscous", row.viscous),
            ("coulomb", row.coulomb),
            ("armature", row.armature),
        ] {
            if v < 0.0 {
                return Err(err(None, format!("{} = {v}: must be >= 0", at(f))));
            }
        }
        let (alpha, theta) = (row.alpha * angle, row.theta * angle);
        let inertia = inertia_matrix(&row.inertia);
        check_inertia(&inertia)
            .map_err(|why| err(None, format!("{}: inertia {why}", at("inertia"))))?;
        // origin: joint frame in the previous link frame; body: DH frame i in link frame i.
        let (origin, body) = match (table.convention, row.joint) {
            (Convention::Modified, _) => (
                Rigid::rot_x(alpha)
                    .then(&Rigid::trans(row.a, 0.0))
                    .then(&Rigid::rot_z(theta))
                    .then(&Rigid::trans(0.0, row.d)),
                Rigid::IDENTITY,
            ),
            (Convention::Standard, RowJoint::Revolute) => (
                carry,
                Rigid::rot_z(theta)
                    .then(&Rigid::trans(0.0, row.d))
                    .then(&Rigid::trans(row.a, 0.0))
                    .then(&Rigid::rot_x(alpha)),
            ),
            (Convention::Standard, RowJoint::Prismatic) => (
                carry.then(&Rigid::rot_z(theta)),
                Rigid::trans(0.0, row.d)
                    .then(&Rigid::trans(row.a, 0.0))
                    .then(&Rigid::rot_x(alpha)),
            ),
        };
        carry = body;
        let com = body.rot * Vector3::from(row.com) + body.pos;
        let il = body.rot * inertia * body.rot.transpose();
        links.push(Link {
            name: format!("link{i}"),
            inertial: Some(Inertial {
                mass: row.mass,
                com: [com.x, com.y, com.z],
                inertia: inertia_components(&il),
            }),
            visuals: vec![],
        });
        let kind = match row.joint {
            RowJoint::Revolute => JointKind::Revolute,
            RowJoint::Prismatic => JointKind::Prismatic,
        };
        let limit_scale = if kind == JointKind::Revolute {
            angle
        } else {
            1.0
        };
        joints.push(Joint {
            name: format!("joint{i}"),
            kind,
            parent: i - 1,
            child: i,
            origin: origin.pose(),
            axis: [0.0, 0.0, 1.0],
            limit: row.limit.as_ref().map(|l| Limit {
                lower: l.lower * limit_scale,
                upper: l.upper * limit_scale,
                effort: l.effort,
                velocity: l.velocity,
            }),
            damping: row.viscous,
            friction: row.coulomb,
            armature: row.armature,
            mimic: None,
        });
    }
    let tool = table.tool.unwrap_or_default();
    for v in tool
        .xyz
        .iter()
        .chain(&tool.rpy)
        .chain(std::iter::once(&tool.mass))
    {
        finite("tool".into(), *v)?;
    }
    if tool.mass < 0.0 {
        return Err(err(
            None,
            format!("tool.mass = {}: must be >= 0", tool.mass),
        ));
    }
    let tool_pose = carry.then(&Rigid {
        rot: rpy_matrix(tool.rpy),
        pos: Vector3::from(tool.xyz),
    });
    let n = links.len();
    links.push(Link {
        name: "tool".into(),
        inertial: (tool.mass > 0.0).then_some(Inertial {
            mass: tool.mass,
            com: [0.0; 3],
            inertia: [0.0; 6],
        }),
        visuals: vec![],
    });
    joints.push(Joint {
        name: "tool".into(),
        kind: JointKind::Fixed,
        parent: n - 1,
        child: n,
        origin: tool_pose.pose(),
        axis: [0.0, 0.0, 1.0],
        limit: None,
        damping: 0.0,
        friction: 0.0,
        armature: 0.0,
        mimic: None,
    });
    Ok(RobotDescription {
        format: FORMAT_VERSION,
        name: table.name,
        root: RootJoint::Fixed,
        root_link: 0,
        gravity: table.gravity,
        links,
        joints,
        frames: vec![n],
        source: source.to_string(),
    })
}
