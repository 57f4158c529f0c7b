"""The control systems of packaging/systems/ co-simulated in three masters: fmpy.ssp,
libcosim (libcosimpy) and ecos (ecospy), at 1 ms communication steps. The move: every joint
0 -> 60 deg in 1.5 s (quintic), then hold to 2.5 s.

How closely the masters must agree, and why. All three are Jacobi masters: every FMU steps
from the values of the previous communication point, so each link delays by one step, in the
same way in all three. Two things differ:
- the communication time: fmpy accumulates t += h (|dt| <= 2500 ulp(2.5) = 1.1e-12 s after
  2500 steps; measured 1.6e-13 s against the others), libcosim counts integer nanoseconds;
  the trajectory then moves by max|qd_ref| |dt| < 2e-12 rad, far below the 1e-9 rad we allow;
- initialisation: libcosim and ecos pass the connected outputs on in initialisation mode,
  fmpy.ssp starts every connector at 0. Where the controllers' first outputs are 0 (the PID's
  bumpless first torque is tau0 = 0) this changes nothing: 1e-9 rad between all three. The
  computed-torque controller's first output is the holding torque g(q0) != 0, which the robot
  does not get in fmpy's first step: its rates start off by dv = -h M^-1 g(q0), and the exact
  loop's decoupled error dynamics (critically damped, omega = 20 rad/s) turn that into
  e(t) = dv t exp(-omega t), peak |dv| / (omega e). fmpy must stay within 1.1 times that peak
  (the 10 % for the loop's own one-step delays) of libcosim; libcosim and ecos within 1e-9.
A Gauss-Seidel master (one delay fewer per loop) would differ from these by O(h) throughout.

Sampling: fmpy and ecos record a connected input (the torque the robot gets) as it is after
the step's transfer (applied in the next step), libcosim's observer before it, one step later.
"""
import numpy as np
import pytest

from conftest import Slave
from control_systems import LIMITS, MASTERS, N, run

ARMS = ["Zoro1", "RRR"]
OMEGA = 20.0  # design bandwidth of the default gains (src/control/mod.rs)


@pytest.mark.parametrize("master", MASTERS)
@pytest.mark.parametrize("arm", ARMS)
def test_pid_tracks_the_quintic_move_within_the_torque_limits(master, arm):
    """Final error < 1e-3 rad on every joint; the torque the robot receives stays below the
    motor limits (the PID's clamp never binds on this move, so the tracking is that of the
    unsaturated loop)."""
    r = run(master, arm, "PID")
    e = r["q_ref"] - r["q"]
    final = np.abs(e[:, -1])
    peak = np.abs(r["tau"]).max(axis=1)
    print(f"{arm} PID in {master}: max|e| {np.abs(e).max(axis=1).round(5)}, final {final.max():.1e} rad, "
          f"peak tau {peak.round(3)} of limits {LIMITS[arm]}")
    assert r["time"][-1] == pytest.approx(2.5, abs=1e-12)
    assert final.max() < 1e-3
    assert np.all(peak < LIMITS[arm])


def compare(a, b, shift_b=False):
    """max |a - b| of q, qd, and of the received torque (b's sampled one step later)."""
    tb = b["tau"][:, 1:] if shift_b else b["tau"]
    ta = a["tau"][:, :-1] if shift_b else a["tau"]
    return (np.abs(a["q"] - b["q"]).max(), np.abs(a["qd"] - b["qd"]).max(), np.abs(ta - tb).max())


@pytest.mark.parametrize("arm", ARMS)
@pytest.mark.parametrize("controller", ["PID", "ComputedTorque"])
def test_masters_agree(arm, controller):
    f, l, e = (run(m, arm, controller) for m in ("fmpy", "libcosim", "ecos"))
    for r in (l, e):
        assert np.abs(r["time"] - f["time"]).max() < 1e-11
    dq, dqd, dtau = compare(e, l, shift_b=True)
    print(f"{arm} {controller}: ecos vs libcosim: |dq| {dq:.1e} rad, |dqd| {dqd:.1e} rad/s, |dtau| {dtau:.1e} N.m")
    assert dq < 1e-9 and dqd < 1e-8 and dtau < 1e-8
    dq, dqd, dtau = compare(f, l, shift_b=True)
    if controller == "PID":
        print(f"{arm} {controller}: fmpy vs libcosim: |dq| {dq:.1e} rad, |dqd| {dqd:.1e} rad/s, |dtau| {dtau:.1e} N.m")
        assert dq < 1e-9 and dqd < 1e-8 and dtau < 1e-8
    else:
        dv = np.abs(f["qd"][:, 0] - l["qd"][:, 0]).max()
        bound = 1.1 * dv / (OMEGA * np.e)
        print(f"{arm} {controller}: fmpy (no initial propagation) vs libcosim: first-step rate "
              f"deficit {dv:.2e} rad/s, |dq| {dq:.2e} rad <= {bound:.2e}")
        assert 1e-3 < dv < 0.2  # the deficit exists and is the one-step fall h M^-1 g
        assert dq <= bound


def max_error(r, after=0.0):
    return np.abs((r["q_ref"] - r["q"])[:, r["time"] > after]).max()


