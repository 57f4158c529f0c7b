"""3D views of runs: `view(result, fmu)` turns an fmpy result into the self-contained HTML page
of `robofmu view` (three.js embedded; opens offline in a browser).

The result must hold `time` and the outputs the robot's drawing needs (fmpy records every
output by default). A result of an SSP system names its variables `<component>.<name>`: pass
`prefix="robot."` to keep the robot's columns only.
"""
import os
import pathlib
import subprocess
import tempfile

ROOT = pathlib.Path(__file__).resolve().parents[2]


def tool():
    """The command that writes the pages: $ROBOFMU_VIEW_TOOL, else the release build of the
    user tool `robofmu view`."""
    exe = os.environ.get("ROBOFMU_VIEW_TOOL")
    if exe:
        return [exe, "view"]
    exe = ROOT / "target" / "release" / "robofmu"
    if not exe.exists():
        raise FileNotFoundError(f"{exe} is missing: run `cargo build --release --bin robofmu`")
    return [str(exe), "view"]


def write_csv(result, path, prefix=None):
    """Writes a run (fmpy's structured array, or a mapping of names to equally long arrays) as
    CSV with quoted names (names such as `ee.R[1,2]` hold commas); with `prefix`, only `time`
    and the columns that start with it, the prefix removed."""
    names = list(result.dtype.names) if hasattr(result, "dtype") else list(result)
    if "time" not in names:
        raise ValueError("the result has no `time` column")
    cols = [("time", "time")]
    for n in names:
        if n == "time":
            continue
        if prefix is None:
            cols.append((n, n))
        elif n.startswith(prefix):
            cols.append((n, n[len(prefix):]))
    data = [result[src] for src, _ in cols]
    with open(path, "w") as f:
        f.write(",".join('"' + out.replace('"', '""') + '"' for _, out in cols) + "\n")
        for row in zip(*data):
            f.write(",".join(repr(float(x)) for x in row) + "\n")


def view(result, fmu, path=None, output=None, prefix=None, max_frames=None):
    """The HTML page of `result` (fmpy's result or a mapping of names to arrays: a run of the
    FMU file `fmu`); also written to `path` if given.
    `output` names the column shown as text. Raises RuntimeError with the tool's message (the
    missing columns, for instance) when the run cannot be drawn."""
    with tempfile.TemporaryDirectory() as d:
        csv = os.path.join(d, "run.csv")
        write_csv(result, csv, prefix)
        out = path if path is not None else os.path.join(d, "view.html")
        cmd = tool() + [csv, "--fmu", str(fmu), "-o", str(out)]
        if output is not None:
            cmd += ["--show", output]
        if max_frames is not None:
            cmd += ["--max-frames", str(max_frames)]
        p = subprocess.run(cmd, capture_output=True, text=True)
        if p.returncode != 0:
            raise RuntimeError(p.stderr.strip() or f"{cmd[0]} exited with {p.returncode}")
        with open(out) as f:
            return f.read()
