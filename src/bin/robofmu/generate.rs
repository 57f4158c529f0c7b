//! `robofmu urdf | dh | flex`: a robot description in, an FMU out. Generating is writing a
//! zip: the shipped binary, `resources/model.json` (the manifest the binary reads at
//! fmi2Instantiate), the user's original file, and meshes a URDF refers to.

use robofmu::dynamics::kinematic_tree::description::{Geometry, RobotDescription, RootJoint};
use robofmu::fmi2::description_files::generated;
use robofmu::fmi2::model_description::date_time;
use robofmu::fmu_archive::{write_fmu_to, Resource};
use robofmu::models::generated::{GeneratedModel, Manifest, MANIFEST, MANIFEST_FORMAT};
use robofmu::models::tree_robot::identifier;
use robofmu::robot_import::{dh as dh_table, urdf as urdf_file};
use std::path::{Path, PathBuf};
use std::time::Instant;

fn read_text(path: &Path) -> Result<String, String> {
    std::fs::read_to_string(path).map_err(|e| format!("cannot read {}: {e}", path.display()))
}

fn file_name(path: &Path) -> String {
    path.file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| path.display().to_string())
}

/// The FMU binary to ship: `--binary`, `$ROBOFMU_FMU_BINARY`, or `librobofmu.so` next to
/// this executable (where `cargo build --release` puts both) or in `../lib/`.
pub fn fmu_binary(explicit: Option<&Path>) -> Result<(PathBuf, Vec<u8>), String> {
    let mut candidates: Vec<PathBuf> = Vec::new();
    if let Some(p) = explicit {
        candidates.push(p.to_path_buf());
    } else if let Ok(p) = std::env::var("ROBOFMU_FMU_BINARY") {
        candidates.push(PathBuf::from(p));
    } else if let Ok(exe) = std::env::current_exe() {
        if let Some(dir) = exe.parent() {
            candidates.push(dir.join("librobofmu.so"));
            candidates.push(dir.join("../lib/librobofmu.so"));
        }
    }
    for c in &candidates {
        if let Ok(bytes) = std::fs::read(c) {
            return Ok((c.clone(), bytes));
        }
    }
    Err(format!(
        "the FMU binary librobofmu.so was not found (looked at {}): build it with `cargo build --release` \
         (it lands next to target/release/robofmu), or name it with --binary or $ROBOFMU_FMU_BINARY",
        candidates
            .iter()
            .map(|c| c.display().to_string())
            .collect::<Vec<_>>()
            .join(", ")
    ))
}

/// A model identifier from a robot name: the identifier rule of the frames, and a letter
/// first (FMI model identifiers name C symbols).
fn model_identifier(explicit: Option<&str>, robot_name: &str) -> Result<String, String> {
    let id = match explicit {
        Some(id) => id.to_string(),
        None => {
            let id = identifier(robot_name);
            if id.starts_with(|c: char| c.is_ascii_alphabetic()) {
                id
            } else {
                format!("Robot{id}")
            }
        }
    };
    robofmu::models::check_model_identifier(&id).map_err(|e| format!("--name: {e}"))?;
    Ok(id)
}

/// Writes the FMU of `manifest` with `resources` beside the manifest; prints a summary.
fn write(
    manifest: Manifest,
    mut resources: Vec<Resource>,
    output: &Path,
    binary: Option<&Path>,
    started: Instant,
) -> Result<(), String> {
    if output.extension().and_then(|e| e.to_str()) != Some("fmu") {
        return Err(format!(
            "-o {}: the output file must end in .fmu",
            output.display()
        ));
    }
    if let Some(dir) = output.parent().filter(|d| !d.as_os_str().is_empty()) {
        if !dir.is_dir() {
            return Err(format!(
                "-o {}: the folder {} does not exist",
                output.display(),
                dir.display()
            ));
        }
    }
    let (_, lib) = fmu_binary(binary)?;
    let bytes = manifest.to_bytes();
    let entry = robofmu::fmi2::catalog::FmuEntry::from(robofmu::models::generated::entry(&bytes)?);
    entry.interface.check_rules().map_err(|errs| {
        format!(
            "the generated interface breaks FMI rules: {}",
            errs.join("; ")
        )
    })?;
    let xml = generated(&entry, &date_time(std::time::SystemTime::now()))?;
    resources.insert(
        0,
        Resource {
            path: MANIFEST.into(),
            bytes,
        },
    );
    let path = write_fmu_to(output, &entry, &xml, &lib, &resources)?;
    let size = std::fs::metadata(&path).map(|m| m.len()).unwrap_or(0);
    println!(
        "wrote {} ({}, {} variables, GUID {}, {:.1} MB) in {:.0} ms",
        path.display(),
        manifest.model_identifier,
        entry.interface.variables.len(),
        entry.guid,
        size as f64 / 1e6,
        started.elapsed().as_secs_f64() * 1e3
    );
    Ok(())
}

