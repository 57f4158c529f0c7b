"""FMI 2.0 Model Exchange of every FMU in dist/, through importers we did not write: fmpy's
CVODE (BDF, SUNDIALS) integrates each ME FMU and agrees with the same FMU's Co-Simulation run
(its own Dormand-Prince inside fmi2DoStep); the FMI Compliance Checker runs each one as ME;
the Gough-Stewart quaternion, a non-minimal ME state, stays within its documented drift bound.
(fmpy validate and fmutool -check of the same modelDescription.xml run in test_rrr_arm.py.)"""
import pathlib
import subprocess

import fmpy
import numpy as np
import pytest

from conftest import DIST, fmu_path
from control_systems import cosim_masters

# Relative tolerance of both runs: CVODE's rtol (its atol is rtol times the nominal 1) and the
# tolerance fmi2SetupExperiment hands the CS solver. Each run's global error is then of order
# 1e-9 over 2 s, well inside the agreement asked for: 1e-6 on every coordinate (rad, m, and
# the flexible links' modal amplitudes), 1e-4 relative to the state's size (or absolute below
# 1) on rates, energies and PID integrals (the kHz modes make a rate error ω times a position
# error).
RTOL = 1e-10
POSITION_AGREEMENT = 1e-6
RATE_AGREEMENT = 1e-4
COORDINATES = {"q", "theta", "base.x", "base.y", "base.phi", "wheel.angle", "p", "quat", "t"}


def damped(n):
    """Joint friction, so that an unactuated arm falling under gravity is not chaotic (whose
    runs would part at any tolerance)."""
    return {f"joint[{i}].viscous": 2.0 for i in range(1, n + 1)}


# (FMU, start values that make it move, stop time), for every FMU with continuous states. The
# parallel robots hover at an unstable equilibrium at their default inputs: an initial twist
# sets them moving, for as long as they stay inside the workspace (Quattro leaves it after
# 0.29 s). PIDs see a constant reference error, so the integrator ramps into saturation and
# the anti-windup acts.
MOVING = {
    "RRRArm": ({"q0[2]": 0.4, "qd0[1]": 1.0, **damped(3)}, 2.0),
    "Zoro1": ({"q0[2]": 0.4, "q0[3]": -0.3, "qd0[1]": 0.5, **damped(6)}, 2.0),
    "GoughStewart": ({"twist0.w[1]": 0.05, "twist0.v[3]": 0.01}, 1.0),
    "Quattro": ({"twist0.v[3]": 0.01}, 0.25),
    "PID3": ({"q_ref[1]": 0.2, "qd[2]": 0.1, "q[3]": -0.3}, 2.0),
    "PID6": ({"q_ref[1]": 0.2, "qd[2]": 0.1, "q[6]": -0.3}, 2.0),
    "MobileFlex2": ({"q0[1]": 0.3, "tauR": 1.0}, 2.0),
    "MobileFlex3": ({"q0[1]": 0.3, "tauR": 1.0}, 0.5),
}


def describe(path):
    return fmpy.read_model_description(str(path))


def all_fmus():
    return sorted(DIST.glob("*.fmu"))


def checkers():
    """The FMI checkers (cosim_masters.checkers_dir: beside the repository, as CI lays
    shared/ next to the clone, or $ROBOFMU_CHECKERS)."""
    d = pathlib.Path(cosim_masters.checkers_dir())
    if not (d / "fmuCheck.linux64").exists():
        pytest.fail(f"{d}/fmuCheck.linux64 is missing (set ROBOFMU_CHECKERS)")
    return d


def test_every_fmu_declares_model_exchange_beside_co_simulation():
    paths = all_fmus()
    assert len(paths) >= 20
    stateful = []
    for p in paths:
        md = describe(p)
        assert md.modelExchange is not None and md.coSimulation is not None, p.stem
        assert md.modelExchange.modelIdentifier == md.coSimulation.modelIdentifier == p.stem
        states = [v for v in md.modelVariables if v.derivative is not None]
        assert len(states) == md.numberOfContinuousStates == len(md.derivatives), p.stem
        for d in md.derivatives:
            # Every derivative lists its true dependencies, never "everything".
            assert d.dependencies is not None, (p.stem, d.variable.name)
            assert len(d.dependencies) < len(states) + len(md.modelVariables), p.stem
        if states:
            stateful.append(p.stem)
    assert set(MOVING) <= set(stateful), set(MOVING) - set(stateful)
    assert set(stateful) <= set(MOVING) | {s for s in stateful if s.startswith("MobileFlex")}


def state_names(md):
    return [d.variable.derivative.name for d in md.derivatives]


