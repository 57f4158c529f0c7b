"""Exact directional derivatives (fmi2GetDirectionalDerivative) and linearisation
(`robofmu linearize`, `robofmu.linearize`) against engines we did not write.

- ∂q̈/∂q, ∂q̈/∂q̇, ∂q̈/∂τ of generated FMUs (UR5 and Panda from example-robot-data's URDFs,
  ZORO-1 from its DH table examples/dh/zoro1.toml) through fmpy's FMU2Model at 1,000 random
  states each, against Pinocchio's `computeABADerivatives` (its analytical derivatives of ABA,
  Carpentier & Mansard, RSS 2018) on Pinocchio's own model: 1e-9 of each matrix's scale. The
  tree FMUs (ZORO-1, UR5, Panda) answer from their analytical Jacobian (the same RNEA derivatives
  through M⁻¹, `KinematicTree::aba_derivatives`), the shipped arms by forward-mode dual numbers
  through the ABA they integrate; both sides are exact up to double rounding along different
  recursions (measured: 7.2e-12 ZORO-1, 8.5e-15 UR5, 2.9e-13 Panda). Joint friction is set to 0
  through the FMU's parameters (Pinocchio's ABA has none).
- The tree FMUs again with friction and armature on: Pinocchio with the same `model.armature`
  at τ − friction(q̇), and the chain rule ∂q̈/∂q̇ −= M⁻¹ diag(friction'(q̇)) (measured: 3.1e-13,
  1.3e-13, 1.9e-13; 1e-9).
- Every output's derivatives (q, qd, qdd, energies, powers, frame positions and quaternions) with
  respect to every state and input against central differences of the FMU itself, step
  h = 1e-6·max(1, |x|): truncation O(h²) and rounding O(ε|y|/h) give 1e-6 of the column's
  scale plus 4ε|y|/h; in CS (FMU2Slave) the same call gives the same numbers as in ME.
- LQR on ZORO-1's linearisation about a non-trivial pose, with the gravity torque at that pose
  (read from the FMU's own B and f at τ = 0) as feed-forward: the closed loop (the FMU in fmpy's
  FMU2Slave, the controller in Python at 1 ms, zero-order hold) brings a 0.02 rad perturbation
  of every joint back by a factor 1,000 within 1.5 s (measured: 27,000) and follows the
  discrete linear model's prediction to 2 % of the perturbation (measured: 0.4 %; the
  neglected terms are second order in it).
- dist/GoughStewart and dist/Quattro (the parallel robots, through fmpy's FMU2Model): the whole
  Jacobian of (der(x), y) with respect to (x, u) against central differences of the FMU, the
  same step and tolerance, at home and at 3 moving states off home.
- dist/MobileFlex2 and dist/MobileFlex3 (the flexible mobile manipulators, ME and CS): the
  whole Jacobian against central differences of the FMU at 4 states, 1e-6 of each unknown's
  scale; CS = ME bit for bit. `robofmu linearize` on MobileFlex2 at rest without gravity and
  damping: A's oscillating eigenvalues are the bending modes' coupled frequencies.
- dist/PID6 (CS and ME): the PID law's derivatives in closed form on each branch of the
  saturation (unsaturated: the gains; saturated: zero, and the anti-windup's -1/T_t), 1e-12.
- The command line: `robofmu linearize` writes the JSON (names, A, B, C, D); an unknown
  variable, a non-numeric value, a missing file, an FMU without derivatives: a message naming
  it, exit status 2, no file.
"""
import json
import os
import subprocess
import sys

import fmpy
import numpy as np
import pinocchio as pin
import pytest
from scipy.linalg import expm, solve_continuous_are

from conftest import ROOT, fmu_path
from test_urdf_robots import ROBOTS_DIR, TOOL, URDFS, ours_and_pin_configs, pin_model, run_tool
from test_zoro1_pinocchio import pinocchio_model

sys.path.insert(0, str(ROOT / "python"))
import robofmu.linearize as lz  # noqa: E402 - this repository's package, as test_view does

# `robofmu linearize` runs `python -m robofmu.linearize`: this repository's package too.
TOOL_ENV = {**os.environ, "PYTHONPATH": str(ROOT / "python")}

SAMPLES = 1000
REL = 1e-9
V_EPS = 1e-3  # the FMU's Coulomb regularisation velocity


