"""Demo co-simulation: the RRRArm FMU in fmpy under a torque profile.

Joint 1 gets a slow sinusoidal torque; joints 2 and 3 follow a PD law evaluated by the master
(so the FMU runs inside a real feedback loop at 1 ms communication steps), joint 2 holding a
fixed angle against gravity, joint 3 tracking a chirp. Writes a PNG with the joint angles and the end-effector path.
"""
import argparse
import os

import fmpy
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from fmpy.fmi2 import FMU2Slave  # noqa: E402


def run(fmu_path, stop=4.0, h=1e-3):
    md = fmpy.read_model_description(fmu_path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    unzipped = fmpy.extract(fmu_path)
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipped,
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName="arm")
    fmu.instantiate()
    fmu.setupExperiment(tolerance=1e-8, startTime=0.0)
    fmu.enterInitializationMode()
    fmu.setReal([vr["q0[2]"]], [0.3])
    fmu.exitInitializationMode()
    outs = ["q[1]", "q[2]", "q[3]", "ee.p[1]", "ee.p[2]", "ee.p[3]"]
    rows = []
    t = 0.0
    q2_ref = 0.3
    while t < stop - 1e-12:
        q = fmu.getReal([vr[n] for n in outs[:3]])
        qd2, qd3 = fmu.getReal([vr["qd[2]"], vr["qd[3]"]])
        q3_ref = 0.6 * np.sin(2 * np.pi * (0.25 + 0.25 * t) * t)
        tau = [1.5 * np.sin(np.pi * t),
               -40.0 * (q[1] - q2_ref) - 4.0 * qd2 + 6.0,
               -6.0 * (q[2] - q3_ref) - 0.4 * qd3]
        fmu.setReal([vr["tau[1]"], vr["tau[2]"], vr["tau[3]"]], tau)
        rows.append([t] + fmu.getReal([vr[n] for n in outs]))
        fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        t += h
    fmu.terminate()
    fmu.freeInstance()
    return np.array(rows)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--fmu", default="dist/RRRArm.fmu")
    ap.add_argument("--out", default="out")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    r = run(a.fmu)
    fig = plt.figure(figsize=(11, 4.5))
    ax = fig.add_subplot(1, 2, 1)
    for k in range(3):
        ax.plot(r[:, 0], np.degrees(r[:, 1 + k]), label=f"q[{k + 1}]")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("joint angle (deg)")
    ax.set_title("RRRArm under a torque profile (fmpy, 1 ms steps)")
    ax.legend()
    ax.grid(True)
    ax3 = fig.add_subplot(1, 2, 2, projection="3d")
    ax3.plot(r[:, 4], r[:, 5], r[:, 6])
    ax3.set_xlabel("x (m)")
    ax3.set_ylabel("y (m)")
    ax3.set_zlabel("z (m)")
    ax3.set_title("end-effector path")
    fig.tight_layout()
    png = os.path.join(a.out, "demo_rrr_arm.png")
    fig.savefig(png, dpi=110)
    print(f"wrote {png}: {len(r)} steps, final q = {np.round(r[-1, 1:4], 4)} rad")


if __name__ == "__main__":
    main()
