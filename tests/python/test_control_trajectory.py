"""QuinticTrajectory3/4/6: boundary conditions, closed form, continuity, derivatives.

The oracle is independent of the coefficient formulas in src/control/quintic.rs: for every
channel the six boundary conditions are solved here as a 6x6 linear system with numpy.
"""
import numpy as np
import pytest
from fmpy.fmi2 import fmi2Error

from conftest import Slave

T_START, MOVE = 0.25, 1.2
H = 1e-3


def oracle(b, tau):
    """q, qd, qdd of the quintic through boundary values b = (q0, v0, a0, qf, vf, af)."""
    T = MOVE
    A = np.array([
        [1, 0, 0, 0, 0, 0],
        [0, 1, 0, 0, 0, 0],
        [0, 0, 2, 0, 0, 0],
        [1, T, T**2, T**3, T**4, T**5],
        [0, 1, 2 * T, 3 * T**2, 4 * T**3, 5 * T**4],
        [0, 0, 2, 6 * T, 12 * T**2, 20 * T**3],
    ])
    s = np.linalg.solve(A, np.asarray(b, dtype=float))
    p = np.polynomial.Polynomial(s)
    return p, p.deriv(), p.deriv(2), p.deriv(3), p.deriv(4)


def boundary_values(n, seed):
    rng = np.random.default_rng(seed)
    return [(rng.uniform(-2, 2), rng.uniform(-1, 1), rng.uniform(-3, 3),
             rng.uniform(-2, 2), rng.uniform(-1, 1), rng.uniform(-3, 3)) for _ in range(n)]


def start(n, bvals):
    s = Slave(f"QuinticTrajectory{n}", f"traj{n}")
    p = {"t_start": T_START, "move_time": MOVE}
    for i, (q0, v0, a0, qf, vf, af) in enumerate(bvals, 1):
        p.update({f"q_start[{i}]": q0, f"qd_start[{i}]": v0, f"qdd_start[{i}]": a0,
                  f"q_end[{i}]": qf, f"qd_end[{i}]": vf, f"qdd_end[{i}]": af})
    return s.init(p)


def read(s, n):
    names = [f"{v}_ref[{i}]" for v in ("q", "qd", "qdd") for i in range(1, n + 1)]
    return np.array(s.get(names)).reshape(3, n)


@pytest.mark.parametrize("n", [3, 4, 6])
def test_boundary_conditions_are_exact(n):
    """At t_start and t_start + move_time the outputs equal the boundary values (1e-12);
    before the move the start state is held, after it the end state, bit for bit."""
    b = np.array(boundary_values(n, 10 + n))
    s = start(n, b)
    try:
        assert np.array_equal(read(s, n), b[:, :3].T), "start state at t = 0"
        s.step(0.1)
        assert np.array_equal(read(s, n), b[:, :3].T), "start state at t = 0.1 < t_start"
        s.step(T_START - 0.1)
        assert s.t == T_START
        assert np.abs(read(s, n) - b[:, :3].T).max() <= 1e-12
        s.step(MOVE)
        got = read(s, n)
        err = np.abs(got - b[:, 3:].T).max()
        print(f"N = {n}: |end - boundary| = {err:.1e}")
        assert err <= 1e-12
        s.step(0.3)
        assert np.array_equal(read(s, n), b[:, 3:].T), "end state held after the move"
    finally:
        s.free()


def sampled(n, bvals):
    """Outputs at t = k H, k = 0 .. (t_start + move + 0.2)/H, shape (3, n, K)."""
    s = start(n, bvals)
    try:
        k = int(round((T_START + MOVE + 0.2) / H))
        out = [read(s, n)]
        for _ in range(k):
            s.step(H)
            out.append(read(s, n))
        return np.arange(k + 1) * H, np.stack(out, axis=-1)
    finally:
        s.free()


def test_matches_closed_form_and_is_continuous():
    n = 6
    b = boundary_values(n, 7)
    t, y = sampled(n, b)
    worst = 0.0
    for i, bi in enumerate(b):
        q, qd, qdd, jerk, _ = oracle(bi, 0)
        tau = np.clip(t - T_START, 0, MOVE)
        want = np.array([q(tau), qd(tau), qdd(tau)])
        # Outside the move the held boundary values, exactly the oracle at tau = 0 or T.
        worst = max(worst, np.abs(y[:, i, :] - want).max())
        # Continuity: no sample-to-sample jump larger than the rate allows.
        jump = np.abs(np.diff(y[0, i])).max()
        vmax = np.abs(qd(np.linspace(0, MOVE, 2001))).max()
        assert jump <= vmax * H * (1 + 1e-6) + 1e-12, (i, jump, vmax * H)
    print(f"max |FMU - closed form| = {worst:.1e}")
    # The oracle's 6x6 solve and the FMU's formulas round differently: 1e-10 on values O(10).
    assert worst < 1e-10


def test_rates_and_accelerations_are_the_derivatives():
    """Inside the move, qd_ref and qdd_ref equal central differences of q_ref and qd_ref to
    within the difference's truncation error (h^2/6) max|f'''| (f = q: the jerk; f = qd: the
    snap) plus 1e-10 of rounding: the error is that truncation error and no more. Outside the move the held boundary rates need not be the
    rate of the held position."""
    n = 6
    b = boundary_values(n, 8)
    t, y = sampled(n, b)
    tc = t[1:-1]
    inner = (tc > T_START + 1.5 * H) & (tc < T_START + MOVE - 1.5 * H)
    for i, bi in enumerate(b):
        _, _, _, jerk, snap = oracle(bi, 0)
        grid = np.linspace(0, MOVE, 2001)
        # 1 % on top: the maximum is taken on a grid of 2001 points.
        tol_qd = 1.01 * H**2 / 6 * np.abs(jerk(grid)).max() + 1e-10
        tol_qdd = 1.01 * H**2 / 6 * np.abs(snap(grid)).max() + 1e-10
        dq = (y[0, i, 2:] - y[0, i, :-2]) / (2 * H)
        dqd = (y[1, i, 2:] - y[1, i, :-2]) / (2 * H)
        e1 = np.abs(dq - y[1, i, 1:-1])[inner].max()
        e2 = np.abs(dqd - y[2, i, 1:-1])[inner].max()
        print(f"channel {i + 1}: |qd - dq/dt| = {e1:.1e} (tol {tol_qd:.1e}), "
              f"|qdd - dqd/dt| = {e2:.1e} (tol {tol_qdd:.1e})")
        assert e1 <= tol_qd and e2 <= tol_qdd


def test_illegal_move_is_refused_with_its_name():
    s = Slave("QuinticTrajectory3", "bad", logs=[])
    try:
        s.fmu.setupExperiment(startTime=0.0)
        s.fmu.enterInitializationMode()
        s.set({"move_time": 0.0})
        with pytest.raises(Exception):
            s.fmu.exitInitializationMode()
        assert any(st == fmi2Error and "move_time = 0 must be finite and > 0" in m for st, _, m in s.logs), s.logs
    finally:
        s.fmu.freeInstance()
