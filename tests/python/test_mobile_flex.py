"""MobileFlex2 / MobileFlex3 (Korayem & Shafei, n viscoelastic links on a differential-drive base)
through fmpy and libcosim: energy balance with and without damping, the nonholonomic base, the
flexible end-effector path about the rigid one, explicit against implicit solver, natural
frequencies against Euler-Bernoulli, and a PID joint loop in two masters.

(fmpy validate and fmutool -check of these FMUs run in test_rrr_arm.py, over every FMU in
dist/.)"""
import os
import pathlib

import fmpy
import numpy as np
import pytest

from conftest import DIST, Slave, fmu_path

G = 9.80665
PID_FMU = pathlib.Path(os.environ.get("ROBOFMU_PID_FMU", DIST / "PID3.fmu"))


def sim(model, stop, step=1e-3, tol=1e-9, start_values=None, output=None, inputs=None):
    return fmpy.simulate_fmu(fmu_path(model), stop_time=stop, output_interval=step,
                             relative_tolerance=tol, start_values=start_values or {},
                             output=output, input=inputs)


def test_first_bending_frequency_is_timoshenko_just_below_euler_bernoulli():
    md = fmpy.read_model_description(fmu_path("MobileFlex2"))
    s = Slave("MobileFlex2").init()
    f = s.get(["link[1].bending_y.freq[1]"])[0]
    s.free()
    # Euler-Bernoulli clamped-free: ω = (βL)² sqrt(EI/(ρA))/L², βL = 1.87510 (doc/models.md §5).
    E, rho, r, L = 70e9, 2700.0, 0.01, 0.5
    I, A = np.pi * r**4 / 4, np.pi * r**2
    f_eb = 1.87510**2 * np.sqrt(E * I / (rho * A)) / L**2 / (2 * np.pi)
    assert f < f_eb and f > 0.995 * f_eb, (f, f_eb)
    names = {v.name for v in md.modelVariables}
    assert {"link[2].bending_y.freq[1]", "link[2].bending_y.delta[1]", "tauR", "tauL",
            "ee.p_rigid[3]", "ee.R[3,3]", "ee.quat[4]"} <= names


@pytest.mark.parametrize("model", ["MobileFlex2", "MobileFlex3"])
def test_energy_is_conserved_without_damping_and_inputs(model):
    n = 2 if model == "MobileFlex2" else 3
    sv = {"q0[2]": 0.4, "qd0[1]": 0.8, "qd0[2]": -0.5, "base.v0": 0.3}
    for i in range(1, n + 1):
        sv[f"link[{i}].gamma"] = 0.0
        sv[f"link[{i}].kv"] = 0.0
    stop = 5.0 if model == "MobileFlex2" else 1.0
    r = sim(model, stop, step=1e-2, tol=1e-9, start_values=sv,
            output=["energy.kinetic", "energy.potential", "energy.dissipated",
                    "link[2].bending_y.delta[1]", "q[2]"])
    e = r["energy.kinetic"] + r["energy.potential"]
    drift = np.max(np.abs(e - e[0])) / abs(e[0])
    print(f"{model}: T+V = {e[0]:.6f} J, relative drift over {stop} s {drift:.2e}, "
          f"delta ptp {np.ptp(r['link[2].bending_y.delta[1]']):.2e} m")
    assert np.ptp(r["q[2]"]) > 0.1, "the arm really moved"
    assert np.ptp(r["link[2].bending_y.delta[1]"]) > 1e-5, "the modes were excited"
    assert np.max(np.abs(r["energy.dissipated"])) == 0.0
    assert drift < 1e-6, f"relative energy drift {drift:.2e}"


def test_energy_lost_equals_the_integrated_dissipation():
    sv = {"q0[2]": 0.4, "qd0[1]": 0.8, "qd0[2]": -0.5,
          "link[1].kv": 2e4, "link[2].kv": 2e4, "link[1].gamma": 2.0, "link[2].gamma": 2.0}
    r = sim("MobileFlex2", 3.0, step=1e-2, tol=1e-9, start_values=sv,
            output=["energy.kinetic", "energy.potential", "energy.dissipated", "energy.input"])
    e = r["energy.kinetic"] + r["energy.potential"]
    lost = e[0] - e
    diss = r["energy.dissipated"]
    err = np.max(np.abs(lost - diss))
    print(f"dissipated {diss[-1]:.4e} J, max |lost - dissipated| {err:.2e} J")
    assert np.all(r["energy.input"] == 0.0)
    # The vibration energy itself is small (tip deflections of tens of µm, ~1e-5 J of strain
    # energy), so the dissipated energy is of that order.
    assert diss[-1] > 1e-6, "damping removed a measurable energy"
    assert np.all(np.diff(diss) >= 0.0)
    assert err < 1e-4 * diss[-1], err


def test_equal_wheel_torques_drive_a_symmetric_system_straight():
    # Arm folded back in the vertical plane of the heading (q1 = 0): the system is symmetric
    # about that plane, so A must neither turn nor drift sideways.
    sv = {"q0[1]": 0.0, "q0[2]": 2.5}
    r = sim("MobileFlex2", 2.0, step=1e-2, tol=1e-9, start_values=sv,
            inputs=np.array([(0.0, 0.5, 0.5)], dtype=[("time", float), ("tauR", float),
                                                      ("tauL", float)]),
            output=["base.x", "base.y", "base.phi", "base.v", "wheelR.rate", "wheelL.rate"])
    print(f"straight: x = {r['base.x'][-1]:.4f} m, max|y| = {np.max(np.abs(r['base.y'])):.1e}, "
          f"max|phi| = {np.max(np.abs(r['base.phi'])):.1e}")
    assert np.max(np.abs(r["base.y"])) < 1e-9
    assert np.max(np.abs(r["base.phi"])) < 1e-9
    assert r["base.x"][-1] > 0.05 and np.all(np.diff(r["base.x"]) >= 0)
    assert np.max(np.abs(r["wheelR.rate"] - r["wheelL.rate"])) < 1e-9


