"""Studies on Dask (python -m robofmu.study): rows against fmpy's and libcosim's own masters,
the same rows with 1 and 2 workers, one unzip per worker, a Discard recorded, a killed
worker, Ctrl-C and --resume, and bad study files refused before any run."""
import math
import os
import signal
import subprocess
import sys
import time

import fmpy
import numpy as np
import pyarrow.parquet as pq
import pytest

from conftest import ROOT, fmu_path
from control_systems import cosim_masters, ssp_path
from robofmu.study import cluster, simulate, spec
from robofmu.study.__main__ import main

PY = sys.executable


def write_study(tmp_path, text, name="study"):
    p = tmp_path / f"{name}.toml"
    p.write_text(text)
    return str(p)


def monte_carlo(tmp_path, runs, stop=0.3, name="mc"):
    """ZORO-1 + PID with uncertain link-2 mass and joint-2 friction (a small version of
    studies/zoro1_pid_monte_carlo.toml)."""
    return write_study(tmp_path, f"""
name = "{name}"
system = "{ssp_path('Zoro1_PID')}"
stop_time = {stop}
step = 1e-3
[random]
runs = {runs}
seed = 11
[[vary]]
name = "robot.link[2].mass"
distribution = {{ kind = "uniform", low = 1.28, high = 1.92 }}
[[vary]]
name = "robot.joint[2].viscous"
distribution = {{ kind = "normal", mean = 0.5, std = 0.05 }}
[[vary]]
name = "robot.payload.mass"
distribution = {{ kind = "log-uniform", low = 0.1, high = 1.0 }}
[[keep]]
variable = "controller.e[2]"
stat = "rms"
[[keep]]
variable = "robot.tau[2]"
stat = "max_abs"
[[keep]]
variable = "robot.q[2]"
stat = "series"
every = 50
""", name)


FLEX_START = {"q0[2]": 0.4, "qd0[1]": 0.8}


def flex_study(tmp_path, name, stop, tolerance, rest):
    """A study of MobileFlex2 released from FLEX_START, 1 ms steps; `rest`: vary and keep."""
    fixed = "\n".join(f'"{k}" = {v}' for k, v in FLEX_START.items())
    return write_study(tmp_path, f"""
name = "{name}"
system = "{fmu_path('MobileFlex2')}"
stop_time = {stop}
step = 1e-3
tolerance = {tolerance}
[fixed]
{fixed}
{rest}""", name)


def without_wall_time(table):
    return table.drop_columns(["wall_time"])


@pytest.fixture(scope="module")
def client2():
    from dask.distributed import Client

    c = cluster.local_cluster(2)
    client = Client(c)
    yield client
    client.close()
    c.close()


@pytest.fixture(scope="module")
def reference(tmp_path_factory, client2):
    """The 12-run Monte Carlo on 2 workers, and the unzip count of each worker after it."""
    tmp = tmp_path_factory.mktemp("ref")
    st = spec.load(monte_carlo(tmp, 12))
    table = cluster.execute(st, str(tmp / "out"), client=client2, progress=False)
    counts = client2.run(lambda: simulate.counts.get(st.digest))
    return st, table, counts


def test_fmu_rows_equal_fmpy_simulate_fmu(tmp_path, client2):
    """A lone FMU: each row's kept quantities equal those of fmpy.simulate_fmu (fmpy's own
    master, same FMU, same 1 ms steps and tolerance) to rounding."""
    kv = [1e2, 1e4, 1e6]
    path = flex_study(tmp_path, "flex", 0.3, 1e-8, f"""
[[vary]]
name = "link[1].kv"
also = ["link[2].kv"]
values = {kv}
[[keep]]
variable = "link[2].bending_y.delta[1]"
stat = "rms"
[[keep]]
variable = "energy.dissipated"
stat = "final"
[[keep]]
variable = "q[2]"
stat = "max_abs"
[[keep]]
variable = "link[2].bending_y.delta[1]"
stat = "series"
every = 10
""")
    rows = cluster.execute(spec.load(path), str(tmp_path / "out"), client=client2,
                           progress=False).to_pylist()
    assert [r["link[1].kv"] for r in rows] == kv
    diss = []
    for r in rows:
        ref = fmpy.simulate_fmu(fmu_path("MobileFlex2"), stop_time=0.3, output_interval=1e-3,
                                relative_tolerance=1e-8,
                                start_values={**FLEX_START, "link[1].kv": r["link[1].kv"],
                                              "link[2].kv": r["link[1].kv"]},
                                output=["link[2].bending_y.delta[1]", "energy.dissipated", "q[2]"])
        d = ref["link[2].bending_y.delta[1]"]
        assert ref["time"].size == 301 and r["status"] == "ok"
        # Not bit for bit: fmpy accumulates the communication point as t += h, the study
        # steps from k h, and the adaptive solver's steps follow those times; the difference
        # stays at rounding level, far below the solver tolerance 1e-8.
        scale = np.max(np.abs(d))
        assert np.max(np.abs(np.array(r["series(link[2].bending_y.delta[1])"]) - d[::10])) <= 1e-9 * scale
        assert abs(r["rms(link[2].bending_y.delta[1])"] - np.sqrt(np.mean(d**2))) <= 1e-9 * scale
        assert abs(r["max_abs(q[2])"] - np.max(np.abs(ref["q[2]"]))) <= 1e-12
        assert abs(r["final(energy.dissipated)"] - ref["energy.dissipated"][-1]) <= 1e-9 * ref["energy.dissipated"][-1]
        diss.append(r["final(energy.dissipated)"])
    print("dissipated over K_v", dict(zip(kv, diss)))
    assert diss[0] < diss[1] < diss[2], "more damping dissipates more in the same time"


