"""The serial arms' joint-range stops (joint[i].q_min/q_max, stop.stiffness, stop.damping): off
by default, so the free dynamics stay the paper's; on, a joint pushed by a constant torque comes to
rest where the stop's spring holds it, with the energy balance closed."""
import fmpy
import numpy as np
import pytest

from conftest import DIST


@pytest.mark.parametrize("arm, joint, tau", [("Zoro1", 2, 5.0), ("RRRArm", 3, 2.0)])
def test_a_pushed_joint_rests_on_its_stop_and_runs_free_without(arm, joint, tau):
    """No gravity, joint `joint` pushed by `tau` N·m towards a range end set at 0.3 rad, viscous
    friction 2 on every joint. Stops off: the joint runs past 0.3 rad. On (k = 1e3 N·m/rad,
    d = 1e2 N·m·s/rad²): at rest the spring alone holds the torque (damper and friction vanish
    at rest), q = 0.3 + tau/k to 1e-6 rad; T + V + E_dissipated − W_input constant."""
    fmu = str(DIST / f"{arm}.fmu")
    k, q_max = 1e3, 0.3
    desc = fmpy.read_model_description(fmu)
    n = sum(1 for v in desc.modelVariables if v.name.startswith("tau["))
    common = {"g": 0.0, f"tau[{joint}]": tau, f"joint[{joint}].q_max": q_max}
    common.update({f"joint[{i}].viscous": 2.0 for i in range(1, n + 1)})
    names = [f"q[{joint}]", f"qd[{joint}]", "energy.kinetic", "energy.potential",
             "energy.dissipated", "energy.input"]
    free = fmpy.simulate_fmu(fmu, stop_time=1.0, output_interval=0.01, start_values=common,
                             output=names, relative_tolerance=1e-9)
    assert free[f"q[{joint}]"][-1] > q_max + 0.1
    held = fmpy.simulate_fmu(fmu, stop_time=8.0, output_interval=0.01,
                             start_values={**common, "stop.stiffness": k, "stop.damping": 1e2},
                             output=names, relative_tolerance=1e-9)
    rest = q_max + tau / k
    q_end = held[f"q[{joint}]"][-1]
    print(f"{arm}: q[{joint}] at 8 s {q_end:.9f} (static {rest:.9f})")
    assert abs(q_end - rest) < 1e-6
    assert abs(held[f"qd[{joint}]"][-1]) < 1e-5
    balance = (held["energy.kinetic"] + held["energy.potential"] + held["energy.dissipated"]
               - held["energy.input"])
    drift = np.max(np.abs(balance - balance[0])) / held["energy.input"][-1]
    print(f"{arm}: energy balance drift {drift:.1e} of the input work")
    assert drift < 1e-6
