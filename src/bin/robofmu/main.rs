//! `robofmu`: the user's tool. Turns a robot (a URDF, a DH table, a flexible mobile
//! manipulator's mode counts) into an FMI 2.0 FMU without a compiler — the FMU carries the
//! shipped binary and a description of the robot in `resources/` — and tells what an FMU
//! holds. (`packaging`, beside it, builds the shipped catalog and is a developer tool.)

mod generate;
mod info;

use clap::{Parser, Subcommand, ValueEnum};
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "robofmu",
    version,
    about = "Robots as FMI 2.0 FMUs: from a URDF or a DH table in a second, no compiler",
    long_about = None
)]
struct Cli {
    #[command(subcommand)]
    command: Cmd,
}

#[derive(Clone, Copy, ValueEnum)]
enum Root {
    /// The root link is fixed to the world.
    Fixed,
    /// The root link floats (6-DOF free-flyer with a unit quaternion).
    Free,
}

/// Options every generator takes.
#[derive(clap::Args)]
struct Output {
    /// The FMU to write (written to a temporary file and renamed: an error leaves none).
    #[arg(short, long)]
    output: PathBuf,
    /// Model identifier (default: from the robot's name). A letter, then letters, digits, _.
    #[arg(long)]
    name: Option<String>,
    /// The FMU binary to ship (default: librobofmu.so next to this executable, or
    /// $ROBOFMU_FMU_BINARY).
    #[arg(long)]
    binary: Option<PathBuf>,
}

#[derive(Subcommand)]
enum Cmd {
    /// A rigid robot from a URDF file.
    Urdf {
        /// The URDF file.
        urdf: PathBuf,
        #[command(flatten)]
        out: Output,
        /// How the root link is attached.
        #[arg(long, value_enum, default_value = "fixed")]
        root: Root,
        /// A link whose world pose is an output, besides every leaf link (repeatable).
        #[arg(long = "frame")]
        frames: Vec<String>,
    },
    /// A serial arm from a DH table (TOML; see the README's "Your own robot").
    Dh {
        /// The DH table.
        table: PathBuf,
        #[command(flatten)]
        out: Output,
    },
    /// A flexible mobile manipulator (Korayem & Shafei) with any link and mode count.
    Flex {
        /// Mode counts per link and kind, e.g. `by=2,2;bz=0,0;ax=0,0;tor=0,0` (bending along
        /// y and z, axial, torsion; one number per link; omitted kinds are 0).
        spec: String,
        /// Bending mode shapes: `paper` (clamped-free, Korayem & Shafei) or `loaded` (the
        /// joint's pin with its armature at the root, the outer links as a tip body);
        /// written into the spec as `basis=loaded`.
        #[arg(long, default_value = "paper")]
        basis: String,
        #[command(flatten)]
        out: Output,
    },
    /// A parameter study (sweep, Monte Carlo) of an FMU or SSP system on Dask: runs the
    /// repository's Python package, `python -m robofmu.study STUDY.toml [--workers N]
    /// [--scheduler ADDRESS] [--out DIR] [--resume]` (see `robofmu study --help`).
    #[command(disable_help_flag = true)]
    Study {
        /// Arguments of `python -m robofmu.study` (STUDY.toml and its options).
        #[arg(trailing_var_arg = true, allow_hyphen_values = true)]
        args: Vec<String>,
    },
    /// A, B, C, D of an FMU at an operating point from its exact directional derivatives:
    /// runs `python -m robofmu.linearize X.fmu --at NAME=VALUE,... -o LIN.json` (see
    /// `robofmu linearize --help`).
    #[command(disable_help_flag = true)]
    Linearize {
        /// Arguments of `python -m robofmu.linearize` (X.fmu and its options).
        #[arg(trailing_var_arg = true, allow_hyphen_values = true)]
        args: Vec<String>,
    },
    /// A self-contained 3D animation (one HTML file that opens offline) of a recorded run of
    /// a robot FMU: the CSV of fmpy, `packaging simulate` or a study; the FMU supplies the
    /// model, its geometry and the variable names.
    View {
        /// The run: header `time,<variable names>`, one row per sample.
        csv: PathBuf,
        /// The FMU the run is of.
        #[arg(long)]
        fmu: PathBuf,
        /// Output HTML file (written to a temporary file and renamed).
        #[arg(short, long)]
        output: PathBuf,
        /// A recorded column shown as text beside the time (default: the FMU's first output).
        #[arg(long)]
        show: Option<String>,
        /// Parameter settings `name=value` of the run (default: the FMU's start values).
        #[arg(long = "set")]
        set: Vec<String>,
        /// At most this many samples become frames.
        #[arg(long, default_value_t = 3000)]
        max_frames: usize,
    },
    /// The FMUs compiled into the binary (the shipped catalog).
    List,
    /// What an FMU holds: interface, and for a generated robot its joints, frames and masses.
    Info {
        /// The FMU file.
        fmu: PathBuf,
    },
}

