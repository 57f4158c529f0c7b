//! `packaging tree-probe`: the numbers of a generated robot's rigid-body dynamics at arbitrary
//! states, evaluated by the engine the FMU runs on and built from the description the FMU
//! carries (`resources/model.json`), for oracles outside Rust (tests/python/test_urdf_robots.py
//! compares them with Pinocchio) and for the benchmark against Pinocchio.

use robofmu::dynamics::kinematic_tree::description::RobotDescription;
use robofmu::dynamics::kinematic_tree::{KinematicTree, TreeData};
use robofmu::models::generated::{GeneratedModel, Manifest, MANIFEST};
use std::fmt::Write as _;
use std::io::Read;
use std::path::Path;
use std::time::Instant;

/// The robot description inside a generated FMU.
pub fn description(fmu: &Path) -> Result<RobotDescription, String> {
    let file = std::fs::File::open(fmu).map_err(|e| format!("{}: {e}", fmu.display()))?;
    let mut zip = zip::ZipArchive::new(file).map_err(|e| format!("{}: {e}", fmu.display()))?;
    let mut entry = zip.by_name(&format!("resources/{MANIFEST}")).map_err(|_| {
        format!(
            "{} has no resources/{MANIFEST}: not a generated robot",
            fmu.display()
        )
    })?;
    let mut bytes = Vec::new();
    entry.read_to_end(&mut bytes).map_err(|e| e.to_string())?;
    let m: Manifest = serde_json::from_slice(&bytes).map_err(|e| e.to_string())?;
    match m.model {
        GeneratedModel::KinematicTree { robot } => Ok(robot),
        GeneratedModel::MobileFlex { .. } => {
            Err("a flexible manipulator is not a kinematic tree".into())
        }
    }
}

fn rows(text: &str, width: usize) -> Result<Vec<Vec<f64>>, String> {
    let mut out = Vec::new();
    for (k, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with(|c: char| c.is_ascii_alphabetic()) {
            continue;
        }
        let v: Result<Vec<f64>, _> = line.split(',').map(|s| s.trim().parse::<f64>()).collect();
        let v = v.map_err(|e| format!("states line {}: {e}", k + 1))?;
        if v.len() != width {
            return Err(format!(
                "states line {}: {} numbers, expected nq + 3 nv = {width}",
                k + 1,
                v.len()
            ));
        }
        out.push(v);
    }
    Ok(out)
}

/// Per state row `q(nq), v(nv), tau(nv), a(nv)`: the world pose of every link (description
/// order; position, then quaternion w, x, y, z), RNEA(q, v, a), M(q) row by row, ABA(q, v,
/// tau). With `rounds`, instead the median ns per ABA call.
pub fn run(fmu: &Path, states: &str, rounds: Option<usize>) -> Result<String, String> {
    let robot = description(fmu)?;
    let tree = KinematicTree::new(&robot).map_err(|e| e.to_string())?;
    let mut data = TreeData::new(&tree);
    let (nq, nv) = (tree.nq(), tree.nv());
    let rows = rows(states, nq + 3 * nv)?;
    if let Some(rounds) = rounds {
        let mut times = Vec::with_capacity(rounds);
        let mut sink = 0.0;
        for _ in 0..rounds {
            let t = Instant::now();
            for r in &rows {
                let (q, rest) = r.split_at(nq);
                let a = tree
                    .aba(q, &rest[..nv], &rest[nv..2 * nv], &mut data)
                    .map_err(|e| e.to_string())?;
                sink += a[0];
            }
            times.push(t.elapsed().as_nanos() as f64 / rows.len() as f64);
        }
        times.sort_by(f64::total_cmp);
        return Ok(format!(
            "{:.1} ns per aba ({} states, {rounds} rounds; checksum {sink:e})\n",
            times[rounds / 2],
            rows.len()
        ));
    }
    let mut out = String::new();
    for r in &rows {
        let (q, rest) = r.split_at(nq);
        let (v, rest) = rest.split_at(nv);
        let (tau, a) = rest.split_at(nv);
        let mut vals: Vec<f64> = Vec::new();
        tree.forward_kinematics(q, &mut data);
        for l in 0..robot.links.len() {
            let (rot, pos) = tree.link_pose(&data, l);
            vals.extend(pos.iter());
            let uq = nalgebra::UnitQuaternion::from_matrix(&rot);
            let uq = if uq.w < 0.0 {
                -uq.into_inner()
            } else {
                uq.into_inner()
            };
            vals.extend([uq.w, uq.i, uq.j, uq.k]);
        }
        vals.extend(tree.rnea(q, v, a, &mut data).iter());
        let m = tree.mass_matrix(q, &mut data);
        for i in 0..nv {
            for j in 0..nv {
                vals.push(m[(i, j)]);
            }
        }
        vals.extend(
            tree.aba(q, v, tau, &mut data)
                .map_err(|e| e.to_string())?
                .iter(),
        );
        let line: Vec<String> = vals.iter().map(|x| format!("{x:e}")).collect();
        writeln!(out, "{}", line.join(",")).expect("write to string");
    }
    Ok(out)
}
