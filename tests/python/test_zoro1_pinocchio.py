"""Zoro1 against Pinocchio, an independent implementation of the same rigid-body algorithms.

The Pinocchio model is built from the FMU's own parameter start values (read from
dist/Zoro1.fmu with fmpy), so a change of defaults or of the DH convention in the FMU that is
not a change of the robot shows up here. Our side's numbers come from the shipped binary where
the FMU exposes them (ee.p, ee.R, ee.v, ee.w, qdd at an initial state) and otherwise from
`packaging dynamics-probe`, which evaluates the chain that the Zoro1 model builds from the same
parameters (Jacobian, RNEA, mass matrix). Tolerances are relative to the size of each
quantity: both sides compute in double precision along different recursions, so they agree
to a few hundred ulp, far inside 1e-10.
"""
import pathlib
import subprocess

import fmpy
import numpy as np
import pinocchio as pin
import pytest
from scipy.integrate import solve_ivp

from conftest import ROOT, Slave, fmu_path

N = 6
REL = 1e-10
SAMPLES = 1000


@pytest.fixture(scope="module")
def params():
    md = fmpy.read_model_description(fmu_path("Zoro1"))
    return {v.name: float(v.start) for v in md.modelVariables
            if v.causality == "parameter" and v.type == "Real"}


def pinocchio_model(p):
    """ZORO-1 in Pinocchio from FMU parameters: modified DH row i is the placement
    Rot_x(alpha) Trans_x(a) Rot_z(theta_offset) Trans_z(d) of a revolute joint about its z
    (Rot_z(q) commutes with Trans_z(d)); link i about its centre of mass in frame i; the
    payload a point mass at the origin of frame 6."""
    for i in range(1, N + 1):
        for f in ("viscous", "coulomb"):
            assert p[f"joint[{i}].{f}"] == 0.0, "Pinocchio's ABA has no joint friction"
    model = pin.Model()
    parent = 0
    for i in range(1, N + 1):
        row = {k: p[f"dh[{i}].{k}"] for k in ("alpha", "a", "d", "theta_offset")}
        placement = (pin.SE3(pin.utils.rotate("x", row["alpha"]), np.array([row["a"], 0.0, 0.0]))
                     * pin.SE3(pin.utils.rotate("z", row["theta_offset"]),
                               np.array([0.0, 0.0, row["d"]])))
        jid = model.addJoint(parent, pin.JointModelRZ(), placement, f"joint{i}")
        xx, yy, zz, xy, xz, yz = (p[f"link[{i}].inertia[{k}]"] for k in range(1, 7))
        inertia = np.array([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]])
        com = np.array([p[f"link[{i}].com[{k}]"] for k in range(1, 4)])
        model.appendBodyToJoint(jid, pin.Inertia(p[f"link[{i}].mass"], com, inertia),
                                pin.SE3.Identity())
        parent = jid
    model.appendBodyToJoint(N, pin.Inertia(p["payload.mass"], np.zeros(3), np.zeros((3, 3))),
                            pin.SE3.Identity())
    model.gravity = pin.Motion(np.array([0.0, 0.0, -p["g"]]), np.zeros(3))
    model.armature = np.array([p[f"joint[{i}].armature"] for i in range(1, N + 1)])
    return model


def random_states(n, seed):
    rng = np.random.default_rng(seed)
    return (rng.uniform(-np.pi, np.pi, (n, N)), rng.uniform(-3, 3, (n, N)),
            rng.uniform(-5, 5, (n, N)), rng.uniform(-10, 10, (n, N)))


