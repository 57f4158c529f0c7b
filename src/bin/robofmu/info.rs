//! `robofmu info X.fmu`: what an FMU holds — identity, variables, and for a generated robot
//! its joints, frames and masses (from `resources/model.json`).

use robofmu::dynamics::kinematic_tree::description::RootJoint;
use robofmu::models::generated::{GeneratedModel, Manifest, MANIFEST};
use std::io::Read;
use std::path::Path;

fn read_entry(zip: &mut zip::ZipArchive<std::fs::File>, name: &str) -> Option<Vec<u8>> {
    let mut f = zip.by_name(name).ok()?;
    let mut b = Vec::new();
    f.read_to_end(&mut b).ok()?;
    Some(b)
}

fn attribute<'a>(xml: &'a str, name: &str) -> Option<&'a str> {
    let key = format!("{name}=\"");
    let start = xml.find(&key)? + key.len();
    Some(&xml[start..start + xml[start..].find('"')?])
}

pub fn print(path: &Path) -> Result<(), String> {
    let file =
        std::fs::File::open(path).map_err(|e| format!("cannot open {}: {e}", path.display()))?;
    let mut zip = zip::ZipArchive::new(file)
        .map_err(|e| format!("{} is not an FMU (zip): {e}", path.display()))?;
    let xml = read_entry(&mut zip, "modelDescription.xml")
        .ok_or_else(|| format!("{} has no modelDescription.xml: not an FMU", path.display()))?;
    let xml = String::from_utf8_lossy(&xml).into_owned();
    let id = attribute(&xml, "modelIdentifier").unwrap_or("?");
    let guid = attribute(&xml, "guid").unwrap_or("?");
    let vars = xml.matches("<ScalarVariable").count();
    let count = |c: &str| xml.matches(&format!("causality=\"{c}\"")).count();
    println!(
        "{}: FMI {} model {id}",
        path.display(),
        attribute(&xml, "fmiVersion").unwrap_or("?")
    );
    println!("  GUID        {guid}");
    println!(
        "  description {}",
        attribute(&xml, "description").unwrap_or("")
    );
    println!(
        "  variables   {vars}: {} parameters, {} inputs, {} outputs",
        count("parameter"),
        count("input"),
        count("output")
    );
    let interfaces: Vec<&str> = ["ModelExchange", "CoSimulation"]
        .into_iter()
        .filter(|k| xml.contains(&format!("<{k} ")))
        .collect();
    println!("  interfaces  {}", interfaces.join(", "));
    let names: Vec<String> = zip
        .file_names()
        .filter_map(|n| n.ok().map(|n| n.into_owned()))
        .collect();
    let binaries: Vec<&String> = names
        .iter()
        .filter(|n| n.starts_with("binaries/"))
        .collect();
    println!(
        "  binaries    {}",
        binaries
            .iter()
            .map(|s| s.as_str())
            .collect::<Vec<_>>()
            .join(", ")
    );
    match read_entry(&mut zip, &format!("resources/{MANIFEST}")) {
        None => {
            let shipped = robofmu::catalog().iter().any(|e| e.guid == guid);
            println!(
                "  robot       compiled into the binary ({})",
                if shipped {
                    "a shipped FMU of this robofmu"
                } else {
                    "not one this robofmu ships"
                }
            );
        }
        Some(bytes) => {
            let m: Manifest = serde_json::from_slice(&bytes)
                .map_err(|e| format!("resources/{MANIFEST} is not a robofmu manifest: {e}"))?;
            match m.model {
                GeneratedModel::MobileFlex { spec } => {
                    println!("  robot       flexible mobile manipulator, modes {spec}")
                }
                GeneratedModel::KinematicTree { robot } => {
                    println!(
                        "  robot       '{}' from {}, root {}, gravity {} m/s2",
                        robot.name,
                        robot.source,
                        match robot.root {
                            RootJoint::Fixed => "fixed",
                            RootJoint::Free => "free (6-DOF)",
                        },
                        robot.gravity
                    );
                    println!("  joints");
                    for (i, ji) in robot.moving_joints().enumerate() {
                        let j = &robot.joints[ji];
                        println!(
                            "    {:>3}  {:<28} {:<10} axis {:?}  {} -> {}",
                            i + 1,
                            j.name,
                            format!("{:?}", j.kind).to_lowercase(),
                            j.axis,
                            robot.links[j.parent].name,
                            robot.links[j.child].name
                        );
                    }
                    let total: f64 = robot
                        .links
                        .iter()
                        .filter_map(|l| l.inertial)
                        .map(|i| i.mass)
                        .sum();
                    println!(
                        "  links       {} (total mass {total:.4} kg)",
                        robot.links.len()
                    );
                    for l in &robot.links {
                        if let Some(i) = l.inertial {
                            println!("    {:<32} {:>10.4} kg", l.name, i.mass);
                        }
                    }
                    println!(
                        "  frames      {}",
                        robot
                            .frames
                            .iter()
                            .map(|&l| robot.links[l].name.as_str())
                            .collect::<Vec<_>>()
                            .join(", ")
                    );
                }
            }
        }
    }
    Ok(())
}
