"""Every FMU of the catalog, as shipped in dist/, through the validators importers' engineers
use, each parsed for its own verdict:

- `fmpy validate` (fmpy.validation.validate_fmu: schema and FMI rules of the modelDescription);
- `fmutool -input X.fmu -check` (fmu_manipulation_toolbox: schema and consistency checks);
- `fmusim validate` (the FMI project's fmusim 0.8.0: archive and schema), exit 0;
- VDMCheck2 (INTO-CPS VDMCheck 1.1.3, the FMI 2.0 static rules formally): "No errors found.";
- the FMI Compliance Checker `fmuCheck.linux64` in Co-Simulation with its default inputs, 2 s
  (its default check) and 10 s, at 1 ms steps: 0 errors in its summary, no step that is not
  fmi2OK, and its result table reaching the stop time;

and a 10 s default-input run in two more importers, fmusim and OMSimulator (at 1 ms
communication steps), without Discard or Error. The last three come from
shared/tools/fmi-checkers beside the repository ($ROBOFMU_CHECKERS elsewhere). The FMU list is the catalog of the
binary (`packaging list`), and a catalog FMU missing from dist/ fails.

The checkers run two at a time (a thread pool) before the first verdict is asked for; each
test then reads its FMU's verdict.
"""
import csv
import pathlib
import re
import subprocess
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor

import pytest

from conftest import DIST, ROOT
from control_systems import cosim_masters

CHECKERS = pathlib.Path(cosim_masters.checkers_dir())
VENV_BIN = ROOT / ".venv" / "bin"
STEP = 1e-3
POOL = 2


def catalog():
    """Model identifiers of the binary's catalog, from `packaging list` (one line per FMU, the
    identifier first)."""
    out = subprocess.run(["cargo", "run", "--quiet", "--release", "--bin", "packaging", "--", "list"],
                         cwd=ROOT, capture_output=True, text=True, check=True).stdout
    ids = [line.split()[0] for line in out.splitlines() if line.strip()]
    assert ids, f"`packaging list` printed no FMU: {out!r}"
    return ids


CATALOG = catalog()


def _run(cmd, cwd, timeout=600):
    p = subprocess.run([str(c) for c in cmd], cwd=cwd, capture_output=True, text=True, timeout=timeout)
    return p.returncode, p.stdout, p.stderr


def _last_time(path, column=0):
    """Time of the last row of a CSV result (first column), None when it has no row."""
    with open(path, newline="") as f:
        rows = [r for r in csv.reader(f) if r]
    try:
        return float(rows[-1][column])
    except (IndexError, ValueError):
        return None


def fmpy_validate(fmu, tmp):
    from fmpy.validation import validate_fmu

    problems = validate_fmu(fmu)
    return not problems, "; ".join(problems) or "no problems"


def fmutool_check(fmu, tmp):
    rc, out, err = _run([VENV_BIN / "fmutool", "-input", fmu, "-check"], tmp)
    text = out + err
    # Its two verdicts, one per family of checks, and no ERROR or WARNING line.
    verdicts = ["This FMU seems to be compliant with FMI-2.0.", "No semantic error against the FMI-2 standard."]
    bad = [line for line in text.splitlines() if re.match(r"\s*(ERROR|WARNING|CRITICAL)\b", line)]
    ok = rc == 0 and all(v in text for v in verdicts) and not bad
    return ok, text.strip()[-2000:]


def fmusim_validate(fmu, tmp):
    rc, out, err = _run([CHECKERS / "fmusim", "validate", fmu], tmp)
    return rc == 0, f"exit {rc}: {(out + err).strip()[-2000:]}"


def vdmcheck2(fmu, tmp):
    rc, out, err = _run(["bash", CHECKERS / "vdmcheck2" / "VDMCheck2.sh", fmu], tmp)
    return rc == 0 and "No errors found." in out, f"exit {rc}: {(out + err).strip()[-2000:]}"


def fmucheck(stop):
    def check(fmu, tmp):
        res = pathlib.Path(tmp) / "out.csv"
        rc, out, err = _run([CHECKERS / "fmuCheck.linux64", "-k", "cs", "-s", stop, "-h", STEP,
                             "-o", res, fmu], tmp)
        text = out + err
        summary = text[text.find("FMU check summary"):] if "FMU check summary" in text else text[-1500:]
        fmu_reported = re.search(r"FMU reported:\s*(\d+) warning\(s\) and error\(s\)", summary)
        checker = re.search(r"Checker reported:\s*(\d+) Warning\(s\)\s*(\d+) Error\(s\)", summary)
        counts = [int(g) for m in (fmu_reported, checker) if m for g in m.groups()]
        finished = re.search(r"Simulation finished successfully at time ([0-9.eE+-]+)", text)
        end = _last_time(res) if res.exists() else None
        ok = (rc == 0 and len(counts) == 3 and not any(counts) and "Fatal" not in summary
              and finished is not None and abs(float(finished.group(1)) - stop) < 1e-9
              and end is not None and abs(end - stop) < 1e-9)
        not_ok = [line.strip() for line in text.splitlines() if re.search(r"status: ?(Discard|Error|Fatal)|\[FATAL\]", line)]
        return ok, f"exit {rc}, result ends at {end}; {' | '.join(not_ok[:3])}\n{summary.strip()}"
    return check


