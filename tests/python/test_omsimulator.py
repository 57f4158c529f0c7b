"""Every shipped SSP system of packaging/systems/ in OMSimulator, the fourth master
(packaging/cosim_masters.py), over its default experiment (stop time, communication step of
the SSD's annotations).

OMSimulator's ordering, measured: its fixed-step master steps every FMU from the values of the
previous communication point (Jacobi, like libcosim, ecos and fmpy.ssp), but at every
communication point it passes the values on along the connections until they settle, so an
output that depends directly on a connected input reaches the next FMU in the same exchange:
the trajectory's new reference reaches the robot through the controller's torque at once, and
each feedback loop has one step of delay fewer than in the other three masters (its ZORO-1 q
leads libcosim's by about one step). So it is compared with a master that has exactly that
ordering (tests/python/propagating_master.py, on fmpy): equal to 1e-9 relative, the difference
of two runs of the same FMUs, the same steps and the same tolerance (OMSimulator accumulates its
clock, fmpy-side steps are k h: 5e-12 measured on Zoro1_PID). Against libcosim the difference
is that one step of delay per loop, an O(h) effect: halving the step halves it.
"""
import pathlib
import re
import zipfile

import numpy as np
import pytest
from fmpy.ssp.ssd import read_ssd

import propagating_master
from control_systems import SYSTEMS, cosim_masters, ssp_path

SHIPPED = ["GoughStewart_ComputedTorque", "GoughStewart_SensorCT", "MobileFlex2_PID", "MobileFlex3_PID",
           "Quattro_ComputedTorque", "Quattro_SensorCT", "RRR_ComputedTorque", "RRR_PID",
           "Zoro1_ComputedTorque", "Zoro1_PID"]


def experiment(ssp):
    """(stop time, communication step) of the SSD's default experiment and master annotation."""
    with zipfile.ZipFile(ssp) as z:
        text = z.read("SystemStructure.ssd").decode()
    stop = float(re.search(r'<ssd:DefaultExperiment [^>]*stopTime="([^"]+)"', text).group(1))
    step = float(re.search(r'<oms:FixedStepMaster [^>]*stepSize="([^"]+)"', text).group(1))
    osp = float(re.search(r'<osp:FixedStepAlgorithm baseStepSize="([^"]+)"', text).group(1))
    assert step == osp, f"{ssp}: OMSimulator's step {step} differs from OSP's {osp}"
    return stop, step


def robot_signals(ssp):
    """Every connector of the robot: its states and outputs, and the forces it receives."""
    robot = next(c for c in read_ssd(ssp).system.elements if c.name == "robot")
    return [f"robot.{c.name}" for c in robot.connectors]


def relative_difference(a, b, names):
    return max(float(np.max(np.abs(a[n] - b[n]) / (1.0 + np.abs(b[n])))) for n in names)


def test_the_shipped_systems_are_these():
    """A system added to or dropped from `packaging systems` fails here until SHIPPED (the
    scope of the tests below) follows."""
    assert sorted(p.stem for p in pathlib.Path(SYSTEMS).glob("*.ssp")) == SHIPPED


@pytest.mark.parametrize("name", SHIPPED)
def test_omsimulator_runs_the_system_with_its_ordering(name):
    ssp = ssp_path(name)
    stop, step = experiment(ssp)
    names = robot_signals(ssp)
    oms = cosim_masters.run("omsimulator", ssp, names, stop, step)
    ref = propagating_master.run(ssp, names, stop, step)
    assert np.abs(oms["time"] - ref["time"]).max() < 1e-12
    finite = all(np.all(np.isfinite(oms[n])) for n in names)
    d = relative_difference(oms, ref, names)
    print(f"{name}: {len(oms['time'])} steps of {step} s in OMSimulator; against a master of the same "
          f"ordering (fmpy): max relative difference {d:.1e} over {len(names)} robot signals")
    assert finite
    assert d < 1e-9


def test_omsimulator_and_libcosim_differ_by_one_step_of_delay_per_loop():
    """RRR_PID at 1 ms and 0.5 ms in OMSimulator and libcosim: the joint angles differ (the
    ordering shows: more than 1e-6 rad) and the difference falls in proportion to the step
    (first order: ratio 2 within 20 %)."""
    ssp = ssp_path("RRR_PID")
    stop, _ = experiment(ssp)
    names = [f"robot.q[{i}]" for i in (1, 2, 3)]
    diff = {}
    for h in (1e-3, 5e-4):
        oms = cosim_masters.run("omsimulator", ssp, names, stop, h)
        lc = cosim_masters.run("libcosim", ssp, names, stop, h)
        diff[h] = max(float(np.abs(oms[n] - lc[n]).max()) for n in names)
    ratio = diff[1e-3] / diff[5e-4]
    print(f"RRR_PID, OMSimulator vs libcosim: max |dq| {diff[1e-3]:.2e} rad at 1 ms, {diff[5e-4]:.2e} rad at "
          f"0.5 ms, ratio {ratio:.2f} (first order: 2)")
    assert diff[1e-3] > 1e-6
    assert 1.6 < ratio < 2.4