def test_opposite_wheel_torques_turn_the_base_in_place_without_side_slip():
    # No gravity, so the folded arm stays at rest relative to the platform unless the turn
    # moves it. From rest, φ̇ = α t; A is pushed only by the centripetal d·φ̇² of the offset
    # centre of mass (Korayem & Shafei, eq. 34), so v_A ∝ t³: second order, A turns in place.
    sv = {"q0[2]": 2.5, "g": 0.0}
    r = sim("MobileFlex2", 1.0, step=1e-3, tol=1e-10, start_values=sv,
            inputs=np.array([(0.0, 0.3, -0.3)], dtype=[("time", float), ("tauR", float),
                                                       ("tauL", float)]),
            output=["base.x", "base.y", "base.phi", "base.v", "base.phid"])
    phi, x, y, t, v = r["base.phi"], r["base.x"], r["base.y"], r["time"], r["base.v"]
    moved = np.hypot(x, y)
    k1, k2 = np.searchsorted(t, 0.05), np.searchsorted(t, 0.1)
    order = np.log2(v[k2] / v[k1])
    print(f"turn: phi = {phi[-1]:.3f} rad, A moved at most {np.max(moved):.2e} m, "
          f"v_A(0.1)/v_A(0.05) = 2^{order:.3f}")
    assert phi[-1] > 0.3, "positive right-wheel torque turns left (about +z)"
    assert np.all(np.diff(phi) > 0)
    assert abs(order - 3.0) < 0.05, order
    assert np.max(moved) < 0.1 * 0.2 * phi[-1]  # measured 0.073 of the wheel travel b·φ
    # No side slip (Korayem & Shafei, eq. 7): the velocity of A lies along the heading.
    vx, vy = np.gradient(x, t), np.gradient(y, t)
    side = -vx * np.sin(phi) + vy * np.cos(phi)
    assert np.max(np.abs(side)) < 1e-3 * np.max(np.abs(v)) + 1e-9


def test_flexible_end_effector_oscillates_about_the_rigid_one():
    # Fig. 6 in kind: zero-mean joint torques move the arm; without gravity (no static sag)
    # the deflected tip oscillates about the rigid-counterpart tip.
    t = np.linspace(0.0, 4.0, 4001)
    inp = np.zeros(t.size, dtype=[("time", float), ("tau[1]", float), ("tau[2]", float),
                                  ("tauR", float), ("tauL", float)])
    inp["time"] = t
    inp["tau[1]"] = 0.6 * np.sin(2 * np.pi * 1.0 * t)
    inp["tau[2]"] = 0.3 * np.sin(2 * np.pi * 1.5 * t)
    inp["tauR"] = 0.2
    inp["tauL"] = 0.2
    names = [f"ee.p[{k}]" for k in (1, 2, 3)] + [f"ee.p_rigid[{k}]" for k in (1, 2, 3)]
    r = sim("MobileFlex2", 4.0, step=1e-3, tol=1e-8, start_values={"g": 0.0},
            inputs=inp, output=names)
    for k in (1, 2, 3):
        d = r[f"ee.p[{k}]"] - r[f"ee.p_rigid[{k}]"]
        mean, rms = np.mean(d), np.sqrt(np.mean(d**2))
        print(f"ee.p[{k}] - ee.p_rigid[{k}]: mean {mean:.2e} m, rms {rms:.2e} m")
        if rms > 1e-7:
            assert abs(mean) < 0.2 * rms, (k, mean, rms)
    dz = r["ee.p[3]"] - r["ee.p_rigid[3]"]
    assert np.sqrt(np.mean(dz**2)) > 1e-6, "link 2 bends in its joint's (vertical) plane"


@pytest.mark.parametrize("model,kv", [("MobileFlex2", None), ("MobileFlex3", None),
                                      ("MobileFlex3", 7e7)])
def test_explicit_and_implicit_solvers_agree(model, kv):
    """Also in the stiff configuration (K_v = 7e7 Pa.s overdamps the axial and torsional
    modes), where sdirk4 is the fast one (benches/mobile_flex.rs). There dopri45 is held at
    its stability limit (steps of ~2 us) and is far more accurate than asked; sdirk4's error
    follows the absolute tolerance (q[1] off by 5e-8, 1.7e-9, 2.2e-11 rad at abs_tol 1e-9,
    1e-11, 1e-13: every state, modal coordinates of 1e-9 included, shares it), so this case
    runs at abs_tol 1e-11."""
    t = np.array([0.0, 1.0])
    n = 2 if model == "MobileFlex2" else 3
    dt = [("time", float)] + [(f"tau[{i}]", float) for i in range(1, n + 1)] + \
        [("tauR", float), ("tauL", float)]
    inp = np.zeros(2, dtype=dt)
    inp["time"] = t
    inp["tau[1]"] = [0.2, 0.5]
    inp["tau[2]"] = [1.0, 1.5]
    inp["tauR"] = 0.4
    inp["tauL"] = 0.1
    out = [f"q[{i}]" for i in range(1, n + 1)] + ["ee.p[1]", "ee.p[2]", "ee.p[3]",
                                                  "link[2].bending_y.delta[1]"]
    stop = 0.5
    res = {}
    damping = {f"link[{i}].kv": kv for i in range(1, n + 1)} if kv else {}
    if kv:
        damping["solver.abs_tol"] = 1e-11
    for method in (1, 3):
        res[method] = sim(model, stop, step=1e-3, tol=1e-8,
                          start_values={"solver.method": method, "q0[2]": 0.3, **damping},
                          inputs=inp, output=out)
    for name in out:
        d = np.max(np.abs(res[1][name] - res[3][name]))
        scale = np.max(np.abs(res[1][name]))
        print(f"{model} (K_v {kv or 'default'}) {name}: max |dopri45 - sdirk4| = {d:.2e} "
              f"(scale {scale:.2e})")
        assert d < 1e-6 * max(scale, 1e-3) + 1e-8, (name, d)


