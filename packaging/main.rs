//! `packaging`: builds the release cdylib and assembles `dist/<Id>.fmu` for every FMU,
//! regenerates the reviewed `modelDescription/*.xml`, and lists what the binary provides.

mod dynamics_probe;
mod op_count;
mod simulate;
mod systems;
mod tree_probe;

use clap::{Parser, Subcommand};
use robofmu::fmi2::description_files::{regenerated, reviewed};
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
    /// Evaluate a generated robot's dynamics (the engine and description its FMU carries) at
    /// given states: world pose of every link, RNEA, mass matrix and ABA as CSV; or time ABA.
    TreeProbe {
        /// A generated FMU (robofmu urdf | dh).
        fmu: PathBuf,
        /// States CSV, one row `q[nq], v[nv], tau[nv], a[nv]` per state.
        #[arg(long)]
        states: PathBuf,
        /// Instead of evaluating, print the median ns per ABA call over this many rounds.
        #[arg(long)]
        time_rounds: Option<usize>,
        /// Instead of the dynamics, ∂qdd/∂(q, v, tau) by dual numbers per state (with
        /// --time-rounds: ns per full Jacobian).
        #[arg(long)]
        jacobian: bool,
        /// With --jacobian: one ABA in vector dual numbers over all nq + 2 nv directions
        /// instead of one scalar-dual ABA per column.
        #[arg(long)]
        vector: bool,
        /// With --jacobian: the analytical derivatives (Carpentier & Mansard's RNEA
        /// derivatives and M⁻¹, `KinematicTree::aba_derivatives`; fixed root) instead of duals.
        #[arg(long, conflicts_with = "vector")]
        analytic: bool,
        /// Output file (default: standard output).
        #[arg(long)]
        out: Option<PathBuf>,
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
        /// Instead of the dynamics, ∂qdd/∂(q, qd, tau) by dual numbers per state (with
        /// --time-rounds: ns per full Jacobian).
        #[arg(long)]
        jacobian: bool,
        /// Output file (default: standard output).
        #[arg(long)]
        out: Option<PathBuf>,
    },
    /// Count the arithmetic of one evaluation of Korayem & Shafei's equations of motion (n links, m
    /// bending modes each, mobile base) at n = 1..6 for m = 1..3 and m = 1..6 for n = 2, 3,
    /// print it against their Table 1 with the fitted growth, and write the figure
    /// (products against m and against n, like their Figs. 3–4).
    OpCount {
        #[arg(long, default_value = "doc/op_count_growth.svg")]
        out: PathBuf,
    },
}

/// Builds the cdylib with cargo profile `profile`.
fn build_library(profile: &str) -> Result<PathBuf, String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let mut cmd = Command::new(cargo);
    cmd.args(["build", "--profile", profile, "--lib"]);
    let target = std::env::var("CARGO_TARGET_DIR").unwrap_or_else(|_| "target".into());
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
        jacobian,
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
        } else if *jacobian {
            dynamics_probe::Action::Jacobian {
                states: &text,
                rounds: *time_rounds,
            }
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
    if let Cmd::TreeProbe {
        fmu,
        states,
        time_rounds,
        jacobian,
        vector,
        analytic,
        out,
    } = &cli.command
    {
        let text =
            std::fs::read_to_string(states).map_err(|e| format!("{}: {e}", states.display()))?;
        let result = if *jacobian && *analytic {
            tree_probe::run_jacobian_analytic(fmu, &text, *time_rounds)?
        } else if *jacobian {
            tree_probe::run_jacobian(fmu, &text, *time_rounds, *vector)?
        } else {
            tree_probe::run(fmu, &text, *time_rounds)?
        };
        match out {
            Some(p) => std::fs::write(p, result).map_err(|e| format!("{}: {e}", p.display()))?,
            None => print!("{result}"),
        }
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
                None => build_library(&profile)?,
            };
            let bytes = std::fs::read(&lib).map_err(|e| format!("{}: {e}", lib.display()))?;
            std::fs::create_dir_all(&out).map_err(|e| format!("{}: {e}", out.display()))?;
            for e in catalog {
                if !only.is_empty() && !only.contains(&e.interface.model_identifier) {
                    continue;
                }
                let p = robofmu::fmu_archive::write_fmu(&out, e, reviewed(e)?, &bytes, &[])?;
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
        | Cmd::TreeProbe { .. }
        | Cmd::OpCount { .. } => {
            unreachable!("handled above")
        }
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
