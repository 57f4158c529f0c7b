"""InverseDynamicsZoro1 / InverseDynamicsRRR: against Pinocchio's RNEA built independently
from the doc/models.md tables, and fed open-loop to the robot FMUs.
"""
import numpy as np
import pinocchio as pin
import pytest

from conftest import Slave

G = 9.80665
DEG = np.pi / 180


def xform(rx=0.0, tx=0.0, rz=0.0, tz=0.0):
    """Rot_x(rx) Trans_x(tx) Rot_z(rz) Trans_z(tz) as a pinocchio SE3."""
    def rot(axis, a):
        c, s = np.cos(a), np.sin(a)
        return {"x": np.array([[1, 0, 0], [0, c, -s], [0, s, c]]),
                "z": np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])}[axis]
    m = pin.SE3(rot("x", rx), np.zeros(3))
    m = m * pin.SE3(np.eye(3), np.array([tx, 0, 0]))
    m = m * pin.SE3(rot("z", rz), np.zeros(3))
    return m * pin.SE3(np.eye(3), np.array([0, 0, tz]))


def zoro1_pinocchio(payload=0.5):
    """doc/models.md §2: modified DH rows (alpha_{i-1}, a_{i-1}, d_i, theta_offset_i), link
    masses, centres and diagonal inertias in link frame i, payload at the origin of frame 6."""
    rows = [(0, 0, 0.32, 0), (-90, 0, 0, -90), (0, 0.19, 0, 0), (-90, 0, 0.23, 0), (90, 0, 0, 0), (-90, 0, 0.11, 0)]
    mass = [2.0, 1.6, 1.2, 0.8, 0.4, 0.3]
    com = [(0, 0, -0.06), (0.095, 0, 0), (0, 0.045, 0), (0, 0, -0.045), (0, 0, 0), (0, 0, -0.055)]
    inertia = [(0.010, 0.010, 0.006), (0.0008, 0.0052, 0.0052), (0.0020, 0.0010, 0.0020),
               (0.0012, 0.0012, 0.0004), (0.0002, 0.0002, 0.0002), (0.0004, 0.0004, 0.0001)]
    model = pin.Model()
    parent = 0
    for i, (al, a, d, th) in enumerate(rows):
        parent = model.addJoint(parent, pin.JointModelRZ(), xform(al * DEG, a, th * DEG, d), f"j{i + 1}")
        body = pin.Inertia(mass[i], np.array(com[i], dtype=float), np.diag(inertia[i]))
        if i == 5:
            body = body + pin.Inertia(payload, np.zeros(3), np.zeros((3, 3)))
        model.appendBodyToJoint(parent, body, pin.SE3.Identity())
    model.gravity.linear = np.array([0, 0, -G])
    return model


def rrr_pinocchio(payload=0.5):
    """doc/models.md §1: standard DH, point masses m_i at the origin of frame i, m4 + payload at
    the tool (L4 along x3). Joint i turns about z_{i-1}; frame i = joint frame i ·
    Trans_z(d_i) Rot_x(alpha_i), the next joint adds its theta offset."""
    L1, L2, L3, L4 = 0.30, 0.10, 0.40, 0.15
    m1, m2, m3, m4 = 2.0, 1.5, 1.5, 1.0
    point = lambda m, p: pin.Inertia(m, np.array(p, dtype=float), np.zeros((3, 3)))  # noqa: E731
    model = pin.Model()
    j1 = model.addJoint(0, pin.JointModelRZ(), pin.SE3.Identity(), "j1")
    model.appendBodyToJoint(j1, point(m1, (0, 0, L1)), pin.SE3.Identity())
    # Joint 2 sits at frame 1 = Trans_z(L1) Rot_x(-90°), with theta offset -90°.
    j2 = model.addJoint(j1, pin.JointModelRZ(), pin.SE3(np.eye(3), np.array([0, 0, L1])) * xform(-90 * DEG, 0, -90 * DEG, 0), "j2")
    model.appendBodyToJoint(j2, point(m2, (0, 0, L2)), pin.SE3.Identity())
    j3 = model.addJoint(j2, pin.JointModelRZ(), pin.SE3(np.eye(3), np.array([0, 0, L2])) * xform(-90 * DEG, 0, 0, 0), "j3")
    model.appendBodyToJoint(j3, point(m3, (0, 0, L3)) + point(m4 + payload, (L4, 0, L3)), pin.SE3.Identity())
    model.gravity.linear = np.array([0, 0, -G])
    return model


@pytest.mark.parametrize("arm,fmu,build,n", [("Zoro1", "InverseDynamicsZoro1", zoro1_pinocchio, 6),
                                             ("RRR", "InverseDynamicsRRR", rrr_pinocchio, 3)])