def _pid_gains():
    """(kp, ki, kd) of joints 1, 2: those of MobileFlex2_PID.ssp (packaging/systems.rs,
    mobile_flex_pid_gains: three closed-loop poles at -w on the rigid joint inertias; w1 = 3
    rad/s because a stiffer joint-1 loop excites link 1's bending, w1 = 5 was seen to
    limit-cycle at tau_max with 1 ms sampling)."""
    p = _pid_parameters()
    return [(p[f"kp[{i}]"], p[f"ki[{i}]"], p[f"kd[{i}]"]) for i in (1, 2)]


def _pid_design():
    """(J, w) of joints 1, 2 behind those gains: kp = 3 J w^2, ki = J w^3, kd = 3 J w."""
    p = _pid_parameters()
    w = np.array([3.0 * p[f"ki[{i}]"] / p[f"kp[{i}]"] for i in (1, 2)])
    j = np.array([p[f"kd[{i}]"] for i in (1, 2)]) / (3.0 * w)
    return j, w


Q_REF = [0.5, 0.4]


def _pid_loop_python(steps, h):
    """The joint PID written in the master (reference for the FMU loop)."""
    s = Slave("MobileFlex2").init(tolerance=1e-6)
    s.set({"tauR": 0.2, "tauL": 0.2})
    gains = _pid_gains()
    integ = [0.0, 0.0]
    qs = []
    for _ in range(steps):
        q = s.get(["q[1]", "q[2]", "qd[1]", "qd[2]"])
        tau = []
        for i in range(2):
            kp, ki, kd = gains[i]
            e = Q_REF[i] - q[i]
            integ[i] += ki * e * h
            tau.append(kp * e - kd * q[2 + i] + integ[i])
        s.set({"tau[1]": tau[0], "tau[2]": tau[1]})
        s.step(h)
        qs.append(q[:2])
    s.free()
    return np.array(qs)


def test_pid_joint_loop_with_constant_wheel_torque_in_fmpy():
    h = 1e-3
    if PID_FMU.exists():
        from fmpy.fmi2 import FMU2Slave
        md = fmpy.read_model_description(str(PID_FMU))
        vr = {v.name: v.valueReference for v in md.modelVariables}
        pid = FMU2Slave(guid=md.guid, unzipDirectory=fmpy.extract(str(PID_FMU)),
                        modelIdentifier=md.coSimulation.modelIdentifier, instanceName="pid")
        pid.instantiate()
        pid.setupExperiment(startTime=0.0)
        pid.enterInitializationMode()
        for i, (kp, ki, kd) in enumerate(_pid_gains(), start=1):
            pid.setReal([vr[f"kp[{i}]"], vr[f"ki[{i}]"], vr[f"kd[{i}]"], vr[f"tau_max[{i}]"]],
                        [kp, ki, kd, _pid_parameters()[f"tau_max[{i}]"]])
        pid.setReal([vr["q_ref[1]"], vr["q_ref[2]"]], Q_REF)
        pid.exitInitializationMode()
        arm = Slave("MobileFlex2").init(tolerance=1e-6)
        arm.set({"tauR": 0.2, "tauL": 0.2})
        t = 0.0
        qs = []
        for _ in range(4000):
            y = arm.get(["q[1]", "q[2]", "qd[1]", "qd[2]"])
            pid.setReal([vr["q[1]"], vr["q[2]"], vr["qd[1]"], vr["qd[2]"]], y)
            tau = pid.getReal([vr["tau[1]"], vr["tau[2]"]])
            arm.set({"tau[1]": tau[0], "tau[2]": tau[1]})
            pid.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            arm.step(h)
            t += h
            qs.append(y[:2])
        x = arm.get(["base.x"])[0]
        arm.free()
        pid.terminate()
        pid.freeInstance()
        qs = np.array(qs)
    else:
        qs = _pid_loop_python(4000, h)
        x = None
    err = np.abs(qs[-1] - Q_REF)
    print(f"PID ({'PID3 FMU' if PID_FMU.exists() else 'in the master'}): final joint errors "
          f"{err}, base.x {x}")
    assert np.all(err < 2e-3), err
    assert np.max(np.abs(qs[:, 1] - Q_REF[1])) < 0.6


