"""The parallel robots run out of the box: 10 s with their default inputs (GoughStewart's
forces and Quattro's torques start at the values that hold home) in three importers we did not
write - the FMI Compliance Checker, the FMI project's fmusim and fmpy - without Discard or
Error. GoughStewart's balance at home is unstable: it drifts off after ~6 s, and its stops
(legs and passive joints) catch it, so it must end at rest on them; Quattro's is stable."""
import csv
import pathlib
import subprocess

import fmpy
import pytest

from conftest import fmu_path
from control_systems import cosim_masters

# CI has shared/ beside the clone; ROBOFMU_CHECKERS points elsewhere (e.g. a worktree).
CHECKERS = pathlib.Path(cosim_masters.checkers_dir())
ROBOTS = ["GoughStewart", "Quattro"]
STOP = 10.0


def checker(name):
    p = CHECKERS / name
    if not p.exists():
        pytest.fail(f"{p} is missing: the FMI checkers are expected beside the repository")
    return str(p)


def final_row(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header = [h.strip().strip('"') for h in rows[0]]
    return dict(zip(header, (float(x) for x in rows[-1])))


def check_final(robot, row):
    """The end state: at rest, and where the robot must rest."""
    assert abs(row["time"] - STOP) < 1e-9, f"{robot} stopped at t = {row['time']}"
    assert row["energy.kinetic"] < 1e-6
    if robot == "GoughStewart":
        q = [row[f"leg[{i}].q"] for i in range(1, 7)]
        print(f"GoughStewart at rest after {STOP} s: legs {[round(v, 4) for v in q]} m, "
              f"condition {row['jacobian.condition']:.1f}")
        assert max(q) > 0.95 or min(q) < 0.45, "it must rest on its stops"
    else:
        print(f"Quattro after {STOP} s: z = {row['pose.p[3]']:.12f} m")
        assert abs(row["pose.p[3]"] - (-0.8205342140136693)) < 1e-9


@pytest.mark.parametrize("robot", ROBOTS)
def test_fmu_check_runs_ten_seconds(robot, tmp_path):
    out = tmp_path / "out.csv"
    r = subprocess.run([checker("fmuCheck.linux64"), "-k", "cs", "-s", str(STOP), "-o",
                        str(out), fmu_path(robot)], capture_output=True, text=True, timeout=600)
    report = r.stdout + r.stderr  # the summary goes to stderr
    assert r.returncode == 0, report
    assert "\t0 Warning(s)\n\t0 Error(s)" in report, report[-2000:]
    check_final(robot, final_row(out))


@pytest.mark.parametrize("robot", ROBOTS)
def test_fmusim_runs_ten_seconds(robot, tmp_path):
    out = tmp_path / "out.csv"
    r = subprocess.run([checker("fmusim"), "simulate", "--interface-type", "cs", "--stop-time",
                        str(STOP), "--output-file", str(out), fmu_path(robot)],
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stdout + r.stderr
    check_final(robot, final_row(out))


@pytest.mark.parametrize("robot", ROBOTS)
def test_fmpy_runs_ten_seconds(robot):
    res = fmpy.simulate_fmu(fmu_path(robot), stop_time=STOP, output_interval=0.01,
                            fmi_type="CoSimulation")
    row = {n: float(res[n][-1]) for n in res.dtype.names}
    check_final(robot, row)
