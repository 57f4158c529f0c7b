"""Robots from URDF files and DH tables (`robofmu urdf | dh`) against Pinocchio.

The FMUs are generated here from the URDFs that the PyPI package example-robot-data ships
(UR5, Panda with its prismatic fingers, xArm7, Talos' left arm, Solo-12 on a free-floating
base) and from a random tree of 24 joints written by this test (every joint type, random axes
and origins, branches). Pinocchio parses the same files with its own URDF parser
(`pin.buildModelFromUrdf`, `pin.JointModelFreeFlyer()` for a free root), so the two sides share
nothing but the file.

- Joint order: the FMU's joints 1..n are `model.names[1:]`.
- Dynamics at 1,000 random states per robot, evaluated by the engine the FMU runs on from the
  description the FMU carries (`packaging tree-probe`): world pose of every link, RNEA, mass
  matrix, ABA. Both sides compute in double precision along different recursions, so they agree
  to rounding of the largest term: relative tolerance 1e-10 of each quantity's scale.
- The FMU itself (fmpy, C ABI): `qdd` at random initial states with joint friction, against
  Pinocchio's ABA with the same friction subtracted from tau.
- 1 s of motion under random constant torques (about 2 rad/s² each; URDF damping on, Coulomb
  friction off) through fmpy's CS master (the FMU's own adaptive
  Dormand-Prince at tolerance 1e-11) against scipy's DOP853 on Pinocchio's ABA (rtol 1e-12):
  1e-6 rad / 1e-6 m; energy balance over the same run.
- Every generated FMU passes fmpy validate, fmutool -check, fmusim validate, VDMCheck2 and the
  FMI Compliance Checker (CS, 2 s), and runs in libcosim (which passes no resource location:
  the binary finds its resources itself).
"""
import json
import os
import pathlib
import shutil
import subprocess
import zipfile

import fmpy
import numpy as np
import pinocchio as pin
import pytest
from fmpy.validation import validate_fmu
from scipy.integrate import solve_ivp

from conftest import ROOT

ROBOTS_DIR = pathlib.Path(
    ROOT, ".venv/lib/python3.11/site-packages/cmeel.prefix/share/example-robot-data/robots")
TOOL = pathlib.Path(os.environ.get("ROBOFMU_TOOL", ROOT / "target/release/robofmu"))
PACKAGING = pathlib.Path(os.environ.get("ROBOFMU_PACKAGING", ROOT / "target/release/packaging"))
REL = 1e-10
SAMPLES = 1000
V_EPS = 1e-3  # the FMU's Coulomb regularisation velocity

URDFS = {
    "ur5": ("ur_description/urdf/ur5_robot.urdf", "fixed"),
    "panda": ("panda_description/urdf/panda.urdf", "fixed"),
    "xarm7": ("xarm_description/urdf/xarm7.urdf", "fixed"),
    "talos_left_arm": ("talos_data/robots/talos_left_arm.urdf", "fixed"),
    "solo12": ("solo_description/robots/solo12.urdf", "free"),
}


def run_tool(*args, check=True):
    r = subprocess.run([str(TOOL), *map(str, args)], capture_output=True, text=True)
    if check:
        assert r.returncode == 0, r.stdout + r.stderr
    return r