def test_libcosim_runs_the_mobile_manipulator_with_constant_torques():
    # Constant joint-2 and wheel torques, compared with the same run through fmpy. (The PID
    # loop in three masters: test_pid_joint_loop_with_constant_wheel_torque_in_three_masters.)
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave
    ex = CosimExecution.from_step_size(step_size=int(1e6))  # 1 ms in ns
    arm = ex.add_local_slave(CosimLocalSlave(fmu_path=fmu_path("MobileFlex2"),
                                             instance_name="arm"))
    names = {v.name.decode(): v.reference for v in ex.slave_variables(arm)}
    ex.real_initial_value(arm, names["tau[2]"], 2.0)
    ex.real_initial_value(arm, names["tauR"], 0.2)
    ex.real_initial_value(arm, names["tauL"], 0.2)
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    assert ex.simulate_until(target_time=int(4e9))
    q2, x, y = obs.last_real_values(arm, [names["q[2]"], names["base.x"], names["base.y"]])
    ref = sim("MobileFlex2", 4.0, step=1e-3, tol=1e-6,
              inputs=np.array([(0.0, 2.0, 0.2, 0.2)],
                              dtype=[("time", float), ("tau[2]", float), ("tauR", float),
                                     ("tauL", float)]),
              output=["q[2]", "base.x"])
    print(f"libcosim: q2 = {q2:.6f} (fmpy {ref['q[2]'][-1]:.6f}), base.x = {x:.6f} "
          f"(fmpy {ref['base.x'][-1]:.6f}), base.y = {y:.1e}")
    assert abs(q2 - ref["q[2]"][-1]) < 1e-4 and abs(x - ref["base.x"][-1]) < 1e-4
    assert x > 0.05 and abs(y) < 1e-9



def test_libcosim_selects_the_fixed_cost_solver_through_the_integer_twin():
    # libcosim cannot set the Enumeration solver.method; its Integer twin solver.method_index
    # = 4 selects rosw. The run must equal fmpy's with solver.method = 4 to 1e-8 (same binary
    # and steps; fmpy accumulates its communication points, so its step lengths differ in the
    # last bits: measured 1.2e-10) and differ from the default dopri45's by the method's error
    # (measured 3.5e-4).
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave
    ex = CosimExecution.from_step_size(step_size=int(1e6))
    arm = ex.add_local_slave(CosimLocalSlave(fmu_path=fmu_path("MobileFlex2"),
                                             instance_name="arm"))
    names = {v.name.decode(): v.reference for v in ex.slave_variables(arm)}
    ex.integer_initial_value(arm, names["solver.method_index"], 4)
    ex.real_initial_value(arm, names["solver.fixed_step"], 5e-4)
    ex.real_initial_value(arm, names["tau[2]"], 2.0)
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    assert ex.simulate_until(target_time=int(1e9))
    q2, z = obs.last_real_values(arm, [names["q[2]"], names["ee.p[3]"]])
    inputs = np.array([(0.0, 2.0)], dtype=[("time", float), ("tau[2]", float)])
    rosw = sim("MobileFlex2", 1.0, start_values={"solver.method": 4, "solver.fixed_step": 5e-4},
               inputs=inputs, output=["q[2]", "ee.p[3]"])
    dopri = sim("MobileFlex2", 1.0, inputs=inputs, output=["q[2]", "ee.p[3]"])
    d_rosw = max(abs(q2 - rosw["q[2]"][-1]), abs(z - rosw["ee.p[3]"][-1]))
    d_dopri = max(abs(q2 - dopri["q[2]"][-1]), abs(z - dopri["ee.p[3]"][-1]))
    print(f"libcosim rosw by solver.method_index: |libcosim - fmpy rosw| {d_rosw:.1e}, "
          f"|libcosim - fmpy dopri45| {d_dopri:.1e}")
    assert d_rosw < 1e-8
    assert d_dopri > 1e-5

# --- MobileFlex2_PID.ssp (packaging/systems.rs): QuinticTrajectory3 -> PID3 -> MobileFlex2 ----
# Joints 1, 2 move to (0.5, 0.4) rad in 1.5 s (quintic), wheel torques 0.2 N.m, 3 s, 0.1 ms
# steps; the PIDs start from the holding torques tau0 = dV/dq at q = 0.
FLEX_SYSTEM = "MobileFlex2_PID"
FLEX_NAMES = ["robot.q[1]", "robot.q[2]", "controller.q_ref[1]", "controller.q_ref[2]",
              "robot.base.x", "robot.base.y", "robot.base.phi", "controller.tau[2]"]
FLEX_STEP = 1e-4
_flex_runs = {}


def _flex_run(master, step=FLEX_STEP):
    from control_systems import cosim_masters, ssp_path
    key = (master, step)
    if key not in _flex_runs:
        _flex_runs[key] = cosim_masters.run(master, ssp_path(FLEX_SYSTEM), FLEX_NAMES, 3.0,
                                            step=step)
    return _flex_runs[key]


def _pid_parameters():
    from control_systems import cosim_masters, ssp_path
    return cosim_masters.ssp_parameters(ssp_path(FLEX_SYSTEM))["controller"]


def _flex_robot(system):
    """(robot FMU, joint count) of the flexible PID system `system`."""
    fmu = system.split("_")[0]
    return fmu, {"MobileFlex2": 2, "MobileFlex3": 3}[fmu]


