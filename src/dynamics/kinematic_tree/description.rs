//! The canonical, versioned description of a rigid robot as a kinematic tree: what a
//! generated FMU carries in `resources/robot.json`, what `robofmu urdf` and `robofmu dh`
//! write, and what [`super::KinematicTree`] is built from.
//!
//! It stays close to URDF (links, joints with an origin and an axis, fixed joints kept)
//! because users read it next to their URDF; the engine merges fixed joints into their
//! parent body at construction (as Pinocchio does) and keeps their frames.
//!
//! Conventions: SI units; a joint's child frame is `origin · motion(q)`, with motion a
//! rotation about `axis` (revolute, continuous) or a translation along it (prismatic), both
//! in the joint frame; `origin` is the child's pose in the parent link frame as URDF gives it
//! (translation, then roll-pitch-yaw about fixed x, y, z: `R = Rz(yaw)·Ry(pitch)·Rx(roll)`).
//! Inertia is about the centre of mass, in the link frame's axes (the URDF `<inertial>`
//! `rpy` is applied by the reader, so the description has none).

use serde::{Deserialize, Serialize};

/// Version of the description format; a reader refuses any other.
pub const FORMAT_VERSION: u32 = 1;

/// A rigid robot: links, joints in the engine's order, root joint, gravity, output frames.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RobotDescription {
    /// Always [`FORMAT_VERSION`] when written by this crate.
    pub format: u32,
    /// The robot's name (URDF `<robot name>`).
    pub name: String,
    /// How the root link is attached to the world.
    pub root: RootJoint,
    /// Index into `links` of the root link.
    pub root_link: usize,
    /// Gravity along world −z, m/s².
    pub gravity: f64,
    pub links: Vec<Link>,
    /// Every joint (fixed ones too), parents before children, in Pinocchio's order:
    /// depth first from the root, the children of a link in increasing byte order of their
    /// joint names (urdfdom keeps joints in a `std::map`). The moving joints, in this order,
    /// are the FMU's joints 1..n.
    pub joints: Vec<Joint>,
    /// Indices into `links` whose world pose the FMU outputs (every leaf and each `--frame`).
    pub frames: Vec<usize>,
    /// Where the description came from, for documentation only.
    pub source: String,
}

/// How the root link moves.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum RootJoint {
    /// Root link rigidly attached to the world at the origin.
    Fixed,
    /// A 6-DOF floating base: position, unit-quaternion attitude, body-frame twist.
    Free,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Link {
    pub name: String,
    /// None for a massless link (a URDF link without `<inertial>`).
    pub inertial: Option<Inertial>,
    /// Visual shapes, for drawings and 3D views only.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub visuals: Vec<Visual>,
}

/// Mass properties of a link.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Inertial {
    /// kg.
    pub mass: f64,
    /// Centre of mass in the link frame, m.
    pub com: [f64; 3],
    /// Inertia about the centre of mass in link-frame axes, kg·m²:
    /// `[ixx, ixy, ixz, iyy, iyz, izz]` (URDF's order).
    pub inertia: [f64; 6],
}

/// The symmetric matrix of URDF's six inertia components `[ixx, ixy, ixz, iyy, iyz, izz]`.
pub fn inertia_matrix(c: &[f64; 6]) -> nalgebra::Matrix3<f64> {
    nalgebra::Matrix3::new(c[0], c[1], c[2], c[1], c[3], c[4], c[2], c[4], c[5])
}

/// The six components `[ixx, ixy, ixz, iyy, iyz, izz]` of a symmetric inertia matrix.
pub fn inertia_components(m: &nalgebra::Matrix3<f64>) -> [f64; 6] {
    [
        m[(0, 0)],
        m[(0, 1)],
        m[(0, 2)],
        m[(1, 1)],
        m[(1, 2)],
        m[(2, 2)],
    ]
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum JointKind {
    /// Rotation about the axis, within position limits (not modelled as stops by default).
    Revolute,
    /// Rotation about the axis, unlimited; its coordinate is an angle like a revolute's.
    Continuous,
    /// Translation along the axis.
    Prismatic,
    /// No motion: the child is merged into the parent body.
    Fixed,
}

impl JointKind {
    pub fn moves(self) -> bool {
        self != JointKind::Fixed
    }
}

/// A rigid transform: translation (m) and roll-pitch-yaw (rad), as URDF's `<origin>`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
pub struct Pose {
    pub xyz: [f64; 3],
    pub rpy: [f64; 3],
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Joint {
    /// The URDF joint name (the FMU variables' descriptions name it).
    pub name: String,
    pub kind: JointKind,
    /// Indices into `links`.
    pub parent: usize,
    pub child: usize,
    /// The joint frame in the parent link frame.
    pub origin: Pose,
    /// Unit axis in the joint frame (ignored for fixed joints).
    pub axis: [f64; 3],
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub limit: Option<Limit>,
    /// Viscous friction, N·m·s/rad (N·s/m): URDF `<dynamics damping>`.
    #[serde(default)]
    pub damping: f64,
    /// Coulomb friction, N·m (N): URDF `<dynamics friction>`.
    #[serde(default)]
    pub friction: f64,
    /// Rotor inertia reflected to the joint, kg·m² (kg).
    #[serde(default)]
    pub armature: f64,
    /// A URDF `<mimic>`: kept for documentation; the joint is independent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mimic: Option<Mimic>,
}

/// URDF `<limit>`: position range (rad or m), effort (N·m or N), velocity.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Limit {
    pub lower: f64,
    pub upper: f64,
    pub effort: f64,
    pub velocity: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Mimic {
    pub joint: String,
    pub multiplier: f64,
    pub offset: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Visual {
    /// Pose of the shape in the link frame.
    pub origin: Pose,
    pub geometry: Geometry,
    /// RGBA in 0..1, when the URDF gives a colour.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rgba: Option<[f64; 4]>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Geometry {
    Box {
        size: [f64; 3],
    },
    /// Axis along the shape's z.
    Cylinder {
        radius: f64,
        length: f64,
    },
    Sphere {
        radius: f64,
    },
    /// A mesh file kept under the FMU's `resources/meshes/` (path relative to it).
    Mesh {
        file: String,
        scale: [f64; 3],
    },
}

impl RobotDescription {
    /// The moving joints in FMU order (joints 1..n), as indices into `joints`.
    pub fn moving_joints(&self) -> impl Iterator<Item = usize> + '_ {
        self.joints
            .iter()
            .enumerate()
            .filter(|(_, j)| j.kind.moves())
            .map(|(i, _)| i)
    }

    /// Number of moving joints (without the free root).
    pub fn dof(&self) -> usize {
        self.moving_joints().count()
    }
}
