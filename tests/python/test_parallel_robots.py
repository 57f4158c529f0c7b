"""The GoughStewart and Quattro FMUs through fmpy: energy balance, static holding, unit
quaternion, and what bad input gets (log text checked)."""
import math

import pytest
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import fmi2LastSuccessfulTime

from parallel_master import LoggedSlave, actuators

GS_POSE = ["pose.p[1]", "pose.p[2]", "pose.p[3]", "pose.rpy[1]", "pose.rpy[2]", "pose.rpy[3]"]
GS_QUAT = ["pose.quat[1]", "pose.quat[2]", "pose.quat[3]", "pose.quat[4]"]
Q_POSE = ["pose.p[1]", "pose.p[2]", "pose.p[3]", "pose.theta"]
ENERGY = ["energy.kinetic", "energy.potential", "energy.input", "energy.dissipated"]

# A small initial twist that keeps each robot well inside its workspace for 2 s.
TWIST0 = {
    "GoughStewart": {"twist0.v[1]": 0.01, "twist0.v[2]": -0.008, "twist0.v[3]": 0.006,
                     "twist0.w[1]": 0.04, "twist0.w[2]": -0.03, "twist0.w[3]": 0.08},
    "Quattro": {"twist0.v[1]": 0.02, "twist0.v[2]": -0.015, "twist0.v[3]": 0.01,
                "twist0.wz": 0.1},
}


def holding(robot):
    """Static actuator forces at home from the inverse-dynamics FMU (pose, twist, rate 0)."""
    c = LoggedSlave(f"InverseDynamics{robot}", "id")
    try:
        if robot == "GoughStewart":
            c.init({"pose.p[3]": 0.6, "pose.quat[1]": 1.0})
        else:
            r = LoggedSlave("Quattro", "probe").init()
            z = r.get1("home.z")
            r.free()
            c.init({"pose.p[3]": z})
        return dict(zip(actuators(robot), c.get(actuators(robot))))
    finally:
        c.free()


@pytest.mark.parametrize("robot", ["GoughStewart", "Quattro"])
def test_energy_is_conserved_with_zero_forces(robot):
    # g = 0 so that zero actuator forces keep the robot in its workspace: the kinetic
    # energy of the coupled legs and platform must stay constant.
    zero = {n: 0.0 for n in actuators(robot)}  # GoughStewart's forces start at holding forces
    s = LoggedSlave(robot).init({"g": 0.0, **TWIST0[robot], **zero}, tolerance=1e-9)
    try:
        e0 = sum(s.get(ENERGY[:2]))
        worst, worst_norm = 0.0, 0.0
        for _ in range(200):
            s.step(0.01)
            e = s.get(ENERGY)
            worst = max(worst, abs(e[0] + e[1] - e0))
            assert e[2] == 0.0 and e[3] == 0.0
            if robot == "GoughStewart":
                q = s.get(GS_QUAT)
                worst_norm = max(worst_norm, abs(math.sqrt(sum(v * v for v in q)) - 1.0))
        print(f"{robot}: kinetic energy {e0:.6f} J, relative drift over 2 s {worst / e0:.2e}, "
              f"|quat| - 1 up to {worst_norm:.1e}")
        assert e0 > 1e-4
        assert worst / e0 < 1e-7
        assert worst_norm < 1e-12
    finally:
        s.free()


@pytest.mark.parametrize("robot", ["GoughStewart", "Quattro"])
def test_energy_balance_with_gravity_and_constant_forces(robot):
    # T + V + E_dissipated - W_input is constant, W_input = integral of f . qd (the FMU's
    # energy.input). Constant forces hold no pose stably: the robot drifts off and the
    # stops (whose springs are part of V and whose dampers dissipate) may catch it.
    f = holding(robot)
    slow = {k: 0.5 * v for k, v in TWIST0[robot].items()}
    s = LoggedSlave(robot).init({**f, **slow}, tolerance=1e-9)
    try:
        k, v, w, d = s.get(ENERGY[:2] + ["energy.input", "energy.dissipated"])
        total0 = k + v + d - w
        worst, work = 0.0, 0.0
        for _ in range(100):
            s.step(0.01)
            k, v, w, d = s.get(ENERGY[:2] + ["energy.input", "energy.dissipated"])
            worst = max(worst, abs(k + v + d - w - total0))
            work = max(work, abs(w))
        print(f"{robot}: |Delta(T + V + E_d - W)| up to {worst:.2e} J, |W| up to {work:.3f} J, "
              f"dissipated by the stops {d:.3f} J")
        assert work > 1e-3, "the forces must do work"
        assert worst < 1e-7 * max(abs(v), 1.0)
    finally:
        s.free()