def _effective_joint_inertia(system=FLEX_SYSTEM, armature=True):
    """1 / (I^-1)_ii of the joints of `system`'s robot (its SSD parameters: the armature, or
    none with `armature` false) at rest, q = 0: the inertia a torque step meets in its first
    instant, from the rate a 1 us step of 1 N.m adds (the gravity-only run subtracted)."""
    from control_systems import cosim_masters, ssp_path
    robot = {k: v for k, v in cosim_masters.ssp_parameters(ssp_path(system))["robot"].items()
             if not isinstance(v, bool) and (armature or not k.endswith(".armature"))}
    fmu, n = _flex_robot(system)
    dt = 1e-6

    def rates(tau):
        s = Slave(fmu).init(robot, tolerance=1e-12)
        s.set({f"tau[{i + 1}]": t for i, t in enumerate(tau)})
        s.step(dt)
        r = np.array(s.get([f"qd[{i}]" for i in range(1, n + 1)]))
        s.free()
        return r

    free = rates([0.0] * n)
    return np.array([dt / (rates(np.eye(n)[i]) - free)[i] for i in range(n)])


def test_pid_joint_loop_with_constant_wheel_torque_in_three_masters():
    """The PID loop of MobileFlex2 in fmpy.ssp, libcosim and ecos (all Jacobi: one step of
    delay per connection). libcosim and ecos pass connected values on in initialisation and
    agree to 1e-9. fmpy.ssp starts connectors at 0, so its robot misses the holding torque
    tau0[2] in the first step: an impulse tau0 h, whose response through the loop (three
    poles at -w, q/tau = s / (J (s + w)^3)) peaks at 0.2306 tau0 h / (J w) for the rigid
    joint-2 inertia J; fmpy must differ from libcosim by 0.8 to 1.1 times that (the bending
    mode and the loop's own delays make up the rest)."""
    runs = {m: _flex_run(m) for m in ("libcosim", "ecos", "fmpy")}
    lc = runs["libcosim"]
    for i in (1, 2):
        e = np.abs(lc[f"robot.q[{i}]"] - lc[f"controller.q_ref[{i}]"])
        print(f"MobileFlex2 + PID3 (libcosim, h = 0.1 ms): joint {i} max |e| {e.max():.4f}, "
              f"final {e[-1]:.1e} rad")
        assert e.max() < 0.04 and e[-1] < 5e-3
    print(f"  base: x {lc['robot.base.x'][-1]:.4f} m, y {lc['robot.base.y'][-1]:.4f} m, "
          f"phi {lc['robot.base.phi'][-1]:.4f} rad")
    assert lc["robot.base.x"][-1] > 0.5
    states = ["robot.q[1]", "robot.q[2]", "robot.base.x", "robot.base.y", "robot.base.phi"]
    d_ecos = max(np.abs(lc[n] - runs["ecos"][n]).max() for n in states)
    d_fmpy = max(np.abs(lc[n] - runs["fmpy"][n]).max() for n in states)
    j, w = _pid_design()
    bound = 0.2306 * _pid_parameters()["tau0[2]"] * FLEX_STEP / (j[1] * w[1])
    print(f"  max |libcosim - ecos| {d_ecos:.1e}, |libcosim - fmpy.ssp| {d_fmpy:.2e} "
          f"(first-step impulse bound {bound:.2e})")
    assert d_ecos < 1e-9
    assert 0.8 * bound < d_fmpy < 1.1 * bound


def test_pid_loop_converges_in_the_communication_step():
    """libcosim at h = 0.2, 0.1 ms against 0.05 ms: the Jacobi delay is O(h), so the
    difference falls in proportion to h - h_ref (ratio 3 from 0.2 to 0.1 ms)."""
    ref = _flex_run("libcosim", 5e-5)
    ts = np.linspace(0.1, 3.0, 300)
    diff = {}
    for h in (2e-4, 1e-4):
        r = _flex_run("libcosim", h)
        diff[h] = max(np.abs(np.interp(ts, r["time"], r[f"robot.q[{i}]"])
                             - np.interp(ts, ref["time"], ref[f"robot.q[{i}]"])).max()
                      for i in (1, 2))
    print(f"max |q(h) - q(0.05 ms)|: 0.2 ms {diff[2e-4]:.2e}, 0.1 ms {diff[1e-4]:.2e} rad, "
          f"ratio {diff[2e-4] / diff[1e-4]:.2f} (first order: 3)")
    assert diff[1e-4] < 2e-5
    assert 2.4 < diff[2e-4] / diff[1e-4] < 3.6


def _flex_system_libcosim(integers, reals, step=FLEX_STEP, stop=3.0):
    """MobileFlex2_PID in libcosim with start values on top of the SSD's (Integer ones through
    integer_initial_value: libcosim cannot set the Enumeration solver.method); robot.q[1, 2]
    and robot.ee.p at every step."""
    from control_systems import ssp_path
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver
    ex = CosimExecution.from_ssp_file(ssp_path=os.path.abspath(ssp_path(FLEX_SYSTEM)),
                                      step_size=int(round(step * 1e9)))
    index = {si.name.decode(): si.index for si in ex.slave_infos()}

    def ref(name):
        comp, var = name.split(".", 1)
        return index[comp], next(v.reference for v in ex.slave_variables(index[comp])
                                 if v.name.decode() == var)

    for name, value in integers.items():
        ex.integer_initial_value(*ref(name), int(value))
    for name, value in reals.items():
        ex.real_initial_value(*ref(name), float(value))
    names = ["robot.q[1]", "robot.q[2]", "robot.ee.p[1]", "robot.ee.p[2]", "robot.ee.p[3]"]
    refs = [ref(n) for n in names]
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    n = int(round(stop / step))
    out = np.empty((n, len(names)))
    for k in range(n):
        assert ex.step(), f"libcosim step {k} failed"
        out[k] = [obs.last_real_values(sl, [vr])[0] for sl, vr in refs]
    return out


