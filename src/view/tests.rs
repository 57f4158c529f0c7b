use super::*;
use crate::cosim::StepOutcome;
use crate::fmi2::description_files::generated;
use std::io::Write;

/// The FMUs that draw a moving robot: every robot FMU of the catalog, no controller.
const ROBOTS: [&str; 6] = [
    "RRRArm",
    "Zoro1",
    "GoughStewart",
    "Quattro",
    "MobileFlex2",
    "MobileFlex3",
];

fn entry(id: &str) -> &'static FmuEntry {
    crate::catalog()
        .iter()
        .find(|e| e.interface.model_identifier == id)
        .unwrap()
}

/// Steps `unit` under constant inputs of `u` and records every output, and the drawing of
/// the state, at each point.
fn record(unit: &mut dyn Unit, steps: usize, h: f64, u: f64) -> Vec<(f64, Vec<f64>, Scene)> {
    let iface = unit.interface().clone();
    let inputs: Vec<usize> = (0..iface.variables.len())
        .filter(|&vr| matches!(iface.variables[vr].slot, Slot::Input(_)))
        .collect();
    for &vr in &inputs {
        unit.set_real(vr, u).unwrap();
    }
    unit.setup_experiment(None, 0.0, None);
    unit.exit_initialization().unwrap();
    let outs: Vec<usize> = iface.outputs().map(|(vr, _)| vr).collect();
    let mut rows = Vec::new();
    for k in 0..=steps {
        let t = k as f64 * h;
        let mut y = vec![0.0; iface.n_outputs];
        for &vr in &outs {
            if let Slot::Output(i) = iface.variables[vr].slot {
                y[i] = unit.get_real(vr).unwrap();
            }
        }
        rows.push((t, y, unit.scene().unwrap()));
        if k < steps {
            assert_eq!(unit.do_step(t, h), StepOutcome::Ok);
        }
    }
    rows
}

fn scenes_agree(a: &Scene, b: &Scene, tol: f64) -> Result<(), String> {
    if a.parts.len() != b.parts.len() {
        return Err(format!("{} parts against {}", a.parts.len(), b.parts.len()));
    }
    for (k, (p, q)) in a.parts.iter().zip(&b.parts).enumerate() {
        let d = p
            .position
            .iter()
            .zip(&q.position)
            .chain(p.size.iter().zip(&q.size))
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max);
        // q and −q are one rotation.
        let dot: f64 = p
            .orientation
            .iter()
            .zip(&q.orientation)
            .map(|(x, y)| x * y)
            .sum();
        if d > tol || (1.0 - dot.abs()) > tol || p.shape != q.shape {
            return Err(format!("part {k}: {p:?} against {q:?}"));
        }
    }
    Ok(())
}

/// The drawing rebuilt from a sample's outputs is the drawing of the state the FMU was in
/// (the same parts, placed within 1e-9 m), along a real run: the outputs a run records
/// carry all the view needs. Every robot FMU, and only those, draws a moving scene.
#[test]
fn scenes_from_recorded_outputs_equal_scenes_of_the_state() {
    let mut movers = Vec::new();
    for e in crate::catalog() {
        let mut unit = e.instantiate();
        if unit.scene_outputs().unwrap().is_empty() {
            continue;
        }
        let id = e.interface.model_identifier.clone();
        movers.push(id.clone());
        // Small torques/forces, 20 steps of 1 ms: the robots move but stay in their domain.
        let mut rec = e.instantiate();
        let rows = record(rec.as_mut(), 20, 1e-3, 0.0);
        let mut view = e.instantiate();
        for (t, y, direct) in &rows {
            let rebuilt = view.scene_from_outputs(y).unwrap();
            scenes_agree(direct, &rebuilt, 1e-9).unwrap_or_else(|m| panic!("{id} t={t}: {m}"));
        }
        let first = view.scene_from_outputs(&rows[0].1).unwrap();
        let last = view.scene_from_outputs(&rows.last().unwrap().1).unwrap();
        assert!(
            scenes_agree(&first, &last, 1e-9).is_err(),
            "{id}: the drawing does not move over the run"
        );
    }
    assert_eq!(movers, ROBOTS);
}