@pytest.fixture(scope="module")
def fmus(tmp_path_factory):
    """name -> (fmu path, Pinocchio model) for the generated robots."""
    d = tmp_path_factory.mktemp("lin_fmus")
    out = {}
    for name in ("ur5", "panda"):
        urdf = ROBOTS_DIR / URDFS[name][0]
        fmu = d / f"{name}.fmu"
        run_tool("urdf", urdf, "-o", fmu, "--name", name)
        out[name] = (fmu, pin_model(urdf, "fixed"))
    zoro = d / "Zoro1DH.fmu"
    run_tool("dh", ROOT / "examples/dh/zoro1.toml", "-o", zoro)
    md = fmpy.read_model_description(fmu_path("Zoro1"))
    params = {v.name: float(v.start) for v in md.modelVariables
              if v.causality == "parameter" and v.type == "Real"}
    model = pinocchio_model(params)
    model.lowerPositionLimit = -np.pi * np.ones(model.nq)
    model.upperPositionLimit = np.pi * np.ones(model.nq)
    out["zoro1"] = (zoro, model)
    # The shipped serial arms (DH chain engine, not the tree engine): the same Pinocchio model
    # of ZORO-1; RRRArm's from its standard DH table.
    out["Zoro1.fmu"] = (fmu_path("Zoro1"), model)
    rrr = fmpy.read_model_description(fmu_path("RRRArm"))
    rrr_params = {v.name: float(v.start) for v in rrr.modelVariables
                  if v.causality == "parameter" and v.type == "Real"}
    # The test runs the FMU frictionless (`frictionless`), so the reference is too.
    rrr_params.update(frictionless(fmu_path("RRRArm")))
    out["RRRArm.fmu"] = (fmu_path("RRRArm"), rrr_pinocchio_model(rrr_params))
    return out


def dh_standard(theta, d, a, alpha):
    """Standard DH: Rot_z(theta) Trans_z(d) Trans_x(a) Rot_x(alpha), as a Pinocchio SE3."""
    return (pin.SE3(pin.utils.rotate("z", theta), np.array([0.0, 0.0, d]))
            * pin.SE3(pin.utils.rotate("x", alpha), np.array([a, 0.0, 0.0])))


def rrr_pinocchio_model(p):
    """RRRArm (doc/models.md §1) in Pinocchio from its FMU parameters, written from the DH
    table, not from the Rust chain: standard DH rows (theta_offset, d, a, alpha) =
    (0, L1, 0, -π/2), (-π/2, L2, 0, -π/2), (0, L3, 0, 0), tool Trans_x(L4); joint i turns
    about z of frame i - 1, so Pinocchio's joint i frame is DH frame i - 1 and the next joint
    is placed at that joint's DH transform; point masses m1, m2, m3 at the origins of frames
    1, 2, 3, m4 + payload at the tool, all carried by the joint that moves their frame."""
    for i in range(1, 4):
        for f in ("viscous", "coulomb"):
            assert p[f"joint[{i}].{f}"] == 0.0, "Pinocchio's ABA has no joint friction"
    L = [p[f"L[{k}]"] for k in range(1, 5)]
    m = [p[f"m[{k}]"] for k in range(1, 5)]
    rows = [(0.0, L[0], 0.0, -np.pi / 2), (-np.pi / 2, L[1], 0.0, -np.pi / 2),
            (0.0, L[2], 0.0, 0.0)]
    model = pin.Model()
    parent, placement = 0, pin.SE3.Identity()
    for i, row in enumerate(rows):
        jid = model.addJoint(parent, pin.JointModelRZ(), placement, f"joint{i + 1}")
        frame = dh_standard(*row)
        model.appendBodyToJoint(jid, pin.Inertia(m[i], frame.translation, np.zeros((3, 3))),
                                pin.SE3.Identity())
        parent, placement = jid, frame
    tool = placement * dh_standard(0.0, 0.0, L[3], 0.0)
    model.appendBodyToJoint(parent, pin.Inertia(m[3] + p["payload.mass"], tool.translation,
                                                np.zeros((3, 3))), pin.SE3.Identity())
    model.gravity = pin.Motion(np.array([0.0, 0.0, -p["g"]]), np.zeros(3))
    model.armature = np.array([p[f"joint[{i}].armature"] for i in range(1, 4)])
    model.lowerPositionLimit = -np.pi * np.ones(model.nq)
    model.upperPositionLimit = np.pi * np.ones(model.nq)
    return model


def frictionless(fmu):
    md = fmpy.read_model_description(str(fmu))
    return {v.name: 0.0 for v in md.modelVariables
            if v.name.endswith(".viscous") or v.name.endswith(".coulomb")}


def named(me, prefix, vars_):
    return [v for v in vars_ if v.name.startswith(prefix)]


def initialised_slave(fmu, values):
    """A Co-Simulation instance (fmpy's FMU2Slave) initialised with `values`, at tolerance
    1e-10; and the value references by name."""
    md = fmpy.read_model_description(str(fmu))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    s = fmpy.fmi2.FMU2Slave(guid=md.guid, unzipDirectory=fmpy.extract(str(fmu)),
                            modelIdentifier=md.coSimulation.modelIdentifier, instanceName="cs")
    s.instantiate()
    s.setupExperiment(tolerance=1e-10, startTime=0.0)
    s.enterInitializationMode()
    s.setReal([vr[k] for k in values], [float(v) for v in values.values()])
    s.exitInitializationMode()
    return s, vr


