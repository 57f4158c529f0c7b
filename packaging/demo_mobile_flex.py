"""Demo co-simulation of the flexible mobile manipulator (Korayem & Shafei):
packaging/systems/MobileFlex2_PID.ssp (QuinticTrajectory3 -> PID3 -> MobileFlex2, constant wheel
torques) in libcosim (the Open Simulation Platform's master) at 0.1 ms communication steps.
Writes a PNG with the joint angles against their references, the platform's path, and the
end-effector height of the flexible arm against its rigid counterpart (Korayem & Shafei's Fig. 6).
"""
import argparse
import os
import sys

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cosim_masters  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
from robofmu.view import view  # noqa: E402

STEP = 1e-4  # packaging/systems.rs MOBILE_FLEX2.step: why 0.1 ms, see there


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--ssp", default="packaging/systems/MobileFlex2_PID.ssp")
    ap.add_argument("--master", default="libcosim", choices=list(cosim_masters.MASTERS))
    ap.add_argument("--out", default="out")
    ap.add_argument("--dist", default="dist", help="folder of the robot FMU (for its 3D view)")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    names = [f"robot.q[{i}]" for i in (1, 2)] + [f"controller.q_ref[{i}]" for i in (1, 2)]
    names += ["robot.base.x", "robot.base.y", "robot.ee.p[3]", "robot.ee.p_rigid[3]"]
    names += [f"robot.link[{i}].bending_y.delta[1]" for i in (1, 2)]
    names += ["robot.base.phi", "robot.wheelR.angle", "robot.wheelL.angle"]
    r = cosim_masters.run(a.master, a.ssp, names, 3.0, step=STEP)
    t = r["time"]
    fig, ax = plt.subplots(1, 3, figsize=(15, 4.5))
    for i in (1, 2):
        line, = ax[0].plot(t, r[f"robot.q[{i}]"], label=f"q[{i}]")
        ax[0].plot(t, r[f"controller.q_ref[{i}]"], "--", color=line.get_color(), linewidth=0.8)
    ax[0].set(xlabel="time (s)", ylabel="angle (rad)",
              title="MobileFlex2 under PID3: q (solid), q_ref (dashed)")
    ax[1].plot(r["robot.base.x"], r["robot.base.y"])
    ax[1].set(xlabel="x (m)", ylabel="y (m)", title="platform point A, wheel torques 0.2 N.m")
    ax[1].axis("equal")
    ax[2].plot(t, 1e3 * (r["robot.ee.p[3]"] - r["robot.ee.p_rigid[3]"]))
    ax[2].set(xlabel="time (s)", ylabel="z flexible - z rigid (mm)",
              title="end-effector height: flexible about rigid (Korayem & Shafei, Fig. 6)")
    for x in ax:
        x.grid(True)
    ax[0].legend(fontsize=8)
    fig.tight_layout()
    png = os.path.join(a.out, "demo_mobile_flex_pid.png")
    fig.savefig(png, dpi=110)
    page = os.path.join(a.out, "demo_mobile_flex_pid.html")
    view(r, os.path.join(a.dist, "MobileFlex2.fmu"), page, output="ee.p[3]", prefix="robot.")
    print(f"wrote {page}")
    e = max(np.abs(r[f"robot.q[{i}]"] - r[f"controller.q_ref[{i}]"]).max() for i in (1, 2))
    dz = r["robot.ee.p[3]"] - r["robot.ee.p_rigid[3]"]
    print(f"wrote {png}: {a.master}, {len(t)} steps of {STEP * 1e3:g} ms; max tracking error "
          f"{e:.3g} rad; base at ({r['robot.base.x'][-1]:.3f}, {r['robot.base.y'][-1]:.3f}) m; "
          f"tip deflection {1e3 * dz.min():.2f} to {1e3 * dz.max():.2f} mm")


if __name__ == "__main__":
    main()
