//! `packaging tree-probe`: the numbers of a generated robot's rigid-body dynamics at arbitrary
//! states, evaluated by the engine the FMU runs on and built from the description the FMU
//! carries (`resources/model.json`), for oracles outside Rust (tests/python/test_urdf_robots.py
//! compares them with Pinocchio) and for the benchmark against Pinocchio.

use nalgebra::{Const, U1};
use num_dual::{Dual64, DualSVec64};
use robofmu::dynamics::kinematic_tree::description::RobotDescription;
use robofmu::dynamics::kinematic_tree::{AbaDerivatives, KinematicTree, TreeData};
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

/// "<median ns> ns per <what> …": `f` over every row, `rounds` times; the median over rounds
/// of the mean time per row. The sum of what `f` returns is printed, so that nothing is
/// optimised away.
fn timed(
    rows: &[Vec<f64>],
    rounds: usize,
    what: &str,
    mut f: impl FnMut(&[f64]) -> Result<f64, String>,
) -> Result<String, String> {
    let mut times = Vec::with_capacity(rounds);
    let mut sink = 0.0;
    for _ in 0..rounds {
        let t = Instant::now();
        for r in rows {
            sink += f(r)?;
        }
        times.push(t.elapsed().as_nanos() as f64 / rows.len() as f64);
    }
    times.sort_by(f64::total_cmp);
    Ok(format!(
        "{:.1} ns per {what} ({} states, {rounds} rounds; checksum {sink:e})\n",
        times[rounds / 2],
        rows.len()
    ))
}

/// The Jacobian of ABA with respect to `x = [q, v, tau]` by forward-mode dual numbers, one
/// ABA evaluation in `Dual64` per column (as fmi2GetDirectionalDerivative computes each
/// column): `jac[i * x.len() + j] = ∂q̈_i/∂x_j`. `seeded` is scratch of the length of `x`.
fn aba_jacobian(
    tree: &KinematicTree<Dual64>,
    data: &mut TreeData<Dual64>,
    x: &[f64],
    seeded: &mut [Dual64],
    jac: &mut [f64],
) -> Result<(), String> {
    let (nq, nv) = (tree.nq(), tree.nv());
    for (s, &v) in seeded.iter_mut().zip(x) {
        *s = Dual64::from(v);
    }
    for j in 0..x.len() {
        seeded[j].eps = 1.0;
        let (q, rest) = seeded.split_at(nq);
        let a = tree
            .aba(q, &rest[..nv], &rest[nv..2 * nv], data)
            .map_err(|e| e.to_string())?;
        for (i, ai) in a.iter().enumerate() {
            jac[i * x.len() + j] = ai.eps;
        }
        seeded[j].eps = 0.0;
    }
    Ok(())
}

/// The same Jacobian by one ABA evaluation in vector dual numbers over all `W = x.len()`
/// directions at once: the real part of ABA is computed once, not once per column.
fn aba_jacobian_vec<const W: usize>(
    tree: &KinematicTree<DualSVec64<W>>,
    data: &mut TreeData<DualSVec64<W>>,
    x: &[f64],
    seeded: &mut [DualSVec64<W>],
    jac: &mut [f64],
) -> Result<(), String> {
    let (nq, nv) = (tree.nq(), tree.nv());
    for (j, (s, &v)) in seeded.iter_mut().zip(x).enumerate() {
        *s = DualSVec64::<W>::from_re(v).derivative(j);
    }
    let (q, rest) = seeded.split_at(nq);
    let a = tree
        .aba(q, &rest[..nv], &rest[nv..2 * nv], data)
        .map_err(|e| e.to_string())?;
    for (i, ai) in a.iter().enumerate() {
        let d = ai.eps.unwrap_generic(Const::<W>, U1);
        jac[i * W..(i + 1) * W].copy_from_slice(d.as_slice());
    }
    Ok(())
}

/// `run_jacobian` in vector duals of width W = nq + 2 nv.
fn run_jacobian_vec<const W: usize>(
    robot: &RobotDescription,
    rows: &[Vec<f64>],
    rounds: Option<usize>,
) -> Result<JacobianRun, String> {
    let tree = KinematicTree::new(robot)
        .map_err(|e| e.to_string())?
        .cast::<DualSVec64<W>>();
    let mut data = TreeData::new(&tree);
    let nv = tree.nv();
    let mut seeded = vec![DualSVec64::<W>::from_re(0.0); W];
    let mut jac = vec![0.0; nv * W];
    if let Some(rounds) = rounds {
        let t = timed(rows, rounds, "Jacobian of aba (vector duals)", |r| {
            aba_jacobian_vec(&tree, &mut data, &r[..W], &mut seeded, &mut jac)?;
            Ok(jac[jac.len() - 1])
        })?;
        return Ok(JacobianRun::Timed(t));
    }
    let mut out = Vec::with_capacity(rows.len());
    for r in rows {
        aba_jacobian_vec(&tree, &mut data, &r[..W], &mut seeded, &mut jac)?;
        out.push(jac.clone());
    }
    Ok(JacobianRun::Values(out))
}