def rel_err(a, b):
    return np.max(np.abs(a - b)) / max(1.0, np.max(np.abs(b)))


@pytest.mark.parametrize("name", ["zoro1", "ur5", "panda", "Zoro1.fmu", "RRRArm.fmu"])
def test_acceleration_jacobians_match_pinocchio_aba_derivatives(fmus, name):
    fmu, model = fmus[name]
    data = model.createData()
    me = lz.ModelExchange(fmu, frictionless(fmu))
    try:
        q_states, qd_states = named(me, "state.q[", me.states), named(me, "state.qd[", me.states)
        qdd = named(me, "der(state.qd[", me.derivatives)
        n = len(q_states)
        assert n == model.nv and len(qd_states) == n and len(me.inputs) == n
        x = me.state()
        rng = np.random.default_rng(13)
        worst = {"dq": 0.0, "dv": 0.0, "dtau": 0.0}
        for _ in range(SAMPLES):
            q, qp = ours_and_pin_configs(model, rng, "fixed", n)
            v, tau = rng.uniform(-2, 2, n), rng.uniform(-5, 5, n)
            x[:n], x[n:2 * n] = q, v
            me.set_states(x)
            me.set_inputs(tau)
            jac = me.jacobian(qdd, q_states + qd_states + me.inputs)
            ddq_dq, ddq_dv, ddq_dtau = pin.computeABADerivatives(model, data, qp, v, tau)
            ddq_dtau = np.triu(ddq_dtau) + np.triu(ddq_dtau, 1).T
            for k, ref, ours in (("dq", ddq_dq, jac[:, :n]), ("dv", ddq_dv, jac[:, n:2 * n]),
                                 ("dtau", ddq_dtau, jac[:, 2 * n:])):
                worst[k] = max(worst[k], rel_err(ours, ref))
    finally:
        me.close()
    print(f"{name}: ∂q̈/∂(q, q̇, τ) vs Pinocchio computeABADerivatives at {SAMPLES} states, "
          "worst relative error " + ", ".join(f"{k} {e:.1e}" for k, e in worst.items()))
    for k, e in worst.items():
        assert e < REL, f"{name} {k}: {e:.2e}"


@pytest.mark.parametrize("name", ["zoro1", "ur5", "panda"])
def test_tree_jacobians_with_friction_and_armature_match_pinocchio(fmus, name):
    """The tree FMUs answer from their analytical Jacobian (Carpentier & Mansard's RNEA
    derivatives and M⁻¹, cached per point) with friction and armature on: against Pinocchio's
    computeABADerivatives with the same armature (model.armature) at τ − friction(q̇), and the
    chain rule for the friction, ∂q̈/∂q̇ = ∂ABA/∂q̇ − M⁻¹ diag(friction'(q̇)), at 1,000 random
    states (a fifth of the rates inside the Coulomb regularisation), 1e-9 of each matrix's
    scale as above."""
    fmu, model0 = fmus[name]
    model = model0.copy()
    n = model.nv
    viscous, coulomb = 0.1 * np.arange(1, n + 1), 0.3 * np.ones(n)
    armature = 0.01 * np.arange(1, n + 1)
    model.armature = armature
    data = model.createData()
    values = {}
    for i in range(n):
        values[f"joint[{i + 1}].viscous"] = viscous[i]
        values[f"joint[{i + 1}].coulomb"] = coulomb[i]
        values[f"joint[{i + 1}].armature"] = armature[i]
    me = lz.ModelExchange(fmu, values)
    try:
        q_states, qd_states = named(me, "state.q[", me.states), named(me, "state.qd[", me.states)
        qdd = named(me, "der(state.qd[", me.derivatives)
        assert len(q_states) == n and len(qd_states) == n and len(me.inputs) == n
        x = me.state()
        rng = np.random.default_rng(17)
        worst = {"dq": 0.0, "dv": 0.0, "dtau": 0.0}
        for k in range(SAMPLES):
            q, qp = ours_and_pin_configs(model, rng, "fixed", n)
            v, tau = rng.uniform(-2, 2, n), rng.uniform(-5, 5, n)
            if k % 5 == 0:
                v = rng.uniform(-3 * V_EPS, 3 * V_EPS, n)
            x[:n], x[n:2 * n] = q, v
            me.set_states(x)
            me.set_inputs(tau)
            jac = me.jacobian(qdd, q_states + qd_states + me.inputs)
            z = np.clip(v / V_EPS, -20, 20)
            friction = viscous * v + coulomb * np.tanh(z)
            dfriction = viscous + np.where(np.abs(v / V_EPS) <= 20,
                                           coulomb / V_EPS * (1 - np.tanh(z) ** 2), 0.0)
            ddq_dq, ddq_dv, minv = pin.computeABADerivatives(model, data, qp, v, tau - friction)
            minv = np.triu(minv) + np.triu(minv, 1).T
            ddq_dv = ddq_dv - minv * dfriction[None, :]
            for key, ref, ours in (("dq", ddq_dq, jac[:, :n]), ("dv", ddq_dv, jac[:, n:2 * n]),
                                   ("dtau", minv, jac[:, 2 * n:])):
                worst[key] = max(worst[key], rel_err(ours, ref))
    finally:
        me.close()
    print(f"{name} (friction, armature on): ∂q̈/∂(q, q̇, τ) vs Pinocchio at {SAMPLES} states, "
          "worst relative error " + ", ".join(f"{k} {e:.1e}" for k, e in worst.items()))
    for key, e in worst.items():
        assert e < REL, f"{name} {key}: {e:.2e}"


