"""RRRArm through fmpy: validation, energy, gravity compensation, agreement with the in-process
integration, FMU-state rollback, independent instances and logging through a C logger."""
import pathlib
import subprocess

import fmpy
import numpy as np
import pytest
from fmpy.validation import validate_fmu

from conftest import DIST, ROOT, Slave, fmu_path

G = 9.80665
L = np.array([0.30, 0.10, 0.40, 0.15])
M = np.array([2.0, 1.5, 1.5, 1.0])
PAYLOAD = 0.5


def all_fmus():
    return sorted(DIST.glob("*.fmu"))


@pytest.mark.parametrize("path", all_fmus(), ids=lambda p: p.stem)
def test_fmpy_validate_and_fmutool_check_find_no_problem(path):
    assert validate_fmu(str(path)) == [], validate_fmu(str(path))
    fmutool = pathlib.Path(ROOT, ".venv", "bin", "fmutool")
    r = subprocess.run([str(fmutool), "-input", str(path), "-check"], capture_output=True, text=True)
    out = r.stdout + r.stderr
    assert r.returncode == 0, out
    assert "This FMU seems to be compliant with FMI-2.0" in out, out
    assert "No semantic error" in out, out


def dh(theta, d, a, alpha):
    ct, st, ca, sa = np.cos(theta), np.sin(theta), np.cos(alpha), np.sin(alpha)
    return np.array([[ct, -st * ca, st * sa, a * ct],
                     [st, ct * ca, -ct * sa, a * st],
                     [0 * ct, sa + 0 * ct, ca + 0 * ct, d + 0 * ct],
                     [0 * ct, 0 * ct, 0 * ct, 1 + 0 * ct]])


def mass_positions(q):
    """World positions of the four point masses (doc/models.md §1), written independently of the
    Rust chain; works with complex q for complex-step derivatives."""
    rows = [(q[0], L[0], 0.0, -np.pi / 2), (q[1] - np.pi / 2, L[1], 0.0, -np.pi / 2),
            (q[2], L[2], 0.0, 0.0), (0.0 * q[0], 0.0, L[3], 0.0)]
    T = np.eye(4, dtype=complex)
    pos = []
    for r in rows:
        T = T @ dh(*r)
        pos.append(T[:3, 3])
    return pos


def potential(q):
    m = [M[0], M[1], M[2], M[3] + PAYLOAD]
    return sum(mk * G * p[2] for mk, p in zip(m, mass_positions(q)))


def gravity_torques(q):
    """G(q) = dV/dq by complex-step differentiation (exact to rounding)."""
    h = 1e-30
    g = np.zeros(3)
    for i in range(3):
        qc = np.array(q, dtype=complex)
        qc[i] += 1j * h
        g[i] = potential(qc).imag / h
    return g


def test_potential_energy_output_matches_an_independent_model():
    rng = np.random.default_rng(3)
    for _ in range(5):
        q0 = rng.uniform(-np.pi, np.pi, 3)
        s = Slave("RRRArm").init({f"q0[{i + 1}]": q0[i] for i in range(3)})
        v = s.get(["energy.potential"])[0]
        p = s.get(["ee.p[1]", "ee.p[2]", "ee.p[3]"])
        s.free()
        assert abs(v - potential(q0).real) < 1e-12
        assert np.allclose(p, mass_positions(q0)[3].real, atol=1e-14)


def test_energy_is_conserved_without_torque_and_friction():
    r = fmpy.simulate_fmu(fmu_path("RRRArm"), stop_time=10.0, output_interval=1e-2,
                          relative_tolerance=1e-8,
                          start_values={"q0[2]": 0.6, "q0[3]": -0.4, "qd0[1]": 1.5, "qd0[3]": 2.0},
                          output=["energy.kinetic", "energy.potential", "q[2]"])
    e = r["energy.kinetic"] + r["energy.potential"]
    drift = np.max(np.abs(e - e[0])) / abs(e[0])
    assert np.ptp(r["q[2]"]) > 0.5, "the arm really moved"
    assert drift < 1e-6, f"relative energy drift {drift:.2e}"


def test_energy_decreases_monotonically_with_friction():
    sv = {"q0[2]": 0.6, "qd0[1]": 1.5, "qd0[3]": 2.0}
    for i in range(1, 4):
        sv[f"joint[{i}].viscous"] = 0.02
        sv[f"joint[{i}].coulomb"] = 0.01
    r = fmpy.simulate_fmu(fmu_path("RRRArm"), stop_time=5.0, output_interval=1e-2,
                          relative_tolerance=1e-9, start_values=sv,
                          output=["energy.kinetic", "energy.potential", "energy.dissipated"])
    e = r["energy.kinetic"] + r["energy.potential"]
    assert np.all(np.diff(e) <= 1e-9), f"largest increase {np.max(np.diff(e)):.2e} J"
    assert e[0] - e[-1] > 0.1, "friction removed energy"
    # The energy removed is the friction work the FMU integrates.
    balance = e + r["energy.dissipated"]
    assert np.max(np.abs(balance - balance[0])) < 1e-6 * abs(balance[0])


def test_gravity_compensation_holds_the_arm():
    q0 = np.array([0.4, 0.7, -1.1])
    tau = gravity_torques(q0)
    s = Slave("RRRArm").init({**{f"q0[{i + 1}]": q0[i] for i in range(3)},
                              **{f"tau[{i + 1}]": tau[i] for i in range(3)}}, tolerance=1e-10)
    worst = 0.0
    for _ in range(1000):
        s.step(1e-3)
        q = np.array(s.get(["q[1]", "q[2]", "q[3]"]))
        worst = max(worst, np.max(np.abs(q - q0)))
    s.free()
    assert worst < 1e-9, f"drift {worst:.2e} rad"


