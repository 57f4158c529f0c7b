"""fmi2GetDirectionalDerivative of the stateless serial-arm FMUs (InverseDynamicsRRR/Zoro1,
ComputedTorqueRRR/Zoro1): forward-mode AD through the same RNEA that gives their outputs.

- InverseDynamicsZoro1: the Jacobians d tau / d(q, qd, qdd) against Pinocchio's
  computeRNEADerivatives on the same model (built from the FMU's parameters as in
  test_zoro1_pinocchio.py). Pinocchio's RNEA has no joint friction and is given no armature
  here: the FMU runs with viscous friction and armature on, and their exact contributions,
  diag(viscous) to d tau / d qd and diag(armature) to d tau / d qdd, are added to
  Pinocchio's. Both sides are exact derivatives evaluated in double precision along different
  recursions: they agree to rounding, 1e-9 of the Jacobian's largest entry is far above it.
- ComputedTorqueRRR/Zoro1: every column against central differences of the FMU's own outputs.
- All four: the ModelStructure. Every Jacobian entry outside an output's declared
  dependencies is exactly 0 at every sampled state, and every declared one is nonzero at
  some sampled state.
"""
import numpy as np
import pytest

from conftest import Slave
from test_zoro1_pinocchio import pinocchio_model

import pinocchio as pin

N = 6
REL = 1e-9
STATES = 200
# ZORO-1's link 6 is symmetric about its axis at the defaults (centre of mass on it, payload
# at the flange): no torque depends on q[6] and g_6 = 0. Off its axis, they do; the
# declaration holds for any parameters, so the nonzero half of the sparsity check runs here.
OFF_AXIS = {"link[6].com[1]": 0.02, "link[6].com[2]": -0.01}


def inputs(s):
    return [v for v in s.md.modelVariables if v.causality == "input"]


def outputs(s):
    return [v for v in s.md.modelVariables if v.causality == "output"]


def jacobian(s, unknown, known):
    """Column by column through fmi2GetDirectionalDerivative (seed 1 on one known)."""
    cols = [s.fmu.getDirectionalDerivative(unknown, [k], [1.0]) for k in known]
    return np.array(cols).T


def params_of(s):
    return {v.name: float(v.start) for v in s.md.modelVariables
            if v.causality == "parameter" and v.type == "Real"}


def test_inverse_dynamics_zoro1_derivatives_match_pinocchio_rnea_derivatives():
    """d tau / dq, d tau / dqd, d tau / dqdd at 200 random states to 1e-9 of each
    Jacobian's largest entry, with viscous friction and armature on (accounted for)."""
    viscous = [0.3, 0.25, 0.2, 0.1, 0.05, 0.02]
    armature = [0.05, 0.04, 0.03, 0.01, 0.005, 0.002]
    setting = {**{f"joint[{i + 1}].viscous": viscous[i] for i in range(N)},
               **{f"joint[{i + 1}].armature": armature[i] for i in range(N)}}
    s = Slave("InverseDynamicsZoro1", "id").init(setting)
    p = params_of(s)
    p.update({f"joint[{i + 1}].{k}": 0.0 for i in range(N) for k in ("viscous", "armature")})
    model = pinocchio_model(p)
    model.armature = np.zeros(N)
    data = model.createData()
    vr = s.vr
    q_vr = [vr[f"q[{i}]"] for i in range(1, N + 1)]
    qd_vr = [vr[f"qd[{i}]"] for i in range(1, N + 1)]
    qdd_vr = [vr[f"qdd[{i}]"] for i in range(1, N + 1)]
    tau_vr = [vr[f"tau[{i}]"] for i in range(1, N + 1)]
    rng = np.random.default_rng(13)
    worst = {"q": 0.0, "qd": 0.0, "qdd": 0.0}
    try:
        for _ in range(STATES):
            q, qd, qdd = rng.uniform(-np.pi, np.pi, N), rng.uniform(-3, 3, N), rng.uniform(-5, 5, N)
            s.fmu.setReal(q_vr + qd_vr + qdd_vr, list(np.concatenate([q, qd, qdd])))
            dq, dv, da = pin.computeRNEADerivatives(model, data, q, qd, qdd)
            want = {"q": np.array(dq), "qd": np.array(dv) + np.diag(viscous),
                    "qdd": np.array(da) + np.diag(armature)}
            # Pinocchio fills the upper triangle of d tau / d qdd = M(q) only.
            want["qdd"] = np.triu(want["qdd"]) + np.triu(want["qdd"], 1).T
            for name, known in (("q", q_vr), ("qd", qd_vr), ("qdd", qdd_vr)):
                got = jacobian(s, tau_vr, known)
                err = np.abs(got - want[name]).max() / np.abs(want[name]).max()
                worst[name] = max(worst[name], err)
    finally:
        s.free()
    print("InverseDynamicsZoro1 vs Pinocchio, worst relative error:",
          ", ".join(f"d tau/d {k}: {v:.1e}" for k, v in worst.items()))
    assert max(worst.values()) < REL, worst