@pytest.mark.parametrize("name", ["zoro1", "ur5", "Zoro1.fmu", "RRRArm.fmu"])
def test_output_jacobians_match_central_differences_of_the_fmu(fmus, name):
    fmu, _ = fmus[name]
    # Friction on (viscous and regularised Coulomb), so that its derivatives count too.
    md = fmpy.read_model_description(str(fmu))
    friction = {v.name: 0.3 for v in md.modelVariables
                if v.name.endswith(".viscous") or v.name.endswith(".coulomb")}
    me = lz.ModelExchange(fmu, friction)
    try:
        unknowns = me.derivatives + me.outputs
        knowns = me.states + me.inputs
        rng = np.random.default_rng(5)
        n = len(me.inputs)
        worst = 0.0
        for _ in range(5):
            x = me.state()
            x[:2 * n] = np.concatenate([rng.uniform(-2, 2, n), rng.uniform(-1, 1, n)])
            u = rng.uniform(-5, 5, n)
            me.set_states(x)
            me.set_inputs(u)
            jac = me.jacobian(unknowns, knowns)
            for j in range(len(knowns)):
                is_state = j < me.nx
                base = x[j] if is_state else u[j - me.nx]
                h = 1e-6 * max(1.0, abs(base))

                def at(d):
                    if is_state:
                        xp = x.copy()
                        xp[j] += d
                        me.set_states(xp)
                    else:
                        up = u.copy()
                        up[j - me.nx] += d
                        me.set_inputs(up)
                    return np.concatenate([me.state_derivative(), me.get(me.outputs)])

                plus, minus = at(h), at(-h)
                me.set_states(x)
                me.set_inputs(u)
                fd = (plus - minus) / (2 * h)
                col = jac[:, j]
                scale = max(1.0, np.max(np.abs(col)))
                rounding = 4 * np.finfo(float).eps * np.maximum(np.abs(plus), np.abs(minus)) / h
                excess = np.abs(col - fd) - (1e-6 * scale + rounding)
                worst = max(worst, np.max(np.abs(col - fd)) / scale)
                bad = np.argmax(excess)
                assert excess[bad] <= 0, (
                    f"{name}: d {unknowns[bad].name} / d {knowns[j].name} = {col[bad]}, "
                    f"central difference {fd[bad]}")
    finally:
        me.close()
    print(f"{name}: {len(unknowns)}×{len(knowns)} Jacobian of (der(x), y) vs central differences "
          f"at 5 states: worst {worst:.1e} of the column scale")


