//! URDF → [`RobotDescription`]: links, joints, inertials and visuals of a URDF file, checked
//! with the line of every offending element, and the joints put in Pinocchio's order.
//!
//! What the reader refuses (each message names the element and its line): malformed XML,
//! an unknown joint type, `planar` and `floating` joints (not a tree of 1-DOF joints), a
//! joint naming a link that does not exist, a link with two parent joints, no root or two
//! roots, a cycle, a duplicate name, a negative or non-finite mass, an inertia that is not
//! positive semi-definite or breaks the triangle inequality, a zero axis, a number that is
//! not finite. A `<mimic>` joint becomes an independent joint (Pinocchio's default) and a
//! warning says so. A link without `<inertial>` is massless, as in Pinocchio.

use super::ImportError;
use crate::dynamics::kinematic_tree::description::{
    inertia_components, inertia_matrix, Geometry, Inertial, Joint, JointKind, Limit, Link, Mimic,
    Pose, RobotDescription, RootJoint, Visual, FORMAT_VERSION,
};
use std::collections::{BTreeMap, HashMap};

/// Reads URDF text. `source` names it in messages (a file name). Returns the description
/// and the warnings (mimic joints).
pub fn read(
    text: &str,
    source: &str,
    root: RootJoint,
) -> Result<(RobotDescription, Vec<String>), ImportError> {
    let doc = roxmltree::Document::parse(text).map_err(|e| ImportError {
        source: source.to_string(),
        line: Some(e.pos().row),
        message: format!("malformed XML: {e}"),
    })?;
    let r = Reader { doc: &doc, source };
    r.robot(root)
}

struct Reader<'a, 'input> {
    doc: &'a roxmltree::Document<'input>,
    source: &'a str,
}

type Node<'a, 'input> = roxmltree::Node<'a, 'input>;

impl<'a, 'input> Reader<'a, 'input> {
    fn err(&self, node: Node, message: String) -> ImportError {
        ImportError {
            source: self.source.to_string(),
            line: Some(self.doc.text_pos_at(node.range().start).row),
            message,
        }
    }

    fn tag(node: Node) -> String {
        match node.attribute("name") {
            Some(n) => format!("<{} name=\"{n}\">", node.tag_name().name()),
            None => format!("<{}>", node.tag_name().name()),
        }
    }

    fn attr<'n>(&self, node: Node<'n, 'input>, name: &str) -> Result<&'n str, ImportError> {
        node.attribute(name).ok_or_else(|| {
            self.err(
                node,
                format!("{} has no `{name}` attribute", Self::tag(node)),
            )
        })
    }

    fn number(&self, node: Node, name: &str, text: &str) -> Result<f64, ImportError> {
        let v: f64 = text.trim().parse().map_err(|_| {
            self.err(
                node,
                format!(
                    "{} attribute `{name}`: '{text}' is not a number",
                    Self::tag(node)
                ),
            )
        })?;
        if !v.is_finite() {
            return Err(self.err(
                node,
                format!(
                    "{} attribute `{name}` = {text}: must be finite",
                    Self::tag(node)
                ),
            ));
        }
        Ok(v)
    }

    fn number_attr(
        &self,
        node: Node,
        name: &str,
        default: Option<f64>,
    ) -> Result<f64, ImportError> {
        match (node.attribute(name), default) {
            (Some(t), _) => self.number(node, name, t),
            (None, Some(d)) => Ok(d),
            (None, None) => Err(self.err(
                node,
                format!("{} has no `{name}` attribute", Self::tag(node)),
            )),
        }
    }

    fn vector(&self, node: Node, name: &str, default: [f64; 3]) -> Result<[f64; 3], ImportError> {
        let Some(text) = node.attribute(name) else {
            return Ok(default);
        };
        let parts: Vec<&str> = text.split_whitespace().collect();
        if parts.len() != 3 {
            return Err(self.err(
                node,
                format!(
                    "{} attribute `{name}` = '{text}': expected 3 numbers",
                    Self::tag(node)
                ),
            ));
        }
        let mut v = [0.0; 3];
        for (k, p) in parts.iter().enumerate() {
            v[k] = self.number(node, name, p)?;
        }
        Ok(v)
    }

    fn pose(&self, parent: Node) -> Result<Pose, ImportError> {
        match element(parent, "origin") {
            Some(o) => Ok(Pose {
                xyz: self.vector(o, "xyz", [0.0; 3])?,
                rpy: self.vector(o, "rpy", [0.0; 3])?,
            }),
            None => Ok(Pose::default()),
        }
    }

