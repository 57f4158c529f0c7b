//! `model.png` of an FMU: the model's sketch at its initial state, drawn in an oblique
//! projection (x to the right, z up, y receding).

use crate::fmi2::catalog::FmuEntry;
use tiny_skia::{Color, FillRule, Paint, PathBuilder, Pixmap, Stroke, Transform};

const SIZE: u32 = 256;

fn project(p: &[f64; 3]) -> (f64, f64) {
    // Cabinet-like projection: y recedes up-right at 30°, half length.
    let (c, s) = (
        30f64.to_radians().cos() * 0.5,
        30f64.to_radians().sin() * 0.5,
    );
    (p[0] + c * p[1], p[2] + s * p[1])
}

pub fn draw(e: &FmuEntry) -> Result<Vec<u8>, String> {
    let mut unit = e.instantiate();
    let sketch = unit
        .sketch()
        .map_err(|err| format!("{}: cannot draw: {err}", e.interface.model_identifier))?;
    let mut pixmap = Pixmap::new(SIZE, SIZE).ok_or("pixmap")?;
    pixmap.fill(Color::from_rgba8(250, 250, 250, 255));
    let pts: Vec<(f64, f64)> = sketch
        .polylines
        .iter()
        .flatten()
        .chain(&sketch.dots)
        .map(project)
        .collect();
    if pts.is_empty() {
        return pixmap.encode_png().map_err(|e| e.to_string());
    }
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for (x, y) in &pts {
        x0 = x0.min(*x);
        x1 = x1.max(*x);
        y0 = y0.min(*y);
        y1 = y1.max(*y);
    }
    let span = (x1 - x0).max(y1 - y0).max(1e-6);
    let scale = 0.8 * SIZE as f64 / span;
    let (cx, cy) = ((x0 + x1) / 2.0, (y0 + y1) / 2.0);
    let to_px = |p: &[f64; 3]| {
        let (x, y) = project(p);
        (
            (SIZE as f64 / 2.0 + (x - cx) * scale) as f32,
            (SIZE as f64 / 2.0 - (y - cy) * scale) as f32,
        )
    };
    // Ground line under the base.
    let mut paint = Paint {
        anti_alias: true,
        ..Paint::default()
    };
    paint.set_color_rgba8(150, 150, 150, 255);
    let mut pb = PathBuilder::new();
    let ground = to_px(&[x0.min(0.0), 0.0, 0.0]).1;
    pb.move_to(8.0, ground);
    pb.line_to(SIZE as f32 - 8.0, ground);
    if let Some(path) = pb.finish() {
        let stroke = Stroke {
            width: 2.0,
            ..Stroke::default()
        };
        pixmap.stroke_path(&path, &paint, &stroke, Transform::identity(), None);
    }
    paint.set_color_rgba8(30, 90, 160, 255);
    for line in &sketch.polylines {
        let mut pb = PathBuilder::new();
        for (k, p) in line.iter().enumerate() {
            let (x, y) = to_px(p);
            if k == 0 {
                pb.move_to(x, y);
            } else {
                pb.line_to(x, y);
            }
        }
        if let Some(path) = pb.finish() {
            let stroke = Stroke {
                width: 7.0,
                line_cap: tiny_skia::LineCap::Round,
                ..Stroke::default()
            };
            pixmap.stroke_path(&path, &paint, &stroke, Transform::identity(), None);
        }
    }
    paint.set_color_rgba8(200, 70, 40, 255);
    for d in &sketch.dots {
        let (x, y) = to_px(d);
        if let Some(c) = PathBuilder::from_circle(x, y, 6.0) {
            pixmap.fill_path(&c, &paint, FillRule::Winding, Transform::identity(), None);
        }
    }
    pixmap.encode_png().map_err(|e| e.to_string())
}
