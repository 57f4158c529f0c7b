"""The summary figure of a study: the plotted quantity over the varied parameters (a line
for one parameter, a heatmap for a grid of two, scatter plots otherwise) and, for a random
study, its histogram. Runs that did not finish are marked, not dropped silently."""
import os

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def summary(study, table, path):
    q = study.plot_quantity
    rows = table.to_pydict()
    y = np.array(rows[q], dtype=float)
    ok = np.array([s == "ok" for s in rows["status"]])
    names = [p.name for p in study.parameters]
    failed = int((~ok).sum())
    panels = len(names) + (1 if study.random else 0)
    if not study.random and len(names) == 2:
        panels = 1
    fig, axes = plt.subplots(1, panels, figsize=(5.2 * panels, 4.2), squeeze=False)
    axes = list(axes.flat)
    if not study.random and len(names) == 2:
        xs, ys = (sorted(set(rows[n])) for n in names)
        grid = np.full((len(ys), len(xs)), np.nan)
        for a, b, v in zip(rows[names[0]], rows[names[1]], y):
            grid[ys.index(b), xs.index(a)] = v
        ax = axes[0]
        im = ax.imshow(grid, origin="lower", aspect="auto", cmap="viridis")
        ax.set_xticks(range(len(xs)), [f"{v:.3g}" for v in xs])
        ax.set_yticks(range(len(ys)), [f"{v:.3g}" for v in ys])
        for (i, j), v in np.ndenumerate(grid):
            ax.text(j, i, "failed" if np.isnan(v) else f"{v:.3g}", ha="center", va="center",
                    fontsize=7, color="w")
        ax.set_xlabel(names[0])
        ax.set_ylabel(names[1])
        fig.colorbar(im, ax=ax, label=q)
    else:
        for ax, n in zip(axes, names):
            x = np.array(rows[n], dtype=float)
            order = np.argsort(x)
            if study.random:
                ax.scatter(x[ok], y[ok], s=6)
            else:
                ax.plot(x[order][ok[order]], y[order][ok[order]], "o-")
                if len(set(x)) > 2 and np.all(x > 0) and x.max() / x.min() > 100:
                    ax.set_xscale("log")
            for xf in x[~ok]:
                ax.axvline(xf, color="r", lw=0.8, alpha=0.5)
            ax.set_xlabel(n)
            ax.set_ylabel(q)
            ax.grid(True)
        if study.random:
            ax = axes[-1]
            ax.hist(y[ok], bins=max(10, int(np.sqrt(ok.sum()))))
            ax.set_xlabel(q)
            ax.set_ylabel("runs")
            ax.set_title(f"mean {np.mean(y[ok]):.4g}, std {np.std(y[ok]):.3g}, "
                         f"p95 {np.percentile(y[ok], 95):.4g}" if ok.any() else "no run finished",
                         fontsize=9)
    fig.suptitle(f"{study.name}: {len(y)} runs" + (f", {failed} did not finish (red)" if failed else ""))
    fig.tight_layout()
    tmp = path + ".tmp.png"
    fig.savefig(tmp, dpi=100)
    plt.close(fig)
    os.replace(tmp, path)