def test_inverse_dynamics_matches_pinocchio(arm, fmu, build, n):
    """tau and tau_gravity at 50 random states equal pinocchio.rnea and
    computeGeneralizedGravity of a model built here from the doc/models.md tables, to 1e-12 N.m
    (both are O(N) recursions in double precision on torques of O(10) N.m)."""
    model = build()
    data = model.createData()
    s = Slave(fmu, "id").init()
    rng = np.random.default_rng(5)
    worst = 0.0
    try:
        for _ in range(50):
            q, qd, qdd = rng.uniform(-3, 3, n), rng.uniform(-2, 2, n), rng.uniform(-5, 5, n)
            s.set({**{f"q[{i + 1}]": q[i] for i in range(n)}, **{f"qd[{i + 1}]": qd[i] for i in range(n)},
                   **{f"qdd[{i + 1}]": qdd[i] for i in range(n)}})
            tau = np.array(s.get([f"tau[{i + 1}]" for i in range(n)]))
            grav = np.array(s.get([f"tau_gravity[{i + 1}]" for i in range(n)]))
            worst = max(worst, np.abs(tau - pin.rnea(model, data, q, qd, qdd)).max(),
                        np.abs(grav - pin.computeGeneralizedGravity(model, data, q)).max())
    finally:
        s.free()
    print(f"{arm}: max |FMU - pinocchio| = {worst:.1e} N.m")
    assert worst < 1e-12


def open_loop(h, first_order_hold, stop=1.5):
    """QuinticTrajectory6 -> InverseDynamicsZoro1 -> Zoro1 without feedback, all three at the
    same communication point (a scripted loop: the torque of t_k drives [t_k, t_k + h]).
    With `first_order_hold` the torque's rate goes along: the trajectory's output
    derivatives become the inverse dynamics' input derivatives, its output derivatives the
    robot's (fmi2SetRealInputDerivatives). Returns t and the error q - q_ref, shape (6, n)."""
    J = range(1, 7)
    traj, inv, robot = Slave("QuinticTrajectory6", "traj"), Slave("InverseDynamicsZoro1", "id"), Slave("Zoro1", "robot")
    p = {f"q_end[{i}]": np.pi / 3 for i in J}
    p["move_time"] = 1.5
    for s, par in ((traj, p), (inv, None), (robot, None)):
        s.init(par, tolerance=1e-10)
    ref_names = [f"{v}_ref[{i}]" for v in ("q", "qd", "qdd") for i in J]
    id_inputs = [inv.vr[f"{v}[{i}]"] for v in ("q", "qd", "qdd") for i in J]
    id_tau = [inv.vr[f"tau[{i}]"] for i in J]
    robot_tau = [robot.vr[f"tau[{i}]"] for i in J]
    errors = []
    try:
        for _ in range(int(round(stop / h))):
            ref = traj.get(ref_names)
            inv.fmu.setReal(id_inputs, ref)
            robot.fmu.setReal(robot_tau, inv.fmu.getReal(id_tau))
            if first_order_hold:
                vrs = [traj.vr[x] for x in ref_names]
                inv.fmu.setRealInputDerivatives(id_inputs, [1] * 18, list(traj.fmu.getRealOutputDerivatives(vrs, [1] * 18)))
                robot.fmu.setRealInputDerivatives(robot_tau, [1] * 6, list(inv.fmu.getRealOutputDerivatives(id_tau, [1] * 6)))
            for s in (traj, inv, robot):
                s.step(h)
            errors.append(np.array(robot.get([f"q[{i}]" for i in J])) - np.array(traj.get(ref_names[:6])))
    finally:
        for s in (traj, inv, robot):
            s.free()
    return (np.arange(len(errors)) + 1) * h, np.array(errors).T


def test_inverse_dynamics_torques_reproduce_the_trajectory_open_loop():
    """The ID torques of the quintic move fed open-loop to Zoro1 reproduce the move to within
    the error of holding the torque over a communication step:
    - zero-order hold: the torque lags by h/2 on average, a first-order error: over the
      first 0.5 s (before the arm's open-loop instability amplifies anything) halving h
      halves it (ratio 2 +- 0.2);
    - first-order hold (input derivatives): the local torque error is tau'' s^2 / 2, second
      order: halving h quarters the error (ratio 4 +- 0.5), over the whole move as well;
      over the first 0.5 s it is more than 20x below the zero-order hold's at h = 1 ms.
    Open loop, ZORO-1's upright shoulder is an inverted pendulum that amplifies any error
    (near the end of the move it doubles every 0.1 s), hence the whole-move bound of 1e-2 rad
    at h = 1 ms (measured 4.8e-3): the order of convergence, not the size, is the check there."""
    runs = {(h, foh): open_loop(h, foh) for h in (1e-3, 5e-4) for foh in (False, True)}

    def err(h, foh, until):
        t, e = runs[(h, foh)]
        return np.abs(e[:, t <= until + 1e-12]).max()

    z1, z2 = err(1e-3, False, 0.5), err(5e-4, False, 0.5)
    f1, f2 = err(1e-3, True, 0.5), err(5e-4, True, 0.5)
    w1, w2 = err(1e-3, True, 1.5), err(5e-4, True, 1.5)
    print(f"first 0.5 s: ZOH {z1:.2e} -> {z2:.2e} (ratio {z1 / z2:.2f}); FOH {f1:.2e} -> {f2:.2e} (ratio {f1 / f2:.2f})")
    print(f"whole move, FOH: {w1:.2e} -> {w2:.2e} rad (ratio {w1 / w2:.2f})")
    assert 1.8 < z1 / z2 < 2.2
    assert 3.5 < f1 / f2 < 4.5
    assert f1 < z1 / 20
    assert 3.5 < w1 / w2 < 4.5
    assert w1 < 1e-2