def test_system_rows_equal_libcosim(tmp_path, client2):
    """An SSP system: the study's Jacobi master gives libcosim's record (same system, same
    parameter override) to rounding: robot.q after every step and the torque the robot
    integrated over every step (libcosim samples an input before passing on the new value,
    the study after, hence the one-sample shift)."""
    masses = [1.3, 1.9]
    path = write_study(tmp_path, f"""
name = "pid"
system = "{ssp_path('Zoro1_PID')}"
stop_time = 0.5
step = 1e-3
[[vary]]
name = "robot.link[2].mass"
values = {masses}
[[keep]]
variable = "robot.q[2]"
stat = "series"
[[keep]]
variable = "robot.tau[2]"
stat = "series"
[[keep]]
variable = "robot.q[2]"
stat = "final"
""")
    rows = cluster.execute(spec.load(path), str(tmp_path / "out"), client=client2,
                           progress=False).to_pylist()
    finals = []
    for r, m in zip(rows, masses):
        ref = cosim_masters.run_libcosim(ssp_path("Zoro1_PID"), ["robot.q[2]", "robot.tau[2]"], 0.5,
                                         overrides={"robot.link[2].mass": m})
        q, tau = np.array(r["series(robot.q[2])"]), np.array(r["series(robot.tau[2])"])
        assert q.size == 501 and ref["robot.q[2]"].size == 500
        dq = np.max(np.abs(q[1:] - ref["robot.q[2]"]))
        dtau = np.max(np.abs(tau[:-1] - ref["robot.tau[2]"]))
        print(f"link[2].mass {m}: max |study - libcosim| q2 {dq:.1e} rad, tau2 {dtau:.1e} N.m")
        assert dq <= 1e-12 * np.max(np.abs(q)) and dtau <= 1e-12 * np.max(np.abs(tau))
        assert r["final(robot.q[2])"] == q[-1]
        finals.append(q[-1])
    assert finals[0] != finals[1], "the override reached the robot"


def test_random_rows_are_the_same_with_one_and_two_workers(tmp_path, reference):
    """Bit-identical rows (all but wall time) on 1 and 2 workers; run i's values come from
    SeedSequence(seed, spawn_key=(i,)), whatever the number of runs."""
    from dask.distributed import Client

    st, table2, _ = reference
    c = cluster.local_cluster(1)
    try:
        with Client(c) as client:
            table1 = cluster.execute(st, str(tmp_path / "out"), client=client, progress=False)
    finally:
        c.close()
    assert table1.num_rows == 12 and table1.column("run").to_pylist() == list(range(12))
    assert without_wall_time(table1).equals(without_wall_time(table2))
    assert set(table1.column("status").to_pylist()) == {"ok"}
    for i, r in enumerate(table1.to_pylist()):
        rng = np.random.default_rng(np.random.SeedSequence(11, spawn_key=(i,)))
        assert r["robot.link[2].mass"] == rng.uniform(1.28, 1.92)
        assert r["robot.joint[2].viscous"] == rng.normal(0.5, 0.05)
        # The log-uniform draw exp(U(ln a, ln b)) in the C library's exp and log, as the
        # study's (numpy's own vectorised np.exp can differ from it by an ulp).
        assert r["robot.payload.mass"] == math.exp(rng.uniform(math.log(0.1), math.log(1.0)))
    six = spec.load(monte_carlo(tmp_path, 6, name="six")).cases()
    assert six == st.cases()[:6]


def test_each_worker_unzips_the_system_once(reference):
    _, table, counts = reference
    print("per worker after 12 runs:", counts)
    assert table.num_rows == 12
    assert sum(c["runs"] for c in counts.values()) == 12
    assert [c["unzips"] for c in counts.values()] == [1, 1], counts


