"""Motor sizing along a quintic move (the ZORO-1 paper, §3.1, its Fig. 7 for our parameters).

The move: every joint 0 -> 60 deg in 1.5 s, rest to rest (QuinticTrajectory FMU). The ZORO-1 paper's
own trajectories (its Figs. 4-6) did not survive extraction; this move drives all joints at
once through configurations where the gravity loads change (upper arm tilted 60 deg forward,
forearm and wrist pitched), at a pick-and-place pace (peak 1.31 rad/s, 2.69 rad/s^2), and it
is the move the controllers track in packaging/systems, so sizing and control agree.

The torques are the InverseDynamics FMU's (RNEA, default parameters) at 1 ms samples; RMS is
over the 1.5 s of the move. The worst static holding torque |g_i(q)| over all poses is found
on a 45-deg grid of the outward joints, refined by Nelder-Mead from the best grid points; it
sizes a motor that must hold any pose, which the move alone does not.

Writes <out>/motor_sizing.md (tables), <out>/motor_sizing_<arm>.csv and
<out>/motor_sizing_<arm>.png (torque curves per joint, gravity part dashed).
"""
import argparse
import csv
import itertools
import os

import fmpy
import matplotlib
import numpy as np
from fmpy.fmi2 import FMU2Slave
from scipy.optimize import minimize

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ARMS = {
    # name: (joints, trajectory FMU, inverse-dynamics FMU, motor limits N.m, what the limits are)
    "zoro1": (6, "QuinticTrajectory6", "InverseDynamicsZoro1", [40.0, 40.0, 20.0, 5.0, 5.0, 2.0],
              "the ZORO-1 paper's motor limits (doc/models.md §2)"),
    "rrr": (3, "QuinticTrajectory3", "InverseDynamicsRRR", [3.0, 30.0, 5.0],
            "ours: 2 x max(peak of this move, worst holding torque), rounded up to one significant digit"),
}
MOVE_END, MOVE_TIME, H = np.pi / 3, 1.5, 1e-3


