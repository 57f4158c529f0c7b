"""Each parallel robot tracks a Cartesian quintic move under the parallel-manipulator paper's sensor-based computed
torque (eq. 54: pose and twist estimated from the legs by eq. 56), co-simulated in fmpy (a
Python master here) and in libcosim (Jacobi ordering); the result must equal the one with
exact pose feedback (eq. 53)."""
import fmpy
import pytest

from conftest import fmu_path
from parallel_master import (GS_REF, Q_REF, LoggedSlave, actuators, gs_pose_error, leg_signals,
                             pose_signals, q_pose_error, quintic, track)


def quattro_home_z():
    r = LoggedSlave("Quattro", "probe").init()
    try:
        return r.get1("home.z")
    finally:
        r.free()


def move(robot):
    """(start, end, pose-error function) of the test move in reference coordinates."""
    if robot == "GoughStewart":
        return ([0.0, 0.0, 0.6, 0.0, 0.0, 0.0], [0.03, -0.02, 0.64, 0.05, -0.04, 0.08],
                gs_pose_error)
    z = quattro_home_z()
    return [0.0, 0.0, z, 0.0], [0.05, -0.04, z + 0.05, 0.3], q_pose_error


def max_difference(a, b):
    return max(abs(x - y) for ra, rb in zip(a, b) for x, y in zip(ra, rb))


@pytest.mark.parametrize("robot", ["GoughStewart", "Quattro"])
def test_fmpy_sensor_based_control_tracks_and_equals_exact_feedback(robot):
    start, end, err = move(robot)
    sensed, logs_s = track(robot, f"SensorCT{robot}", start, end)
    exact, logs_e = track(robot, f"ComputedTorque{robot}", start, end)
    e_pos, e_rot = err(sensed[-1], end)
    diff = max_difference(sensed, exact)
    # Largest tracking error along the move (the quintic is tracked, not just reached).
    worst = max(max(err(p, quintic(0.001 * (k + 1), start, end, 0.0, 1.0)[0]))
                for k, p in enumerate(sensed))
    print(f"{robot} (fmpy): final error {e_pos:.2e} m, {e_rot:.2e} rad; worst along the move "
          f"{worst:.2e}; sensed vs exact feedback max |difference| {diff:.2e}")
    assert e_pos < 1e-4 and e_rot < 1e-3
    assert worst < 5e-3
    assert diff < 1e-9, "leg-sensing estimate must reproduce exact feedback"


def libcosim_track(robot, controller, start, end, t_move=1.0, t_end=1.5, h=1e-3):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimManipulator import CosimManipulator
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    log_output_level(CosimLogLevel.WARNING)
    ex = CosimExecution.from_step_size(step_size=int(round(h * 1e9)))
    vr = {}
    idx = {}
    for name, model in (("robot", robot), ("controller", controller)):
        path = fmu_path(model)
        vr[name] = {v.name: v.valueReference for v in fmpy.read_model_description(path).modelVariables}
        idx[name] = ex.add_local_slave(CosimLocalSlave(fmu_path=path, instance_name=name))
        if "solver.rel_tol" in vr[name]:  # the controllers have no states and no solver
            ex.real_initial_value(idx[name], vr[name]["solver.rel_tol"], 1e-8)
    measured = leg_signals(robot) if controller.startswith("Sensor") else pose_signals(robot)
    for n in measured:
        ex.connect_real_variables(idx["robot"], vr["robot"][n], idx["controller"], vr["controller"][n])
    for n in actuators(robot):
        ex.connect_real_variables(idx["controller"], vr["controller"][n], idx["robot"], vr["robot"][n])
    manip = CosimManipulator.create_override()
    ex.add_manipulator(manip)
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    ref = GS_REF if robot == "GoughStewart" else Q_REF
    ref_vrs = [vr["controller"][n] for names in ref for n in names]
    out_vrs = [vr["robot"][n] for n in pose_signals(robot)]
    poses = []
    for k in range(int(round(t_end / h))):
        x, xd, xdd = quintic(k * h, start, end, 0.0, t_move)
        manip.slave_real_values(idx["controller"], ref_vrs, x + xd + xdd)
        assert ex.step(1), f"libcosim step {k} failed"
        poses.append(obs.last_real_values(idx["robot"], out_vrs))
    return poses


@pytest.mark.parametrize("robot", ["GoughStewart", "Quattro"])
def test_libcosim_sensor_based_control_tracks_and_equals_exact_feedback(robot):
    start, end, err = move(robot)
    sensed = libcosim_track(robot, f"SensorCT{robot}", start, end)
    exact = libcosim_track(robot, f"ComputedTorque{robot}", start, end)
    e_pos, e_rot = err(sensed[-1], end)
    diff = max_difference(sensed, exact)
    print(f"{robot} (libcosim, Jacobi): final error {e_pos:.2e} m, {e_rot:.2e} rad; sensed vs "
          f"exact feedback max |difference| {diff:.2e}")
    assert e_pos < 1e-4 and e_rot < 1e-3
    assert diff < 1e-9