def probe(params, states, tmp_path):
    """Our chain's FK (frame 6), J, RNEA, M and ABA at each state, via `packaging dynamics-probe`."""
    q, qd, tau, qdd = states
    path = tmp_path / "states.csv"
    np.savetxt(path, np.hstack([q, qd, tau, qdd]), delimiter=",", fmt="%.17g")
    exe = ROOT / "target" / "release" / "packaging"
    cmd = [str(exe)] if exe.exists() else ["cargo", "run", "-q", "--release", "--bin", "packaging", "--"]
    sets = [a for k, v in params.items() for a in ("--set", f"{k}={v!r}")]
    out = subprocess.run(cmd + ["dynamics-probe", "Zoro1", "--states", str(path)] + sets,
                         capture_output=True, text=True, cwd=ROOT)
    assert out.returncode == 0, out.stderr
    rows = np.loadtxt(out.stdout.splitlines(), delimiter=",", ndmin=2)
    assert rows.shape == (len(q), 3 + 9 + 6 * N + N + N * N + N)
    cuts = np.cumsum([3, 9, 6 * N, N, N * N])
    p, r, j, tau_id, m, a = np.split(rows, cuts, axis=1)
    return dict(p=p, R=r.reshape(-1, 3, 3), J=j.reshape(-1, 6, N), rnea=tau_id,
                M=m.reshape(-1, N, N), aba=a)


def rel_err(ours, ref):
    return np.max(np.abs(np.asarray(ours) - ref)) / np.max(np.abs(ref))


@pytest.fixture(scope="module")
def fmu_instance():
    s = Slave("Zoro1")
    yield s
    s.free()


def fmu_at(s, q, qd, tau):
    """The FMU initialised at (q, qd) with torque tau: its ee.p, ee.R, ee.v, ee.w and qdd."""
    s.fmu.reset()
    s.fmu.setupExperiment(tolerance=1e-8, startTime=0.0)
    s.fmu.enterInitializationMode()
    s.set({**{f"q0[{i + 1}]": q[i] for i in range(N)},
           **{f"qd0[{i + 1}]": qd[i] for i in range(N)},
           **{f"tau[{i + 1}]": tau[i] for i in range(N)}})
    s.fmu.exitInitializationMode()
    y = s.get([f"ee.p[{k}]" for k in (1, 2, 3)]
              + [f"ee.R[{r},{c}]" for r in (1, 2, 3) for c in (1, 2, 3)]
              + [f"ee.v[{k}]" for k in (1, 2, 3)] + [f"ee.w[{k}]" for k in (1, 2, 3)]
              + [f"qdd[{i + 1}]" for i in range(N)])
    return np.array(y[:3]), np.array(y[3:12]).reshape(3, 3), np.array(y[12:18]), np.array(y[18:])


def test_fmu_and_chain_agree_with_pinocchio_at_1000_random_states(params, fmu_instance, tmp_path):
    model = pinocchio_model(params)
    data = model.createData()
    states = random_states(SAMPLES, seed=2026)
    ours = probe(params, states, tmp_path)
    worst = dict.fromkeys(["fmu ee.p", "fmu ee.R", "fmu ee.v/ee.w", "fmu qdd", "p", "R", "J",
                           "rnea", "M", "aba"], 0.0)
    for k, (q, qd, tau, qdd) in enumerate(zip(*states)):
        pin.forwardKinematics(model, data, q)
        pin.computeJointJacobians(model, data, q)
        flange = data.oMi[N]
        jac = pin.getJointJacobian(model, data, N, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)
        rnea = pin.rnea(model, data, q, qd, qdd)
        mass = pin.crba(model, data, q, pin.Convention.WORLD)
        mass = np.triu(mass) + np.triu(mass, 1).T  # crba fills the upper triangle
        aba = pin.aba(model, data, q, qd, tau)
        p, rot, twist, fmu_qdd = fmu_at(fmu_instance, q, qd, tau)
        for name, a, b in [("fmu ee.p", p, flange.translation),
                           ("fmu ee.R", rot, flange.rotation),
                           ("fmu ee.v/ee.w", twist, jac @ qd),
                           ("fmu qdd", fmu_qdd, aba),
                           ("p", ours["p"][k], flange.translation),
                           ("R", ours["R"][k], flange.rotation),
                           ("J", ours["J"][k], jac),
                           ("rnea", ours["rnea"][k], rnea),
                           ("M", ours["M"][k], mass),
                           ("aba", ours["aba"][k], aba)]:
            worst[name] = max(worst[name], rel_err(a, b))
    print("worst relative error against Pinocchio over", SAMPLES, "states:",
          {k: f"{v:.1e}" for k, v in worst.items()})
    assert max(worst.values()) < REL, worst