def test_fixed_cost_solver_follows_the_reference_in_the_pid_systems_motion():
    """The fixed-cost rosw (one substep per 0.1 ms communication step, the model's elastic W)
    in the PID system's motion over 3 s, against the robot at dopri45 rel 1e-10 in the same
    co-simulation: within 1e-6 rad and 1e-6 m (measured 8.9e-8 rad, 3.4e-9 m). The open-loop
    bench's torque steps excite a ringing that rosw damps (its 1e-5 m there); the PID loop's
    smooth torques hardly do. rk4 at the same step is the second opinion (measured 4.2e-9 rad)."""
    ref = _flex_system_libcosim({}, {"robot.solver.rel_tol": 1e-10, "robot.solver.abs_tol": 1e-13})
    for label, integers, bound in (("rosw", {"robot.solver.method_index": 4}, 1e-6),
                                   ("rk4", {"robot.solver.method_index": 2}, 1e-7)):
        r = _flex_system_libcosim(integers, {"robot.solver.fixed_step": FLEX_STEP})
        d = np.abs(r - ref).max(axis=0)
        print(f"MobileFlex2_PID at 0.1 ms, robot {label}: q {d[:2].max():.2e} rad, "
              f"ee.p {d[2:].max():.2e} m from dopri45 rel 1e-10")
        assert d[:2].max() < bound and d[2:].max() < bound


def _flex_system_gauss_seidel(robot_integers, robot_reals, step=1e-3, stop=3.0,
                              system=FLEX_SYSTEM, robot_booleans=None, extra=()):
    """`system` (MobileFlex2_PID or MobileFlex3_PID, the SSD's parameters) closed in the master
    at `step`, Gauss-Seidel: the controller reads the trajectory and the robot at t and its
    torques drive the robot over [t, t + step] (stable at 1 ms, where the Jacobi masters need
    0.1 ms for MobileFlex2). robot.q[1..n], robot.ee.p and the robot outputs `extra` after every
    step."""
    from control_systems import cosim_masters, ssp_path
    p = cosim_masters.ssp_parameters(ssp_path(system))
    fmu, n = _flex_robot(system)
    trajectory = Slave("QuinticTrajectory3", "trajectory").init(p["trajectory"])
    controller = Slave("PID3", "controller").init(p["controller"])
    robot = Slave(fmu, "robot")
    robot.fmu.setupExperiment(tolerance=robot_reals.get("solver.rel_tol", 1e-6), startTime=0.0)
    robot.fmu.enterInitializationMode()
    robot.set({**p["robot"], **robot_reals, **(robot_booleans or {})})
    for name, v in robot_integers.items():
        robot.fmu.setInteger([robot.vr[name]], [v])
    robot.fmu.exitInitializationMode()
    robot.t = 0.0
    q = [f"q[{i}]" for i in range(1, n + 1)]
    joints = q + [f"qd[{i}]" for i in range(1, n + 1)]
    refs = [f"{v}_ref[{i}]" for v in ("q", "qd") for i in range(1, n + 1)]
    tau = [f"tau[{i}]" for i in range(1, n + 1)]
    out = []
    for _ in range(int(round(stop / step))):
        controller.set(dict(zip(joints + refs, robot.get(joints) + trajectory.get(refs))))
        robot.set(dict(zip(tau, controller.get(tau))))
        for s in (trajectory, controller, robot):
            s.step(step)
        out.append(robot.get(q + ["ee.p[1]", "ee.p[2]", "ee.p[3]"] + list(extra)))
    for s in (trajectory, controller, robot):
        s.free()
    return np.array(out)


TIGHT = {"solver.rel_tol": 1e-10, "solver.abs_tol": 1e-13}
ROSW = {"solver.method_index": 4}
ROSW4 = {"solver.method_index": 5}


def test_pid_systems_motion_at_1_ms_within_1e_6_of_the_reference():
    """The issue's accuracy goal at the 1 ms step: MobileFlex2_PID closed Gauss-Seidel at 1 ms
    for 3 s, the robot's joint angles and end-effector position against the same loop with the
    robot at dopri45 rel 1e-10. The arm starts at rest in its static deflection, so the
    loop's smooth torques leave the bending modes (136-266 Hz) barely excited. dopri45 at rel
    1e-4 and 1e-3 (about 90x real time in benches/real_time.rs, row MobileFlex2pid) stays
    within 1e-6 (measured 2.5e-8 m, 5.5e-8 rad and 9e-8 m, 2.0e-7 rad), and so does the
    fixed-cost rosw at 0.5 ms substeps (50x; measured 1.3e-7 m, 2.7e-7 rad). rosw at one 1 ms
    substep (80x) measured 1.1e-6 m, 2.4e-6 rad: within 5e-6. rosw4 at 0.5 ms (75x) measured
    2.6e-7 m, 3.9e-7 rad."""
    ref = _flex_system_gauss_seidel({}, TIGHT)
    assert np.abs(ref[-1, :2] - Q_REF).max() < 0.01
    for label, integers, reals, bound in (
            ("dopri45 rel 1e-4", {}, {"solver.rel_tol": 1e-4, "solver.abs_tol": 1e-7}, 1e-6),
            ("dopri45 rel 1e-3", {}, {"solver.rel_tol": 1e-3, "solver.abs_tol": 1e-6}, 1e-6),
            ("rosw 0.5 ms", ROSW, {"solver.fixed_step": 5e-4}, 1e-6),
            ("rosw 1 ms", ROSW, {"solver.fixed_step": 1e-3}, 5e-6),
            ("rosw4 0.5 ms", ROSW4, {"solver.fixed_step": 5e-4}, 1e-6)):
        d = np.abs(_flex_system_gauss_seidel(integers, reals) - ref).max(axis=0)
        print(f"MobileFlex2_PID at 1 ms (Gauss-Seidel), robot {label}: q {d[:2].max():.2e} rad, "
              f"ee.p {d[2:].max():.2e} m from dopri45 rel 1e-10")
        assert d[:2].max() < bound and d[2:].max() < bound, (label, d)