@pytest.mark.parametrize("name", sorted(MOVING))
def test_cvode_model_exchange_agrees_with_co_simulation(name):
    start, stop = MOVING[name]
    path = fmu_path(name)
    md = describe(path)
    states = state_names(md)
    common = dict(start_values=start, stop_time=stop, output_interval=stop / 200,
                  relative_tolerance=RTOL, output=states)
    me = fmpy.simulate_fmu(path, fmi_type="ModelExchange", solver="CVode", record_events=False,
                           **common)
    cs = fmpy.simulate_fmu(path, fmi_type="CoSimulation", **common)
    assert len(me) == len(cs) == 201
    assert np.allclose(me["time"], cs["time"], atol=1e-12)
    moved = max(np.ptp(me[s]) for s in states)
    assert moved > 1e-3, f"{name} did not move ({moved})"
    worst_position, worst_rate = 0.0, 0.0
    for s in states:
        diff = np.max(np.abs(me[s] - cs[s]))
        if s[len("state."):].split("[")[0] in COORDINATES:
            worst_position = max(worst_position, diff)
            assert diff <= POSITION_AGREEMENT, (s, diff)
        else:
            relative = diff / max(1.0, np.max(np.abs(me[s])))
            worst_rate = max(worst_rate, relative)
            assert relative <= RATE_AGREEMENT, (s, diff)
    print(f"{name}: max |ME - CS| over {stop} s: coordinates {worst_position:.2e}, "
          f"rates and integrals {worst_rate:.2e} relative")


# fmuCheck integrates ME with explicit Euler: the flexible manipulators' kHz modes need
# microsecond steps to stay stable, and Quattro, hovering open loop at an unstable
# equilibrium, leaves its workspace after about 0.29 s (it then asks to terminate, as it
# should); (stop time, step) for them, 0.5 s by 1 ms for the others.
CHECKER_RUN = {"MobileFlex2": ("0.02", "1e-6"), "MobileFlex3": ("0.02", "1e-6"),
               "Quattro": ("0.2", "1e-3")}


@pytest.mark.parametrize("path", all_fmus(), ids=lambda p: p.stem)
def test_fmi_compliance_checker_runs_each_fmu_as_model_exchange(path, tmp_path):
    tool = checkers() / "fmuCheck.linux64"
    out = tmp_path / "me.csv"
    stop, step = CHECKER_RUN.get(path.stem, ("0.5", "1e-3"))
    r = subprocess.run([str(tool), "-k", "me", "-s", stop, "-h", step, "-o", str(out),
                        str(path)], capture_output=True, text=True, timeout=300)
    log = r.stdout + r.stderr
    assert r.returncode == 0, log
    assert f"Model identifier for ModelExchange: {path.stem}" in log, log
    assert f"Simulation finished successfully at time {stop}" in log, log
    assert "\t0 warning(s) and error(s)" in log, log
    assert "\t0 Warning(s)" in log and "\t0 Error(s)" in log, log
    rows = out.read_text().strip().splitlines()
    assert len(rows) > 10, log


def test_gough_stewart_quaternion_drift_stays_within_the_projection_bound():
    """CVODE integrates the quaternion freely; fmi2CompletedIntegratorStep asks for an event
    once projecting it would move a component by more than 1e-9 (PROJECTION_EVENT_TOLERANCE),
    and the event projects it. fmpy records each event twice (before and after): at rtol 1e-5
    the integrator's drift before an event is far beyond the bound, after it every recorded
    norm is within it."""
    path = fmu_path("GoughStewart")
    quat = [f"state.quat[{i}]" for i in range(1, 5)]
    r = fmpy.simulate_fmu(path, fmi_type="ModelExchange", solver="CVode",
                          relative_tolerance=1e-5, stop_time=0.5, output_interval=1e-3,
                          start_values={"twist0.w[1]": 0.2, "twist0.w[3]": 0.3},
                          output=quat, record_events=True)
    assert np.isclose(r["time"][-1], 0.5)
    drift = np.abs(np.sqrt(sum(r[q] ** 2 for q in quat)) - 1.0)
    before_event = np.append(np.diff(r["time"]) == 0, False)
    events = int(np.sum(before_event))
    print(f"GoughStewart ME at rtol 1e-5: {events} projection events, drift before them up to "
          f"{np.max(drift[before_event]):.2e}, after them and elsewhere {np.max(drift[~before_event]):.2e}")
    assert events >= 10
    assert np.max(drift[before_event]) > 1e-8
    # One component moves by at most 1e-9 before an event: the norm by at most 2e-9.
    assert np.max(drift[~before_event]) <= 2e-9