fn run(cli: Cli) -> Result<(), String> {
    match cli.command {
        Cmd::Urdf {
            urdf,
            out,
            root,
            frames,
        } => {
            let root = match root {
                Root::Fixed => robofmu::dynamics::kinematic_tree::description::RootJoint::Fixed,
                Root::Free => robofmu::dynamics::kinematic_tree::description::RootJoint::Free,
            };
            generate::urdf(
                &urdf,
                &out.output,
                out.name.as_deref(),
                out.binary.as_deref(),
                root,
                &frames,
            )
        }
        Cmd::Dh { table, out } => generate::dh(
            &table,
            &out.output,
            out.name.as_deref(),
            out.binary.as_deref(),
        ),
        Cmd::Flex { spec, basis, out } => generate::flex(
            &spec,
            &basis,
            &out.output,
            out.name.as_deref(),
            out.binary.as_deref(),
        ),
        Cmd::List => {
            for e in robofmu::catalog() {
                println!(
                    "{:<28} {} {:>4} variables  {}",
                    e.interface.model_identifier,
                    e.guid,
                    e.interface.variables.len(),
                    e.interface.description
                );
            }
            Ok(())
        }
        Cmd::Info { fmu } => info::print(&fmu),
        Cmd::Study { args } => python_tool("robofmu.study", &args),
        Cmd::Linearize { args } => python_tool("robofmu.linearize", &args),
        Cmd::View {
            csv,
            fmu,
            output,
            show,
            set,
            max_frames,
        } => view(&csv, &fmu, &output, show, &set, max_frames),
    }
}

fn view(
    csv: &std::path::Path,
    fmu: &std::path::Path,
    output: &std::path::Path,
    show: Option<String>,
    set: &[String],
    max_frames: usize,
) -> Result<(), String> {
    let text =
        std::fs::read_to_string(csv).map_err(|e| format!("cannot read {}: {e}", csv.display()))?;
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
        output: show,
        set,
        max_frames,
    };
    let html = robofmu::view::page(fmu, &text, &opts).map_err(|e| e.to_string())?;
    let name = output
        .file_name()
        .ok_or_else(|| format!("-o {}: not a file name", output.display()))?;
    let tmp = output.with_file_name(format!(
        ".{}.tmp{}",
        name.to_string_lossy(),
        std::process::id()
    ));
    std::fs::write(&tmp, html.as_bytes())
        .and_then(|()| std::fs::rename(&tmp, output))
        .map_err(|e| {
            std::fs::remove_file(&tmp).ok();
            format!("{}: {e}", output.display())
        })?;
    println!("wrote {}", output.display());
    Ok(())
}

/// The Python that has the repository's `robofmu` package: `$ROBOFMU_PYTHON`, else the
/// venv that `packaging/setup-env.sh` made in the repository this binary was built from, else
/// `python3` on the PATH.
fn python() -> PathBuf {
    if let Ok(p) = std::env::var("ROBOFMU_PYTHON") {
        return PathBuf::from(p);
    }
    let venv = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(".venv/bin/python");
    if venv.is_file() {
        venv
    } else {
        PathBuf::from("python3")
    }
}

/// Runs `python -m module args…`, passing its exit status on.
fn python_tool(module: &str, args: &[String]) -> Result<(), String> {
    let py = python();
    let status = std::process::Command::new(&py)
        .arg("-m")
        .arg(module)
        .args(args)
        .status()
        .map_err(|e| format!("cannot run {} -m {module}: {e} (set ROBOFMU_PYTHON to the Python of the repository's .venv)", py.display()))?;
    match status.code() {
        Some(0) => Ok(()),
        // The module has said what is wrong; its exit status (2: bad input, 130:
        // interrupted) is the tool's.
        Some(code) => std::process::exit(code),
        None => Err(format!("{module} failed ({status})")),
    }
}

fn main() -> ExitCode {
    match run(Cli::parse()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("robofmu: error: {e}");
            ExitCode::FAILURE
        }
    }
}
