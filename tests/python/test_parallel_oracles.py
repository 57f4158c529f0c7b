"""Third-party oracle for the parallel robots: the GoughStewart and Quattro FMUs against the
same mechanisms built in Pinocchio as closed kinematic loops (parallel_pinocchio.py) and solved
by its constrained dynamics (`pin.constraintDynamics`), which shares no code with ours: it
works in joint coordinates of an open tree with Lagrange multipliers for the loop closures,
where the FMUs work in the platform's Cartesian coordinates with Kane's legs and Khalil's
balance (no multipliers at all).

Figures printed (pytest -s): the engine's constraint accuracy (how well its accelerations
close the loops), the largest acceleration difference at 200 random admissible states and
actuator inputs, and the pose difference after 0.5 s of motion from the holding inputs plus a
perturbation. Tolerances follow from the measured accuracies (see each assert)."""
import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.spatial.transform import Rotation

from parallel_master import LoggedSlave, actuators
from parallel_pinocchio import GoughStewartPin, QuattroPin

STATES = 200
SEED = 20261216

GS_LEG = ["leg[{i}].q", "leg[{i}].qd"] + [f"leg[{{i}}].u[{k}]" for k in (1, 2, 3)] + \
    [f"leg[{{i}}].ud[{k}]" for k in (1, 2, 3)]
Q_LEG = ["q[{i}]", "qd[{i}]"] + [f"forearm[{{i}}].x[{k}]" for k in (1, 2, 3)] + \
    [f"forearm[{{i}}].xd[{k}]" for k in (1, 2, 3)]


def leg_outputs(robot, s):
    n, names = (6, GS_LEG) if robot == "GoughStewart" else (4, Q_LEG)
    legs = []
    for i in range(1, n + 1):
        v = s.get([x.format(i=i) for x in names])
        legs.append((v[0], v[1], np.array(v[2:5]), np.array(v[5:8])))
    return legs


class Robot:
    """One FMU instance, re-initialised at any state, and its Pinocchio twin."""

    def __init__(self, robot):
        self.robot = robot
        self.s = LoggedSlave(robot)
        self.s.init()
        self.act = actuators(robot)
        self.hold = np.array(self.s.get(self.act))  # the inputs' start values: holding
        if robot == "GoughStewart":
            self.home = np.array([0.0, 0.0, 0.6])
            self.pin = GoughStewartPin(self.s.md, self.home)
        else:
            self.home = np.array([0.0, 0.0, self.s.get1("home.z")])
            self.pin = QuattroPin(self.s.md, self.home[2])

    def set_state(self, pose, twist, u, tolerance=1e-8):
        """Re-initialises the FMU at (pose, twist) with inputs u."""
        s = self.s
        s.fmu.reset()
        gs = self.robot == "GoughStewart"
        pose_names = ["pose0.p[1]", "pose0.p[2]", "pose0.p[3]"] + \
            (["pose0.rpy[1]", "pose0.rpy[2]", "pose0.rpy[3]"] if gs else ["pose0.theta"])
        twist_names = ["twist0.v[1]", "twist0.v[2]", "twist0.v[3]"] + \
            (["twist0.w[1]", "twist0.w[2]", "twist0.w[3]"] if gs else ["twist0.wz"])
        values = dict(zip(pose_names, pose))
        values.update(zip(twist_names, twist))
        values.update(zip(self.act, u))
        s.init(values, tolerance=tolerance)

    def fmu_acceleration(self):
        if self.robot == "GoughStewart":
            names = [f"twist_dot.v[{k}]" for k in (1, 2, 3)] + \
                [f"twist_dot.w[{k}]" for k in (1, 2, 3)]
        else:
            names = [f"twist_dot.v[{k}]" for k in (1, 2, 3)] + ["twist_dot.wz"]
        return np.array(self.s.get(names))

    def pin_state(self, pose, twist):
        legs = leg_outputs(self.robot, self.s)
        if self.robot == "GoughStewart":
            return self.pin.state(pose[:3], pose[3:], twist[:3], twist[3:], legs)
        return self.pin.state(pose[:3], pose[3], twist[:3], twist[3], legs)

    def pin_acceleration(self, q, v, a):
        lin, ang = self.pin.platform_acceleration(q, v, a)
        return np.concatenate([lin, ang]) if self.robot == "GoughStewart" else \
            np.concatenate([lin, [ang[2]]])

    def random_state(self, rng):
        """A pose well inside the workspace (off the stops, far from singularities), a twist
        and inputs around the holding ones."""
        if self.robot == "GoughStewart":
            pose = np.concatenate([self.home + rng.uniform(-0.05, 0.05, 3),
                                   rng.uniform(-0.1, 0.1, 3)])
            twist = np.concatenate([rng.uniform(-0.2, 0.2, 3), rng.uniform(-0.5, 0.5, 3)])
            u = self.hold + rng.uniform(-50.0, 50.0, 6)
        else:
            pose = np.concatenate([self.home + rng.uniform([-0.1, -0.1, -0.08], [0.1, 0.1, 0.08]),
                                   [rng.uniform(-0.3, 0.3)]])
            twist = np.concatenate([rng.uniform(-0.3, 0.3, 3), [rng.uniform(-1.0, 1.0)]])
            u = self.hold + rng.uniform(-5.0, 5.0, 4)
        return pose, twist, u

    def free(self):
        self.s.free()


@pytest.fixture(params=["GoughStewart", "Quattro"])
def robot(request):
    r = Robot(request.param)
    yield r
    r.free()