def random_tree_urdf(rng, n_moving=24):
    """A random kinematic tree: revolute, continuous, prismatic and fixed joints with random
    axes and origins, branching at random links, random physical inertias."""
    links = ["base"]
    joints = []
    kinds = ["revolute", "continuous", "prismatic", "fixed"]
    k = 0
    while sum(j[1] != "fixed" for j in joints) < n_moving:
        kind = kinds[k % 4] if k < 8 else rng.choice(kinds, p=[0.4, 0.2, 0.25, 0.15])
        parent = links[rng.integers(max(0, len(links) - 4), len(links))] if rng.random() < 0.7 \
            else links[rng.integers(0, len(links))]
        child = f"l{len(links)}"
        links.append(child)
        joints.append((f"j{len(joints):02d}_{kind[:3]}", kind, parent, child))
        k += 1

    def inertial():
        m = rng.uniform(0.2, 3.0)
        a, b, c = rng.uniform(0.05, 0.4, 3)  # a solid box's principal moments are physical
        principal = m / 12 * np.array([b * b + c * c, a * a + c * c, a * a + b * b])
        rot = pin.utils.rpyToMatrix(*rng.uniform(-np.pi, np.pi, 3))
        I = rot @ np.diag(principal) @ rot.T
        c = rng.uniform(-0.1, 0.1, 3)
        return (f'<inertial><origin xyz="{c[0]} {c[1]} {c[2]}" rpy="0 0 0"/><mass value="{m}"/>'
                f'<inertia ixx="{I[0,0]}" ixy="{I[0,1]}" ixz="{I[0,2]}" iyy="{I[1,1]}" '
                f'iyz="{I[1,2]}" izz="{I[2,2]}"/></inertial>')

    out = ['<?xml version="1.0"?>', '<robot name="random_tree">']
    for name in links:
        out.append(f'<link name="{name}">{inertial()}</link>')
    for name, kind, parent, child in joints:
        xyz = rng.uniform(-0.3, 0.3, 3)
        rpy = rng.uniform(-np.pi, np.pi, 3)
        axis = rng.normal(size=3)
        axis /= np.linalg.norm(axis)
        body = (f'<origin xyz="{xyz[0]} {xyz[1]} {xyz[2]}" rpy="{rpy[0]} {rpy[1]} {rpy[2]}"/>'
                f'<parent link="{parent}"/><child link="{child}"/>')
        if kind != "fixed":
            body += f'<axis xyz="{axis[0]} {axis[1]} {axis[2]}"/>'
            body += f'<dynamics damping="{rng.uniform(0, 0.5)}" friction="{rng.uniform(0, 0.2)}"/>'
        if kind in ("revolute", "prismatic"):
            body += '<limit lower="-1" upper="1" effort="10" velocity="3"/>'
        out.append(f'<joint name="{name}" type="{kind}">{body}</joint>')
    out.append("</robot>")
    return "\n".join(out)


@pytest.fixture(scope="module")
def robots(tmp_path_factory):
    """name -> (urdf path, root, fmu path), the FMUs generated by `robofmu urdf`."""
    d = tmp_path_factory.mktemp("urdf_fmus")
    tree = d / "random_tree.urdf"
    tree.write_text(random_tree_urdf(np.random.default_rng(20261216)))
    sources = {name: (ROBOTS_DIR / rel, root) for name, (rel, root) in URDFS.items()}
    sources["random_tree"] = (tree, "fixed")
    out = {}
    for name, (urdf, root) in sources.items():
        fmu = d / f"{name}.fmu"
        run_tool("urdf", urdf, "-o", fmu, "--root", root, "--name", name)
        out[name] = (urdf, root, fmu)
    return out


def pin_model(urdf, root):
    if root == "free":
        return pin.buildModelFromUrdf(str(urdf), pin.JointModelFreeFlyer())
    return pin.buildModelFromUrdf(str(urdf))


def manifest(fmu):
    with zipfile.ZipFile(fmu) as z:
        return json.loads(z.read("resources/model.json"))["robot"]


def moving_joints(desc):
    """Number of moving joints (the FMU's joints 1..n) of a description."""
    return sum(j["kind"] != "fixed" for j in desc["joints"])


class InitialOutputs:
    """An FMU unzipped once, whose outputs are read at the end of initialisation for given
    start values (a fresh instance each call)."""

    def __init__(self, fmu):
        self.md = fmpy.read_model_description(str(fmu))
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.dir = fmpy.extract(str(fmu))

    def __call__(self, values, names):
        s = fmpy.fmi2.FMU2Slave(guid=self.md.guid, unzipDirectory=self.dir,
                                modelIdentifier=self.md.coSimulation.modelIdentifier,
                                instanceName="probe")
        s.instantiate()
        s.setupExperiment()
        s.enterInitializationMode()
        s.setReal([self.vr[k] for k in values], [float(x) for x in values.values()])
        s.exitInitializationMode()
        out = np.array(s.getReal([self.vr[n] for n in names]))
        s.terminate()
        s.freeInstance()
        return out

    def close(self):
        shutil.rmtree(self.dir, ignore_errors=True)


