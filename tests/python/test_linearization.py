"""Exact directional derivatives (fmi2GetDirectionalDerivative) and linearisation
(`robofmu linearize`, `robofmu.linearize`) against engines we did not write.

- ∂q̈/∂q, ∂q̈/∂q̇, ∂q̈/∂τ of generated FMUs (UR5 and Panda from example-robot-data's URDFs,
  ZORO-1 from its DH table examples/dh/zoro1.toml) through fmpy's FMU2Model at 1,000 random
  states each, against Pinocchio's `computeABADerivatives` (its analytical derivatives of ABA,
  Carpentier & Mansard, RSS 2018) on Pinocchio's own model: 1e-9 of each matrix's scale. Ours are
  forward-mode dual numbers through the same ABA the FMU integrates, so both sides are exact up
  to double rounding along different recursions (measured: 3.7e-12 ZORO-1, 4.3e-15 UR5,
  1.5e-13 Panda). Joint friction is set to 0
  through the FMU's parameters (Pinocchio's ABA has none).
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
        ([fmu_path("SensorCTGoughStewart")], "providesDirectionalDerivative=false"),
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