class Unit:
    def __init__(self, path, params=None):
        md = fmpy.read_model_description(path)
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.fmu = FMU2Slave(guid=md.guid, unzipDirectory=fmpy.extract(path),
                             modelIdentifier=md.coSimulation.modelIdentifier, instanceName="u")
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        if params:
            self.set(params)
        self.fmu.exitInitializationMode()
        self.t = 0.0

    def set(self, values):
        self.fmu.setReal([self.vr[k] for k in values], [float(v) for v in values.values()])

    def get(self, names):
        return np.array(self.fmu.getReal([self.vr[n] for n in names]))

    def step(self, h):
        self.fmu.doStep(self.t, h)
        self.t += h

    def free(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


def sizing(arm, dist):
    n, traj_id, id_id, limits, _ = ARMS[arm]
    J = range(1, n + 1)
    traj = Unit(os.path.join(dist, f"{traj_id}.fmu"),
                {**{f"q_end[{i}]": MOVE_END for i in J}, "move_time": MOVE_TIME})
    inv = Unit(os.path.join(dist, f"{id_id}.fmu"))
    refs = [f"{v}_ref[{i}]" for v in ("q", "qd", "qdd") for i in J]
    ins = [f"{v}[{i}]" for v in ("q", "qd", "qdd") for i in J]
    taus, gravs, ts = [], [], []
    steps = int(round(MOVE_TIME / H))
    for k in range(steps + 1):
        inv.set(dict(zip(ins, traj.get(refs))))
        taus.append(inv.get([f"tau[{i}]" for i in J]))
        gravs.append(inv.get([f"tau_gravity[{i}]" for i in J]))
        ts.append(k * H)
        if k < steps:
            traj.step(H)

    def gravity(q):
        inv.set({**{f"q[{i}]": q[i - 1] for i in J}, **{f"qd[{i}]": 0.0 for i in J}, **{f"qdd[{i}]": 0.0 for i in J}})
        return inv.get([f"tau_gravity[{i}]" for i in J])

    # Worst holding torque: q1 (a vertical axis on both arms) changes no gravity torque.
    grid = np.radians(np.arange(-180, 180, 45))
    pts = [np.array((0.0,) + c) for c in itertools.product(grid, repeat=n - 1)]
    g_grid = np.array([np.abs(gravity(q)) for q in pts])
    worst = g_grid.max(axis=0)
    for i in range(n):
        for k in np.argsort(g_grid[:, i])[-3:]:
            res = minimize(lambda x: -abs(gravity(np.concatenate(([0.0], x)))[i]), pts[k][1:],
                           method="Nelder-Mead", options={"xatol": 1e-6, "fatol": 1e-9})
            worst[i] = max(worst[i], -res.fun)
    traj.free()
    inv.free()
    tau, grav = np.array(taus).T, np.array(gravs).T
    rows = []
    for i in range(n):
        rows.append({"joint": i + 1, "peak": np.abs(tau[i]).max(), "rms": np.sqrt(np.mean(tau[i] ** 2)),
                     "peak_gravity": np.abs(grav[i]).max(), "worst_holding": worst[i], "limit": limits[i]})
    return np.array(ts), tau, grav, rows


def plot(arm, t, tau, grav, rows, path):
    n = tau.shape[0]
    cols = 3
    fig, axes = plt.subplots((n + cols - 1) // cols, cols, figsize=(12, 3.2 * ((n + cols - 1) // cols)), squeeze=False)
    for i, ax in enumerate(axes.flat):
        if i >= n:
            ax.axis("off")
            continue
        r = rows[i]
        ax.plot(t, tau[i], label="tau (RNEA)")
        ax.plot(t, grav[i], "--", label="gravity part")
        ax.set_title(f"joint {i + 1}: peak {r['peak']:.3g}, RMS {r['rms']:.3g} N.m (limit {r['limit']:g})", fontsize=9)
        ax.set_xlabel("time (s)")
        ax.set_ylabel("torque (N.m)")
        ax.grid(True)
        if i == 0:
            ax.legend(fontsize=8)
    fig.suptitle(f"{arm}: inverse-dynamics torques, every joint 0 -> 60 deg in {MOVE_TIME} s (quintic)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--dist", default="dist")
    ap.add_argument("--out", default="out")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    md = ["# Motor sizing along the quintic reference move", "",
          f"Every joint 0 -> 60 deg in {MOVE_TIME} s, rest to rest; torques of the InverseDynamics FMUs "
          "(default parameters, 0.5 kg payload) at 1 ms samples; RMS over the move; worst holding torque "
          "= max over all poses of the static gravity torque.", ""]
    for arm in ARMS:
        t, tau, grav, rows = sizing(arm, a.dist)
        with open(os.path.join(a.out, f"motor_sizing_{arm}.csv"), "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0]))
            w.writeheader()
            w.writerows(rows)
        plot(arm, t, tau, grav, rows, os.path.join(a.out, f"motor_sizing_{arm}.png"))
        md += [f"## {arm} (limits: {ARMS[arm][4]})", "",
               "| joint | peak (N.m) | RMS (N.m) | peak gravity part (N.m) | worst holding (N.m) | limit (N.m) | peak / limit |",
               "|---|---|---|---|---|---|---|"]
        for r in rows:
            md.append(f"| {r['joint']} | {r['peak']:.4g} | {r['rms']:.4g} | {r['peak_gravity']:.4g} | "
                      f"{r['worst_holding']:.4g} | {r['limit']:g} | {r['peak'] / r['limit']:.1%} |")
        md.append("")
    path = os.path.join(a.out, "motor_sizing.md")
    with open(path, "w") as f:
        f.write("\n".join(md))
    print("\n".join(md))
    print(f"wrote {path} and the CSV/PNG files in {a.out}/")


if __name__ == "__main__":
    main()