def test_accelerations_match_pinocchio_constraint_dynamics(robot):
    rng = np.random.default_rng(SEED)
    worst_diff, worst_rel, scale = 0.0, 0.0, 0.0
    closure = np.zeros(3)
    for _ in range(STATES):
        pose, twist, u = robot.random_state(rng)
        robot.set_state(pose, twist, u)
        a_fmu = robot.fmu_acceleration()
        q, v = robot.pin_state(pose, twist)
        a = robot.pin.accelerations(q, v, robot.pin.torques(u))
        closure = np.maximum(closure, robot.pin.closure_residual(q, v, a))
        a_pin = robot.pin_acceleration(q, v, a)
        diff = np.abs(a_fmu - a_pin).max()
        worst_diff = max(worst_diff, diff)
        worst_rel = max(worst_rel, diff / np.abs(a_pin).max())
        scale = max(scale, np.abs(a_pin).max())
    print(f"\n{robot.robot} vs Pinocchio constraintDynamics, {STATES} states: loops closed to "
          f"{closure[0]:.1e} m, {closure[1]:.1e} m/s, {closure[2]:.1e} m/s^2 (constraint "
          f"accuracy of the engine); platform accelerations up to {scale:.1f}, largest "
          f"difference {worst_diff:.2e} (relative {worst_rel:.1e})")
    # The leg states come from the FMU's kinematics: Pinocchio's own forward kinematics
    # closes every loop with them to rounding.
    assert closure[0] < 1e-12 and closure[1] < 1e-12
    # The engine's accelerations close the loops to ~5e-14 m/s^2 against accelerations of
    # ~100 (5e-16 relative); through the loop Jacobians (condition ~10-100 here) that is
    # ~5e-14 relative on the platform, so 1e-11 relative leaves two orders for the rounding
    # of both computations, and is nine orders below any modelling difference (a leg inertia
    # term is ~1e-2 relative).
    assert closure[2] < 1e-11
    assert worst_rel < 1e-11


def _integrate_pinocchio(model, q0, v0, tau, t_out):
    n = model.model.nq

    def rhs(_t, y):
        return np.concatenate([y[n:], model.accelerations(y[:n], y[n:], tau)])

    sol = solve_ivp(rhs, (0.0, t_out[-1]), np.concatenate([q0, v0]), method="DOP853",
                    t_eval=t_out, rtol=1e-12, atol=1e-12)
    assert sol.success, sol.message
    return sol.y.T


def test_half_second_of_motion_matches_pinocchio(robot):
    rng = np.random.default_rng(SEED + 1)
    gs = robot.robot == "GoughStewart"
    pose = np.concatenate([robot.home, np.zeros(3 if gs else 1)])
    twist = np.concatenate([rng.uniform(-0.05, 0.05, 3), rng.uniform(-0.1, 0.1, 3 if gs else 1)])
    u = robot.hold * (1.0 + rng.uniform(-0.05, 0.05, robot.hold.size))
    robot.set_state(pose, twist, u, tolerance=1e-11)
    q0, v0 = robot.pin_state(pose, twist)
    h, steps = 0.01, 50
    fmu = [robot.s.get(["pose.p[1]", "pose.p[2]", "pose.p[3]"] +
                       (["pose.quat[1]", "pose.quat[2]", "pose.quat[3]", "pose.quat[4]"] if gs
                        else ["pose.theta"]))]
    for _ in range(steps):
        robot.s.step(h)
        fmu.append(robot.s.get(["pose.p[1]", "pose.p[2]", "pose.p[3]"] +
                               (["pose.quat[1]", "pose.quat[2]", "pose.quat[3]",
                                 "pose.quat[4]"] if gs else ["pose.theta"])))
    t_out = np.arange(steps + 1) * h
    traj = _integrate_pinocchio(robot.pin, q0, v0, robot.pin.torques(u), t_out)
    n = robot.pin.model.nq
    worst_p, worst_r, moved, drift = 0.0, 0.0, 0.0, 0.0
    for row, y in zip(fmu, traj):
        placement = robot.pin.platform_placement(y[:n])
        worst_p = max(worst_p, np.abs(np.array(row[:3]) - placement.translation).max())
        moved = max(moved, np.abs(np.array(row[:3]) - robot.home).max())
        if gs:
            w, x, yq, z = row[3:]
            r_fmu = Rotation.from_quat([x, yq, z, w]).as_matrix()
            worst_r = max(worst_r, np.abs(r_fmu - placement.rotation).max())
        else:
            worst_r = max(worst_r, abs(row[3] - y[3]))
        drift = max(drift, robot.pin.closure_residual(y[:n], y[n:])[0])
    inside = (robot.pin.leg_lengths(traj[-1][:n]) if gs else robot.pin.arm_angles(traj[-1][:n]))
    print(f"\n{robot.robot}: 0.5 s from home under holding inputs +-5 % and a small twist, "
          f"platform moved {moved * 1e3:.2f} mm; FMU vs Pinocchio (DOP853, rtol 1e-12): "
          f"position {worst_p:.2e} m, orientation {worst_r:.2e}; Pinocchio's loops drift "
          f"{drift:.1e} m (constraint accuracy of the integrated engine); final "
          f"{'leg lengths' if gs else 'arm angles'} {np.round(inside, 4)}")
    assert moved > 1e-3, "the perturbation must move the robot"
    # Both integrations are at 1e-11..1e-12 tolerance; the loops drift by `drift` (index
    # reduction without stabilisation), which bounds how far Pinocchio's platform can sit
    # from a consistent pose. 1e-8 is above both by two orders.
    assert drift < 1e-9
    assert worst_p < 1e-8 and worst_r < 1e-8