def test_two_seconds_of_free_motion_match_pinocchio_aba_integrated_by_dop853(params):
    model = pinocchio_model(params)
    data = model.createData()
    q0 = np.array([0.3, -0.7, 1.1, 0.4, -0.9, 0.6])
    qd0 = np.array([0.8, -0.5, 0.6, -1.2, 1.5, -2.0])
    h, steps = 0.01, 200

    def f(_t, x):
        return np.concatenate([x[N:], pin.aba(model, data, x[:N], x[N:], np.zeros(N))])

    ref = solve_ivp(f, (0.0, h * steps), np.concatenate([q0, qd0]), method="DOP853",
                    t_eval=h * np.arange(1, steps + 1), rtol=1e-13, atol=1e-13)
    assert ref.success
    s = Slave("Zoro1").init({**{f"q0[{i + 1}]": q0[i] for i in range(N)},
                             **{f"qd0[{i + 1}]": qd0[i] for i in range(N)},
                             "solver.abs_tol": 1e-13}, tolerance=1e-12)
    names = [f"q[{i + 1}]" for i in range(N)]
    worst = 0.0
    moved = 0.0
    for k in range(steps):
        s.step(h)
        q = np.array(s.get(names))
        worst = max(worst, np.max(np.abs(q - ref.y[:N, k])))
        moved = max(moved, np.max(np.abs(q - q0)))
    s.free()
    print(f"2 s free motion: max |q_fmu - q_pinocchio| = {worst:.2e} rad (joints moved up to "
          f"{moved:.2f} rad)")
    assert moved > 0.5  # a non-trivial motion
    assert worst < 1e-6


def test_seed_end_effector_position_eq3_is_reproduced_by_ee_p(params, fmu_instance):
    """The ZORO-1 paper, eq. (3): ⁰₆T(1..3, 4). s_i = sin q_i with the joint variable q_i (the −90° of
    joint 2 is folded into the printed ¹₂T), s23 = sin(q2 + q3). The printed (2,4) entry has
    lost the term +d6·s1·c23·c5: it is the y image of the term −(−c1·c23·c5)·d6 of (1,4) under
    the base rotation by q1 (x → y takes c1 → s1 and −s1 → c1, as the a3 and d4 terms of both
    rows show), so it is added back here; with it the three entries are exact."""
    d1, a3, d4, d6 = params["dh[1].d"], params["dh[3].a"], params["dh[4].d"], params["dh[6].d"]
    rng = np.random.default_rng(4)
    worst = 0.0
    for _ in range(50):
        q = rng.uniform(-np.pi, np.pi, N)
        s, c = np.sin(q), np.cos(q)
        s1, s2, s4, s5 = s[0], s[1], s[3], s[4]
        c1, c2, c4, c5 = c[0], c[1], c[3], c[4]
        s23, c23 = np.sin(q[1] + q[2]), np.cos(q[1] + q[2])
        p_seed = np.array([
            a3 * c1 * s2 + d4 * c1 * c23 - d6 * (s1 * s4 * s5 + c1 * s23 * c4 * s5 - c1 * c23 * c5),
            a3 * s1 * s2 + d4 * s1 * c23 + d6 * (c1 * s4 * s5 - s1 * s23 * c4 * s5)
            + d6 * s1 * c23 * c5,  # the term the printed (2,4) lost
            d1 + a3 * c2 - d4 * s23 - d6 * (s23 * c5 + c23 * c4 * s5)])
        p, _, _, _ = fmu_at(fmu_instance, q, np.zeros(N), np.zeros(N))
        worst = max(worst, np.max(np.abs(p - p_seed)))
    assert worst < 1e-14, worst