def test_scheduler_option_runs_on_an_existing_cluster(tmp_path, reference, client2):
    """--scheduler ADDRESS: the command line connects to a running scheduler (the module's
    2-worker cluster) instead of starting one; same rows as through the Python API."""
    st, ref, _ = reference
    path = monte_carlo(tmp_path, 12)
    address = client2.scheduler.address
    assert main([path, "--scheduler", address, "--out", str(tmp_path / "out"), "--quiet"]) == 0
    table = pq.read_table(tmp_path / "out" / "mc.parquet")
    assert without_wall_time(table).equals(without_wall_time(ref))
    with pytest.raises(SystemExit) as e:
        main([path, "--scheduler", address, "--workers", "2"])
    assert e.value.code == 2


def test_a_discard_is_recorded_and_the_study_goes_on(tmp_path, client2):
    """solver.max_steps = 3 cannot cover a 1 ms step at tolerance 1e-10: fmi2Discard, with the
    FMU's reason and its last successful time in the row; the other runs finish."""
    path = flex_study(tmp_path, "discard", 0.2, 1e-10, """
[[vary]]
name = "solver.max_steps"
values = [1000000, 3, 200000]
[[keep]]
variable = "q[2]"
stat = "final"
""")
    out = tmp_path / "out"
    assert main([path, "--out", str(out), "--workers", "1", "--quiet"]) == 0
    rows = pq.read_table(out / "discard.parquet").to_pylist()
    assert [r["status"] for r in rows] == ["ok", "discard", "ok"]
    bad = rows[1]
    assert "fmi2DoStep returned discard in the step from t = 0.0" in bad["message"]
    assert "3 solver steps did not reach t = 0.001" in bad["message"]
    assert 0.0 < bad["time_reached"] < 1e-3
    assert np.isnan(bad["final(q[2])"])
    assert rows[0]["final(q[2])"] == rows[2]["final(q[2])"] and rows[0]["time_reached"] == 0.2
    assert (out / "discard.png").stat().st_size > 10_000


def test_a_killed_worker_loses_no_run(tmp_path, reference):
    """SIGKILL one of two worker processes after the third row: the scheduler gives its
    running task to the other worker (its nanny starts a new one), and the Parquet file has
    every run exactly once, equal to the undisturbed study's rows."""
    from dask.distributed import Client

    st, ref, _ = reference
    c = cluster.local_cluster(2)
    killed = {}

    def kill_one(row, client):
        if len(killed) == 0 and row is not None:
            counts = client.processing()
            busy = next(a for a, tasks in counts.items() if tasks)
            killed[busy] = client.run(os.getpid, workers=[busy])[busy]
            os.kill(killed[busy], signal.SIGKILL)

    try:
        with Client(c) as client:
            table = cluster.execute(st, str(tmp_path / "out"), client=client, progress=False,
                                    on_row=kill_one)
            pid = next(iter(killed.values()))
            alive = client.run(os.getpid)
    finally:
        c.close()
    print("killed worker", killed, "workers after:", alive)
    assert pid not in alive.values()
    with pytest.raises(ProcessLookupError):
        os.kill(pid, 0)
    runs = table.column("run").to_pylist()
    assert runs == list(range(12))
    assert pq.read_table(tmp_path / "out" / "mc.parquet").column("run").to_pylist() == runs
    assert without_wall_time(table).equals(without_wall_time(ref))