/// Copies the meshes a URDF names into `resources/meshes/` and points the description at
/// them. `package://pkg/rest` is looked for in a folder `pkg` above the URDF; relative
/// paths are relative to the URDF. A mesh that cannot be found is reported and dropped
/// (it only serves drawings).
fn collect_meshes(robot: &mut RobotDescription, urdf: &Path, resources: &mut Vec<Resource>) {
    let base = urdf.parent().map(Path::to_path_buf).unwrap_or_default();
    let resolve = |file: &str| -> Option<PathBuf> {
        if let Some(rest) = file.strip_prefix("package://") {
            let (pkg, tail) = rest.split_once('/')?;
            let mut dir = Some(base.as_path());
            while let Some(d) = dir {
                let candidate = d.join(pkg).join(tail);
                if candidate.is_file() {
                    return Some(candidate);
                }
                if d.file_name().is_some_and(|n| n == pkg) {
                    let candidate = d.join(tail);
                    if candidate.is_file() {
                        return Some(candidate);
                    }
                }
                dir = d.parent();
            }
            None
        } else {
            let p = file.strip_prefix("file://").unwrap_or(file);
            let p = base.join(p);
            p.is_file().then_some(p)
        }
    };
    let mut copied: Vec<(String, String)> = Vec::new();
    let mut missing = Vec::new();
    for link in &mut robot.links {
        link.visuals.retain_mut(|v| {
            let Geometry::Mesh { file, .. } = &mut v.geometry else {
                return true;
            };
            if let Some((_, to)) = copied.iter().find(|(from, _)| from == file) {
                *file = to.clone();
                return true;
            }
            match resolve(file).and_then(|p| std::fs::read(&p).ok().map(|b| (p, b))) {
                Some((p, bytes)) => {
                    let to = format!("meshes/{}_{}", copied.len() + 1, file_name(&p));
                    resources.push(Resource {
                        path: to.clone(),
                        bytes,
                    });
                    copied.push((file.clone(), to.clone()));
                    *file = to;
                    true
                }
                None => {
                    missing.push(file.clone());
                    false
                }
            }
        });
    }
    if !missing.is_empty() {
        missing.sort();
        missing.dedup();
        eprintln!(
            "robofmu: warning: {} mesh file(s) not found, their visuals are left out of the drawings: {}",
            missing.len(),
            missing.join(", ")
        );
    }
}

pub fn urdf(
    path: &Path,
    output: &Path,
    name: Option<&str>,
    binary: Option<&Path>,
    root: RootJoint,
    frames: &[String],
) -> Result<(), String> {
    let started = Instant::now();
    let text = read_text(path)?;
    let source = file_name(path);
    let (mut robot, warnings) = urdf_file::read(&text, &source, root).map_err(|e| e.to_string())?;
    for w in warnings {
        eprintln!("robofmu: warning: {w}");
    }
    for f in frames {
        let Some(l) = robot.links.iter().position(|l| &l.name == f) else {
            return Err(format!("--frame {f}: {source} has no link named '{f}'"));
        };
        if !robot.frames.contains(&l) {
            robot.frames.push(l);
        }
    }
    eprintln!(
        "robofmu: {source}: robot '{}', {} joints ({} moving), {} links, {} frames",
        robot.name,
        robot.joints.len(),
        robot.dof(),
        robot.links.len(),
        robot.frames.len()
    );
    let mut resources = vec![Resource {
        path: source.clone(),
        bytes: text.into_bytes(),
    }];
    collect_meshes(&mut robot, path, &mut resources);
    let id = model_identifier(name, &robot.name)?;
    let manifest = Manifest {
        format: MANIFEST_FORMAT,
        model_identifier: id,
        model: GeneratedModel::KinematicTree { robot },
    };
    write(manifest, resources, output, binary, started)
}

