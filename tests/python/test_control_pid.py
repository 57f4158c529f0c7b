"""PID3/PID6 and the computed-torque and inverse-dynamics FMUs as single units: bumpless
start, back-calculation anti-windup against its closed-form solution, declared direct
feedthrough, and what bad input gets."""
import math

import fmpy
import numpy as np
import pytest
from fmpy.fmi2 import fmi2Error

from conftest import Slave, fmu_path

GAINS = {"kp[1]": 10.0, "ki[1]": 20.0, "kd[1]": 1.0, "tau_max[1]": 2.0, "tracking_time[1]": 0.1}


def test_bumpless_start_first_output_is_tau0():
    """With an initial error the first torque is tau0 + tau_ff (1e-12), not
    kp e0 + kd ed0 + tau_ff; one step later it has moved by ki e0 h only (1e-9)."""
    s = Slave("PID3", "pid", logs=[])
    s.fmu.setupExperiment(tolerance=1e-10, startTime=0.0)
    s.fmu.enterInitializationMode()
    kp, ki, kd = 40.0, 30.0, 2.0
    p = {"tau0[1]": 0.7, "tau0[2]": -0.4, "tau0[3]": 0.0}
    for i in (1, 2, 3):
        p.update({f"kp[{i}]": kp, f"ki[{i}]": ki, f"kd[{i}]": kd, f"tau_max[{i}]": 50.0})
    e0, ed0, ff = [0.05, -0.02, 0.1], [0.3, 0.0, -0.2], [0.2, 0.0, -0.1]
    for i in (1, 2, 3):
        p.update({f"q_ref[{i}]": e0[i - 1], f"q[{i}]": 0.0, f"qd_ref[{i}]": ed0[i - 1],
                  f"qd[{i}]": 0.0, f"tau_ff[{i}]": ff[i - 1]})
    s.set(p)
    s.fmu.exitInitializationMode()
    s.t = 0.0
    try:
        tau = np.array(s.get(["tau[1]", "tau[2]", "tau[3]"]))
        want = np.array([0.7, -0.4, 0.0]) + ff
        jump_without = kp * np.array(e0) + kd * np.array(ed0)
        print(f"first torque {tau}, expected {want}; an integrator at 0 would add {jump_without}")
        assert np.abs(tau - want).max() < 1e-12
        h = 1e-3
        s.step(h)
        tau1 = np.array(s.get(["tau[1]", "tau[2]", "tau[3]"]))
        assert np.abs(tau1 - (want + ki * np.array(e0) * h)).max() < 1e-9
    finally:
        s.free()


def test_back_calculation_anti_windup_follows_its_closed_form():
    """Joint 1 held at e = 1 rad (kp 10, ki 20, kd 1, tau_max 2, T_t 0.1 s, tau0 0):
    I0 = -kp e = -10 (bumpless); I grows at ki e until v = kp e + I reaches tau_max at
    t1 = 0.1 s (I = -8); then dI/dt = ki e + (tau_max - v)/T_t, so
    I(t) = I_inf + (I(t1) - I_inf) exp(-(t - t1)/T_t), I_inf = tau_max + ki e T_t - kp e = -6.
    At t = 1.1 s the error drops to 0.6 rad and the (unsaturated) output kp 0.6 + I shows
    I(1.1) = -6 - 2 e^-10: matched to 1e-6 (solver tolerance 1e-10). Without anti-windup
    I would be -10 + 20 * 1.1 = 12 and the output would stay saturated at +2."""
    s = Slave("PID3", "pid")
    p = dict(GAINS)
    p.update({"q_ref[1]": 1.0})
    s.init(p, tolerance=1e-10)
    try:
        h = 1e-3
        taus = []
        for _ in range(1100):
            s.step(h)
            taus.append(s.get(["tau[1]"])[0])
        taus = np.array(taus)
        t = (np.arange(1100) + 1) * h
        unsat = t < 0.1 - 1e-9
        assert np.abs(taus[unsat] - (0.0 + 20.0 * t[unsat])).max() < 1e-9  # v = kp e + I0 + ki e t
        assert np.all(taus[t > 0.1 + 1e-9] == 2.0), "saturated output sits on tau_max"
        s.set({"q_ref[1]": 0.6})
        got = s.get(["tau[1]"])[0]
        i_inf = 2.0 + 20.0 * 1.0 * 0.1 - 10.0
        i_11 = i_inf + (-8.0 - i_inf) * math.exp(-(1.1 - 0.1) / 0.1)
        want = 10.0 * 0.6 + i_11
        print(f"after 1 s at the limit: tau = {got:.9f}, closed form {want:.9f}")
        assert abs(got - want) < 1e-6
    finally:
        s.free()