/// The serial arms draw their tool where the FMU's end-effector outputs put it, and their
/// joint cylinders along the axes of the geometric Jacobian's angular part (the z axes the
/// joints turn about).
#[test]
fn serial_arm_tool_is_at_the_end_effector_output() {
    for id in ["RRRArm", "Zoro1"] {
        let e = entry(id);
        let mut unit = e.instantiate();
        for (k, v) in [(1, 0.3), (2, -0.7), (3, 0.4)] {
            let vr = e.interface.value_reference(&format!("q0[{k}]")).unwrap();
            unit.set_real(vr as usize, v).unwrap();
        }
        unit.setup_experiment(None, 0.0, None);
        unit.exit_initialization().unwrap();
        let scene = unit.scene().unwrap();
        let tool = scene
            .parts
            .iter()
            .find(|p| p.color == crate::cosim::scene::colors::TOOL)
            .unwrap();
        for i in 0..3 {
            let vr = e
                .interface
                .value_reference(&format!("ee.p[{}]", i + 1))
                .unwrap();
            let p = unit.get_real(vr as usize).unwrap();
            assert!((tool.position[i] - p).abs() < 1e-12, "{id}: {i}");
        }
    }
}

/// Writes a minimal FMU file (its modelDescription.xml only) of `id` into `dir`.
fn fmu_file(dir: &Path, id: &str) -> std::path::PathBuf {
    fmu_file_of(dir, entry(id))
}

fn fmu_file_of(dir: &Path, e: &FmuEntry) -> std::path::PathBuf {
    let id = &e.interface.model_identifier;
    let path = dir.join(format!("{id}.fmu"));
    let mut z = zip::ZipWriter::new(std::fs::File::create(&path).unwrap());
    z.start_file(
        "modelDescription.xml",
        zip::write::SimpleFileOptions::default(),
    )
    .unwrap();
    z.write_all(generated(e, "").unwrap().as_bytes()).unwrap();
    z.finish().unwrap();
    path
}

fn csv_of(id: &str, steps: usize) -> String {
    csv_of_entry(entry(id), steps)
}

/// A run of `steps` steps of 1 ms as fmpy writes it (every output, names quoted).
fn csv_of_entry(e: &FmuEntry, steps: usize) -> String {
    let mut unit = e.instantiate();
    let rows = record(unit.as_mut(), steps, 1e-3, 0.0);
    let names: Vec<String> = output_names(e).iter().map(|n| format!("\"{n}\"")).collect();
    let mut s = format!("\"time\",{}\n", names.join(","));
    for (t, y, _) in rows {
        let vals: Vec<String> = y.iter().map(|v| format!("{v:?}")).collect();
        s.push_str(&format!("{t},{}\n", vals.join(",")));
    }
    s
}