@pytest.mark.parametrize("name", ["GoughStewart", "Quattro"])
def test_parallel_robot_jacobians_match_central_differences_of_the_fmu(name):
    me = lz.ModelExchange(fmu_path(name))
    try:
        unknowns = me.derivatives + me.outputs
        knowns = me.states + me.inputs
        rng = np.random.default_rng(3)
        x0, hold = me.state(), me.get(me.inputs)
        worst = 0.0
        for sample in range(4):
            # Home at rest, then moved by up to 1 cm (Quattro: 0.05 rad of yaw), the twist
            # (the entries after the pose; Gough–Stewart: [p, quat, v, w], Quattro:
            # [p, theta, v, wz]) up to 0.1, the inputs 1 % off the holding forces (torques).
            x = x0.copy()
            if sample:
                x[:3] += rng.uniform(-0.01, 0.01, 3)
                if name == "Quattro":
                    x[3] += rng.uniform(-0.05, 0.05)
                    x[4:8] = rng.uniform(-0.1, 0.1, 4)
                else:
                    x[7:13] = rng.uniform(-0.1, 0.1, 6)
            u = hold * (1 + rng.uniform(-0.01, 0.01, len(hold)))
            me.set_states(x)
            me.set_inputs(u)
            jac = me.jacobian(unknowns, knowns)
            for j in range(len(knowns)):
                is_state = j < me.nx
                base = x[j] if is_state else u[j - me.nx]
                h = 1e-6 * max(1.0, abs(base))

                def at(d):
                    if is_state:
                        xp = x.copy()
                        xp[j] += d
                        me.set_states(xp)
                    else:
                        up = u.copy()
                        up[j - me.nx] += d
                        me.set_inputs(up)
                    return np.concatenate([me.state_derivative(), me.get(me.outputs)])

                plus, minus = at(h), at(-h)
                me.set_states(x)
                me.set_inputs(u)
                fd = (plus - minus) / (2 * h)
                col = jac[:, j]
                scale = max(1.0, np.max(np.abs(col)))
                rounding = 4 * np.finfo(float).eps * np.maximum(np.abs(plus), np.abs(minus)) / h
                excess = np.abs(col - fd) - (1e-6 * scale + rounding)
                worst = max(worst, np.max(np.abs(col - fd)) / scale)
                bad = np.argmax(excess)
                assert excess[bad] <= 0, (
                    f"{name}: d {unknowns[bad].name} / d {knowns[j].name} = {col[bad]}, "
                    f"central difference {fd[bad]}")
    finally:
        me.close()
    print(f"{name}: {len(unknowns)}×{len(knowns)} Jacobian of (der(x), y) vs central differences "
          f"at 4 states: worst {worst:.1e} of the column scale")


def flex_state_sizes(me):
    """Natural size of each MobileFlex state: modal amplitudes 1e-4 (m or rad, what their
    loads give), their rates 1e-2, everything else 1. Θ holds each link's joint angle
    followed by its modes, counted from the link's delta outputs."""
    theta = []
    i = 1
    while any(v.name.startswith(f"link[{i}].") for v in me.outputs):
        modes = sum(1 for v in me.outputs
                    if v.name.startswith(f"link[{i}].") and ".delta[" in v.name)
        theta += [1.0] + [1e-4] * modes
        i += 1
    sizes = []
    for v in me.states:
        name = v.name
        if name.startswith("state.theta["):
            sizes.append(theta[int(name[12:-1]) - 1])
        elif name.startswith("state.u[") and int(name[8:-1]) <= len(theta):
            sizes.append(1e-2 if theta[int(name[8:-1]) - 1] < 1 else 1.0)
        else:
            sizes.append(1.0)
    return np.array(sizes)


# A generic initial point: joints off home and moving, the platform driving and turning,
# every torque on.
FLEX_AT = {"q0[1]": 0.3, "q0[2]": -0.6, "qd0[1]": 0.4, "qd0[2]": -0.3, "base.v0": 0.2,
           "base.phid0": 0.15, "tau[1]": 0.5, "tau[2]": -1.0, "tauR": 0.3, "tauL": -0.2}