def packaging_binary():
    for p in [ROOT / "target" / "release" / "packaging", ROOT / "target" / "debug" / "packaging"]:
        if p.exists():
            return str(p)
    pytest.fail("build the packaging binary first")


def test_fmpy_with_an_input_signal_matches_the_in_process_integration(tmp_path):
    t = np.arange(0.0, 2.0 + 1e-9, 1e-3)
    sig = np.zeros(len(t), dtype=[("time", float), ("tau[1]", float), ("tau[2]", float), ("tau[3]", float)])
    sig["time"] = t
    sig["tau[1]"] = 0.8 * np.sin(3 * t)
    sig["tau[2]"] = 5.0 + 2.0 * np.cos(2 * t)
    sig["tau[3]"] = 0.3 * np.sin(7 * t)
    names = ["q[1]", "q[2]", "q[3]", "qd[1]", "qd[2]", "qd[3]"]
    r = fmpy.simulate_fmu(fmu_path("RRRArm"), stop_time=2.0, step_size=1e-3, output_interval=1e-3,
                          relative_tolerance=1e-8, input=sig, output=names,
                          start_values={"q0[2]": 0.3})
    table = tmp_path / "in.csv"
    with open(table, "w") as f:
        f.write("time,tau[1],tau[2],tau[3]\n")
        for row in sig:
            f.write(",".join(repr(float(x)) for x in row) + "\n")
    out = tmp_path / "out.csv"
    subprocess.run([packaging_binary(), "simulate", "RRRArm", "--input", str(table), "--stop", "2",
                    "--step", "1e-3", "--tolerance", "1e-8", "--set", "q0[2]=0.3", "--out", str(out)]
                   + sum([["--output", n] for n in names], []), check=True, capture_output=True)
    ref = np.genfromtxt(out, delimiter=",", names=True, deletechars="")
    assert len(ref) == len(r)
    for n in names:
        err = np.max(np.abs(r[n] - ref[n]))
        # Same solver code and inputs at the same communication points; fmpy's interpolation
        # rounds the inputs differently by an ulp, which can flip one accept/reject decision of
        # the adaptive solver, so agreement is at the solver tolerance (1e-8 relative), not to
        # the bit (measured 4e-12 rad in q, 2e-10 rad/s in qd).
        assert err < 1e-7, f"{n}: {err:.2e}"
    assert np.ptp(r["q[1]"]) > 0.1


def run_steps(s, n, h=1e-3, tau=(0.2, 3.0, -0.1)):
    for _ in range(n):
        s.set({"tau[1]": tau[0], "tau[2]": tau[1], "tau[3]": tau[2]})
        s.step(h)
    return s.get(["q[1]", "q[2]", "q[3]", "qd[1]", "qd[2]", "qd[3]", "time"])


def test_rollback_and_serialisation_reproduce_the_continued_run_bit_for_bit():
    s = Slave("RRRArm").init({"q0[2]": 0.5, "qd0[1]": 1.0})
    run_steps(s, 100)
    state = s.fmu.getFMUstate()
    blob = s.fmu.serializeFMUstate(state)
    t_saved = s.t
    reference = run_steps(s, 300, tau=(0.5, -1.0, 0.2))
    s.fmu.setFMUstate(state)
    s.t = t_saved
    assert run_steps(s, 300, tau=(0.5, -1.0, 0.2)) == reference
    other = Slave("RRRArm", "other").init()
    st2 = other.fmu.deSerializeFMUstate(blob)
    other.fmu.setFMUstate(st2)
    other.t = t_saved
    assert run_steps(other, 300, tau=(0.5, -1.0, 0.2)) == reference
    s.fmu.freeFMUstate(state)
    other.fmu.freeFMUstate(st2)
    s.free()
    other.free()


def test_two_instances_stepped_alternately_equal_each_alone():
    def alone(p):
        s = Slave("RRRArm").init(p)
        r = run_steps(s, 500)
        s.free()
        return r

    p1, p2 = {"q0[2]": 0.5}, {"q0[3]": -1.0, "payload.mass": 2.0}
    r1, r2 = alone(p1), alone(p2)
    a, b = Slave("RRRArm", "a").init(p1), Slave("RRRArm", "b").init(p2)
    for _ in range(500):
        run_steps(a, 1)
        run_steps(b, 1)
    assert a.get(["q[1]", "q[2]", "q[3]", "qd[1]", "qd[2]", "qd[3]", "time"]) == r1
    assert b.get(["q[1]", "q[2]", "q[3]", "qd[1]", "qd[2]", "qd[3]", "time"]) == r2
    a.free()
    b.free()


def test_a_percent_sign_reaches_a_c_logger_intact():
    logs = []
    s = Slave("RRRArm", "pct", logs=logs)
    with pytest.raises(Exception):
        s.fmu.setDebugLogging(True, ["log%s%d%n"])
    assert any("'log%s%d%n'" in m for _, _, m in logs), logs
    s.fmu.freeInstance()


def test_bad_parameter_is_refused_with_a_message_through_fmpy():
    logs = []
    s = Slave("RRRArm", "bad", logs=logs)
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.enterInitializationMode()
    with pytest.raises(Exception):
        s.set({"m[2]": -1.0})
    assert any("m[2] = -1" in m and "range" in m for _, _, m in logs), logs
    s.fmu.freeInstance()