def fmusim_simulate(fmu, tmp):
    res = pathlib.Path(tmp) / "out.csv"
    rc, out, err = _run([CHECKERS / "fmusim", "simulate", "--interface-type", "cs", "--stop-time", 10,
                         "--output-interval", STEP, "--output-file", res, fmu], tmp)
    text = out + err
    bad = [line for line in text.splitlines() if re.search(r"discard|error|fatal", line, re.I)]
    end = _last_time(res) if res.exists() else None
    ok = rc == 0 and not bad and end is not None and abs(end - 10) < 1e-9
    return ok, f"exit {rc}, last time {end}: {text.strip()[-2000:]}"


def omsimulator_simulate(fmu, tmp):
    res = pathlib.Path(tmp) / "out.csv"
    rc, out, err = _run([CHECKERS / "omsimulator" / "bin" / "OMSimulator", fmu, "--mode=cs", "--stopTime=10",
                         f"--stepSize={STEP}", f"--resultFile={res}", f"--tempDir={tmp}"], tmp)
    text = out + err
    bad = [line for line in text.splitlines() if re.search(r"^\s*(error|warning|fatal)", line, re.I)
           or re.search(r"discard", line, re.I)]
    end = _last_time(res) if res.exists() else None
    ok = rc == 0 and not bad and end is not None and abs(end - 10) < 1e-9
    return ok, f"exit {rc}, last time {end}: {text.strip()[-2000:]}"


CHECKS = {
    "fmpy validate": fmpy_validate,
    "fmutool -check": fmutool_check,
    "fmusim validate": fmusim_validate,
    "VDMCheck2": vdmcheck2,
    "fmuCheck cs 2 s": fmucheck(2),
    "fmuCheck cs 10 s": fmucheck(10),
    "fmusim cs 10 s": fmusim_simulate,
    "OMSimulator cs 10 s": omsimulator_simulate,
}
_verdicts = {}


def _job(check, fmu_id):
    with tempfile.TemporaryDirectory(prefix="robofmu-check-") as tmp:
        t0 = time.perf_counter()
        ok, detail = CHECKS[check](str(DIST / f"{fmu_id}.fmu"), tmp)
        return ok, detail, time.perf_counter() - t0


def verdict(check, fmu_id):
    """(passed, detail, seconds) of `check` on dist/<fmu_id>.fmu; the first call runs every
    check on every FMU of dist/, POOL at a time."""
    if not _verdicts:
        jobs = [(c, f) for f in CATALOG for c in CHECKS if (DIST / f"{f}.fmu").exists()]
        t0 = time.perf_counter()
        with ThreadPoolExecutor(POOL) as pool:
            for key, result in zip(jobs, pool.map(lambda j: _job(*j), jobs)):
                _verdicts[key] = result
        wall = time.perf_counter() - t0
        by_check = {c: sum(v[2] for (cc, _), v in _verdicts.items() if cc == c) for c in CHECKS}
        print(f"\n{len(jobs)} checker runs in {wall:.0f} s wall ({POOL} at a time); CPU-side seconds per "
              f"checker: " + ", ".join(f"{c} {s:.0f}" for c, s in by_check.items()))
    return _verdicts[(check, fmu_id)]


def test_dist_holds_every_catalog_fmu():
    """dist/ has an FMU for every model of the catalog, and the reviewed modelDescription/ files
    are those of the catalog."""
    missing = [f for f in CATALOG if not (DIST / f"{f}.fmu").exists()]
    assert not missing, f"not in {DIST}: {missing}: run `cargo run --release --bin packaging -- build`"
    reviewed = sorted(p.stem for p in (ROOT / "modelDescription").glob("*.xml"))
    assert reviewed == sorted(CATALOG)


@pytest.mark.parametrize("fmu_id", CATALOG)
@pytest.mark.parametrize("check", list(CHECKS))
def test_fmu_passes(check, fmu_id):
    if not (DIST / f"{fmu_id}.fmu").exists():
        pytest.fail(f"{fmu_id}.fmu is missing from {DIST}")
    ok, detail, seconds = verdict(check, fmu_id)
    print(f"{fmu_id}, {check}: {'pass' if ok else 'FAIL'} in {seconds:.1f} s")
    assert ok, f"{fmu_id} fails {check}:\n{detail}"