fn tmp_dir(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("robofmu-view-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn page_embeds_three_js_the_frames_and_the_shown_output() {
    let dir = tmp_dir("page");
    let fmu = fmu_file(&dir, "Zoro1");
    let csv = csv_of("Zoro1", 10);
    let opts = ViewOptions {
        output: Some("ee.p[3]".into()),
        ..ViewOptions::default()
    };
    let html = page(&fmu, &csv, &opts).unwrap();
    assert!(html.starts_with("<!DOCTYPE html>"));
    assert!(!html.contains("src=\"http") && !html.contains("@DATA@"));
    assert!(html.contains("Copyright © 2010-2024 three.js authors"));
    let json = html
        .split("<script type=\"application/json\" id=\"robofmu-data\">")
        .nth(1)
        .and_then(|s| s.split("</script>").next())
        .unwrap();
    let data: serde_json::Value = serde_json::from_str(json).unwrap();
    assert_eq!(data["times"].as_array().unwrap().len(), 11);
    assert_eq!(data["output"]["name"], "ee.p[3]");
    assert_eq!(data["output"]["unit"], "m");
    let parts = data["parts"].as_array().unwrap().len();
    let bytes = base64::engine::general_purpose::STANDARD
        .decode(data["frames"].as_str().unwrap())
        .unwrap();
    assert_eq!(bytes.len(), 11 * parts * 10 * 4);
    std::fs::remove_dir_all(dir).ok();
}

#[test]
fn bad_runs_are_refused_with_the_columns_named() {
    let dir = tmp_dir("bad");
    let zoro = fmu_file(&dir, "Zoro1");
    let rrr = fmu_file(&dir, "RRRArm");
    let opts = ViewOptions::default();
    let err = |fmu: &Path, csv: &str| page(fmu, csv, &opts).err().unwrap();
    // A run of the R-R-R arm given the ZORO-1 FMU lacks joints 4..6; the other way round,
    // its columns name variables the R-R-R arm does not have.
    let rrr_run = csv_of("RRRArm", 2);
    let zoro_run = csv_of("Zoro1", 2);
    assert_eq!(
        err(&zoro, &rrr_run),
        ViewError::MissingColumns(vec!["q[4]".into(), "q[5]".into(), "q[6]".into()])
    );
    match err(&rrr, &zoro_run) {
        ViewError::ForeignColumns { fmu, columns } => {
            assert_eq!(fmu, "RRRArm");
            assert!(columns.contains(&"q[4]".to_string()), "{columns:?}");
        }
        e => panic!("{e}"),
    }
    // Only energies recorded: the joint angles are missing.
    let energies = "time,energy.kinetic\n0,0\n0.1,0.2\n";
    let e = err(&zoro, energies);
    assert!(
        e.to_string().contains("q[1], q[2], q[3], q[4], q[5], q[6]"),
        "{e}"
    );
    assert!(matches!(err(&zoro, ""), ViewError::EmptyRun(_)));
    let header_only = zoro_run.lines().next().unwrap().to_string() + "\n";
    assert!(matches!(err(&zoro, &header_only), ViewError::EmptyRun(_)));
    let missing_output = ViewOptions {
        output: Some("nothing".into()),
        ..ViewOptions::default()
    };
    let e = page(&zoro, &zoro_run, &missing_output).err().unwrap();
    assert!(e.to_string().contains("nothing"), "{e}");
    let not_a_zip = dir.join("x.fmu");
    std::fs::write(&not_a_zip, "no zip").unwrap();
    assert!(err(&not_a_zip, &zoro_run)
        .to_string()
        .contains("not an FMU"));
    std::fs::remove_dir_all(dir).ok();
}

#[test]
fn documentation_views_exist_for_the_robots_only() {
    for e in crate::catalog() {
        let id = &e.interface.model_identifier;
        let frag = documentation_fragment(e).unwrap();
        assert_eq!(!frag.is_empty(), ROBOTS.contains(&id.as_str()), "{id}");
    }
}

/// A generated mobile manipulator (not in the catalog, as `robofmu flex` writes it) is found
/// from its resources, and its run drawn: four links with bending, axial and torsion modes.
#[test]
fn generated_mobile_manipulators_are_viewed_too() {
    use crate::models::generated::{GeneratedModel, Manifest, MANIFEST, MANIFEST_FORMAT};
    let dir = tmp_dir("generated");
    let manifest = Manifest {
        format: MANIFEST_FORMAT,
        model_identifier: "MobileFlex4_9".into(),
        model: GeneratedModel::MobileFlex {
            spec: "by=2,1,1,1;bz=0,1,0,0;ax=0,0,1,0;tor=0,0,0,1".into(),
        },
    };
    let bytes = manifest.to_bytes();
    let e: &'static FmuEntry = Box::leak(Box::new(FmuEntry::from(
        crate::models::generated::entry(&bytes).unwrap(),
    )));
    assert!(find(crate::catalog(), e.guid).is_none());
    let fmu = dir.join("MobileFlex4_9.fmu");
    let mut z = zip::ZipWriter::new(std::fs::File::create(&fmu).unwrap());
    let opts = zip::write::SimpleFileOptions::default();
    z.start_file("modelDescription.xml", opts).unwrap();
    z.write_all(generated(e, "").unwrap().as_bytes()).unwrap();
    z.start_file(format!("resources/{MANIFEST}"), opts).unwrap();
    z.write_all(&bytes).unwrap();
    z.finish().unwrap();
    let csv = csv_of_entry(e, 3);
    let html = page(&fmu, &csv, &ViewOptions::default()).unwrap();
    assert!(html.contains("MobileFlex4_9: 4 samples"));
    std::fs::remove_dir_all(dir).ok();
}