def test_mobile_flex3_pid_motion_at_1_ms_against_the_reference():
    """MobileFlex3_PID closed Gauss-Seidel at 1 ms for 3 s (the system's own step) against the
    same loop with the robot at dopri45 rel 1e-10.
    The fixed-cost rosw4 (ROS34PW3 with the lagged Jacobian correction) at 0.5 ms substeps,
    about 11x real time in benches/real_time.rs (row MobileFlex3pid), meets the issue's goal:
    the end effector within 1e-6 m and the joint angles within 1e-6 rad (measured 2.7e-7 m,
    9.2e-9 rad).
    rosw (ROS34PW2) at one 1 ms substep (about 13x) holds the joints (measured 3.9e-7 rad) but
    not the end effector (measured 2.3e-5 m; within 1e-4): the platform's heading, which no
    stiffness holds, drifts by 1.3e-5 rad over the 3 s (within 5e-5), and the arm's reach and
    the distance driven turn that into a lateral error. Its W, the elastic estimate with the
    joint angles' columns, is what costs it: with the whole Jacobian differenced it is 5.3e-6 m.
    With the axial and torsional modes quasi-static (model.quasi_static_axial_torsion, about
    5x real time) rosw at 1 ms is within 1e-6 of that model's own reference in both (measured
    6.7e-8 m, 4.3e-8 rad); that model differs from the dynamic one by 2.7e-4 m, 3.5e-5 rad over
    this motion (the option's model error, printed)."""
    run = lambda integers, reals, booleans=None: _flex_system_gauss_seidel(  # noqa: E731
        integers, reals, system="MobileFlex3_PID", robot_booleans=booleans, extra=["base.phi"])
    ref = run({}, TIGHT)
    assert np.abs(ref[-1, :3] - [0.5, 0.5, 0.4]).max() < 0.05
    d = np.abs(run(ROSW4, {"solver.fixed_step": 5e-4}) - ref).max(axis=0)
    print(f"MobileFlex3_PID at 1 ms, robot rosw4 0.5 ms: q {d[:3].max():.2e} rad, "
          f"ee.p {d[3:6].max():.2e} m, base.phi {d[6]:.2e} rad from dopri45 rel 1e-10")
    assert d[:3].max() < 1e-6 and d[3:6].max() < 1e-6, d
    d = np.abs(run(ROSW, {"solver.fixed_step": 1e-3}) - ref).max(axis=0)
    print(f"  robot rosw 1 ms: q {d[:3].max():.2e} rad, "
          f"ee.p {d[3:6].max():.2e} m, base.phi {d[6]:.2e} rad from dopri45 rel 1e-10")
    assert d[:3].max() < 1e-6 and d[3:6].max() < 1e-4 and d[6] < 5e-5, d
    qs = {"model.quasi_static_axial_torsion": True}
    ref_qs = run({}, TIGHT, qs)
    model_error = np.abs(ref_qs - ref).max(axis=0)
    d = np.abs(run(ROSW, {"solver.fixed_step": 1e-3}, qs) - ref_qs).max(axis=0)
    print(f"  quasi-static axial/torsion: rosw 1 ms q {d[:3].max():.2e} rad, ee.p "
          f"{d[3:6].max():.2e} m from its dopri45 rel 1e-10; that model against the dynamic one: "
          f"q {model_error[:3].max():.2e} rad, ee.p {model_error[3:6].max():.2e} m")
    assert d[:3].max() < 1e-6 and d[3:6].max() < 1e-6, d


def test_static_deflection_start_holds_the_arm_at_rest():
    """model.start_at_static_deflection with the systems' holding torques (their PIDs' tau0)
    and no wheel torque: the arm stays at rest, its first bending amplitudes within 1e-8 of
    the largest over 0.5 s at rel 1e-10, abs 1e-13 (measured 1e-10); started undeformed (the paper's
    start) under the same torques they swing through their static value, to about twice it
    (lightly damped)."""
    from control_systems import cosim_masters, ssp_path
    from fmpy.ssp.ssd import read_ssd
    for system in ("MobileFlex2_PID", "MobileFlex3_PID"):
        fmu, n = _flex_robot(system)
        p = cosim_masters.ssp_parameters(ssp_path(system))
        robot = {k: v for k, v in p["robot"].items() if not isinstance(v, bool)}
        tau = {f"tau[{i}]": p["controller"][f"tau0[{i}]"] for i in range(1, n + 1)}
        # The modal amplitudes the system records (each link's first, in its plane of bending).
        names = [c.name for e in read_ssd(ssp_path(system)).system.elements if e.name == "robot"
                 for c in e.connectors if ".delta[" in c.name]
        assert len(names) == n
        runs = {}
        for deflected in (True, False):
            s = Slave(fmu)
            s.fmu.setupExperiment(tolerance=1e-10, startTime=0.0)
            s.fmu.enterInitializationMode()
            s.set({**robot, "tauR": 0.0, "tauL": 0.0, "solver.abs_tol": 1e-13, **tau,
                   "model.start_at_static_deflection": deflected})
            s.fmu.exitInitializationMode()
            s.t = 0.0
            out = [s.get(names)]
            for _ in range(250):
                s.step(2e-3)
                out.append(s.get(names))
            s.free()
            runs[deflected] = np.array(out)
        rest = runs[True][0]
        drift = np.abs(runs[True] - rest).max(axis=0)
        swing = np.abs(runs[False]).max(axis=0)
        print(f"{system}: static bending {rest}, drift at rest {drift}, undeformed start swings to "
              f"{swing / np.abs(rest)} of it")
        # MobileFlex2's link 1 stands vertical and its one mode bends out of the plane of
        # the load: no static deflection there.
        loaded = np.abs(rest) > 1e-3 * np.abs(rest).max()
        assert np.abs(rest).max() > 1e-5 and loaded.sum() >= n - 1
        assert np.all(drift < 1e-8 * np.abs(rest).max())
        assert np.all(swing[loaded] > 1.5 * np.abs(rest[loaded]))


