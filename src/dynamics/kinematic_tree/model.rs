//! `KinematicTree`: the immutable model built once from a [`RobotDescription`] — validation
//! with an error naming the element, fixed joints merged into their parent body, every
//! moving joint's frame rotated so that its axis is the local z, constant transforms
//! precomputed. The evaluations (kinematics, RNEA, CRBA, ABA, energies) are in
//! `super::algorithms`.
//!
//! Bodies: one per moving joint, in the description's joint order (parents before
//! children), plus body 0 for a free root. A link rigidly attached (through fixed joints) to
//! a body is merged into it, as Pinocchio's `appendBodyToJoint` does; a link attached to the
//! world through fixed joints (fixed root) carries no dynamics. Every link keeps its
//! placement in its body, so its world pose is one product away.
//!
//! Body frame of a moving joint = the joint frame after the joint motion, rotated by a
//! constant `R_a` with `R_a e_z = axis`: the motion is then `Rot_z(q)` or `Trans_z(q)` and
//! the motion subspace a coordinate axis, whatever the URDF axis. The link frame is
//! `body · R_aᵀ`; `R_a` is an exact signed permutation when the axis is ±x, ±y or ±z.

use super::description::{JointKind, Pose, RobotDescription, RootJoint};
use crate::dynamics::rigid_body::{BodyError, Frame, RigidBody};
use crate::dynamics::spatial::{cst, BodyInertia, Inertia6, Real};
use nalgebra::{Matrix3, Vector3};
use std::fmt;

/// How a body moves relative to its parent.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BodyMotion {
    /// Rotation about the local z axis (revolute and continuous joints).
    Revolute,
    /// Translation along the local z axis.
    Prismatic,
    /// The 6-DOF floating base (body 0 of a free root).
    Free,
}

/// One body of the tree: its joint, its constant transform and its (merged) inertia.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct Body<T: Real> {
    /// Parent body; None = the world.
    pub parent: Option<usize>,
    pub motion: BodyMotion,
    /// Joint frame at q = 0 (already rotated by R_a) in the parent body frame.
    pub tree_rot: Matrix3<T>,
    pub tree_pos: Vector3<T>,
    /// `tree_rot` is exactly the identity / `tree_pos` exactly zero: the step is skipped.
    pub rot_identity: bool,
    pub pos_zero: bool,
    /// Mass properties of every link merged into the body, about the body-frame origin.
    pub inertia: BodyInertia<T>,
    pub blocks: Inertia6<T>,
    /// Rotor inertia on the joint coordinate (0 for the free root).
    pub armature: T,
    /// First index of the joint in q and in v.
    pub iq: usize,
    pub iv: usize,
}

/// Where a link is: its pose in its body frame, or in the world if `body` is None.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct LinkPlacement<T: Real> {
    pub body: Option<usize>,
    pub rot: Matrix3<T>,
    pub pos: Vector3<T>,
}

/// The immutable model of a rigid kinematic tree (see the module documentation), over the
/// scalar `T` (f64; a dual number via [`KinematicTree::cast`] for exact derivatives).
#[derive(Clone, Debug, PartialEq)]
pub struct KinematicTree<T: Real = f64> {
    pub(super) bodies: Vec<Body<T>>,
    pub(super) links: Vec<LinkPlacement<T>>,
    /// Name of each body's joint ("root_joint" for a free root), for messages.
    pub(super) body_names: Vec<String>,
    pub(super) link_names: Vec<String>,
    /// Gravity along world −z (m/s²).
    pub(super) gravity: T,
    pub(super) root: RootJoint,
    pub(super) nq: usize,
    pub(super) nv: usize,
}