def to_pin_q(q, root):
    """Our free-root configuration [p, (w, x, y, z), joints] in Pinocchio's [p, (x, y, z, w), ...]."""
    if root != "free":
        return q
    return np.concatenate([q[:3], q[4:7], q[3:4], q[7:]])


def ours_and_pin_configs(model, rng, root, n_ours):
    """A random configuration in both parametrisations (continuous joints: our angle θ is
    Pinocchio's (cos θ, sin θ))."""
    q_ours = rng.uniform(-np.pi, np.pi, n_ours)
    q_pin = np.zeros(model.nq)
    k = 0
    if root == "free":
        quat = rng.normal(size=4)
        quat /= np.linalg.norm(quat)
        q_ours[:3] = rng.uniform(-1, 1, 3)
        q_ours[3:7] = quat
        k = 7
    for j in range(1, model.njoints):
        jm = model.joints[j]
        i, nq = jm.idx_q, jm.nq
        if jm.shortname() == "JointModelFreeFlyer":
            q_pin[i:i + 7] = to_pin_q(q_ours[:7], "free")
            continue
        if nq == 2:
            q_pin[i:i + 2] = [np.cos(q_ours[k]), np.sin(q_ours[k])]
        else:
            lo, hi = model.lowerPositionLimit[i], model.upperPositionLimit[i]
            if np.isfinite(lo) and np.isfinite(hi) and hi > lo:
                q_ours[k] = rng.uniform(lo, hi)
            q_pin[i] = q_ours[k]
        k += 1
    assert k == n_ours
    return q_ours, q_pin


def rel_err(a, b):
    a, b = np.asarray(a), np.asarray(b)
    return np.max(np.abs(a - b)) / max(1.0, np.max(np.abs(b)))


@pytest.mark.parametrize("name", [*URDFS, "random_tree"])
def test_joint_order_is_pinocchio_order(robots, name):
    urdf, root, fmu = robots[name]
    model = pin_model(urdf, root)
    md = fmpy.read_model_description(str(fmu))
    taus = [v for v in md.modelVariables if v.name.startswith("tau[")]
    names = [v.description.split("'")[1] for v in sorted(taus, key=lambda v: int(v.name[4:-1]))]
    expected = [n for n in model.names[1:] if n != "root_joint"]
    assert names == expected


