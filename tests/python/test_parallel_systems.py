"""The parallel-robot SSP systems of packaging/systems/ (trajectory → controller → robot, leg
variables or exact pose fed back) in every master of packaging/cosim_masters.py: each robot
reaches the end of its Cartesian quintic move, and the sensor-based controller (the parallel-manipulator paper, eq.
54, pose from the legs by eq. 56) reproduces exact pose feedback (eq. 53)."""
import math

import numpy as np
import pytest

from control_systems import MASTERS, cosim_masters, ssp_path
from parallel_master import gs_pose_error, q_pose_error

STOP = 1.5
# parallel_move() of packaging/systems.rs (the Quattro's z is its home height + 5 cm).
END = {"GoughStewart": [0.03, -0.02, 0.64, 0.05, -0.04, 0.08]}
POSE = {
    "GoughStewart": [f"robot.pose.p[{k}]" for k in (1, 2, 3)]
    + [f"robot.pose.quat[{k}]" for k in (1, 2, 3, 4)],
    "Quattro": [f"robot.pose.p[{k}]" for k in (1, 2, 3)] + ["robot.pose.theta"],
}
_cache = {}


def record(master, robot, controller):
    key = (master, robot, controller)
    if key not in _cache:
        r = cosim_masters.run(master, ssp_path(f"{robot}_{controller}"),
                              POSE[robot] + ["trajectory.q_ref[3]"], STOP)
        _cache[key] = r
    return _cache[key]


def end_of_move(robot, r):
    if robot == "GoughStewart":
        return END[robot]
    z_end = r["trajectory.q_ref[3]"][-1]
    return [0.05, -0.04, z_end, 0.3]


@pytest.mark.parametrize("master", MASTERS)
@pytest.mark.parametrize("robot", ["GoughStewart", "Quattro"])
def test_sensor_based_control_reaches_the_target_and_equals_exact_feedback(master, robot):
    sensed = record(master, robot, "SensorCT")
    exact = record(master, robot, "ComputedTorque")
    last = [sensed[n][-1] for n in POSE[robot]]
    target = end_of_move(robot, sensed)
    err = gs_pose_error if robot == "GoughStewart" else q_pose_error
    e_pos, e_rot = err(last, target)
    diff = max(float(np.max(np.abs(sensed[n] - exact[n]))) for n in POSE[robot])
    print(f"{robot} in {master}: final error {e_pos:.2e} m, {e_rot:.2e} rad; "
          f"sensed vs exact feedback max |difference| {diff:.2e}")
    assert all(math.isfinite(v) for v in last)
    assert e_pos < 1e-4 and e_rot < 1e-3
    assert diff < 1e-9