/// Why a description cannot be built into a tree, or an evaluation failed. Every variant
/// names the element (joint or link, by its URDF name).
#[derive(Clone, Debug, PartialEq)]
pub enum TreeError {
    /// `root_link` is not an index into `links`.
    RootIndex { index: usize, links: usize },
    /// Joint `joint`'s `field` ("parent" or "child") is not an index into `links`.
    LinkIndex {
        joint: String,
        field: &'static str,
        index: usize,
        links: usize,
    },
    /// `frames[position]` is not an index into `links`.
    FrameIndex {
        position: usize,
        index: usize,
        links: usize,
    },
    /// A number of `element` is NaN or infinite.
    NonFinite { element: String },
    /// Link `link` has unphysical mass properties.
    InvalidBody { link: String, source: BodyError },
    /// Joint `joint`'s axis is zero, or not of unit length (the reader normalises).
    InvalidAxis { joint: String, norm: f64 },
    /// Joint `joint`'s `field` (damping, friction, armature) is negative.
    NegativeDrive {
        joint: String,
        field: &'static str,
        value: f64,
    },
    /// Link `link` is the child of two joints.
    TwoParents {
        link: String,
        first: String,
        second: String,
    },
    /// The root link is the child of a joint.
    RootIsChild { link: String, joint: String },
    /// The joints form a closed loop.
    Cycle { joints: Vec<String> },
    /// Joint `joint` comes before the joint whose child is its parent link.
    ParentAfterChild { joint: String, parent: String },
    /// Link `link` is not connected to the root link.
    Disconnected { link: String, root: String },
    /// Joint `joint` moves a subtree without mass (prismatic) or without any inertia
    /// (revolute) and has no armature: its row of M(q) would be zero.
    MasslessSubtree { joint: String },
    /// Forward dynamics met a joint whose articulated inertia about its axis (armature
    /// included) is zero, or a free root whose articulated 6×6 inertia is singular.
    SingularInertia { joint: String },
    /// Forward dynamics produced a non-finite acceleration at joint `joint`: an input
    /// (q, v or tau) was not finite.
    NonFiniteAcceleration { joint: String },
}

impl fmt::Display for TreeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        use TreeError::*;
        match self {
            RootIndex { index, links } => {
                write!(f, "root link index {index} is out of range ({links} links)")
            }
            LinkIndex {
                joint,
                field,
                index,
                links,
            } => write!(
                f,
                "joint {joint}: {field} link index {index} is out of range ({links} links)"
            ),
            FrameIndex {
                position,
                index,
                links,
            } => write!(
                f,
                "frame {position}: link index {index} is out of range ({links} links)"
            ),
            NonFinite { element } => write!(f, "{element} has a non-finite number"),
            InvalidBody { link, source } => write!(f, "link {link}: {source}"),
            InvalidAxis { joint, norm } => write!(
                f,
                "joint {joint}: axis has length {norm:e}; it must be a unit vector"
            ),
            NegativeDrive {
                joint,
                field,
                value,
            } => write!(f, "joint {joint}: {field} = {value} must be >= 0"),
            TwoParents {
                link,
                first,
                second,
            } => write!(
                f,
                "link {link} is the child of two joints, {first} and {second}"
            ),
            RootIsChild { link, joint } => {
                write!(
                    f,
                    "root link {link} is the child of joint {joint} (a cycle)"
                )
            }
            Cycle { joints } => write!(f, "joints {} form a closed loop", joints.join(", ")),
            ParentAfterChild { joint, parent } => write!(
                f,
                "joint {joint}: parent link {parent} is neither the root nor the child of an \
                 earlier joint (parents must come before children)"
            ),
            Disconnected { link, root } => {
                write!(f, "link {link} is not connected to the root link {root}")
            }
            MasslessSubtree { joint } => write!(
                f,
                "joint {joint} moves a massless subtree (no inertia and no armature)"
            ),
            SingularInertia { joint } => write!(
                f,
                "joint {joint}: articulated inertia about the joint axis vanishes, so the \
                 mass matrix is singular"
            ),
            NonFiniteAcceleration { joint } => write!(
                f,
                "joint {joint}: acceleration is not finite; q, v and tau must be finite"
            ),
        }
    }
}

impl std::error::Error for TreeError {}

/// Name of the free root's joint in messages (Pinocchio's name for it).
pub const ROOT_JOINT_NAME: &str = "root_joint";

/// URDF origin → transform: `R = Rz(yaw)·Ry(pitch)·Rx(roll)`, then the translation.
pub fn pose_frame(p: &Pose) -> Frame {
    let [r, pi, y] = p.rpy;
    let (sr, cr) = r.sin_cos();
    let (sp, cp) = pi.sin_cos();
    let (sy, cy) = y.sin_cos();
    let rot = Matrix3::new(
        cy * cp,
        cy * sp * sr - sy * cr,
        cy * sp * cr + sy * sr,
        sy * cp,
        sy * sp * sr + cy * cr,
        sy * sp * cr - cy * sr,
        -sp,
        cp * sr,
        cp * cr,
    );
    Frame::new(rot, Vector3::from(p.xyz))
}