@pytest.mark.parametrize("robot", ["GoughStewart", "Quattro"])
def test_static_holding_forces_keep_home(robot):
    f = holding(robot)
    s = LoggedSlave(robot).init(f, tolerance=1e-10)
    names = GS_POSE if robot == "GoughStewart" else Q_POSE
    try:
        home = s.get(names)
        worst = 0.0
        for _ in range(100):
            s.step(0.01)
            worst = max(worst, max(abs(a - b) for a, b in zip(s.get(names), home)))
        print(f"{robot}: holding forces {[round(v, 4) for v in f.values()]}, "
              f"largest drift from home over 1 s {worst:.2e}")
        assert worst < 1e-9
        assert any(abs(v) > 1.0 for v in f.values())
    finally:
        s.free()


@pytest.mark.parametrize("robot,params,text", [
    ("GoughStewart", {"pose0.p[3]": 1.2}, "initial pose (pose0.p, pose0.rpy) is outside the "
                                          "workspace: leg[1].q = "),
    ("Quattro", {"pose0.p[3]": -0.1}, "initial pose (pose0.p, pose0.theta) is outside the "
                                      "workspace: leg 1 cannot reach its nacelle joint"),
])
def test_pose_outside_workspace_at_initialisation_is_an_error(robot, params, text):
    s = LoggedSlave(robot)
    try:
        s.fmu.setupExperiment(startTime=0.0)
        s.fmu.enterInitializationMode()
        s.set(params)
        with pytest.raises(FMICallException) as e:
            s.fmu.exitInitializationMode()
        assert e.value.status == 3  # fmi2Error
        print(s.text())
        assert text in s.text()
    finally:
        s.fmu.freeInstance()


@pytest.mark.parametrize("robot", ["GoughStewart", "Quattro"])
def test_nan_actuator_input_is_refused_and_the_instance_stays_usable(robot):
    s = LoggedSlave(robot).init()
    name = actuators(robot)[0]
    try:
        with pytest.raises(FMICallException) as e:
            s.set({name: float("nan")})
        assert e.value.status == 3
        assert f"{name} = NaN: values must be finite" in s.text()
        s.step(0.01)  # the refused value was not taken
        assert math.isfinite(s.get1("pose.p[3]"))
    finally:
        s.free()


def discard_step(s, h):
    with pytest.raises(FMICallException) as e:
        s.step(h)
    assert e.value.status == 2  # fmi2Discard
    s.t -= h
    return s.fmu.getRealStatus(fmi2LastSuccessfulTime)


def rest_on_stops(s, names, seconds=2.0, h=0.01):
    """Steps `seconds` (no Discard allowed) and returns the final values of `names`, the
    kinetic energy over the last 0.5 s, and the largest change of T + V + E_d - W (the stops'
    springs are in V, their dampers in E_d) relative to the energy the stops dissipated."""
    def balance():
        k, v, w, d = s.get(ENERGY[:2] + ["energy.input", "energy.dissipated"])
        return k + v + d - w
    total0, worst, worst_kinetic = balance(), 0.0, 0.0
    for k in range(int(round(seconds / h))):
        s.step(h)
        worst = max(worst, abs(balance() - total0))
        if k * h >= seconds - 0.5:
            worst_kinetic = max(worst_kinetic, s.get1("energy.kinetic"))
    dissipated = s.get1("energy.dissipated")
    print(f"energy balance closes to {worst:.1e} J with {dissipated:.3f} J dissipated by the stops")
    assert dissipated > 0.01, "the robot must have hit its stops"
    # rel_tol 1e-10; a stiff contact costs accuracy: 1e-6 of the dissipated energy.
    assert worst < 1e-6 * dissipated
    return s.get(names), worst_kinetic