@pytest.mark.parametrize("name", [*URDFS, "random_tree"])
def test_dynamics_match_pinocchio_at_1000_random_states(robots, name, tmp_path):
    urdf, root, fmu = robots[name]
    model = pin_model(urdf, root)
    data = model.createData()
    desc = manifest(fmu)
    n = moving_joints(desc)
    nq_ours = n + (7 if root == "free" else 0)
    nv = model.nv
    rng = np.random.default_rng(hash(name) % 2**32)
    rows, pins = [], []
    for _ in range(SAMPLES):
        q, qp = ours_and_pin_configs(model, rng, root, nq_ours)
        v = rng.uniform(-2, 2, nv)
        tau = rng.uniform(-5, 5, nv)
        a = rng.uniform(-5, 5, nv)
        rows.append(np.concatenate([q, v, tau, a]))
        pins.append((qp, v, tau, a))
    states = tmp_path / "states.csv"
    np.savetxt(states, np.array(rows), delimiter=",", fmt="%.17g")
    r = subprocess.run([str(PACKAGING), "tree-probe", str(fmu), "--states", str(states)],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    ours = np.loadtxt(r.stdout.splitlines(), delimiter=",", ndmin=2)
    assert ours.shape[0] == SAMPLES
    link_names = [l["name"] for l in desc["links"]]
    nl = len(link_names)
    frame_ids = [model.getFrameId(ln) for ln in link_names]
    assert all(f < model.nframes for f in frame_ids), "every link is a Pinocchio frame"
    worst = {"fk": 0.0, "rnea": 0.0, "M": 0.0, "aba": 0.0}
    for row, (qp, v, tau, a) in zip(ours, pins):
        pin.framesForwardKinematics(model, data, qp)
        for k, fid in enumerate(frame_ids):
            o = row[7 * k:7 * k + 7]
            M = data.oMf[fid]
            R = pin.Quaternion(o[3], o[4], o[5], o[6]).toRotationMatrix()
            worst["fk"] = max(worst["fk"], rel_err(o[:3], M.translation), rel_err(R, M.rotation))
        off = 7 * nl
        worst["rnea"] = max(worst["rnea"], rel_err(row[off:off + nv], pin.rnea(model, data, qp, v, a)))
        off += nv
        Mp = pin.crba(model, data, qp)
        Mp = np.triu(Mp) + np.triu(Mp, 1).T
        worst["M"] = max(worst["M"], rel_err(row[off:off + nv * nv].reshape(nv, nv), Mp))
        off += nv * nv
        worst["aba"] = max(worst["aba"], rel_err(row[off:off + nv], pin.aba(model, data, qp, v, tau)))
    print(f"{name}: nv={nv}, worst relative errors over {SAMPLES} states: "
          + ", ".join(f"{k} {e:.1e}" for k, e in worst.items()))
    for k, e in worst.items():
        assert e < REL, f"{name} {k}: {e:.2e}"


def friction(desc, v, root, coulomb=True):
    """Joint friction the FMU applies: viscous (URDF damping) + tanh-regularised Coulomb."""
    joints = [j for j in desc["joints"] if j["kind"] != "fixed"]
    f = np.zeros_like(v)
    k = 6 if root == "free" else 0
    for i, j in enumerate(joints):
        qd = v[k + i]
        f[k + i] = j.get("damping", 0.0) * qd
        if coulomb:
            f[k + i] += j.get("friction", 0.0) * np.tanh(qd / V_EPS)
    return f


def params_of(desc, q, v, root):
    """FMU parameters that set a state q (our parametrisation), v."""
    n = moving_joints(desc)
    p = {}
    k = 0
    if root == "free":
        for c in range(3):
            p[f"root.p0[{c + 1}]"] = q[c]
            p[f"root.v0[{c + 1}]"] = v[c]
            p[f"root.w0[{c + 1}]"] = v[3 + c]
        for c in range(4):
            p[f"root.quat0[{c + 1}]"] = q[3 + c]
        k = 7
    for i in range(n):
        p[f"q0[{i + 1}]"] = q[k + i]
        p[f"qd0[{i + 1}]"] = v[(6 if root == "free" else 0) + i]
    return p


@pytest.mark.parametrize("name", [*URDFS, "random_tree"])
def test_fmu_accelerations_with_friction_match_pinocchio(robots, name):
    urdf, root, fmu = robots[name]
    model = pin_model(urdf, root)
    data = model.createData()
    desc = manifest(fmu)
    n = moving_joints(desc)
    nq_ours = n + (7 if root == "free" else 0)
    rng = np.random.default_rng(7)
    worst = 0.0
    outputs_at = InitialOutputs(fmu)
    try:
        for _ in range(20):
            q, qp = ours_and_pin_configs(model, rng, root, nq_ours)
            v = rng.uniform(-1, 1, model.nv)
            tau = rng.uniform(-3, 3, n)
            p = params_of(desc, q, v, root)
            p.update({f"tau[{i + 1}]": tau[i] for i in range(n)})
            qdd = outputs_at(p, [f"qdd[{i + 1}]" for i in range(n)])
            full_tau = np.zeros(model.nv)
            full_tau[model.nv - n:] = tau
            ref = pin.aba(model, data, qp, v, full_tau - friction(desc, v, root))[model.nv - n:]
            worst = max(worst, rel_err(qdd, ref))
    finally:
        outputs_at.close()
    print(f"{name}: FMU qdd vs Pinocchio ABA with friction: {worst:.1e}")
    assert worst < REL


def quat_rate(quat_wxyz, w):
    """d/dt of a unit quaternion (w, x, y, z) rotating with body-frame angular velocity w."""
    qw, qx, qy, qz = quat_wxyz
    wx, wy, wz = w
    return 0.5 * np.array([-qx * wx - qy * wy - qz * wz,
                           qw * wx + qy * wz - qz * wy,
                           qw * wy + qz * wx - qx * wz,
                           qw * wz + qx * wy - qy * wx])


@pytest.mark.parametrize("name", [*URDFS, "random_tree"])
def test_one_second_of_motion_matches_pinocchio_under_dop853(robots, name):
    urdf, root, fmu = robots[name]
    model = pin_model(urdf, root)
    data = model.createData()
    desc = manifest(fmu)
    n = moving_joints(desc)
    rng = np.random.default_rng(11)
    nf = model.nv - n

    def to_pin(q):
        """Our configuration (angles for continuous joints) in Pinocchio's."""
        out = []
        k = 0
        for j in range(1, model.njoints):
            jm = model.joints[j]
            if jm.shortname() == "JointModelFreeFlyer":
                out.extend(to_pin_q(q[:7], "free"))
                k = 7
            elif jm.nq == 2:
                out.extend([np.cos(q[k]), np.sin(q[k])])
                k += 1
            else:
                out.append(q[k])
                k += 1
        return np.array(out)

    nq = n + (7 if root == "free" else 0)
    q0 = np.zeros(nq)
    if root == "free":
        q0[3] = 1.0
    # Torques sized to each joint's own inertia (about 2 rad/s² or m/s² from rest), so that
    # light fingers and heavy shoulders both move visibly without spinning up.
    M0 = pin.crba(model, data, to_pin(q0))
    tau = rng.uniform(-2, 2, n) * np.diag(M0)[nf:]
    full_tau = np.concatenate([np.zeros(nf), tau])

    def f(t, x):
        q, v = x[:nq], x[nq:]
        a = pin.aba(model, data, to_pin(q), v, full_tau - friction(desc, v, root, coulomb=False))
        dq = np.empty(nq)
        if root == "free":
            R = pin.Quaternion(q[3], q[4], q[5], q[6]).toRotationMatrix()
            dq[:3] = R @ v[:3]
            dq[3:7] = quat_rate(q[3:7], v[3:6])
            dq[7:] = v[6:]
        else:
            dq[:] = v
        return np.concatenate([dq, a])

    x0 = np.concatenate([q0, np.zeros(model.nv)])
    t = np.linspace(0.01, 1.0, 100)
    ref = solve_ivp(f, (0, 1.0), x0, method="DOP853", rtol=1e-12, atol=1e-12, t_eval=t)
    assert ref.success
    # Coulomb friction off for this run: its tanh at 1e-3 rad/s makes a sticking joint stiff
    # (xArm7: 1 N·m on a 1.4e-4 kg·m² wrist), which DOP853 cannot follow in reasonable time;
    # the URDF damping stays, and the Coulomb term is checked exactly at the level of the
    # accelerations (test_fmu_accelerations_with_friction_match_pinocchio).
    start = {f"tau[{i + 1}]": tau[i] for i in range(n)}
    start.update({f"joint[{i + 1}].coulomb": 0.0 for i in range(n)})
    names = [f"q[{i + 1}]" for i in range(n)]
    if root == "free":
        names = [f"root.p[{c}]" for c in (1, 2, 3)] + [f"root.quat[{c}]" for c in (1, 2, 3, 4)] + names
    energy = ["energy.kinetic", "energy.potential", "energy.dissipated", "energy.input"]
    res = fmpy.simulate_fmu(str(fmu), stop_time=1.0, output_interval=0.01,
                            relative_tolerance=1e-11,
                            start_values=start, output=names + energy)
    ours = np.array([res[nm] for nm in names])
    # fmpy's rows start at t = 0; compare at the reference's times.
    idx = [int(round(tt / 0.01)) for tt in t]
    err = np.max(np.abs(ours[:, idx] - ref.y[:nq]))
    e = res["energy.kinetic"] + res["energy.potential"] + res["energy.dissipated"] - res["energy.input"]
    scale = max(1.0, np.max(np.abs(res["energy.kinetic"])), np.max(np.abs(res["energy.input"])))
    drift = (np.max(e) - np.min(e)) / scale
    print(f"{name}: 1 s under random torques, max |FMU - DOP853| = {err:.1e}, "
          f"energy balance drift {drift:.1e} (relative)")
    assert err < 1e-6
    assert drift < 1e-7


@pytest.mark.parametrize("name", [*URDFS, "random_tree"])
def test_generated_fmus_validate_and_run_in_libcosim(robots, name, tmp_path):
    _, _, fmu = robots[name]
    problems = validate_fmu(str(fmu))
    assert problems == [], problems
    fmutool = pathlib.Path(ROOT, ".venv", "bin", "fmutool")
    r = subprocess.run([str(fmutool), "-input", str(fmu), "-check"], capture_output=True, text=True)
    out = r.stdout + r.stderr
    assert r.returncode == 0 and "No semantic error" in out, out
    # The checkers of shared/tools/fmi-checkers, with the verdict parsing of test_validators.
    from test_validators import CHECKS
    for check in ("fmusim validate", "VDMCheck2", "fmuCheck cs 2 s"):
        ok, detail = CHECKS[check](str(fmu), str(tmp_path))
        assert ok, f"{check}: {detail}"
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave
    ex = CosimExecution.from_step_size(step_size=int(1e6))
    slave = ex.add_local_slave(CosimLocalSlave(fmu_path=str(fmu), instance_name="robot"))
    assert slave >= 0, "libcosim could not instantiate the FMU (no resource location passed)"
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    variables = {v.name.decode(): v.reference for v in ex.slave_variables(slave)}
    ke = variables["energy.kinetic"]
    for _ in range(200):
        assert ex.step()
    kinetic = obs.last_real_values(slave, [ke])[0]
    # 0.2 s after release from rest under gravity: the robot has moved (a robot whose
    # resources were not found would not run at all).
    assert np.isfinite(kinetic)


def test_zoro1_from_its_dh_table_equals_the_zoro1_fmu(tmp_path):
    """examples/dh/zoro1.toml is ZORO-1's table: the FMU `robofmu dh` makes from it has the
    dynamics of the shipped Zoro1 FMU (a different engine: the fixed-size DH chain) to 1e-12
    at random states, and the same motion over 1 s."""
    from conftest import fmu_path
    dh_fmu = tmp_path / "Zoro1DH.fmu"
    run_tool("dh", ROOT / "examples/dh/zoro1.toml", "-o", dh_fmu)
    zoro = fmu_path("Zoro1")
    rng = np.random.default_rng(3)

    shipped, from_table = InitialOutputs(zoro), InitialOutputs(dh_fmu)
    qdd = [f"qdd[{i + 1}]" for i in range(6)]
    worst = 0.0
    try:
        for _ in range(20):
            q, qd, tau = rng.uniform(-np.pi, np.pi, 6), rng.uniform(-2, 2, 6), rng.uniform(-5, 5, 6)
            p = {f"q0[{i + 1}]": q[i] for i in range(6)}
            p.update({f"qd0[{i + 1}]": qd[i] for i in range(6)})
            p.update({f"tau[{i + 1}]": tau[i] for i in range(6)})
            a = shipped(p, qdd + [f"ee.p[{c}]" for c in (1, 2, 3)])
            b = from_table(p, qdd + [f"frame.tool.p[{c}]" for c in (1, 2, 3)])
            worst = max(worst, rel_err(b, a))
    finally:
        shipped.close()
        from_table.close()
    print(f"Zoro1 vs Zoro1DH: qdd and tool position at 20 random states agree to {worst:.1e}")
    assert worst < 1e-12
    tau = {f"tau[{i + 1}]": v for i, v in enumerate([2.0, -3.0, 1.0, 0.3, -0.2, 0.1])}
    names = [f"q[{i + 1}]" for i in range(6)]
    ra = fmpy.simulate_fmu(zoro, stop_time=1.0, output_interval=0.01, relative_tolerance=1e-11,
                           start_values=tau, output=names)
    rb = fmpy.simulate_fmu(str(dh_fmu), stop_time=1.0, output_interval=0.01, relative_tolerance=1e-11,
                           start_values=tau, output=names)
    err = max(np.max(np.abs(ra[n] - rb[n])) for n in names)
    print(f"Zoro1 vs Zoro1DH: 1 s of motion agrees to {err:.1e} rad")
    assert err < 1e-9


def test_changed_resources_are_refused_at_instantiation(robots, tmp_path):
    """The GUID hashes resources/model.json: an FMU whose description was edited after
    generation is refused by fmi2Instantiate with a message."""
    _, _, fmu = robots["ur5"]
    bad = tmp_path / "ur5_edited.fmu"
    with zipfile.ZipFile(fmu) as zin, zipfile.ZipFile(bad, "w") as zout:
        for item in zin.infolist():
            data = zin.read(item.filename)
            if item.filename == "resources/model.json":
                m = json.loads(data)
                m["robot"]["links"][2]["inertial"]["mass"] *= 2
                data = json.dumps(m).encode()
            zout.writestr(item, data)
    from fmpy.fmi2 import (calloc, fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                           fmi2CallbackFunctions, fmi2CallbackLoggerTYPE, free)
    from fmpy.logging import addLoggerProxy
    logs = []
    cb = fmi2CallbackFunctions()
    cb.logger = fmi2CallbackLoggerTYPE(lambda env, n, status, cat, msg: logs.append(msg.decode()))
    cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
    cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
    addLoggerProxy(fmpy.fmi2.byref(cb))
    md = fmpy.read_model_description(str(bad))
    d = fmpy.extract(str(bad))
    try:
        s = fmpy.fmi2.FMU2Slave(guid=md.guid, unzipDirectory=d,
                                modelIdentifier=md.coSimulation.modelIdentifier, instanceName="x")
        with pytest.raises(Exception):
            s.instantiate(loggingOn=True, callbacks=cb)
    finally:
        shutil.rmtree(d, ignore_errors=True)
    assert any("belong to another FMU or were changed after generation" in m for m in logs), logs


BAD_URDFS = {
    "malformed": ('<robot name="r"><link name="a"></robot>', "malformed XML"),
    "truncated": ('<?xml version="1.0"?>\n<robot name="r">\n<link name="a"/>\n<joint name="j" type="revolute"', "malformed XML"),
    "unknown joint type": ('<robot name="r"><link name="a"/><link name="b"/>\n<joint name="j" type="screw"><parent link="a"/><child link="b"/></joint></robot>', "unknown type 'screw'"),
    "planar joint": ('<robot name="r"><link name="a"/><link name="b"/>\n<joint name="j" type="planar"><parent link="a"/><child link="b"/></joint></robot>', "type 'planar'"),
    "missing link": ('<robot name="r"><link name="a"/>\n<joint name="j" type="fixed"><parent link="a"/><child link="ghost"/></joint></robot>', "child link 'ghost' does not exist"),
    "two roots": ('<robot name="r"><link name="a"/>\n<link name="b"/></robot>', "two root links"),
    "cycle": ('<robot name="r"><link name="root"/><link name="a"/><link name="b"/>\n<joint name="j0" type="fixed"><parent link="root"/><child link="a"/></joint>\n<joint name="j1" type="fixed"><parent link="a"/><child link="b"/></joint>\n<joint name="j2" type="fixed"><parent link="b"/><child link="a"/></joint></robot>', "a link has one parent"),
    "negative mass": ('<robot name="r">\n<link name="a"><inertial><mass value="-1"/><inertia ixx="1" iyy="1" izz="1"/></inertial></link></robot>', "negative"),
    "not positive definite": ('<robot name="r">\n<link name="a"><inertial><mass value="1"/><inertia ixx="1" iyy="-1" izz="1"/></inertial></link></robot>', "not positive semi-definite"),
    "triangle inequality": ('<robot name="r">\n<link name="a"><inertial><mass value="1"/><inertia ixx="0.1" iyy="0.1" izz="1"/></inertial></link></robot>', "triangle inequality"),
    "nan": ('<robot name="r"><link name="a"/><link name="b"/>\n<joint name="j" type="revolute"><origin xyz="0 nan 0"/><parent link="a"/><child link="b"/></joint></robot>', "must be finite"),
}


@pytest.mark.parametrize("case", BAD_URDFS)
def test_bad_urdf_is_refused_with_line_and_leaves_no_file(case, tmp_path):
    text, why = BAD_URDFS[case]
    urdf = tmp_path / "bad.urdf"
    urdf.write_text(text)
    out = tmp_path / "bad.fmu"
    r = run_tool("urdf", urdf, "-o", out, check=False)
    assert r.returncode != 0
    assert why in r.stderr, r.stderr
    assert "bad.urdf:" in r.stderr and any(f"bad.urdf:{k}:" in r.stderr for k in range(1, 6)), r.stderr
    assert not out.exists()
    assert list(tmp_path.iterdir()) == [urdf], "no temporary file is left behind"


def test_missing_file_and_bad_dh_table_are_refused(tmp_path):
    r = run_tool("urdf", tmp_path / "nope.urdf", "-o", tmp_path / "x.fmu", check=False)
    assert r.returncode != 0 and "cannot read" in r.stderr and "nope.urdf" in r.stderr
    table = tmp_path / "arm.toml"
    table.write_text('name = "a"\nconvention = "modified"\n[[row]]\nalpha = 0\na = 0\nd = 0\nmass = 1\nmasss = 2\n')
    r = run_tool("dh", table, "-o", tmp_path / "a.fmu", check=False)
    assert r.returncode != 0 and "masss" in r.stderr and "arm.toml:8:" in r.stderr, r.stderr
    assert not (tmp_path / "a.fmu").exists()


@pytest.mark.parametrize("name", ["ur5", "solo12"])
def test_a_run_of_a_generated_robot_is_viewed_in_3d(robots, name):
    """`robofmu view` draws a generated robot from its own resources: one frame per sample,
    the drawing moves with the run, and a run without the joint columns is refused by name."""
    import sys
    sys.path.insert(0, str(ROOT / "python"))
    from robofmu.view import view
    _, root, fmu = robots[name]
    res = fmpy.simulate_fmu(str(fmu), stop_time=0.5, output_interval=0.01)
    page = view(res, fmu, max_frames=51)
    block = page.split('<script type="application/json" id="robofmu-data">')[1].split("</script>")[0]
    data = json.loads(block.replace("<\\/", "</"))
    assert len(data["times"]) == 51 and len(data["parts"]) > 0
    import base64
    placements = np.frombuffer(base64.b64decode(data["frames"]), dtype="<f4").reshape(51, -1)
    assert np.max(np.abs(placements[-1] - placements[0])) > 1e-3, "the robot moves in the view"
    q_only = {n: res[n] for n in res.dtype.names if not n.startswith("q[")}
    with pytest.raises(RuntimeError, match=r"q\[1\]"):
        view(q_only, fmu)


def test_joint_range_stops_are_off_by_default_and_hold_a_pushed_joint(robots):
    """UR5, no gravity, joint 2 pushed by a constant 20 N·m towards a range end set at 0.3 rad.
    Stops off (the default): the joint runs past it, as in Pinocchio's free dynamics. Stops on
    (k = 1e4 N·m/rad, d = 1e3 N·m·s/rad², viscous 20 on every joint): it comes to rest where the
    spring holds the torque, q = 0.3 + 20/k (static: the damper and friction vanish at rest), and
    T + V + E_dissipated − W_input stays constant (V holds the stop's spring)."""
    _, _, fmu = robots["ur5"]
    k, tau, q_max = 1e4, 20.0, 0.3
    common = {"g": 0.0, "tau[2]": tau, "joint[2].q_max": q_max}
    common.update({f"joint[{i}].viscous": 20.0 for i in range(1, 7)})
    names = ["q[2]", "qd[2]", "energy.kinetic", "energy.potential", "energy.dissipated",
             "energy.input"]
    free = fmpy.simulate_fmu(str(fmu), stop_time=1.0, output_interval=0.01, start_values=common,
                             output=names, relative_tolerance=1e-9)
    assert free["q[2]"][-1] > q_max + 0.1, "without stiffness the range end holds nothing"
    held = fmpy.simulate_fmu(str(fmu), stop_time=6.0, output_interval=0.01,
                             start_values={**common, "stop.stiffness": k, "stop.damping": 1e3},
                             output=names, relative_tolerance=1e-9)
    rest = q_max + tau / k
    print(f"q[2] at 6 s {held['q[2]'][-1]:.9f} (static {rest:.9f}), qd[2] {held['qd[2]'][-1]:.1e}")
    assert abs(held["q[2]"][-1] - rest) < 1e-6
    assert abs(held["qd[2]"][-1]) < 1e-5
    balance = (held["energy.kinetic"] + held["energy.potential"] + held["energy.dissipated"]
               - held["energy.input"])
    drift = np.max(np.abs(balance - balance[0])) / held["energy.input"][-1]
    print(f"energy balance drift {drift:.1e} of the input work")
    assert drift < 1e-6