/// Roll-pitch-yaw (URDF order, `R = Rz(yaw)·Ry(pitch)·Rx(roll)`) of a rotation matrix: the
/// inverse of [`pose_frame`]'s rotation; at gimbal lock (pitch = ±90°) the yaw is folded
/// into the roll.
pub fn rotation_rpy(r: &Matrix3<f64>) -> [f64; 3] {
    let sp = (-r[(2, 0)]).clamp(-1.0, 1.0);
    if sp.abs() > 1.0 - 1e-12 {
        // R = Ry(±90°)·Rx(roll): R01 = ±sin(roll), R11 = cos(roll).
        [
            (sp.signum() * r[(0, 1)]).atan2(r[(1, 1)]),
            sp.signum() * std::f64::consts::FRAC_PI_2,
            0.0,
        ]
    } else {
        [
            r[(2, 1)].atan2(r[(2, 2)]),
            sp.asin(),
            r[(1, 0)].atan2(r[(0, 0)]),
        ]
    }
}

/// Snaps entries within 1e-15 of 0 or ±1 to them, so that URDF angles of multiples of 90°
/// (cos(π/2) evaluates to 6e-17) give exact signed permutations, which the evaluations
/// then skip or apply exactly; the change is below double precision of any result.
fn snapped(m: &Matrix3<f64>) -> Matrix3<f64> {
    m.map(|x| {
        if x.abs() < 1e-15 {
            0.0
        } else if (x.abs() - 1.0).abs() < 1e-15 {
            x.signum()
        } else {
            x
        }
    })
}

/// A rotation R_a with `R_a e_z = axis` (unit axis): an exact signed permutation for ±x,
/// ±y, ±z, else a right-handed orthonormal completion of the axis.
fn axis_alignment(a: &Vector3<f64>) -> Matrix3<f64> {
    let e = |i: usize| Vector3::ith(i, 1.0);
    let signed_unit = |i: usize| {
        let mut u = Vector3::zeros();
        u[i] = a[i];
        a[i].abs() == 1.0 && *a == u
    };
    let cols = if signed_unit(0) {
        // x → (y, z, x) or (z, y, −x): det +1 either way.
        if a.x > 0.0 {
            [e(1), e(2), e(0)]
        } else {
            [e(2), e(1), -e(0)]
        }
    } else if signed_unit(1) {
        if a.y > 0.0 {
            [e(2), e(0), e(1)]
        } else {
            [e(0), e(2), -e(1)]
        }
    } else if signed_unit(2) {
        if a.z > 0.0 {
            [e(0), e(1), e(2)]
        } else {
            [e(1), e(0), -e(2)]
        }
    } else {
        let h = if a.x.abs() < 0.9 { e(0) } else { e(1) };
        let x = (h - a * h.dot(a)).normalize();
        [x, a.cross(&x), *a]
    };
    Matrix3::from_columns(&cols)
}

impl KinematicTree<f64> {
    /// Validates `desc` (every rule of [`TreeError`]) and builds the tree.
    pub fn new(desc: &RobotDescription) -> Result<Self, TreeError> {
        let inertials = validate(desc)?;
        let nl = desc.links.len();
        let free = desc.root == RootJoint::Free;
        // Placement of every link in its body (None: the world), filled in joint order.
        let mut place: Vec<Option<(Option<usize>, Frame)>> = vec![None; nl];
        let mut bodies: Vec<Body<f64>> = Vec::new();
        let mut body_names = Vec::new();
        let mut mass: Vec<RigidBody> = Vec::new();
        let mut joint_of_body = Vec::new();
        let (off_q, off_v) = if free { (7, 6) } else { (0, 0) };
        if free {
            place[desc.root_link] = Some((Some(0), Frame::identity()));
            bodies.push(new_body(
                None,
                BodyMotion::Free,
                Frame::identity(),
                0.0,
                0,
                0,
            ));
            body_names.push(ROOT_JOINT_NAME.to_string());
            mass.push(RigidBody::massless());
            joint_of_body.push(None);
        } else {
            place[desc.root_link] = Some((None, Frame::identity()));
        }
        for (j, joint) in desc.joints.iter().enumerate() {
            // Validation guarantees the parent is placed.
            let (parent_body, x_p) = place[joint.parent].expect("validated order");
            let origin = x_p * pose_frame(&joint.origin);
            if !joint.kind.moves() {
                place[joint.child] = Some((parent_body, origin));
                continue;
            }
            let r_a = axis_alignment(&Vector3::from(joint.axis));
            let mut tree = origin * Frame::rotation(r_a);
            tree.rot = snapped(&tree.rot);
            let motion = if joint.kind == JointKind::Prismatic {
                BodyMotion::Prismatic
            } else {
                BodyMotion::Revolute
            };
            let k = bodies.len() - usize::from(free);
            bodies.push(new_body(
                parent_body,
                motion,
                tree,
                joint.armature,
                off_q + k,
                off_v + k,
            ));
            body_names.push(joint.name.clone());
            mass.push(RigidBody::massless());
            joint_of_body.push(Some(j));
            place[joint.child] = Some((Some(bodies.len() - 1), Frame::rotation(r_a.transpose())));
        }
        let mut links = Vec::with_capacity(nl);
        for (l, p) in place.iter().enumerate() {
            let (body, frame) = p.expect("validated: every link is connected");
            if let (Some(b), Some(inertial)) = (body, &inertials[l]) {
                mass[b] = mass[b].combined(&inertial.transformed(&frame));
            }
            links.push(LinkPlacement {
                body,
                rot: frame.rot,
                pos: frame.pos,
            });
        }
        for (body, m) in bodies.iter_mut().zip(&mass) {
            body.inertia = BodyInertia::from_body(m);
            body.blocks = body.inertia.blocks();
        }
        let nb = bodies.len();
        let tree = Self {
            bodies,
            links,
            body_names,
            link_names: desc.links.iter().map(|l| l.name.clone()).collect(),
            gravity: desc.gravity,
            root: desc.root,
            nq: off_q + nb - usize::from(free),
            nv: off_v + nb - usize::from(free),
        };
        tree.check_subtrees(&mass)?;
        Ok(tree)
    }