    fn robot(&self, root: RootJoint) -> Result<(RobotDescription, Vec<String>), ImportError> {
        let robot = self.doc.root_element();
        if !robot.has_tag_name("robot") {
            return Err(self.err(
                robot,
                format!(
                    "the document's root element is <{}>, not <robot>",
                    robot.tag_name().name()
                ),
            ));
        }
        let name = self.attr(robot, "name")?.to_string();
        let mut links = Vec::new();
        let mut link_nodes = Vec::new();
        let mut by_name: HashMap<String, usize> = HashMap::new();
        for node in robot
            .children()
            .filter(|c| c.is_element() && c.has_tag_name("link"))
        {
            let link = self.link(node)?;
            if by_name.insert(link.name.clone(), links.len()).is_some() {
                return Err(self.err(node, format!("a second link named '{}'", link.name)));
            }
            links.push(link);
            link_nodes.push(node);
        }
        if links.is_empty() {
            return Err(self.err(robot, "the robot has no <link>".into()));
        }
        let mut warnings = Vec::new();
        // Joints keyed by name: urdfdom keeps them in a std::map, so a link's children come
        // in byte order of their joint names, which fixes Pinocchio's joint numbering.
        let mut joints: BTreeMap<String, (Joint, Node)> = BTreeMap::new();
        let mut parent_of: HashMap<usize, String> = HashMap::new();
        for node in robot
            .children()
            .filter(|c| c.is_element() && c.has_tag_name("joint"))
        {
            let joint = self.joint(node, &by_name, &mut warnings)?;
            if let Some(other) = parent_of.insert(joint.child, joint.name.clone()) {
                return Err(self.err(
                    node,
                    format!(
                        "link '{}' is the child of joint '{other}' and of joint '{}': a link has one parent in a tree (closed loops are not supported)",
                        links[joint.child].name, joint.name
                    ),
                ));
            }
            if joints.contains_key(&joint.name) {
                return Err(self.err(node, format!("a second joint named '{}'", joint.name)));
            }
            joints.insert(joint.name.clone(), (joint, node));
        }
        let roots: Vec<usize> = (0..links.len())
            .filter(|i| !parent_of.contains_key(i))
            .collect();
        let root_link = match roots.as_slice() {
            [r] => *r,
            [] => {
                // Every link has a parent: the joints form a cycle.
                let (j, node) = joints
                    .values()
                    .next()
                    .expect("links without roots have joints");
                return Err(self.err(
                    *node,
                    format!(
                        "the joints form a cycle (through joint '{}'): no root link",
                        j.name
                    ),
                ));
            }
            [a, b, ..] => {
                return Err(self.err(
                    link_nodes[*b],
                    format!(
                        "two root links (links no joint has as child): '{}' and '{}'",
                        links[*a].name, links[*b].name
                    ),
                ))
            }
        };
        // Depth first from the root, children in joint-name order.
        let mut children: HashMap<usize, Vec<&str>> = HashMap::new();
        for (name, (j, _)) in &joints {
            children.entry(j.parent).or_default().push(name);
        }
        let mut ordered = Vec::with_capacity(joints.len());
        fn visit<'j>(
            link: usize,
            children: &HashMap<usize, Vec<&'j str>>,
            joints: &'j BTreeMap<String, (Joint, Node)>,
            out: &mut Vec<Joint>,
        ) {
            if let Some(names) = children.get(&link) {
                for name in names {
                    let j = &joints[*name].0;
                    out.push(j.clone());
                    visit(j.child, children, joints, out);
                }
            }
        }
        visit(root_link, &children, &joints, &mut ordered);
        let mut visited = vec![false; links.len()];
        visited[root_link] = true;
        for j in &ordered {
            visited[j.child] = true;
        }
        if let Some(l) = visited.iter().position(|v| !v) {
            // Unreachable links with a parent: a cycle away from the root.
            let j = &parent_of[&l];
            return Err(self.err(
                joints[j].1,
                format!("the joints form a cycle through joint '{j}' (link '{}' is not reachable from the root '{}')", links[l].name, links[root_link].name),
            ));
        }
        let frames = (0..links.len())
            .filter(|l| (!children.contains_key(l) && *l != root_link) || links.len() == 1)
            .collect();
        Ok((
            RobotDescription {
                format: FORMAT_VERSION,
                name,
                root,
                root_link,
                gravity: 9.81,
                links,
                joints: ordered,
                frames,
                source: self.source.to_string(),
            },
            warnings,
        ))
    }

    fn link(&self, node: Node) -> Result<Link, ImportError> {
        let name = self.attr(node, "name")?.to_string();
        let inertial = match element(node, "inertial") {
            Some(i) => Some(self.inertial(i, &name)?),
            None => None,
        };
        let mut visuals = Vec::new();
        for v in node
            .children()
            .filter(|c| c.is_element() && c.has_tag_name("visual"))
        {
            if let Some(visual) = self.visual(v)? {
                visuals.push(visual);
            }
        }
        Ok(Link {
            name,
            inertial,
            visuals,
        })
    }

    fn inertial(&self, node: Node, link: &str) -> Result<Inertial, ImportError> {
        let origin = self.pose(node)?;
        let mass_node = element(node, "mass")
            .ok_or_else(|| self.err(node, format!("<inertial> of link '{link}' has no <mass>")))?;
        let mass = self.number_attr(mass_node, "value", None)?;
        if mass < 0.0 {
            return Err(self.err(
                mass_node,
                format!("link '{link}': mass {mass} kg is negative"),
            ));
        }
        let inode = element(node, "inertia").ok_or_else(|| {
            self.err(
                node,
                format!("<inertial> of link '{link}' has no <inertia>"),
            )
        })?;
        let mut c = [0.0; 6];
        for (k, a) in ["ixx", "ixy", "ixz", "iyy", "iyz", "izz"]
            .iter()
            .enumerate()
        {
            c[k] = self.number_attr(inode, a, Some(0.0))?;
        }
        let i = inertia_matrix(&c);
        // Rotate from the inertial frame into the link frame: I_link = R I Rᵀ.
        let r = rpy_matrix(origin.rpy);
        let il = r * i * r.transpose();
        check_inertia(&il).map_err(|why| {
            self.err(
                inode,
                format!(
                    "link '{link}': inertia [{}] {why}",
                    c.map(|v| v.to_string()).join(", ")
                ),
            )
        })?;
        Ok(Inertial {
            mass,
            com: origin.xyz,
            inertia: inertia_components(&il),
        })
    }

    fn visual(&self, node: Node) -> Result<Option<Visual>, ImportError> {
        let origin = self.pose(node)?;
        let Some(g) = element(node, "geometry") else {
            return Ok(None);
        };
        let Some(shape) = g.children().find(|c| c.is_element()) else {
            return Ok(None);
        };
        let geometry = match shape.tag_name().name() {
            "box" => Geometry::Box {
                size: self.vector(shape, "size", [0.0; 3])?,
            },
            "cylinder" => Geometry::Cylinder {
                radius: self.number_attr(shape, "radius", None)?,
                length: self.number_attr(shape, "length", None)?,
            },
            "sphere" => Geometry::Sphere {
                radius: self.number_attr(shape, "radius", None)?,
            },
            "mesh" => Geometry::Mesh {
                file: self.attr(shape, "filename")?.to_string(),
                scale: self.vector(shape, "scale", [1.0; 3])?,
            },
            _ => return Ok(None),
        };
        let rgba = match element(node, "material").and_then(|m| element(m, "color")) {
            Some(c) => match c.attribute("rgba") {
                Some(t) => {
                    let v: Vec<f64> = t
                        .split_whitespace()
                        .filter_map(|p| p.parse().ok())
                        .collect();
                    (v.len() == 4 && v.iter().all(|x| x.is_finite()))
                        .then(|| [v[0], v[1], v[2], v[3]])
                }
                None => None,
            },
            None => None,
        };
        Ok(Some(Visual {
            origin,
            geometry,
            rgba,
        }))
    }

    fn joint(
        &self,
        node: Node,
        links: &HashMap<String, usize>,
        warnings: &mut Vec<String>,
    ) -> Result<Joint, ImportError> {
        let name = self.attr(node, "name")?.to_string();
        let ty = self.attr(node, "type")?;
        let kind = match ty {
            "revolute" => JointKind::Revolute,
            "continuous" => JointKind::Continuous,
            "prismatic" => JointKind::Prismatic,
            "fixed" => JointKind::Fixed,
            "planar" | "floating" => {
                return Err(self.err(
                    node,
                    format!("joint '{name}' is of type '{ty}': only revolute, continuous, prismatic and fixed joints are supported inside the tree (use --root free for a floating base)"),
                ))
            }
            other => {
                return Err(self.err(
                    node,
                    format!("joint '{name}' has unknown type '{other}' (URDF types: revolute, continuous, prismatic, fixed, floating, planar)"),
                ))
            }
        };
        let link_of = |tag: &str| -> Result<usize, ImportError> {
            let n = element(node, tag)
                .ok_or_else(|| self.err(node, format!("joint '{name}' has no <{tag}>")))?;
            let l = self.attr(n, "link")?;
            links.get(l).copied().ok_or_else(|| {
                self.err(
                    n,
                    format!("joint '{name}': {tag} link '{l}' does not exist"),
                )
            })
        };
        let parent = link_of("parent")?;
        let child = link_of("child")?;
        if parent == child {
            return Err(self.err(node, format!("joint '{name}' connects link to itself")));
        }
        let origin = self.pose(node)?;
        let mut axis = match element(node, "axis") {
            Some(a) => self.vector(a, "xyz", [1.0, 0.0, 0.0])?,
            None => [1.0, 0.0, 0.0],
        };
        if kind.moves() {
            let n = (axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]).sqrt();
            if n < 1e-12 {
                let at = element(node, "axis").unwrap_or(node);
                return Err(self.err(at, format!("joint '{name}': the axis is zero")));
            }
            axis = axis.map(|c| c / n);
        }
        let limit = match element(node, "limit") {
            Some(l) if kind != JointKind::Fixed => Some(Limit {
                lower: self.number_attr(l, "lower", Some(0.0))?,
                upper: self.number_attr(l, "upper", Some(0.0))?,
                effort: self.number_attr(l, "effort", Some(0.0))?,
                velocity: self.number_attr(l, "velocity", Some(0.0))?,
            }),
            _ => None,
        };
        let (damping, friction) = match element(node, "dynamics") {
            Some(d) => (
                self.number_attr(d, "damping", Some(0.0))?,
                self.number_attr(d, "friction", Some(0.0))?,
            ),
            None => (0.0, 0.0),
        };
        for (what, v) in [("damping", damping), ("friction", friction)] {
            if v < 0.0 {
                let d = element(node, "dynamics").unwrap_or(node);
                return Err(self.err(d, format!("joint '{name}': {what} {v} is negative")));
            }
        }
        let mimic = match element(node, "mimic") {
            Some(m) if kind.moves() => {
                let mimic = Mimic {
                    joint: self.attr(m, "joint")?.to_string(),
                    multiplier: self.number_attr(m, "multiplier", Some(1.0))?,
                    offset: self.number_attr(m, "offset", Some(0.0))?,
                };
                warnings.push(format!(
                    "joint '{name}' mimics '{}': it becomes an independent joint (as in Pinocchio's default)",
                    mimic.joint
                ));
                Some(mimic)
            }
            _ => None,
        };
        Ok(Joint {
            name,
            kind,
            parent,
            child,
            origin,
            axis,
            limit,
            damping,
            friction,
            armature: 0.0,
            mimic,
        })
    }
}