@pytest.mark.parametrize("arm", ARMS)
def test_computed_torque_tracks_an_order_of_magnitude_better_than_pid(arm):
    """At equal bandwidth (PID: triple pole at -20 rad/s on the design inertias; computed
    torque: double error pole at -20 rad/s) and with the exact model, the computed torque's
    largest tracking error is below a tenth of the PID's, over the whole run and also after
    the first 0.5 s (the PID starts from zero torque, tau0 = 0, and its first 0.2 s are the
    arm sagging until the integral holds it). At rest the computed torque returns to the
    reference to 1e-9 rad without an integral: its model cancels gravity exactly."""
    for master in ("libcosim", "ecos"):
        pid, ct = run(master, arm, "PID"), run(master, arm, "ComputedTorque")
        ratio = max_error(ct) / max_error(pid)
        ratio_late = max_error(ct, 0.5) / max_error(pid, 0.5)
        final = np.abs(ct["q_ref"][:, -1] - ct["q"][:, -1]).max()
        print(f"{arm} in {master}: max|e| PID {max_error(pid):.2e} (after 0.5 s {max_error(pid, 0.5):.2e}), "
              f"computed torque {max_error(ct):.2e} ({max_error(ct, 0.5):.2e}) rad; ratios {ratio:.3f}, "
              f"{ratio_late:.3f}; computed torque final {final:.1e} rad")
        assert ratio < 0.1 and ratio_late < 0.1
        assert final < 1e-9


def static_offset(arm, q_end, robot_payload, controller_payload, kp):
    """Steady state of computed torque with a wrong model at rest: the robot needs g(q), the
    controller gives M^(q) Kp e + g^(q), so e = (Kp M^(q))^-1 (g(q) - g^(q)) with
    q = q_end - e. Solved by fixed-point iteration with the inverse-dynamics FMU: its gravity
    output for g and g^, and M^ by columns M^ e_j = tau(q, 0, e_j) - tau(q, 0, 0)."""
    n = N[arm]
    fmu = "InverseDynamicsZoro1" if arm == "Zoro1" else "InverseDynamicsRRR"
    robot = Slave(fmu, "id_robot").init({"payload.mass": robot_payload})
    model = Slave(fmu, "id_model").init({"payload.mass": controller_payload})
    try:
        def tau(s, q, qdd, out="tau"):
            s.set({**{f"q[{i + 1}]": q[i] for i in range(n)}, **{f"qd[{i + 1}]": 0.0 for i in range(n)},
                   **{f"qdd[{i + 1}]": qdd[i] for i in range(n)}})
            return np.array(s.get([f"{out}[{i + 1}]" for i in range(n)]))

        e = np.zeros(n)
        for _ in range(30):
            q = q_end - e
            zero = np.zeros(n)
            g, g_hat = tau(robot, q, zero, "tau_gravity"), tau(model, q, zero, "tau_gravity")
            base = tau(model, q, zero)
            m_hat = np.column_stack([tau(model, q, np.eye(n)[j]) - base for j in range(n)])
            e_new = np.linalg.solve(kp * m_hat, g - g_hat)
            if np.abs(e_new - e).max() < 1e-13:
                break
            e = e_new
        return e_new
    finally:
        robot.free()
        model.free()


@pytest.mark.parametrize("arm", ARMS)
def test_payload_mismatch_degrades_computed_torque_by_the_static_offset(arm):
    """The controller believes payload.mass = 0.25 kg, the robot carries 0.5 kg (50 %
    mismatch). The largest error grows by more than 10x over the exact model (the wrist has
    little inertia to hide the missing gravity torque in), and the error at rest is the static
    offset (Kp M^)^-1 (g - g^) computed independently from the inverse-dynamics FMU, to 1e-5
    relative: the loop has settled ((1 + 20 t) exp(-20 t) = 4e-8 after 1 s of hold) and the
    FMUs integrate with relative tolerance 1e-6 on angles of 1 rad, i.e. 1e-5 of an offset of
    0.1 rad. Measured: ZORO-1 x117, rel. 2e-7; R-R-R x29, rel. 1e-8."""
    exact = run("libcosim", arm, "ComputedTorque")
    wrong = run("libcosim", arm, "ComputedTorque", overrides={"controller.payload.mass": 0.25})
    growth = max_error(wrong) / max_error(exact)
    e_final = wrong["q_ref"][:, -1] - wrong["q"][:, -1]
    e_pred = static_offset(arm, wrong["q_ref"][:, -1], 0.5, 0.25, 400.0)
    rel = np.abs(e_final - e_pred).max() / np.abs(e_pred).max()
    print(f"{arm}: max|e| exact model {max_error(exact):.2e}, 50 % payload mismatch {max_error(wrong):.2e} rad "
          f"(x{growth:.0f}); final error {np.round(e_final, 5)} vs static offset {np.round(e_pred, 5)} (rel {rel:.1e})")
    assert growth > 10
    assert rel < 1e-5


@pytest.mark.parametrize("name,fmus,links", [("Zoro1_PID", {"QuinticTrajectory6", "PID6", "Zoro1"}, 30),
                                             ("Zoro1_ComputedTorque", {"QuinticTrajectory6", "ComputedTorqueZoro1", "Zoro1"}, 36),
                                             ("RRR_PID", {"QuinticTrajectory3", "PID3", "RRRArm"}, 15),
                                             ("RRR_ComputedTorque", {"QuinticTrajectory3", "ComputedTorqueRRR", "RRRArm"}, 18)])
def test_systems_are_valid_ssp(name, fmus, links):
    """Each system validates against the SSP 1.0 schema (fmpy.ssp's read_ssd), holds the
    three FMUs and one connection per joint signal: q_ref, qd_ref (and qdd_ref for computed
    torque) in, q and qd back, tau out."""
    from fmpy.ssp.ssd import read_ssd

    from control_systems import ssp_path

    ssd = read_ssd(ssp_path(name), validate=True)
    assert ssd.version == "1.0"
    assert {c.source.split("/")[-1][:-4] for c in ssd.system.elements} == fmus
    assert len(ssd.system.connections) == links
