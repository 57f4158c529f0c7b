//! `packaging op-count`: the operation count of one evaluation of the equations of motion of
//! Korayem & Shafei over the growth grid (table, fit against Table 1) and the figure
//! `doc/op_count_growth.svg`, two panels like Korayem & Shafei's Figs. 3–4: non-trivial products
//! against m at n = 2, 3 and against n at m = 1, 2, 3, ours (solid) and Table 1 (dashed).

use robofmu::dynamics::flexible::op_count::{self, GrowthRow, TABLE1_PRODUCTS};
use std::fmt::Write;
use std::path::Path;

const COLOURS: [&str; 3] = ["#1f77b4", "#d62728", "#2ca02c"];

/// Computes the counts, writes the figure to `out` and returns the table.
pub fn run(out: &Path) -> Result<String, String> {
    let rows = op_count::growth(&op_count::growth_grid()).map_err(|e| e.to_string())?;
    if let Some(dir) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    }
    std::fs::write(out, figure(&rows)).map_err(|e| format!("{}: {e}", out.display()))?;
    Ok(op_count::report(&rows))
}

struct Series {
    label: String,
    colour: &'static str,
    dashed: bool,
    points: Vec<(f64, f64)>,
}

/// Ours and Table 1 at the rows where `fixed` picks the held count and `free` the abscissa.
fn series(
    rows: &[GrowthRow],
    held: &[usize],
    name: &str,
    fixed: fn(&GrowthRow) -> usize,
    free: fn(&GrowthRow) -> usize,
) -> Vec<Series> {
    let mut out = Vec::new();
    for (k, &h) in held.iter().enumerate() {
        let mut pts: Vec<&GrowthRow> = rows.iter().filter(|r| fixed(r) == h).collect();
        pts.sort_by_key(|r| free(r));
        out.push(Series {
            label: format!("ours, {name} = {h}"),
            colour: COLOURS[k],
            dashed: false,
            points: pts
                .iter()
                .map(|r| (free(r) as f64, r.equations.products() as f64))
                .collect(),
        });
        out.push(Series {
            label: format!("Table 1, {name} = {h}"),
            colour: COLOURS[k],
            dashed: true,
            points: pts
                .iter()
                .map(|r| {
                    let v = op_count::polynomial(&TABLE1_PRODUCTS, r.n, r.m);
                    (free(r) as f64, v)
                })
                .collect(),
        });
    }
    out
}

/// A tick step of 1, 2 or 5 × 10^k giving at most 8 intervals up to `max`.
fn tick_step(max: f64) -> f64 {
    let raw = max / 8.0;
    let p = 10f64.powf(raw.log10().floor());
    [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|f| f * p)
        .find(|s| *s >= raw)
        .unwrap_or(10.0 * p)
}

/// One panel with its plot area at (x0, y0), size w × h.
fn panel(svg: &mut String, x0: f64, y0: f64, title: &str, xlabel: &str, series: &[Series]) {
    let (w, h) = (360.0, 270.0);
    let xmax = series
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p.0))
        .fold(1.0, f64::max);
    let ymax_data = series
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p.1))
        .fold(1.0, f64::max);
    let step = tick_step(ymax_data);
    let ymax = (ymax_data / step).ceil() * step;
    let (xmin, xmax) = (1.0, xmax);
    let px = |x: f64| x0 + (x - xmin) / (xmax - xmin) * w;
    let py = |y: f64| y0 + h - y / ymax * h;
    let _ = writeln!(
        svg,
        r##"<text x="{:.1}" y="{:.1}" text-anchor="middle" font-weight="bold">{title}</text>"##,
        x0 + w / 2.0,
        y0 - 12.0
    );
    let mut y = 0.0;
    while y <= ymax + 0.5 * step {
        let _ = writeln!(
            svg,
            r##"<line x1="{x0:.1}" y1="{0:.1}" x2="{1:.1}" y2="{0:.1}" stroke="#ddd"/><text x="{2:.1}" y="{3:.1}" text-anchor="end">{y}</text>"##,
            py(y),
            x0 + w,
            x0 - 6.0,
            py(y) + 4.0
        );
        y += step;
    }
    for x in (xmin as usize)..=(xmax as usize) {
        let _ = writeln!(
            svg,
            r##"<line x1="{0:.1}" y1="{1:.1}" x2="{0:.1}" y2="{2:.1}" stroke="#ddd"/><text x="{0:.1}" y="{3:.1}" text-anchor="middle">{x}</text>"##,
            px(x as f64),
            y0,
            y0 + h,
            y0 + h + 16.0
        );
    }
    let _ = writeln!(
        svg,
        r##"<rect x="{x0:.1}" y="{y0:.1}" width="{w}" height="{h}" fill="none" stroke="#000"/><text x="{:.1}" y="{:.1}" text-anchor="middle">{xlabel}</text><text transform="translate({:.1},{:.1}) rotate(-90)" text-anchor="middle">products per evaluation</text>"##,
        x0 + w / 2.0,
        y0 + h + 34.0,
        x0 - 52.0,
        y0 + h / 2.0
    );
    for (k, s) in series.iter().enumerate() {
        let path: Vec<String> = s
            .points
            .iter()
            .map(|&(x, y)| format!("{:.1},{:.1}", px(x), py(y)))
            .collect();
        let dash = if s.dashed {
            r#" stroke-dasharray="6,4""#
        } else {
            ""
        };
        let _ = writeln!(
            svg,
            r##"<polyline points="{}" fill="none" stroke="{}" stroke-width="1.8"{dash}/>"##,
            path.join(" "),
            s.colour
        );
        if !s.dashed {
            for &(x, y) in &s.points {
                let _ = writeln!(
                    svg,
                    r##"<circle cx="{:.1}" cy="{:.1}" r="3" fill="{}"/>"##,
                    px(x),
                    py(y),
                    s.colour
                );
            }
        }
        // Legend, top left inside the plot area.
        let ly = y0 + 16.0 + 15.0 * k as f64;
        let _ = writeln!(
            svg,
            r##"<line x1="{:.1}" y1="{ly:.1}" x2="{:.1}" y2="{ly:.1}" stroke="{}" stroke-width="1.8"{dash}/><text x="{:.1}" y="{:.1}">{}</text>"##,
            x0 + 10.0,
            x0 + 34.0,
            s.colour,
            x0 + 40.0,
            ly + 4.0,
            s.label
        );
    }
}

/// The two-panel figure as SVG text.
pub fn figure(rows: &[GrowthRow]) -> String {
    let mut svg = String::from(
        r##"<svg xmlns="http://www.w3.org/2000/svg" width="900" height="370" viewBox="0 0 900 370" font-family="sans-serif" font-size="12">
<rect width="900" height="370" fill="#fff"/>
"##,
    );
    let by_m = series(rows, &[2, 3], "n", |r| r.n, |r| r.m);
    panel(
        &mut svg,
        80.0,
        40.0,
        "constant n (Korayem & Shafei, Fig. 3), mobile base",
        "m (bending modes per link)",
        &by_m,
    );
    let by_n = series(rows, &[1, 2, 3], "m", |r| r.m, |r| r.n);
    panel(
        &mut svg,
        520.0,
        40.0,
        "constant m (Korayem & Shafei, Fig. 4), mobile base",
        "n (flexible links)",
        &by_n,
    );
    svg.push_str("</svg>\n");
    svg
}