/// The first child element of `node` with tag `tag`.
fn element<'n, 'i>(node: Node<'n, 'i>, tag: &str) -> Option<Node<'n, 'i>> {
    node.children()
        .find(|c| c.is_element() && c.has_tag_name(tag))
}

/// URDF's roll-pitch-yaw: `R = Rz(yaw) Ry(pitch) Rx(roll)`.
pub fn rpy_matrix(rpy: [f64; 3]) -> nalgebra::Matrix3<f64> {
    *nalgebra::Rotation3::from_euler_angles(rpy[0], rpy[1], rpy[2]).matrix()
}

/// A physical rotational inertia about the centre of mass: symmetric positive
/// semi-definite with principal moments obeying the triangle inequality
/// (`I1 + I2 >= I3`, …), within rounding of the largest moment.
pub fn check_inertia(i: &nalgebra::Matrix3<f64>) -> Result<(), String> {
    let e = i.symmetric_eigen().eigenvalues;
    let scale = e.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let tol = 1e-9 * scale.max(1e-300);
    if e.iter().any(|&v| v < -tol) {
        return Err(format!(
            "is not positive semi-definite (principal moments {:.3e}, {:.3e}, {:.3e})",
            e[0], e[1], e[2]
        ));
    }
    for k in 0..3 {
        if e[(k + 1) % 3] + e[(k + 2) % 3] < e[k] - tol {
            return Err(format!(
                "violates the triangle inequality (principal moments {:.3e}, {:.3e}, {:.3e})",
                e[0], e[1], e[2]
            ));
        }
    }
    Ok(())
}