def test_ctrl_c_then_resume_gives_every_row_once(tmp_path, client2):
    """Ctrl-C (SIGINT to the process group, as a terminal sends it) during a 1-worker study:
    exit 130, whole part files only; a rerun without --resume is refused; --resume runs the
    remaining runs only and the result equals the uninterrupted study."""
    # Runs of 3 s (some 0.3 s each here): the first part file is flushed after FLUSH_SECONDS,
    # a few runs in, and the study then goes on for about 10 s.
    runs = 40
    path = monte_carlo(tmp_path, runs, stop=3.0)
    out = tmp_path / "out"
    parts = out / "mc.parts"
    start = time.monotonic()
    # The study starts as a terminal's foreground job does, SIGINT not ignored. Tests started
    # in the background of a non-interactive shell inherit SIGINT ignored, and so would the
    # study (a handler is reset at exec, an ignored signal stays ignored), and Python then
    # leaves it ignored, as a background job should.
    old = signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        proc = subprocess.Popen([PY, "-m", "robofmu.study", path, "--workers", "1", "--out", str(out),
                                 "--quiet"], cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                text=True, start_new_session=True)
    finally:
        signal.signal(signal.SIGINT, old)
    deadline = start + 120
    while not (parts.is_dir() and list(parts.glob("part-*.parquet"))) and time.monotonic() < deadline:
        assert proc.poll() is None, proc.communicate()
        time.sleep(0.05)
    seen = time.monotonic() - start
    os.killpg(proc.pid, signal.SIGINT)
    output, err = proc.communicate(timeout=60)
    assert proc.returncode == 130, (f"exit {proc.returncode}, {time.monotonic() - start:.1f} s after "
                                    f"the start; first part file seen at {seen:.1f} s", output, err)
    assert "continue with --resume" in err
    assert not (out / "mc.parquet").exists()
    done = pq.read_table(parts).column("run").to_pylist()
    assert 0 < len(done) < runs and len(set(done)) == len(done)
    assert not list(parts.glob("*.tmp"))

    assert main([path, "--out", str(out), "--quiet"]) == 2, "an interrupted study is not overwritten"
    assert main([path, "--out", str(out), "--workers", "2", "--resume", "--quiet"]) == 0
    table = pq.read_table(out / "mc.parquet")
    assert not parts.exists()
    assert table.column("run").to_pylist() == list(range(runs))
    # The same study uninterrupted (same seed: values from the run index).
    whole = cluster.execute(spec.load(path), str(tmp_path / "whole"), client=client2, progress=False)
    assert without_wall_time(table).equals(without_wall_time(whole))
    print(f"interrupted after {len(done)} of {runs} runs (part file seen at {seen:.1f} s), "
          f"resumed to {runs}")


BAD = {
    "unknown parameter": ('name = "robot.link[9].mass"\nvalues = [1.0]',
                          "vary[0] ('robot.link[9].mass'): unknown parameter name 'robot.link[9].mass'"),
    "below the minimum": ('name = "robot.link[2].mass"\nvalues = [1.0, -0.5]',
                          "vary[0] ('robot.link[2].mass'): value -0.5 is below the minimum 0.0 of robot.link[2].mass"),
    "unknown distribution": ('name = "robot.link[2].mass"\ndistribution = { kind = "gamma", low = 1, high = 2 }',
                             "distribution.kind must be one of uniform, normal, log-uniform, not 'gamma'"),
    "missing bound": ('name = "robot.link[2].mass"\ndistribution = { kind = "uniform", low = 1 }',
                      "vary[0] ('robot.link[2].mass'): a uniform distribution is { kind, low, high }"),
    "negative std": ('name = "robot.link[2].mass"\ndistribution = { kind = "normal", mean = 1, std = -1 }',
                     "vary[0] ('robot.link[2].mass'): normal std must be > 0"),
    "sample below the minimum": ('name = "robot.link[2].mass"\ndistribution = { kind = "normal", mean = 0.1, std = 1.0 }',
                                 "vary ('robot.link[2].mass'), run "),
    "output as parameter": ('name = "robot.q[2]"\nvalues = [1.0]',
                            "vary[0] ('robot.q[2]'): 'robot.q[2]' cannot be set by a study (causality output"),
    "connected input": ('name = "robot.tau[2]"\nvalues = [1.0]',
                        "'robot.tau[2]' cannot be set by a study (causality input, connected in the system)"),
}


@pytest.mark.parametrize("case", list(BAD))
def test_a_bad_study_file_is_refused_before_any_run(tmp_path, capsys, case):
    vary, message = BAD[case]
    random = "[random]\nruns = 50\nseed = 1\n" if "distribution" in vary else ""
    path = write_study(tmp_path, f"""
name = "bad"
system = "{ssp_path('Zoro1_PID')}"
stop_time = 0.1
step = 1e-3
{random}
[[vary]]
{vary}
[[keep]]
variable = "robot.q[2]"
stat = "final"
""")
    out = tmp_path / "out"
    assert main([path, "--out", str(out)]) == 2
    err = capsys.readouterr().err
    print(err)
    assert message in err
    assert not out.exists(), "nothing written, no cluster started"


def test_the_command_line_refuses_bad_arguments(tmp_path, capsys):
    r = subprocess.run([PY, "-m", "robofmu.study", str(tmp_path / "missing.toml")], cwd=ROOT,
                       capture_output=True, text=True)
    assert r.returncode == 2 and "missing.toml" in r.stderr and "No such file" in r.stderr
    with pytest.raises(SystemExit) as e:
        main(["studies/zoro1_pid_monte_carlo.toml", "--workers", "0"])
    assert e.value.code == 2 and "--workers must be at least 1" in capsys.readouterr().err
    with pytest.raises(SystemExit) as e:
        main(["--help"])
    out = capsys.readouterr().out
    assert e.value.code == 0
    for option in ("--workers", "--scheduler", "--out", "--resume", ".parquet", ".png"):
        assert option in out