enum JacobianRun {
    Timed(String),
    Values(Vec<Vec<f64>>),
}

/// `--jacobian`: per state row, ∂q̈/∂q (nv × nq), ∂q̈/∂v, ∂q̈/∂tau, each row-major; with
/// `rounds`, instead the median ns per full Jacobian (nq + 2 nv dual ABA evaluations, or with
/// `vector` one ABA in vector duals of width nq + 2 nv; the widths of 4 to 9 joints).
pub fn run_jacobian(
    fmu: &Path,
    states: &str,
    rounds: Option<usize>,
    vector: bool,
) -> Result<String, String> {
    let robot = description(fmu)?;
    let tree = KinematicTree::new(&robot)
        .map_err(|e| e.to_string())?
        .cast::<Dual64>();
    let mut data = TreeData::new(&tree);
    let (nq, nv) = (tree.nq(), tree.nv());
    let rows = rows(states, nq + 3 * nv)?;
    let width = nq + 2 * nv;
    let mut seeded = vec![Dual64::from(0.0); width];
    let mut jac = vec![0.0; nv * width];
    let values = if vector {
        let run = match width {
            12 => run_jacobian_vec::<12>(&robot, &rows, rounds),
            15 => run_jacobian_vec::<15>(&robot, &rows, rounds),
            18 => run_jacobian_vec::<18>(&robot, &rows, rounds),
            21 => run_jacobian_vec::<21>(&robot, &rows, rounds),
            24 => run_jacobian_vec::<24>(&robot, &rows, rounds),
            27 => run_jacobian_vec::<27>(&robot, &rows, rounds),
            _ => Err(format!(
                "--vector: no vector-dual width {width} (4 to 9 joints)"
            )),
        }?;
        match run {
            JacobianRun::Timed(t) => return Ok(t),
            JacobianRun::Values(v) => Some(v),
        }
    } else {
        None
    };
    if let Some(rounds) = rounds {
        return timed(&rows, rounds, "Jacobian of aba", |r| {
            aba_jacobian(&tree, &mut data, &r[..width], &mut seeded, &mut jac)?;
            Ok(jac[jac.len() - 1])
        });
    }
    let mut out = String::new();
    for (k, r) in rows.iter().enumerate() {
        match &values {
            Some(v) => jac.copy_from_slice(&v[k]),
            None => aba_jacobian(&tree, &mut data, &r[..width], &mut seeded, &mut jac)?,
        }
        let mut vals: Vec<f64> = Vec::with_capacity(nv * width);
        for (start, len) in [(0, nq), (nq, nv), (nq + nv, nv)] {
            for i in 0..nv {
                vals.extend(&jac[i * width + start..i * width + start + len]);
            }
        }
        let line: Vec<String> = vals.iter().map(|x| format!("{x:e}")).collect();
        writeln!(out, "{}", line.join(",")).expect("write to string");
    }
    Ok(out)
}

/// `--jacobian --analytic`: the same rows as `run_jacobian` by the analytical derivatives
/// (`KinematicTree::aba_derivatives`: RNEA derivatives, CRBA, Cholesky; fixed root only);
/// with `rounds`, the median ns per full Jacobian (q̈ included).
pub fn run_jacobian_analytic(
    fmu: &Path,
    states: &str,
    rounds: Option<usize>,
) -> Result<String, String> {
    let robot = description(fmu)?;
    let tree = KinematicTree::new(&robot).map_err(|e| e.to_string())?;
    if !tree.has_analytic_derivatives() {
        return Err("--analytic: a free-floating root has no analytical path (use duals)".into());
    }
    let mut d = AbaDerivatives::new(&tree);
    let nv = tree.nv();
    let rows = rows(states, 4 * nv)?;
    let eval = |r: &[f64], d: &mut AbaDerivatives| {
        tree.aba_derivatives(&r[..nv], &r[nv..2 * nv], &r[2 * nv..3 * nv], d)
            .map_err(|e| e.to_string())
    };
    if let Some(rounds) = rounds {
        return timed(&rows, rounds, "Jacobian of aba (analytical)", |r| {
            eval(r, &mut d)?;
            Ok(d.dqdd_dq()[(nv - 1, nv - 1)] + d.dqdd_dv()[(0, 0)] + d.dqdd_dtau()[(0, 0)])
        });
    }
    let mut out = String::new();
    for r in &rows {
        eval(r, &mut d)?;
        let mut vals: Vec<f64> = Vec::with_capacity(3 * nv * nv);
        for m in [d.dqdd_dq(), d.dqdd_dv(), d.dqdd_dtau()] {
            for i in 0..nv {
                vals.extend(m.row(i).iter());
            }
        }
        let line: Vec<String> = vals.iter().map(|x| format!("{x:e}")).collect();
        writeln!(out, "{}", line.join(",")).expect("write to string");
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
        return timed(&rows, rounds, "aba", |r| {
            let (q, rest) = r.split_at(nq);
            let a = tree
                .aba(q, &rest[..nv], &rest[nv..2 * nv], &mut data)
                .map_err(|e| e.to_string())?;
            Ok(a[0])
        });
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
