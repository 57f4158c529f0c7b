"""Demo co-simulation of a control system: packaging/systems/Zoro1_PID.ssp (QuinticTrajectory6
-> PID6 -> Zoro1 -> PID6) in fmpy's SSP master at 1 ms communication steps. Writes a PNG with
the joint angles against their references, the tracking errors and the motor torques as a
fraction of their limits.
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

LIMITS = np.array([40.0, 40.0, 20.0, 5.0, 5.0, 2.0])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--ssp", default="packaging/systems/Zoro1_PID.ssp")
    ap.add_argument("--master", default="fmpy", choices=list(cosim_masters.MASTERS))
    ap.add_argument("--out", default="out")
    ap.add_argument("--dist", default="dist", help="folder of the robot FMU (for its 3D view)")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    n = 6
    names = [f"{c}.{v}[{i}]" for c, v in (("robot", "q"), ("trajectory", "q_ref"), ("robot", "tau"))
             for i in range(1, n + 1)]
    r = cosim_masters.run(a.master, a.ssp, names, 2.5)
    t = r["time"]
    q = np.array([r[f"robot.q[{i}]"] for i in range(1, n + 1)])
    q_ref = np.array([r[f"trajectory.q_ref[{i}]"] for i in range(1, n + 1)])
    tau = np.array([r[f"robot.tau[{i}]"] for i in range(1, n + 1)])
    fig, ax = plt.subplots(1, 3, figsize=(15, 4.5))
    for i in range(n):
        line, = ax[0].plot(t, np.degrees(q[i]), label=f"q[{i + 1}]")
        ax[0].plot(t, np.degrees(q_ref[i]), "--", color=line.get_color(), linewidth=0.8)
        ax[1].plot(t, 1e3 * (q_ref[i] - q[i]), label=f"joint {i + 1}")
        ax[2].plot(t, tau[i] / LIMITS[i], label=f"tau[{i + 1}] / {LIMITS[i]:g} N.m")
    ax[0].set(xlabel="time (s)", ylabel="angle (deg)", title="ZORO-1 under PID6: q (solid), q_ref (dashed)")
    ax[1].set(xlabel="time (s)", ylabel="q_ref - q (mrad)", title="tracking error")
    ax[2].set(xlabel="time (s)", ylabel="torque / motor limit", title="motor torques (the ZORO-1 paper's limits)")
    for x in ax:
        x.grid(True)
        x.legend(fontsize=7)
    fig.tight_layout()
    png = os.path.join(a.out, "demo_zoro1_pid.png")
    fig.savefig(png, dpi=110)
    page = os.path.join(a.out, "demo_zoro1_pid.html")
    view(r, os.path.join(a.dist, "Zoro1.fmu"), page, output="q[2]", prefix="robot.")
    print(f"wrote {page}")
    e = np.abs(q_ref - q)
    print(f"wrote {png}: {a.master}, {len(t)} steps of 1 ms; max tracking error {e.max():.3g} rad, "
          f"final {e[:, -1].max():.2g} rad; peak torque {np.abs(tau / LIMITS[:, None]).max():.1%} of the limit")


if __name__ == "__main__":
    main()