@pytest.mark.parametrize("fmu,n", [("ComputedTorqueRRR", 3), ("ComputedTorqueZoro1", 6)])
def test_computed_torque_derivatives_match_central_differences(fmu, n):
    """Every column of d(tau, e) / d(q_ref, qd_ref, qdd_ref, q, qd) at 50 random states
    equals the central difference of the FMU's outputs, step h = 1e-6 max(|u_j|, 1), to
    1e-7 of the column's scale (at least 1) plus the difference's rounding 4 eps |y| / h
    (the truncation h^2 |y'''| / 6 of sines and cosines of O(1) angles is ~1e-12 |y|).
    The torque limits stay on: a clamped torque has derivative 0 on both sides, and both
    branches occur among the states (counted)."""
    s = Slave(fmu, "ct").init()
    ins, outs = inputs(s), outputs(s)
    in_vr = [v.valueReference for v in ins]
    out_vr = [v.valueReference for v in outs]
    tau_max = np.array([float(v.start) for v in s.md.modelVariables if v.name.startswith("tau_max[")])
    rng = np.random.default_rng(3)
    clamped = free = 0
    worst = 0.0
    try:
        for _ in range(50):
            u = rng.uniform(-1.5, 1.5, len(ins))
            s.fmu.setReal(in_vr, list(u))
            y = np.array(s.fmu.getReal(out_vr))
            tau = y[:n]
            on_limit = np.isclose(np.abs(tau), tau_max, rtol=0, atol=1e-12)
            clamped += on_limit.sum()
            free += (~on_limit).sum()
            for j in range(len(ins)):
                col = np.array(s.fmu.getDirectionalDerivative(out_vr, [in_vr[j]], [1.0]))
                h = 1e-6 * max(abs(u[j]), 1.0)

                def at(d):
                    up = u.copy()
                    up[j] += d
                    s.fmu.setReal(in_vr, list(up))
                    return np.array(s.fmu.getReal(out_vr))

                plus, minus = at(h), at(-h)
                s.fmu.setReal(in_vr, list(u))
                fd = (plus - minus) / (2 * h)
                # A torque within h of its limit has a kink between the two samples.
                near = np.zeros(len(outs), bool)
                near[:n] = np.abs(np.abs(tau) - tau_max) < 1e-3
                rounding = 4 * np.finfo(float).eps * np.maximum(np.abs(plus), np.abs(minus)) / h
                scale = max(1.0, np.abs(col).max())
                bad = (np.abs(col - fd) > 1e-7 * scale + rounding) & ~near
                assert not bad.any(), (fmu, ins[j].name, [outs[k].name for k in np.flatnonzero(bad)],
                                       col[bad], fd[bad])
                worst = max(worst, (np.abs(col - fd)[~near] / scale).max())
    finally:
        s.free()
    print(f"{fmu}: worst |DD - central difference| / column scale = {worst:.1e}; "
          f"{clamped} torques on their limit, {free} inside")
    assert clamped > 0 and free > 0