def test_gough_stewart_pushed_past_its_stroke_rests_on_the_stops():
    # 3000 N on every leg (the robot weighs ~250 N) drives the legs out to q_max, where the
    # stops take the excess: each leg presses in by about (3000 N - its share of the weight) / k.
    s = LoggedSlave("GoughStewart").init(tolerance=1e-10)
    try:
        s.set({f"f[{i}]": 3000.0 for i in range(1, 7)})
        q, kinetic = rest_on_stops(s, [f"leg[{i}].q" for i in range(1, 7)])
        k = s.get1("stop.stiffness")
        print(f"legs {[round(v, 6) for v in q]} m, stop.stiffness {k:.0e} N/m, kinetic energy "
              f"over the last 0.5 s up to {kinetic:.1e} J")
        assert all(0.95 + 2000.0 / k < v < 0.95 + 3000.0 / k for v in q)
        assert kinetic < 1e-6
    finally:
        s.free()


def test_gough_stewart_without_stops_driven_out_of_its_stroke_is_a_discard():
    s = LoggedSlave("GoughStewart").init({"stop.stiffness": 0.0})
    try:
        s.set({f"f[{i}]": 3000.0 for i in range(1, 7)})
        t_last = discard_step(s, 0.5)
        print(s.text())
        assert 0.0 < t_last < 0.5
        assert "the platform left its workspace: leg[" in s.text()
        assert "must lie in the stroke [0.45, 0.95] m" in s.text()
        # The state stays at the last good point: every leg within its stroke.
        q = s.get([f"leg[{i}].q" for i in range(1, 7)])
        assert all(0.45 <= v <= 0.95 for v in q) and max(q) > 0.9
    finally:
        s.free()


def test_gough_stewart_driven_into_a_singularity_is_a_discard():
    # Opposite forces on alternate legs twist the platform about z until the legs lie close
    # to the platform plane's tangents and J_inv loses rank (condition above the limit).
    s = LoggedSlave("GoughStewart").init({"condition_limit": 40.0})
    try:
        s.set({f"f[{i}]": (2000.0 if i % 2 else -2000.0) for i in range(1, 7)})
        t_last = discard_step(s, 1.0)
        print(s.text())
        assert 0.0 < t_last < 1.0
        assert "Frobenius condition number of the inverse kinematic Jacobian" in s.text()
        assert "(singular pose)" in s.text()
        assert s.get1("jacobian.condition") <= 40.0
    finally:
        s.free()


@pytest.mark.parametrize("torque,stop", [(-200.0, "stop.q_min"), (0.0, "stop.q_max")])
def test_quattro_left_alone_or_pulled_up_rests_on_its_arm_stops(torque, stop):
    # Without torque the nacelle falls and the arms swing down to stop.q_max; -200 N.m lifts
    # them up to stop.q_min. With all four arms on their stops the robot is rigid.
    s = LoggedSlave("Quattro").init(tolerance=1e-10)
    try:
        s.set({f"tau[{i}]": torque for i in range(1, 5)})
        q, kinetic = rest_on_stops(s, [f"q[{i}]" for i in range(1, 5)])
        limit, k = s.get1(stop), s.get1("stop.stiffness")
        print(f"arms {[round(v, 6) for v in q]} rad, {stop} = {limit:.6f} rad, kinetic energy "
              f"over the last 0.5 s up to {kinetic:.1e} J")
        # Each arm presses in by its torque over k: a few mrad at most.
        assert all(abs(v - limit) < 2e-2 for v in q)
        assert all((v < limit) if stop == "stop.q_min" else (v > limit) for v in q)
        assert kinetic < 1e-6
    finally:
        s.free()


def test_quattro_without_stops_driven_into_a_singularity_is_a_discard():
    # Large torques lifting every arm pull the legs straight: arm and forearm align and
    # y_p . x_a -> 0 (the parallel-manipulator paper, eq. 38).
    s = LoggedSlave("Quattro").init({"stop.stiffness": 0.0})
    try:
        s.set({f"tau[{i}]": -200.0 for i in range(1, 5)})
        t_last = discard_step(s, 1.0)
        print(s.text())
        assert 0.0 < t_last < 1.0
        assert "the nacelle reached a singularity or left the workspace: leg " in s.text()
        assert "near singularity: |y_p·x_a| = " in s.text() and "(the parallel-manipulator paper, eq. 38)" in s.text()
        assert all(abs(v) >= 1e-3 for v in s.get([f"leg[{i}].singularity" for i in range(1, 5)]))
    finally:
        s.free()