def test_pid_communication_step_is_inside_the_flexible_joint_stability_limit():
    """Why the system runs at 0.1 ms and not 1 ms: a flexible link's inertia seen by a torque
    step, 1 / (I^-1)_ii, is a small fraction of the rigid one (the bending mode takes the rest),
    and a delayed rate feedback kd is stable only while kd h / J_eff stays well below 1 (1 ms
    gives about 1 here, and libcosim diverges). The system's step must keep it below 0.15."""
    j_eff = _effective_joint_inertia()
    kd = np.array([g[2] for g in _pid_gains()])
    rigid, _ = _pid_design()
    print(f"J_eff {j_eff} kg.m^2 = {j_eff / rigid} of the rigid joint inertias {rigid}; "
          f"kd h / J_eff: {kd * 1e-3 / j_eff} at 1 ms, {kd * FLEX_STEP / j_eff} at 0.1 ms")
    assert np.all(j_eff < 0.05 * rigid)
    assert np.all(kd * FLEX_STEP / j_eff < 0.15)


def test_mobile_flex3_pid_step_of_1_ms_is_inside_the_stability_limit_through_the_armature():
    """MobileFlex3_PID runs at 1 ms because its motors' armature (0.05 kg.m^2 per joint, a
    geared motor's reflected rotor inertia) bounds the inertia a torque step meets from below:
    kd h / J_eff stays below 0.3 at 1 ms. Without it J_eff is below 1e-3 of the rigid joint
    inertias (the torsion of link 1 and the axial and second bending modes carry the rest;
    measured 1.4e-4 to 7e-4) and the same gains meet kd h / J_eff above 10 at 1 ms."""
    from control_systems import cosim_masters, ssp_path
    p = cosim_masters.ssp_parameters(ssp_path("MobileFlex3_PID"))
    j_eff = _effective_joint_inertia("MobileFlex3_PID")
    bare = _effective_joint_inertia("MobileFlex3_PID", armature=False)
    kd = np.array([p["controller"][f"kd[{i}]"] for i in (1, 2, 3)])
    armature = np.array([p["robot"][f"joint[{i}].armature"] for i in (1, 2, 3)])
    # The design's J (kd = 3 J w, w = 3 ki / kp) holds the armature: the rigid arm's is J - armature.
    w = np.array([3.0 * p["controller"][f"ki[{i}]"] / p["controller"][f"kp[{i}]"] for i in (1, 2, 3)])
    rigid = kd / (3.0 * w) - armature
    print(f"MobileFlex3_PID: J_eff {j_eff} kg.m^2 (armature {armature}); kd h / J_eff at 1 ms "
          f"{kd * 1e-3 / j_eff}; without the armature J_eff {bare} = {bare / rigid} of the rigid "
          f"{rigid}, kd h / J_eff {kd * 1e-3 / bare}")
    assert np.all(j_eff > armature)
    assert np.all(kd * 1e-3 / j_eff < 0.3)
    assert np.all(bare < 1e-3 * rigid)
    assert np.all(kd * 1e-3 / bare > 10)


def test_every_master_applies_the_systems_boolean_binding():
    """MobileFlex3_PID binds model.start_at_static_deflection = true (ssv:Boolean): libcosim,
    ecos and OMSimulator start the arm in its static deflection, so that after the first 1 ms
    step the recorded bending amplitudes are those of the deflected rest (the FMU initialised
    alone with the flag) to 1e-4 (the first step's motion, measured 6e-6); fmpy.ssp too,
    within 5 %: its connectors start at 0, so the first step misses the holding torques and
    the arm sags (measured 2 %). Started undeformed, they would be 1 % of it after 1 ms."""
    from control_systems import cosim_masters, ssp_path
    ssp = ssp_path("MobileFlex3_PID")
    p = cosim_masters.ssp_parameters(ssp)
    assert p["robot"]["model.start_at_static_deflection"] is True
    names = ["link[2].bending_y.delta[1]", "link[3].bending_y.delta[1]"]
    s = Slave("MobileFlex3").init(p["robot"])
    rest = np.array(s.get(names))
    s.free()
    for master, bound in (("libcosim", 1e-4), ("ecos", 1e-4), ("omsimulator", 1e-4), ("fmpy", 0.05)):
        r = cosim_masters.run(master, ssp, [f"robot.{n}" for n in names], 0.002, step=1e-3)
        first = np.array([r[f"robot.{n}"][0] for n in names])
        d = np.abs(first / rest - 1.0).max()
        print(f"{master}: bending after the first step {first} against the deflected rest {rest}: "
              f"{d:.1e}")
        assert d < bound, master