@pytest.mark.parametrize("name", ["MobileFlex2", "MobileFlex3"])
def test_flexible_manipulator_jacobians_match_central_differences_of_the_fmu(name):
    """The whole Jacobian of (der(x), y) of dist/MobileFlex2 and dist/MobileFlex3 (fmpy's
    FMU2Model) against central differences of the FMU at a moving initial point and 3 random
    states: step h = 1e-4 of each known's natural size (flex_state_sizes; 1 along the
    quasi-velocities, in which f and g are quadratic). Its truncation h²|f'''|/6 is ~1e-9 of
    the unknown's scale, its rounding κε/h ~2e-8 (κ ≈ 1e4, the amplification by the
    stiff-mode inertia matrix, tests/flex_jacobian.rs). Asserted: 1e-6 of the unknown's scale
    (its largest change under a change of one known by its natural size: a stiff row's
    rounding is that of its largest terms) plus the difference's rounding 4ε|y|/h; measured
    worst 2.7e-8 (MobileFlex2), 5.0e-8 (MobileFlex3). In Co-Simulation (FMU2Slave) the same
    calls at the same point give the same numbers bit for bit. (The quasi-static mode, a
    Boolean parameter ModelExchange cannot set, is checked in tests/flex_jacobian.rs.)"""
    fmu = fmu_path(name)
    at = FLEX_AT
    me = lz.ModelExchange(fmu, at)
    try:
        unknowns = me.derivatives + me.outputs
        knowns = me.states + me.inputs
        sizes = flex_state_sizes(me)
        # The step's unit: the size, except along the quasi-velocities (1): f and g are
        # quadratic in them (Korayem & Shafei, eqs. 54-56: I(Θ) does not depend on u), so a
        # central difference along them has no truncation error and a longer step only cuts
        # its rounding.
        rates = np.array([v.name.startswith("state.u[") for v in me.states])
        scales = np.concatenate([np.where(rates, 1.0, sizes), np.ones(len(me.inputs))])
        rng = np.random.default_rng(5)
        x0, u0 = me.state(), me.get(me.inputs)
        jac0 = me.jacobian(unknowns, knowns)
        worst = 0.0
        for sample in range(4):
            x, u = x0.copy(), u0.copy()
            if sample:
                x = x0 + sizes * rng.uniform(-1, 1, me.nx)
                u = rng.uniform(-2, 2, len(u0))
            me.set_states(x)
            me.set_inputs(u)
            jac = me.jacobian(unknowns, knowns)
            fd = np.empty_like(jac)
            rounding = np.empty_like(jac)
            for j in range(len(knowns)):
                is_state = j < me.nx
                h = 1e-4 * scales[j]

                def shifted(d):
                    if is_state:
                        xp = x.copy()
                        xp[j] += d
                        me.set_states(xp)
                    else:
                        up = u.copy()
                        up[j - me.nx] += d
                        me.set_inputs(up)
                    return np.concatenate([me.state_derivative(), me.get(me.outputs)])

                plus, minus = shifted(h), shifted(-h)
                me.set_states(x)
                me.set_inputs(u)
                fd[:, j] = (plus - minus) / (2 * h)
                rounding[:, j] = 4 * np.finfo(float).eps * np.maximum(np.abs(plus),
                                                                       np.abs(minus)) / h
            # Each unknown's scale: its largest change under a change of one known by its
            # natural size (the stiff rows' rounding is that of their largest terms).
            weight = np.concatenate([sizes, np.ones(len(me.inputs))])
            row = np.max(np.abs(jac) * weight, axis=1)[:, None]
            err = np.abs(jac - fd) * weight
            excess = err - (1e-6 * row + rounding * weight)
            worst = max(worst, np.max(np.where(row > 0, err / np.where(row > 0, row, 1), 0)))
            k, j = np.unravel_index(np.argmax(excess), excess.shape)
            assert excess[k, j] <= 0, (
                f"{name}: d {unknowns[k].name} / d {knowns[j].name} = {jac[k, j]}, "
                f"central difference {fd[k, j]}")
    finally:
        me.close()
    cs, vr = initialised_slave(fmu, at)
    try:
        for j, known in enumerate(knowns):
            col = np.array(cs.getDirectionalDerivative(
                [v.valueReference for v in unknowns], [known.valueReference], [1.0]))
            assert np.array_equal(col, jac0[:, j]), f"{name}: CS and ME differ on {known.name}"
    finally:
        cs.terminate()
        cs.freeInstance()
    print(f"{name}: {len(unknowns)}×{len(knowns)} Jacobian of (der(x), y) vs central differences "
          f"at 4 states: worst {worst:.1e} of the unknown's scale; CS = ME bit for bit")


def test_cosimulation_gives_the_same_directional_derivatives(fmus):
    fmu, _ = fmus["ur5"]
    at = {"q0[2]": -0.7, "qd0[3]": 0.4, "tau[1]": 1.5}
    lin = lz.linearize(fmu, at)
    cs, vr = initialised_slave(fmu, at)
    unknown = [vr[f"der({s})"] for s in lin["states"]] + [vr[o] for o in lin["outputs"]]
    for j, known in enumerate(lin["states"] + lin["inputs"]):
        col = np.array(cs.getDirectionalDerivative(unknown, [vr[known]], [1.0]))
        ref = np.concatenate([lin["A"], lin["C"]])[:, j] if j < len(lin["states"]) else \
            np.concatenate([lin["B"], lin["D"]])[:, j - len(lin["states"])]
        assert np.array_equal(col, ref), known
    cs.terminate()
    cs.freeInstance()


