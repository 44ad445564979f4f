#!/usr/bin/env python3
"""Plots scripts/map_convergence.sh's convergence.csv files: Gradient MSE against the truth, and the change
of the map since the previous checkpoint, against env steps (one line per file, labelled NAME=CSV).

    /usr/bin/python3 scripts/plot_convergence.py sc=conv/sc/convergence.csv usc=conv/usc/convergence.csv \
        --flat 1.59 --out docs/results/table2_convergence.png
"""
import argparse
import csv

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    steps = [int(r["step"]) / 1000 for r in rows]
    grad = [float(r["gradient_mse"]) for r in rows]
    change = [(int(r["step"]) / 1000, float(r["change_gradient_mse"])) for r in rows if r["change_gradient_mse"]]
    return steps, grad, change


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("series", nargs="+", help="NAME=path/to/convergence.csv")
    ap.add_argument("--flat", type=float, help="Gradient MSE of a flat map, drawn as a line")
    ap.add_argument("--out", required=True)
    args = ap.parse_args()
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 3.6))
    for s in args.series:
        name, _, path = s.partition("=")
        if not path:
            ap.error(f"{s}: expected NAME=CSV")
        steps, grad, change = read(path)
        ax1.plot(steps, grad, marker="o", ms=3, label=name)
        ax2.plot([c[0] for c in change], [c[1] for c in change], marker="o", ms=3, label=name)
    if args.flat is not None:
        ax1.axhline(args.flat, color="grey", ls="--", lw=1, label="flat map")
    ax1.set(xlabel="env steps (k)", ylabel="Gradient MSE vs truth", title="map error (mean of 5 layouts)")
    ax2.set(xlabel="env steps (k)", ylabel="Gradient MSE vs previous map", title="change since the last checkpoint")
    ax2.set_ylim(bottom=0)
    for ax in (ax1, ax2):
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