    /// Every moving joint must move some inertia (or have armature); a free root must
    /// carry mass. Composite mass and rotational inertia per subtree, summed leaf to root
    /// (any nonzero entry counts, so no frame change is needed).
    fn check_subtrees(&self, mass: &[RigidBody]) -> Result<(), TreeError> {
        let mut sub_mass: Vec<f64> = mass.iter().map(|m| m.mass).collect();
        let mut sub_rot: Vec<f64> = mass.iter().map(|m| m.inertia_com.amax()).collect();
        for b in (0..self.bodies.len()).rev() {
            let body = &self.bodies[b];
            let empty = match body.motion {
                BodyMotion::Prismatic | BodyMotion::Free => sub_mass[b] == 0.0,
                BodyMotion::Revolute => sub_mass[b] == 0.0 && sub_rot[b] == 0.0,
            };
            if empty && body.armature == 0.0 {
                return Err(TreeError::MasslessSubtree {
                    joint: self.body_names[b].clone(),
                });
            }
            if let Some(p) = body.parent {
                sub_mass[p] += sub_mass[b];
                sub_rot[p] += sub_rot[b];
            }
        }
        Ok(())
    }

    /// The same tree over another scalar (a dual number for derivatives): every constant
    /// converted once.
    pub fn cast<U: Real>(&self) -> KinematicTree<U> {
        let m = |x: &Matrix3<f64>| x.map(cst::<U>);
        let v = |x: &Vector3<f64>| x.map(cst::<U>);
        KinematicTree {
            bodies: self
                .bodies
                .iter()
                .map(|b| {
                    let inertia = BodyInertia {
                        mass: cst(b.inertia.mass),
                        h: v(&b.inertia.h),
                        i_o: m(&b.inertia.i_o),
                    };
                    Body {
                        parent: b.parent,
                        motion: b.motion,
                        tree_rot: m(&b.tree_rot),
                        tree_pos: v(&b.tree_pos),
                        rot_identity: b.rot_identity,
                        pos_zero: b.pos_zero,
                        inertia,
                        blocks: inertia.blocks(),
                        armature: cst(b.armature),
                        iq: b.iq,
                        iv: b.iv,
                    }
                })
                .collect(),
            links: self
                .links
                .iter()
                .map(|l| LinkPlacement {
                    body: l.body,
                    rot: m(&l.rot),
                    pos: v(&l.pos),
                })
                .collect(),
            body_names: self.body_names.clone(),
            link_names: self.link_names.clone(),
            gravity: cst(self.gravity),
            root: self.root,
            nq: self.nq,
            nv: self.nv,
        }
    }
}

fn new_body(
    parent: Option<usize>,
    motion: BodyMotion,
    tree: Frame,
    armature: f64,
    iq: usize,
    iv: usize,
) -> Body<f64> {
    let inertia = BodyInertia {
        mass: 0.0,
        h: Vector3::zeros(),
        i_o: Matrix3::zeros(),
    };
    Body {
        parent,
        motion,
        tree_rot: tree.rot,
        tree_pos: tree.pos,
        rot_identity: tree.rot == Matrix3::identity(),
        pos_zero: tree.pos == Vector3::zeros(),
        inertia,
        blocks: inertia.blocks(),
        armature,
        iq,
        iv,
    }
}

