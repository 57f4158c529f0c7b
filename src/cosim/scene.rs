//! 3D drawing of a model at one state: a list of solid parts placed in the world frame (z up,
//! metres). The same parts, in the same order, are drawn at every sample of a run, so a
//! viewer only moves them. Models build it (`Model::scene`); the viewer (`crate::view`) knows
//! nothing of robots.

use super::model::Sketch;
use nalgebra::{Matrix3, Rotation3, UnitQuaternion, Vector3};

/// What a part is, in its own frame: cylinders run along the local z axis.
#[derive(Debug, Clone, PartialEq)]
pub enum Shape {
    /// Cylinder of diameter `size[0]` (= `size[1]`) and length `size[2]`, centred.
    Cylinder,
    /// Box of edges `size`, centred.
    Box,
    /// Ellipsoid of diameters `size` (a sphere when they are equal), centred.
    Sphere,
    /// The x (red), y (green), z (blue) axes of a frame, each `size[0]` long.
    Axes,
    /// A mesh file of the FMU's `resources/` (STL), scaled by `size` (a URDF visual).
    Mesh(String),
}

/// One solid part: shape, placement (world from part) and size.
#[derive(Debug, Clone, PartialEq)]
pub struct Part {
    pub shape: Shape,
    pub position: [f64; 3],
    /// Unit quaternion (w, x, y, z), world from part.
    pub orientation: [f64; 4],
    pub size: [f64; 3],
    /// sRGB colour.
    pub color: [u8; 3],
}

/// Colours shared by the models, so that the same kind of body looks the same everywhere.
pub mod colors {
    pub const LINK: [u8; 3] = [60, 110, 180];
    pub const JOINT: [u8; 3] = [230, 140, 40];
    pub const BASE: [u8; 3] = [120, 120, 120];
    pub const PLATFORM: [u8; 3] = [70, 150, 90];
    pub const LEG: [u8; 3] = [180, 70, 60];
    pub const TOOL: [u8; 3] = [200, 60, 160];
    pub const WHEEL: [u8; 3] = [40, 40, 40];
}

fn quaternion_of(rot: &Matrix3<f64>) -> [f64; 4] {
    let q = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(*rot));
    [q.w, q.i, q.j, q.k]
}

/// The rotation taking the local z axis onto `dir` (any unit or non-zero vector).
fn z_onto(dir: &Vector3<f64>) -> Matrix3<f64> {
    let z = Vector3::z();
    match UnitQuaternion::rotation_between(&z, dir) {
        Some(q) => q.to_rotation_matrix().into_inner(),
        // dir = −z (or zero): a half turn about x.
        None if dir.z < 0.0 => {
            Rotation3::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI).into_inner()
        }
        None => Matrix3::identity(),
    }
}

impl Part {
    /// A part of `shape` at `position` with rotation `rot` (world from part).
    pub fn placed(
        shape: Shape,
        position: Vector3<f64>,
        rot: &Matrix3<f64>,
        size: [f64; 3],
        color: [u8; 3],
    ) -> Part {
        Part {
            shape,
            position: position.into(),
            orientation: quaternion_of(rot),
            size,
            color,
        }
    }

    /// A link drawn as a cylinder of `radius` from `a` to `b`.
    pub fn rod(a: Vector3<f64>, b: Vector3<f64>, radius: f64, color: [u8; 3]) -> Part {
        let d = b - a;
        let rot = z_onto(&d);
        let size = [2.0 * radius, 2.0 * radius, d.norm()];
        Part::placed(Shape::Cylinder, (a + b) / 2.0, &rot, size, color)
    }

    /// A joint drawn as a cylinder of `radius` and `length` centred at `center` along `axis`.
    pub fn joint(center: Vector3<f64>, axis: Vector3<f64>, radius: f64, length: f64) -> Part {
        let rot = z_onto(&axis);
        let size = [2.0 * radius, 2.0 * radius, length];
        Part::placed(Shape::Cylinder, center, &rot, size, colors::JOINT)
    }

    pub fn with_color(mut self, color: [u8; 3]) -> Part {
        self.color = color;
        self
    }

    pub fn sphere(center: Vector3<f64>, radius: f64, color: [u8; 3]) -> Part {
        let d = 2.0 * radius;
        Part::placed(Shape::Sphere, center, &Matrix3::identity(), [d; 3], color)
    }

    /// The axes of the frame at `origin` with rotation `rot` (world from frame).
    pub fn axes(origin: Vector3<f64>, rot: &Matrix3<f64>, length: f64) -> Part {
        Part::placed(Shape::Axes, origin, rot, [length; 3], [0, 0, 0])
    }
}

/// A model's 3D drawing at one state, plus lines of text the viewer shows with it (e.g. the
/// magnification of drawn deflections).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Scene {
    pub parts: Vec<Part>,
    pub notes: Vec<String>,
}

impl Scene {
    /// Cylinders between consecutive points of `points` (a bent link drawn piecewise).
    pub fn tube(&mut self, points: &[Vector3<f64>], radius: f64, color: [u8; 3]) {
        for w in points.windows(2) {
            self.parts.push(Part::rod(w[0], w[1], radius, color));
        }
    }

    /// The default drawing of a model without its own: the sketch's polylines as rods and
    /// its dots as spheres, sized from the sketch's extent.
    pub fn from_sketch(s: &Sketch) -> Scene {
        let pts: Vec<Vector3<f64>> = s
            .polylines
            .iter()
            .flatten()
            .chain(&s.dots)
            .map(|p| Vector3::from(*p))
            .collect();
        let extent = pts
            .iter()
            .flat_map(|a| pts.iter().map(move |b| (a - b).norm()))
            .fold(0.0, f64::max)
            .max(1e-3);
        let mut scene = Scene::default();
        for line in &s.polylines {
            let line: Vec<Vector3<f64>> = line.iter().map(|p| Vector3::from(*p)).collect();
            scene.tube(&line, 0.01 * extent, colors::LINK);
        }
        for d in &s.dots {
            scene.parts.push(Part::sphere(
                Vector3::from(*d),
                0.02 * extent,
                colors::JOINT,
            ));
        }
        scene
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A rod's cylinder, mapped back to the world, ends exactly at the two points it joins.
    #[test]
    fn rod_ends_at_its_points() {
        let cases = [
            (Vector3::new(0.1, -0.2, 0.3), Vector3::new(0.5, 0.4, -0.1)),
            (Vector3::zeros(), Vector3::new(0.0, 0.0, -2.0)),
            (Vector3::zeros(), Vector3::new(0.0, 0.0, 2.0)),
        ];
        for (a, b) in cases {
            let p = Part::rod(a, b, 0.01, colors::LINK);
            let [w, x, y, z] = p.orientation;
            let q = UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(w, x, y, z));
            let c = Vector3::from(p.position);
            let half = q * Vector3::new(0.0, 0.0, p.size[2] / 2.0);
            assert!(((c + half) - b).norm() < 1e-12, "{a} {b}");
            assert!(((c - half) - a).norm() < 1e-12, "{a} {b}");
        }
    }
}
