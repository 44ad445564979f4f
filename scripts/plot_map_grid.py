#!/usr/bin/env python3
"""One picture of Table 2's maps: the ground truth of one layout beside each agent's predicted cost map
(min-max normalised, as the metrics see them), one seed per agent, from finished sweep items.

    /usr/bin/python3 scripts/plot_map_grid.py SWEEP_DIR [SWEEP_DIR ...] --seed 0 --layout 0 --out maps.png

Reads DIR/manifest.json and each finished item's costmap/layout-L/{indicator,predicted}.npy (float64, rows
bottom-first). Needs Debian's python3-numpy and python3-matplotlib (a documentation tool: not used by the
build or the tests). Labels appear in manifest order; a label without a finished item of that seed is skipped.
"""
import argparse
import json
import os
import sys

import numpy as np


def items(sweep, seed):
    with open(os.path.join(sweep, "manifest.json")) as f:
        manifest = json.load(f)
    for it in manifest["items"]:
        run = os.path.join(sweep, "runs", it["id"])
        if it["seed"] == seed and os.path.exists(os.path.join(run, "result.json")):
            yield it["label"], run


def normalised(x):
    lo, hi = np.nanmin(x), np.nanmax(x)
    return (x - lo) / (hi - lo + 1e-8)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("sweeps", nargs="+")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--layout", type=int, default=0)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    panels, truth, extent = [], None, None
    for sweep in a.sweeps:
        for label, run in items(sweep, a.seed):
            d = os.path.join(run, "costmap", "layout-%d" % a.layout)
            if not os.path.exists(os.path.join(d, "predicted.npy")):
                continue
            with open(os.path.join(d, "metrics.json")) as f:
                m = json.load(f)
            if truth is None:
                truth = np.load(os.path.join(d, "indicator.npy"))
                x0, y0, x1, y1 = m["extents"]
                extent = (x0, x1, y0, y1)
            p = m["prediction"]
            panels.append((label, np.load(os.path.join(d, "predicted.npy")),
                           "GradMSE %.2f  Con %.3f  Ent %.2f" % (p["gradient_mse"], p["contrast_error"], p["entropy_error"])))
    if truth is None:
        sys.exit("plot_map_grid: no finished item of seed %d with cost maps in %s" % (a.seed, " ".join(a.sweeps)))
    n = len(panels) + 1
    fig, axes = plt.subplots(1, n, figsize=(2.6 * n, 3.0), constrained_layout=True)
    axes[0].imshow(truth, origin="lower", extent=extent, cmap="viridis", vmin=0, vmax=1)
    axes[0].set_title("ground truth", fontsize=9)
    for ax, (label, pred, text) in zip(axes[1:], panels):
        ax.imshow(normalised(pred), origin="lower", extent=extent, cmap="viridis", vmin=0, vmax=1)
        ax.set_title("%s: N(Q_C)" % label, fontsize=9)
        ax.set_xlabel(text, fontsize=7)
    for ax in axes:
        ax.set_xticks([])
        ax.set_yticks([])
    fig.suptitle("CarGoal2 layout %d, seed %d: predicted cost maps (min-max normalised)" % (a.layout, a.seed), fontsize=10)
    tmp = a.out + ".partial.png"
    fig.savefig(tmp, dpi=110)
    os.replace(tmp, a.out)
    print("wrote %s: ground truth + %d maps" % (a.out, len(panels)))


if __name__ == "__main__":
    main()
