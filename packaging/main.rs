//! `packaging`: builds the release cdylib and assembles `dist/<Id>.fmu` for every FMU,
//! regenerates the reviewed `modelDescription/*.xml`, and lists what the binary provides.

mod documentation;
mod icon;
mod simulate;
mod systems;

use clap::{Parser, Subcommand};
use robofmu::fmi2::description_files::{regenerated, reviewed};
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
}

fn build_library(profile: &str) -> Result<PathBuf, String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let status = Command::new(cargo)
        .args(["build", "--profile", profile, "--lib"])
        .status()
        .map_err(|e| format!("cannot run cargo: {e}"))?;
    if !status.success() {
        return Err(format!("cargo build --profile {profile} --lib failed"));
    }
    let target = std::env::var("CARGO_TARGET_DIR").unwrap_or_else(|_| "target".into());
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
    lib: &[u8],
) -> Result<PathBuf, String> {
    let id = &e.interface.model_identifier;
    let xml = reviewed(e)?;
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
                None => build_library(&profile)?,
            };
            let bytes = std::fs::read(&lib).map_err(|e| format!("{}: {e}", lib.display()))?;
            std::fs::create_dir_all(&out).map_err(|e| format!("{}: {e}", out.display()))?;
            for e in catalog {
                if !only.is_empty() && !only.contains(&e.interface.model_identifier) {
                    continue;
                }
                let p = write_fmu(&out, e, &bytes)?;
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
        Cmd::Simulate { .. } => unreachable!("handled above"),
        Cmd::Systems { dist, out } => {
            for p in systems::write_all(&dist, &out, catalog)? {
                println!("wrote {}", p.display());
            }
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