@pytest.mark.parametrize("fmu,params", [
    ("InverseDynamicsRRR", {}), ("InverseDynamicsZoro1", {}), ("InverseDynamicsZoro1", OFF_AXIS),
    ("ComputedTorqueRRR", {}), ("ComputedTorqueZoro1", {}), ("ComputedTorqueZoro1", OFF_AXIS)])
def test_model_structure_is_the_jacobian_s_sparsity(fmu, params):
    """At 200 random inputs: outside the declared dependencies every entry is exactly 0;
    with `params` that give every dependency a chance (OFF_AXIS for ZORO-1), every declared
    one is nonzero somewhere (checked for the parameter sets where a dependency can exist;
    the defaults of ZORO-1 make d tau / d q[6] vanish, which the declaration allows)."""
    s = Slave(fmu, "ms").init(params)
    ins, outs = inputs(s), outputs(s)
    in_vr = [v.valueReference for v in ins]
    out_vr = [v.valueReference for v in outs]
    declared = np.zeros((len(outs), len(ins)), bool)
    deps = {u.variable.name: {d.name for d in (u.dependencies or [])} for u in s.md.outputs}
    for i, o in enumerate(outs):
        for j, v in enumerate(ins):
            declared[i, j] = v.name in deps[o.name]
    seen = np.zeros_like(declared)
    rng = np.random.default_rng(11)
    try:
        for _ in range(STATES):
            s.fmu.setReal(in_vr, list(rng.uniform(-3, 3, len(ins))))
            jac = jacobian(s, out_vr, in_vr)
            stray = (jac != 0) & ~declared
            assert not stray.any(), [(outs[i].name, ins[j].name, jac[i, j]) for i, j in zip(*np.nonzero(stray))]
            seen |= jac != 0
    finally:
        s.free()
    zoro_defaults = fmu.endswith("Zoro1") and not params
    if not zoro_defaults:
        never = declared & ~seen
        assert not never.any(), [(outs[i].name, ins[j].name) for i, j in zip(*np.nonzero(never))]
    print(f"{fmu} {params}: {declared.sum()} declared dependencies, {seen.sum()} seen nonzero")


# ------------------------------------------------------------------ parallel robots

def columns_against_central_differences(s, u0, in_vr, out_vr, h_rel=1e-6, tol=1e-7):
    """Every column at inputs u0 against the central difference of the FMU's outputs, step
    h = h_rel max(|u_j|, 1), to tol of the column's scale (at least 1) plus the difference's
    rounding 4 eps |y| / h. Returns the worst deviation relative to the column scale."""
    s.fmu.setReal(in_vr, list(u0))
    worst = 0.0
    for j in range(len(in_vr)):
        col = np.array(s.fmu.getDirectionalDerivative(out_vr, [in_vr[j]], [1.0]))
        h = h_rel * max(abs(u0[j]), 1.0)

        def at(d):
            up = u0.copy()
            up[j] += d
            s.fmu.setReal(in_vr, list(up))
            return np.array(s.fmu.getReal(out_vr))

        plus, minus = at(h), at(-h)
        s.fmu.setReal(in_vr, list(u0))
        fd = (plus - minus) / (2 * h)
        rounding = 4 * np.finfo(float).eps * np.maximum(np.abs(plus), np.abs(minus)) / h
        scale = max(1.0, np.abs(col).max())
        bad = np.abs(col - fd) > tol * scale + rounding
        assert not bad.any(), (j, col[bad], fd[bad])
        worst = max(worst, (np.abs(col - fd) / scale).max())
    return worst


@pytest.mark.parametrize("fmu", ["InverseDynamicsGoughStewart", "InverseDynamicsQuattro",
                                 "ComputedTorqueGoughStewart", "ComputedTorqueQuattro",
                                 "SensorCTGoughStewart", "SensorCTQuattro"])
