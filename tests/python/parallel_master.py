"""Helpers for the parallel-robot tests: an FMU instance that records its log, a quintic
reference, and a small fixed-step co-simulation master (robot + controller) on fmpy."""
import math

from conftest import Slave


class LoggedSlave(Slave):
    """conftest's Slave (its log lands in `self.logs` as (status, category, text)), with
    shorthands for one value and the whole log, and a `free` that tolerates an instance
    already in the error state."""

    def __init__(self, model_identifier, instance_name="inst"):
        super().__init__(model_identifier, instance_name)
        self.t = 0.0

    def get1(self, name):
        return self.get([name])[0]

    def text(self):
        return "\n".join(m for _, _, m in self.logs)

    def free(self):
        try:
            self.fmu.terminate()
        except Exception:
            pass
        self.fmu.freeInstance()


def quintic(t, start, end, t0, duration):
    """Position, rate and second rate of the minimum-jerk quintic from `start` to `end`."""
    tau = min(max((t - t0) / duration, 0.0), 1.0)
    s = 10 * tau**3 - 15 * tau**4 + 6 * tau**5
    ds = (30 * tau**2 - 60 * tau**3 + 30 * tau**4) / duration
    dds = (60 * tau - 180 * tau**2 + 120 * tau**3) / duration**2
    return ([a + (b - a) * s for a, b in zip(start, end)],
            [(b - a) * ds for a, b in zip(start, end)],
            [(b - a) * dds for a, b in zip(start, end)])


# Wire format of the references: coordinate names per robot, as the controllers declare them.
GS_REF = (["ref.p[1]", "ref.p[2]", "ref.p[3]", "ref.rpy[1]", "ref.rpy[2]", "ref.rpy[3]"],
          ["ref.pd[1]", "ref.pd[2]", "ref.pd[3]", "ref.rpyd[1]", "ref.rpyd[2]", "ref.rpyd[3]"],
          ["ref.pdd[1]", "ref.pdd[2]", "ref.pdd[3]", "ref.rpydd[1]", "ref.rpydd[2]",
           "ref.rpydd[3]"])
Q_REF = (["ref.p[1]", "ref.p[2]", "ref.p[3]", "ref.theta"],
         ["ref.pd[1]", "ref.pd[2]", "ref.pd[3]", "ref.thetad"],
         ["ref.pdd[1]", "ref.pdd[2]", "ref.pdd[3]", "ref.thetadd"])


def leg_signals(robot):
    """The names the robot outputs and the sensor-based controller reads."""
    if robot == "GoughStewart":
        n = 6
        names = [f"leg[{i}].q" for i in range(1, n + 1)] + [f"leg[{i}].qd" for i in range(1, n + 1)]
        names += [f"leg[{i}].u[{k}]" for i in range(1, n + 1) for k in (1, 2, 3)]
        names += [f"leg[{i}].ud[{k}]" for i in range(1, n + 1) for k in (1, 2, 3)]
    else:
        n = 4
        names = [f"q[{i}]" for i in range(1, n + 1)] + [f"qd[{i}]" for i in range(1, n + 1)]
        names += [f"forearm[{i}].x[{k}]" for i in range(1, n + 1) for k in (1, 2, 3)]
        names += [f"forearm[{i}].xd[{k}]" for i in range(1, n + 1) for k in (1, 2, 3)]
    return names


def pose_signals(robot):
    if robot == "GoughStewart":
        return (["pose.p[1]", "pose.p[2]", "pose.p[3]", "pose.quat[1]", "pose.quat[2]",
                 "pose.quat[3]", "pose.quat[4]", "twist.v[1]", "twist.v[2]", "twist.v[3]",
                 "twist.w[1]", "twist.w[2]", "twist.w[3]"])
    return ["pose.p[1]", "pose.p[2]", "pose.p[3]", "pose.theta", "twist.v[1]", "twist.v[2]",
            "twist.v[3]", "twist.wz"]


def actuators(robot):
    return [f"f[{i}]" for i in range(1, 7)] if robot == "GoughStewart" else \
        [f"tau[{i}]" for i in range(1, 5)]


def track(robot, controller, start, end, t_move=1.0, t_end=1.5, h=1e-3, tol=1e-8,
          robot_params=None):
    """Runs robot + controller with the reference computed here, Gauss–Seidel order (the
    controller sees the robot's outputs at t_k and its forces act over [t_k, t_k + h]).
    Returns the time series of the robot's pose outputs and the final errors."""
    ref = GS_REF if robot == "GoughStewart" else Q_REF
    r = LoggedSlave(robot, "robot").init(robot_params or {}, tolerance=tol)
    c = LoggedSlave(controller, "controller").init({}, tolerance=tol)
    measured = leg_signals(robot) if controller.startswith("Sensor") else pose_signals(robot)
    act = actuators(robot)
    n = int(round(t_end / h))
    poses = []
    try:
        for k in range(n):
            t = k * h
            x, xd, xdd = quintic(t, start, end, 0.0, t_move)
            vals = dict(zip(ref[0], x))
            vals.update(zip(ref[1], xd))
            vals.update(zip(ref[2], xdd))
            vals.update(zip(measured, r.get(measured)))
            c.set(vals)
            r.set(dict(zip(act, c.get(act))))
            r.step(h)
            c.step(h)
            poses.append(r.get(pose_signals(robot)))
    finally:
        logs = r.text() + c.text()
        r.free()
        c.free()
    return poses, logs


def gs_pose_error(pose, target):
    """(position error m, rotation error rad) of a GS pose output row against p + rpy."""
    import numpy as np
    from scipy.spatial.transform import Rotation
    p = np.array(pose[:3])
    w, x, y, z = pose[3:7]
    rot = Rotation.from_quat([x, y, z, w])
    want = Rotation.from_euler("xyz", target[3:])  # R = Rz Ry Rx = extrinsic x, y, z
    return float(np.linalg.norm(p - np.array(target[:3]))), float((rot * want.inv()).magnitude())


def q_pose_error(pose, target):
    import numpy as np
    e_p = float(np.linalg.norm(np.array(pose[:3]) - np.array(target[:3])))
    d = (pose[3] - target[3] + math.pi) % (2 * math.pi) - math.pi
    return e_p, abs(d)