def outputs_with_dependencies(md_path):
    md = fmpy.read_model_description(md_path)
    return {u.variable.name: sorted(d.name for d in u.dependencies) for u in md.outputs}


def test_direct_feedthrough_is_declared():
    pid = outputs_with_dependencies(fmu_path("PID6"))
    for i in range(1, 7):
        # Its own joint's signals and, through the integrator, its own state (Model Exchange).
        assert pid[f"tau[{i}]"] == sorted(
            f"{v}[{i}]" for v in ("q_ref", "qd_ref", "q", "qd", "tau_ff", "state.integral"))
        assert pid[f"e[{i}]"] == sorted([f"q_ref[{i}]", f"q[{i}]"])
    ct = outputs_with_dependencies(fmu_path("ComputedTorqueZoro1"))
    all_ct = sorted(f"{v}[{i}]" for v in ("q_ref", "qd_ref", "qdd_ref", "q", "qd") for i in range(1, 7))
    assert all(ct[f"tau[{i}]"] == all_ct for i in range(1, 7))
    inv = outputs_with_dependencies(fmu_path("InverseDynamicsRRR"))
    # Joint 1 turns about the axis of gravity: no torque depends on its angle.
    assert inv["tau[2]"] == sorted(
        ["q[2]", "q[3]"] + [f"{v}[{i}]" for v in ("qd", "qdd") for i in (1, 2, 3)])
    assert inv["tau_gravity[2]"] == ["q[2]", "q[3]"]
    traj = outputs_with_dependencies(fmu_path("QuinticTrajectory6"))
    assert all(deps == [] for deps in traj.values())


@pytest.mark.parametrize("fmu", ["PID6", "ComputedTorqueZoro1", "ComputedTorqueRRR", "PID3"])
def test_nan_input_is_an_error_with_a_log_line_and_the_instance_stays_usable(fmu):
    logs = []
    s = Slave(fmu, "ctl", logs=logs).init()
    try:
        with pytest.raises(Exception):
            s.set({"q[2]": float("nan")})
        assert any(st == fmi2Error and "q[2]" in m and "finite" in m for st, _, m in logs), logs
        s.step(1e-3)
        assert all(math.isfinite(v) for v in s.get(["tau[1]", "tau[2]"]))
    finally:
        s.free()


@pytest.mark.parametrize("fmu", ["PID6", "PID3", "ComputedTorqueZoro1", "ComputedTorqueRRR"])
def test_torque_limit_must_be_positive(fmu):
    """tau_max < 0 is refused by fmi2SetReal (declared min 0, message names the variable);
    tau_max = 0 by fmi2ExitInitializationMode with the rule."""
    logs = []
    s = Slave(fmu, "ctl", logs=logs)
    try:
        s.fmu.setupExperiment(startTime=0.0)
        s.fmu.enterInitializationMode()
        with pytest.raises(Exception):
            s.set({"tau_max[2]": -1.0})
        assert any(st == fmi2Error and "tau_max[2] = -1" in m for st, _, m in logs), logs
        s.set({"tau_max[2]": 0.0})
        with pytest.raises(Exception):
            s.fmu.exitInitializationMode()
        assert any(st == fmi2Error and "tau_max[2] = 0 must be finite and > 0" in m for st, _, m in logs), logs
    finally:
        s.fmu.freeInstance()
