//! `packaging`: builds the release cdylib and assembles `dist/<Id>.fmu` for every FMU,
//! regenerates the reviewed `modelDescription/*.xml`, and lists what the binary provides.

mod documentation;
mod dynamics_probe;
mod icon;
mod op_count;
mod simulate;
mod systems;

use clap::{Parser, Subcommand};
use robofmu::fmi2::description_files::{generated, regenerated, reviewed};
use robofmu::fmi2::model_description::date_time;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

#[derive(Parser)]
#[command(name = "packaging", about = "Build and package the robofmu FMUs")]
struct Cli {
    #[command(subcommand)]
    command: Cmd,
}

#[derive(Subcommand)]
enum Cmd {
    /// Build the release library and write dist/<Id>.fmu for every FMU.
    Build {
        /// Output folder.
        #[arg(long, default_value = "dist")]
        out: PathBuf,
        /// Use this shared library instead of building one.
        #[arg(long)]
        lib: Option<PathBuf>,
        /// Only these model identifiers (default: all).
        #[arg(long)]
        only: Vec<String>,
        /// Cargo profile of the library (`release` ships; `fmu-dev` builds faster).
        #[arg(long, default_value = "release")]
        profile: String,
    },
    /// Write modelDescription/<Id>.xml from the Rust interfaces (keeps files whose content is
    /// unchanged, dates the changed ones now).
    Regen,
    /// List the FMUs with their GUIDs and variable counts.
    List,
    /// Generate a mobile-manipulator FMU (seed 001) for any link and mode count: compiles a
    /// library whose catalog holds that configuration (into target/generated) and writes
    /// dist/<id>.fmu. Counts are per link, comma-separated; a single number applies to all.
    GenerateMobileFlex {
        /// Number of links.
        #[arg(long)]
        links: usize,
        /// Bending modes along each link's y axis (the plane its joint drives).
        #[arg(long, alias = "bending", default_value = "1")]
        bending_y: String,
        /// Bending modes along each link's z axis.
        #[arg(long, default_value = "0")]
        bending_z: String,
        /// Axial modes per link.
        #[arg(long, default_value = "0")]
        axial: String,
        /// Torsional modes per link.
        #[arg(long, default_value = "0")]
        torsion: String,
        /// Model identifier (default MobileFlex<links>_<total modes>).
        #[arg(long)]
        id: Option<String>,
        #[arg(long, default_value = "dist")]
        out: PathBuf,
        /// Cargo profile of the library.
        #[arg(long, default_value = "release")]
        profile: String,
        /// Only print the configuration string and the interface size; compile nothing.
        #[arg(long)]
        dry_run: bool,
    },
    /// Simulate one model in-process (no C ABI, no FMI master): inputs from a CSV table held
    /// constant over each communication step, outputs to a CSV file.
    Simulate {
        /// Model identifier, e.g. RRRArm.
        model: String,
        /// Input table: header `time,<input names>`, values applied at each step start.
        #[arg(long)]
        input: Option<PathBuf>,
        /// Parameter settings `name=value`.
        #[arg(long = "set")]
        set: Vec<String>,
        #[arg(long, default_value_t = 1.0)]
        stop: f64,
        #[arg(long, default_value_t = 1e-3)]
        step: f64,
        /// Relative tolerance (as fmi2SetupExperiment would give it).
        #[arg(long)]
        tolerance: Option<f64>,
        /// Output variables (default: all outputs).
        #[arg(long = "output")]
        outputs: Vec<String>,
        #[arg(long, default_value = "simulation.csv")]
        out: PathBuf,
    },
    /// Write a self-contained 3D animation (one HTML file, opens offline) of a recorded run
    /// of a robot FMU: the CSV of fmpy, `packaging simulate` or a study; the FMU supplies the
    /// model (by GUID), its geometry and the variable names.
    View {
        /// The run: header `time,<variable names>`, one row per sample.
        csv: PathBuf,
        /// The FMU the run is of.
        #[arg(long)]
        fmu: PathBuf,
        /// Output HTML file.
        #[arg(short = 'o', long = "out")]
        out: PathBuf,
        /// A recorded column shown as text beside the time (default: the FMU's first output).
        #[arg(long)]
        output: Option<String>,
        /// Parameter settings `name=value` of the run (default: the FMU's start values).
        #[arg(long = "set")]
        set: Vec<String>,
        /// At most this many samples become frames.
        #[arg(long, default_value_t = 3000)]
        max_frames: usize,
    },
    /// Write the SSP co-simulation systems of the control FMUs (packaging/systems/*.ssp)
    /// from the FMUs in dist/.
    Systems {
        /// Folder holding the FMUs.
        #[arg(long, default_value = "dist")]
        dist: PathBuf,
        /// Output folder.
        #[arg(long, default_value = "packaging/systems")]
        out: PathBuf,
    },
    /// Evaluate a serial arm's dynamics (the chain its FMU builds from its parameters) at
    /// given states: FK of the last frame, Jacobian, RNEA, mass matrix and ABA as CSV; or write
    /// the chain as a table of numbers; or time its ABA.
    DynamicsProbe {
        /// Model identifier: Zoro1 or RRRArm.
        model: String,
        /// Parameter settings `name=value` (default: the FMU's start values).
        #[arg(long = "set")]
        set: Vec<String>,
        /// States CSV, one row `q[N], qd[N], tau[N], qdd[N]` per state (a header line allowed).
        #[arg(long)]
        states: Option<PathBuf>,
        /// Instead of evaluating, write the chain (DH rows, bodies, gravity) as numbers.
        #[arg(long)]
        write_model: bool,
        /// Instead of evaluating, print the median ns per ABA call over this many rounds.
        #[arg(long)]
        time_rounds: Option<usize>,
        /// Output file (default: standard output).
        #[arg(long)]
        out: Option<PathBuf>,
    },
    /// Count the arithmetic of one evaluation of the seed-001 equations of motion (n links, m
    /// bending modes each, mobile base) at n = 1..6 for m = 1..3 and m = 1..6 for n = 2, 3,
    /// print it against the seed's Table 1 with the fitted growth, and write the figure
    /// (products against m and against n, like the seed's Figs. 3–4).
    OpCount {
        #[arg(long, default_value = "doc/op_count_growth.svg")]
        out: PathBuf,
    },
}