/// Checks every rule of [`TreeError`] that the description alone decides; returns each
/// link's validated mass properties (None: massless link).
fn validate(desc: &RobotDescription) -> Result<Vec<Option<RigidBody>>, TreeError> {
    let nl = desc.links.len();
    let non_finite = |element: String| TreeError::NonFinite { element };
    if !desc.gravity.is_finite() {
        return Err(non_finite("gravity".into()));
    }
    if desc.root_link >= nl {
        return Err(TreeError::RootIndex {
            index: desc.root_link,
            links: nl,
        });
    }
    let mut inertials = Vec::with_capacity(nl);
    for link in &desc.links {
        inertials.push(match &link.inertial {
            None => None,
            Some(i) => {
                let [ixx, ixy, ixz, iyy, iyz, izz] = i.inertia;
                let m = Matrix3::new(ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz);
                Some(
                    RigidBody::new(i.mass, Vector3::from(i.com), m).map_err(|source| {
                        TreeError::InvalidBody {
                            link: link.name.clone(),
                            source,
                        }
                    })?,
                )
            }
        });
    }
    let mut parent_joint: Vec<Option<usize>> = vec![None; nl];
    for (j, joint) in desc.joints.iter().enumerate() {
        for (field, index) in [("parent", joint.parent), ("child", joint.child)] {
            if index >= nl {
                return Err(TreeError::LinkIndex {
                    joint: joint.name.clone(),
                    field,
                    index,
                    links: nl,
                });
            }
        }
        let o = &joint.origin;
        if !o.xyz.iter().chain(&o.rpy).all(|x| x.is_finite()) {
            return Err(non_finite(format!("joint {} origin", joint.name)));
        }
        if joint.kind.moves() {
            if !joint.axis.iter().all(|x| x.is_finite()) {
                return Err(non_finite(format!("joint {} axis", joint.name)));
            }
            let norm = Vector3::from(joint.axis).norm();
            if (norm - 1.0).abs() > 1e-9 {
                return Err(TreeError::InvalidAxis {
                    joint: joint.name.clone(),
                    norm,
                });
            }
        }
        for (field, value) in [
            ("damping", joint.damping),
            ("friction", joint.friction),
            ("armature", joint.armature),
        ] {
            if !value.is_finite() {
                return Err(non_finite(format!("joint {} {field}", joint.name)));
            }
            if value < 0.0 {
                return Err(TreeError::NegativeDrive {
                    joint: joint.name.clone(),
                    field,
                    value,
                });
            }
        }
        if let Some(first) = parent_joint[joint.child] {
            return Err(TreeError::TwoParents {
                link: desc.links[joint.child].name.clone(),
                first: desc.joints[first].name.clone(),
                second: joint.name.clone(),
            });
        }
        parent_joint[joint.child] = Some(j);
    }
    if let Some(j) = parent_joint[desc.root_link] {
        return Err(TreeError::RootIsChild {
            link: desc.links[desc.root_link].name.clone(),
            joint: desc.joints[j].name.clone(),
        });
    }
    // Each link has at most one parent: walking up from any link either ends (at a link
    // without parent) within `nl` steps, or is still going, and then stands on a loop.
    for start in 0..nl {
        let mut link = start;
        for _ in 0..=nl {
            match parent_joint[link] {
                Some(j) => link = desc.joints[j].parent,
                None => break,
            }
        }
        if parent_joint[link].is_some() {
            let mut joints = Vec::new();
            let mut l = link;
            loop {
                let j = parent_joint[l].expect("on the loop");
                joints.push(desc.joints[j].name.clone());
                l = desc.joints[j].parent;
                if l == link {
                    break;
                }
            }
            return Err(TreeError::Cycle { joints });
        }
    }
    let mut reached = vec![false; nl];
    reached[desc.root_link] = true;
    for joint in &desc.joints {
        if !reached[joint.parent] {
            return Err(TreeError::ParentAfterChild {
                joint: joint.name.clone(),
                parent: desc.links[joint.parent].name.clone(),
            });
        }
        reached[joint.child] = true;
    }
    if let Some(l) = reached.iter().position(|r| !r) {
        return Err(TreeError::Disconnected {
            link: desc.links[l].name.clone(),
            root: desc.links[desc.root_link].name.clone(),
        });
    }
    for (position, &index) in desc.frames.iter().enumerate() {
        if index >= nl {
            return Err(TreeError::FrameIndex {
                position,
                index,
                links: nl,
            });
        }
    }
    Ok(inertials)
}