def test_lqr_on_the_linearisation_brings_a_perturbation_back(fmus):
    fmu, _ = fmus["zoro1"]
    n, h = 6, 1e-3
    pose = np.array([0.4, -0.6, 0.5, 0.3, -0.8, 0.2])
    at = {f"q0[{i + 1}]": pose[i] for i in range(n)}
    # The gravity torque at the pose: q̈ is affine in τ, q̈(τ) = q̈(0) + B τ at rest, so the
    # torque that holds the pose is -B⁻¹ q̈(0), from the FMU's own linearisation.
    lin0 = lz.linearize(fmu, at)
    qdd = slice(n, 2 * n)
    tau_g = -np.linalg.solve(lin0["B"][qdd], lin0["dx0"][qdd])
    at.update({f"tau[{i + 1}]": tau_g[i] for i in range(n)})
    lin = lz.linearize(fmu, at)
    assert np.max(np.abs(lin["dx0"][:2 * n])) < 1e-10, "the pose is an equilibrium"
    # The mechanical states [q, qd]; the energy integrals do not act back on them.
    A, B = lin["A"][:2 * n, :2 * n], lin["B"][:2 * n]
    # Weights on the joint errors and on the accelerations the torques cause (R = Bᵀ B in
    # the q̈ rows), so that every joint, heavy or light, gets about the loop of a double
    # integrator with q̈ = -100 e - 14 ė: 10 rad/s, damping 0.7.
    Q = np.diag([1e4] * n + [1.0] * n)
    R = B[n:].T @ B[n:]
    P = solve_continuous_are(A, B, Q, R)
    K = np.linalg.solve(R, B.T @ P)
    poles = np.linalg.eigvals(A - B @ K)
    assert np.all(poles.real < 0)
    assert np.max(np.abs(poles)) * h < 0.2, "the 1 ms sampling is fast against the loop"
    # Zero-order-hold discretisation of the linear model: the prediction the FMU must follow.
    M = expm(np.block([[A, B], [np.zeros((n, 2 * n + n))]]) * h)
    Ad, Bd = M[:2 * n, :2 * n], M[:2 * n, 2 * n:]

    delta = 0.02 * np.array([1, -1, 1, -1, 1, -1])
    s, vr = initialised_slave(fmu, {f"q0[{i + 1}]": pose[i] + delta[i] for i in range(n)})
    y_vr = [vr[f"q[{i + 1}]"] for i in range(n)] + [vr[f"qd[{i + 1}]"] for i in range(n)]
    tau_vr = [vr[f"tau[{i + 1}]"] for i in range(n)]
    x_star = np.concatenate([pose, np.zeros(n)])
    e_lin = np.concatenate([delta, np.zeros(n)])
    steps = 1500
    worst = 0.0
    for k in range(steps):
        e = np.array(s.getReal(y_vr)) - x_star
        worst = max(worst, np.max(np.abs(e[:n] - e_lin[:n])))
        u = -K @ e
        s.setReal(tau_vr, list(tau_g + u))
        s.doStep(k * h, h)
        e_lin = Ad @ e_lin - Bd @ (K @ e_lin)
    e_end = np.array(s.getReal(y_vr)) - x_star
    s.terminate()
    s.freeInstance()
    shrink = np.max(np.abs(delta)) / np.max(np.abs(e_end[:n]))
    print(f"LQR on ZORO-1 at {pose.tolist()}: poles |λ| ≤ {np.max(np.abs(poles)):.1f} rad/s; "
          f"the 0.02 rad perturbation shrinks by {shrink:.0f}× in {steps * h} s; the FMU follows "
          f"the linear prediction to {worst:.2e} rad ({worst / 0.02:.1%} of the perturbation)")
    assert shrink > 1000
    assert worst < 0.02 * 0.02


def test_the_command_line_writes_the_linearisation_and_refuses_bad_input(fmus, tmp_path):
    fmu, _ = fmus["ur5"]
    out = tmp_path / "lin.json"
    r = subprocess.run([str(TOOL), "linearize", str(fmu), "--at", "q0[2]=-0.7,tau[1]=1.5",
                        "-o", str(out)], capture_output=True, text=True, env=TOOL_ENV)
    assert r.returncode == 0, r.stderr
    doc = json.loads(out.read_text())
    ref = lz.linearize(fmu, {"q0[2]": -0.7, "tau[1]": 1.5})
    assert doc["states"] == ref["states"] and doc["inputs"] == ref["inputs"]
    assert doc["outputs"] == ref["outputs"]
    for k in "ABCD":
        assert np.array_equal(np.array(doc[k]), ref[k]), k
    assert doc["states"][:2] == ["state.q[1]", "state.q[2]"] and doc["inputs"][0] == "tau[1]"
    bad = [
        ([str(fmu), "--at", "q0[9]=1"], "no variable 'q0[9]'"),
        ([str(fmu), "--at", "q0[2]=abc"], "q0[2]: 'abc' is not a number"),
        ([str(fmu), "--at", "q[2]=1"], "'q[2]' has causality output"),
        ([str(fmu), "--at", "q0[2]"], "is not NAME=VALUE"),
        ([str(tmp_path / "missing.fmu")], "missing.fmu: no such file"),
        # A trajectory has no input to differentiate with respect to.
        ([fmu_path("QuinticTrajectory3")], "providesDirectionalDerivative=false"),
    ]
    for args, message in bad:
        target = tmp_path / "bad.json"
        r = subprocess.run([str(TOOL), "linearize", *args, "-o", str(target)],
                           capture_output=True, text=True, env=TOOL_ENV)
        assert r.returncode == 2, (args, r.stderr)
        assert message in r.stderr, (message, r.stderr)
        assert not target.exists() and not list(tmp_path.glob("bad.json*"))