/// Builds the cdylib; `extra` = (target dir, `ROBOFMU_EXTRA_MOBILE_FLEX` value) for a
/// generated FMU.
fn build_library(profile: &str, extra: Option<(&str, &str)>) -> Result<PathBuf, String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let mut cmd = Command::new(cargo);
    cmd.args(["build", "--profile", profile, "--lib"]);
    let target = match extra {
        Some((dir, spec)) => {
            cmd.env("CARGO_TARGET_DIR", dir)
                .env("ROBOFMU_EXTRA_MOBILE_FLEX", spec);
            dir.to_string()
        }
        None => std::env::var("CARGO_TARGET_DIR").unwrap_or_else(|_| "target".into()),
    };
    let status = cmd.status().map_err(|e| format!("cannot run cargo: {e}"))?;
    if !status.success() {
        return Err(format!("cargo build --profile {profile} --lib failed"));
    }
    let dir = if profile == "dev" { "debug" } else { profile };
    let lib = Path::new(&target).join(dir).join("librobofmu.so");
    if !lib.exists() {
        return Err(format!("{} was not built", lib.display()));
    }
    Ok(lib)
}

fn write_fmu(
    out: &Path,
    e: &robofmu::fmi2::catalog::FmuEntry,
    xml: &str,
    lib: &[u8],
) -> Result<PathBuf, String> {
    let id = &e.interface.model_identifier;
    let html = documentation::page(e, xml);
    let png = icon::draw(e)?;
    let path = out.join(format!("{id}.fmu"));
    let file = std::fs::File::create(&path).map_err(|err| format!("{}: {err}", path.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let opts = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .unix_permissions(0o644);
    let mut add = |name: &str, data: &[u8], mode: u32| -> Result<(), String> {
        zip.start_file(name, opts.unix_permissions(mode))
            .map_err(|err| format!("{name}: {err}"))?;
        zip.write_all(data).map_err(|err| format!("{name}: {err}"))
    };
    add("modelDescription.xml", xml.as_bytes(), 0o644)?;
    add(&format!("binaries/linux64/{id}.so"), lib, 0o755)?;
    add("documentation/index.html", html.as_bytes(), 0o644)?;
    add("model.png", &png, 0o644)?;
    zip.finish()
        .map_err(|err| format!("{}: {err}", path.display()))?;
    Ok(path)
}

/// Writes `bytes` to a temporary file beside `path`, then renames it: a failure leaves no
/// half-written file.
fn write_atomically(path: &Path, bytes: &[u8]) -> Result<(), String> {
    let name = path
        .file_name()
        .ok_or_else(|| format!("{}: not a file name", path.display()))?;
    let tmp = path.with_file_name(format!(
        ".{}.tmp{}",
        name.to_string_lossy(),
        std::process::id()
    ));
    let result = std::fs::write(&tmp, bytes).and_then(|()| std::fs::rename(&tmp, path));
    result.map_err(|e| {
        std::fs::remove_file(&tmp).ok();
        format!("{}: {e}", path.display())
    })
}

fn run(cli: Cli) -> Result<(), String> {
    if let Cmd::Simulate {
        model,
        input,
        set,
        stop,
        step,
        tolerance,
        outputs,
        out,
    } = &cli.command
    {
        let table = match input {
            Some(p) => Some(simulate::read_table(p)?),
            None => None,
        };
        let csv = simulate::simulate(
            model,
            table.as_ref(),
            set,
            *stop,
            *step,
            *tolerance,
            outputs,
        )?;
        std::fs::write(out, csv).map_err(|e| format!("{}: {e}", out.display()))?;
        println!("wrote {}", out.display());
        return Ok(());
    }
    if let Cmd::DynamicsProbe {
        model,
        set,
        states,
        write_model,
        time_rounds,
        out,
    } = &cli.command
    {
        let text = match states {
            Some(p) => std::fs::read_to_string(p).map_err(|e| format!("{}: {e}", p.display()))?,
            None => String::new(),
        };
        let action = if *write_model {
            dynamics_probe::Action::WriteModel
        } else if states.is_none() {
            return Err("dynamics-probe needs --states (or --write-model)".into());
        } else if let Some(rounds) = time_rounds {
            dynamics_probe::Action::Time {
                states: &text,
                rounds: (*rounds).max(1),
            }
        } else {
            dynamics_probe::Action::Evaluate { states: &text }
        };
        let result = dynamics_probe::run(model, set, action)?;
        match out {
            Some(p) => std::fs::write(p, result).map_err(|e| format!("{}: {e}", p.display()))?,
            None => print!("{result}"),
        }
        return Ok(());
    }
    if let Cmd::View {
        csv,
        fmu,
        out,
        output,
        set,
        max_frames,
    } = &cli.command
    {
        let text = std::fs::read_to_string(csv).map_err(|e| format!("{}: {e}", csv.display()))?;
        let set = set
            .iter()
            .map(|s| {
                let (n, v) = s
                    .split_once('=')
                    .ok_or_else(|| format!("--set {s}: expected name=value"))?;
                let v: f64 = v
                    .trim()
                    .parse()
                    .map_err(|_| format!("--set {s}: '{v}' is not a number"))?;
                Ok((n.trim().to_string(), v))
            })
            .collect::<Result<Vec<_>, String>>()?;
        let opts = robofmu::view::ViewOptions {
            output: output.clone(),
            set,
            max_frames: *max_frames,
        };
        let html = robofmu::view::page(fmu, &text, &opts).map_err(|e| e.to_string())?;
        write_atomically(out, html.as_bytes())?;
        println!("wrote {}", out.display());
        return Ok(());
    }
    if let Cmd::OpCount { out } = &cli.command {
        print!("{}", op_count::run(out)?);
        println!("wrote {}", out.display());
        return Ok(());
    }
    let catalog = robofmu::catalog();
    match cli.command {
        Cmd::Build {
            out,
            lib,
            only,
            profile,
        } => {
            let lib = match lib {
                Some(l) => l,
                None => build_library(&profile, None)?,
            };
            let bytes = std::fs::read(&lib).map_err(|e| format!("{}: {e}", lib.display()))?;
            std::fs::create_dir_all(&out).map_err(|e| format!("{}: {e}", out.display()))?;
            for e in catalog {
                if !only.is_empty() && !only.contains(&e.interface.model_identifier) {
                    continue;
                }
                let p = write_fmu(&out, e, reviewed(e)?, &bytes)?;
                println!("wrote {}", p.display());
            }
        }
        Cmd::Regen => {
            std::fs::create_dir_all("modelDescription").map_err(|e| e.to_string())?;
            for e in catalog {
                let path = format!("modelDescription/{}.xml", e.interface.model_identifier);
                let old = std::fs::read_to_string(&path).ok();
                let new = regenerated(e, old.as_deref())?;
                if old.as_deref() != Some(new.as_str()) {
                    std::fs::write(&path, &new).map_err(|err| format!("{path}: {err}"))?;
                    println!("wrote {path}");
                } else {
                    println!("unchanged {path}");
                }
            }
        }
        Cmd::Simulate { .. }
        | Cmd::DynamicsProbe { .. }
        | Cmd::OpCount { .. }
        | Cmd::View { .. } => {
            unreachable!("handled above")
        }
        Cmd::Systems { dist, out } => {
            for p in systems::write_all(&dist, &out, catalog)? {
                println!("wrote {}", p.display());
            }
        }
        Cmd::GenerateMobileFlex {
            links,
            bending_y,
            bending_z,
            axial,
            torsion,
            id,
            out,
            profile,
            dry_run,
        } => {
            let per_link = |what: &str, s: &str| -> Result<String, String> {
                let v: Vec<&str> = s.split(',').map(str::trim).collect();
                match v.len() {
                    1 => Ok(vec![v[0]; links].join(",")),
                    k if k == links => Ok(v.join(",")),
                    k => Err(format!("--{what} lists {k} counts for {links} links")),
                }
            };
            let spec = format!(
                "by={};bz={};ax={};tor={}",
                per_link("bending-y", &bending_y)?,
                per_link("bending-z", &bending_z)?,
                per_link("axial", &axial)?,
                per_link("torsion", &torsion)?
            );
            let cfg = robofmu::models::mobile_flex::FlexConfig::parse(&spec)?;
            let id = id.unwrap_or_else(|| format!("MobileFlex{links}_{}", cfg.total_modes()));
            let full = format!("{id}:{}", cfg.spec());
            let (id, cfg) = robofmu::models::parse_mobile_flex_spec(&full)?;
            if catalog.iter().any(|e| e.interface.model_identifier == id) {
                return Err(format!("{id} is a shipped FMU: choose another --id"));
            }
            let e = robofmu::models::mobile_flex_entry(&id, cfg);
            e.interface
                .check_rules()
                .map_err(|errs| format!("{id}: {}", errs.join("; ")))?;
            println!(
                "{id}: ROBOFMU_EXTRA_MOBILE_FLEX={full}, {} variables, GUID {}",
                e.interface.variables.len(),
                e.guid
            );
            if dry_run {
                return Ok(());
            }
            // One target dir for every generated configuration: cargo tracks the variable
            // that option_env! reads and recompiles only this crate when it changes.
            let lib = build_library(&profile, Some(("target/generated", &full)))?;
            let bytes = std::fs::read(&lib).map_err(|e| format!("{}: {e}", lib.display()))?;
            std::fs::create_dir_all(&out).map_err(|e| format!("{}: {e}", out.display()))?;
            let xml = generated(&e, &date_time(std::time::SystemTime::now()))?;
            let p = write_fmu(&out, &e, &xml, &bytes)?;
            println!("wrote {}", p.display());
        }
        Cmd::List => {
            for e in catalog {
                println!(
                    "{:<20} {} {} variables",
                    e.interface.model_identifier,
                    e.guid,
                    e.interface.variables.len()
                );
            }
        }
    }
    Ok(())
}

fn main() {
    if let Err(e) = run(Cli::parse()) {
        eprintln!("packaging: {e}");
        std::process::exit(1);
    }
}