def test_parallel_controller_derivatives_match_central_differences(fmu):
    """The actuator forces (and, for computed torque, the error and the command u) at the
    start inputs, which are home with the reference on it (zero tracking error: the point
    where a closed loop is linearised, and where the rotation vector's derivative needs its
    limit), and at 20 states about it (inputs within +-0.02 of their start values, a
    quaternion off the unit sphere included): every column against central differences
    (see columns_against_central_differences; the forces are O(100) N, sines and cosines
    of O(1) angles and a 6x6 LU: truncation h^2 |y'''| / 6 ~ 1e-10 of the scale)."""
    s = Slave(fmu, "pc").init()
    ins, outs = inputs(s), outputs(s)
    in_vr = [v.valueReference for v in ins]
    out_vr = [v.valueReference for v in outs]
    start = np.array([float(v.start or 0.0) for v in ins])
    rng = np.random.default_rng(17)
    try:
        worst = columns_against_central_differences(s, start, in_vr, out_vr)
        for _ in range(20):
            u = start + rng.uniform(-0.02, 0.02, len(ins))
            worst = max(worst, columns_against_central_differences(s, u, in_vr, out_vr))
    finally:
        s.free()
    print(f"{fmu}: worst |DD - central difference| / column scale = {worst:.1e}")


@pytest.mark.parametrize("fmu", ["InverseDynamicsGoughStewart", "InverseDynamicsQuattro",
                                 "ComputedTorqueGoughStewart", "ComputedTorqueQuattro",
                                 "SensorCTGoughStewart", "SensorCTQuattro"])
def test_parallel_controller_model_structure_is_the_jacobian_s_sparsity(fmu):
    """At 100 states about home (inputs within +-0.02 of their start values): outside the
    declared dependencies every entry is exactly 0, every declared one is nonzero at some
    state (the error and the command u per Cartesian coordinate, the estimate of the pose
    from the leg lengths and directions only)."""
    s = Slave(fmu, "pms").init()
    ins, outs = inputs(s), outputs(s)
    in_vr = [v.valueReference for v in ins]
    out_vr = [v.valueReference for v in outs]
    start = np.array([float(v.start or 0.0) for v in ins])
    deps = {u.variable.name: {d.name for d in (u.dependencies or [])} for u in s.md.outputs}
    declared = np.array([[v.name in deps[o.name] for v in ins] for o in outs])
    seen = np.zeros_like(declared)
    rng = np.random.default_rng(23)
    try:
        for _ in range(100):
            s.fmu.setReal(in_vr, list(start + rng.uniform(-0.02, 0.02, len(ins))))
            jac = jacobian(s, out_vr, in_vr)
            stray = (jac != 0) & ~declared
            assert not stray.any(), [(outs[i].name, ins[j].name, jac[i, j]) for i, j in zip(*np.nonzero(stray))]
            seen |= jac != 0
    finally:
        s.free()
    never = declared & ~seen
    if fmu == "SensorCTQuattro":
        # Known over-declaration (left to do): the Quattro's estimator separates the
        # Cartesian components (position k from component k of the forearm directions, the
        # yaw from x and y), which the declaration, written for every robot at once, does not
        # express. Any other declared entry must be seen.
        over = [(outs[i].name, ins[j].name) for i, j in zip(*np.nonzero(never))]
        assert all(n.startswith("forearm[") for _, n in over), over
        never[:] = False
        print(f"{fmu}: {len(over)} declared entries are structurally 0 (forearm components)")
    assert not never.any(), [(outs[i].name, ins[j].name) for i, j in zip(*np.nonzero(never))]
    print(f"{fmu}: {declared.sum()} declared dependencies of {declared.size}, all seen nonzero")


def test_a_trajectory_without_inputs_declares_no_directional_derivative():
    """A trajectory's outputs follow from time and parameters alone: no input, no state,
    nothing to differentiate; providesDirectionalDerivative stays false and the call is
    refused."""
    s = Slave("QuinticTrajectory3", "traj").init()
    try:
        assert not s.md.coSimulation.providesDirectionalDerivative
        assert not [v for v in s.md.modelVariables if v.causality == "input"]
        from fmpy.fmi1 import FMICallException
        with pytest.raises(FMICallException):
            s.fmu.getDirectionalDerivative([s.vr["q_ref[1]"]], [], [])
    finally:
        s.free()