def test_pid_fmu_of_dist_has_the_law_s_derivatives_on_each_branch():
    """dist/PID6 in CS (FMU2Slave) and through `linearize` in ME: tau = sat(kp e + kd ė + I +
    tau_ff), dI/dt = ki e + (sat(v) - v)/T_t. Unsaturated joints: ∂tau/∂(q_ref, qd_ref, q, qd,
    tau_ff, I) = (kp, kd, -kp, -kd, 1, 1), ∂(dI/dt)/∂q_ref = ki; a joint started beyond its
    limit (tau0 = 1e4): the saturated branch, ∂tau/∂· = 0 and ∂(dI/dt)/∂I = -1/T_t. Exact
    (the law is linear on each branch): equality to rounding, 1e-12."""
    fmu = fmu_path("PID6")
    at = {"tau0[2]": 1e4}
    lin = lz.linearize(fmu, at)
    md = fmpy.read_model_description(fmu)
    start = {v.name: float(v.start) for v in md.modelVariables if v.start is not None}
    s, vr = initialised_slave(fmu, at)
    col = {k: i for i, k in enumerate(lin["inputs"])}
    row = {k: i for i, k in enumerate(lin["outputs"])}
    for j in (1, 2):
        kp, kd, ki, tt = (start[f"{g}[{j}]"] for g in ("kp", "kd", "ki", "tracking_time"))
        saturated = j == 2
        expect = {"q_ref": kp, "qd_ref": kd, "q": -kp, "qd": -kd, "tau_ff": 1.0}
        for name, d in expect.items():
            got = lin["D"][row[f"tau[{j}]"], col[f"{name}[{j}]"]]
            cs = s.getDirectionalDerivative([vr[f"tau[{j}]"]], [vr[f"{name}[{j}]"]], [1.0])[0]
            want = 0.0 if saturated else d
            assert abs(got - want) <= 1e-12 * max(1.0, abs(d)) and cs == got, (j, name, got)
        i = lin["states"].index(f"state.integral[{j}]")
        assert lin["C"][row[f"tau[{j}]"], i] == (0.0 if saturated else 1.0)
        assert abs(lin["A"][i, i] - (-1.0 / tt if saturated else 0.0)) <= 1e-12 / tt
        d_rate = lin["B"][i, col[f"q_ref[{j}]"]]
        want = ki - (kp / tt if saturated else 0.0)
        assert abs(d_rate - want) <= 1e-12 * max(1.0, abs(want)), (j, d_rate, want)
    s.terminate()
    s.freeInstance()


def test_mobile_flex2_linearisation_rings_at_its_coupled_bending_frequencies(tmp_path):
    """`robofmu linearize` on dist/MobileFlex2 at rest without gravity (g = 0) and damping
    (γ = K_v = 0), joints and platform free (zero torques). There Re = Q - bias vanishes, so
    the quasi-accelerations linearise to -I(Θ)⁻¹ K Θ (Korayem & Shafei, eqs. 40-41, 54): A's
    eigenvalues are 0 (the rigid motions, the pose, the wheels, the energies) and ±iω of the
    two coupled bending modes, with ω² the eigenvalues of K v = ω² I v. Their ω/2π against the
    frequencies the model reports for this configuration: the first coupled frequency
    `robofmu flex "by=1,1"` prints (135.94 Hz, two decimals) to 0.01 Hz, the second the FMU
    documentation's table gives (266 Hz, rounded) to 0.5 Hz; the oscillating pairs undamped
    to 1e-9 of ω (the Jacobian is exact; the rest is the eigen solver's rounding)."""
    out = tmp_path / "lin.json"
    at = "g=0,link[1].gamma=0,link[2].gamma=0,link[1].kv=0,link[2].kv=0"
    r = subprocess.run([str(TOOL), "linearize", str(fmu_path("MobileFlex2")), "--at", at,
                        "-o", str(out)], capture_output=True, text=True, env=TOOL_ENV)
    assert r.returncode == 0, r.stderr
    lin = json.loads(out.read_text())
    eig = np.linalg.eigvals(np.array(lin["A"]))
    scale = np.max(np.abs(eig))
    oscillating = eig[np.abs(eig.imag) > 1e-6 * scale]
    rigid = eig[np.abs(eig.imag) <= 1e-6 * scale]
    assert len(oscillating) == 4, eig
    assert np.max(np.abs(rigid)) <= 1e-6 * scale, rigid
    assert np.max(np.abs(oscillating.real) / np.abs(oscillating.imag)) <= 1e-9, oscillating
    freqs = np.sort(np.abs(oscillating.imag[oscillating.imag > 0])) / (2 * np.pi)
    print(f"MobileFlex2 linearised at rest (g = 0, no damping): bending modes at "
          f"{freqs[0]:.4f} Hz and {freqs[1]:.4f} Hz")
    assert abs(freqs[0] - 135.94) <= 0.01, freqs
    assert abs(freqs[1] - 266.0) <= 0.5, freqs