pub fn dh(
    path: &Path,
    output: &Path,
    name: Option<&str>,
    binary: Option<&Path>,
) -> Result<(), String> {
    let started = Instant::now();
    let text = read_text(path)?;
    let source = file_name(path);
    let robot = dh_table::read(&text, &source).map_err(|e| e.to_string())?;
    eprintln!(
        "robofmu: {source}: arm '{}', {} joints",
        robot.name,
        robot.dof()
    );
    let id = model_identifier(name, &robot.name)?;
    let manifest = Manifest {
        format: MANIFEST_FORMAT,
        model_identifier: id,
        model: GeneratedModel::KinematicTree { robot },
    };
    let resources = vec![Resource {
        path: source,
        bytes: text.into_bytes(),
    }];
    write(manifest, resources, output, binary, started)
}

pub fn flex(
    spec: &str,
    basis: &str,
    output: &Path,
    name: Option<&str>,
    binary: Option<&Path>,
) -> Result<(), String> {
    use robofmu::dynamics::flexible::BendingBasis;
    let started = Instant::now();
    let mut cfg = robofmu::models::mobile_flex::FlexConfig::parse(spec)
        .map_err(|e| format!("SPEC '{spec}': {e}"))?;
    // `--basis loaded` or `basis=loaded` in the spec: either chooses the loaded basis.
    if BendingBasis::parse(basis).map_err(|e| format!("--basis: {e}"))? != BendingBasis::Paper {
        cfg.basis = BendingBasis::parse(basis)?;
    }
    let default = format!("MobileFlex{}_{}", cfg.links.len(), cfg.total_modes());
    let id = model_identifier(name, &default)?;
    if robofmu::catalog()
        .iter()
        .any(|e| e.interface.model_identifier == id)
    {
        return Err(format!("{id} is a shipped FMU: choose another --name"));
    }
    eprintln!(
        "robofmu: {} links, {} assumed modes ({})",
        cfg.links.len(),
        cfg.total_modes(),
        cfg.spec()
    );
    warn_truncation(&cfg)?;
    let manifest = Manifest {
        format: MANIFEST_FORMAT,
        model_identifier: id,
        model: GeneratedModel::MobileFlex { spec: cfg.spec() },
    };
    write(manifest, vec![], output, binary, started)
}

/// Largest error of the first coupled frequency `robofmu flex` accepts without a warning.
const TRUNCATION_WARNING: f64 = 0.10;

/// Prints the first coupled frequency of the configuration (default parameters, at rest)
/// with its modes, in its bending basis, and its converged estimate (the model's own, see
/// `robofmu::dynamics::flexible::natural_frequencies`), and warns above 10 %.
fn warn_truncation(cfg: &robofmu::models::mobile_flex::FlexConfig) -> Result<(), String> {
    use robofmu::dynamics::flexible::natural_frequencies::truncation_estimate;
    if cfg.total_modes() == 0 {
        return Ok(());
    }
    let est = truncation_estimate(&cfg.default_params()).map_err(|e| e.to_string())?;
    eprintln!(
        "robofmu: first coupled frequency {:.2} Hz, converged estimate {:.2} Hz ({:+.1} %)",
        est.chosen,
        est.converged,
        100.0 * est.error()
    );
    if est.error() > TRUNCATION_WARNING {
        eprintln!(
            "robofmu: warning: these modes leave the first coupled frequency {:.0} % too high \
             (more than {:.0} %): add bending modes",
            100.0 * est.error(),
            100.0 * TRUNCATION_WARNING
        );
    }
    Ok(())
}
