#!/usr/bin/env python3
"""Plots of a `hydroride pareto` run directory.

    scripts/plot_front.py DIR [--variables NAME NAME]

DIR/front.png: the front (and the NSGA-II peer's, when it ran) over every evaluated
design, faded, with the marker designs (passive, skyhook, the paper's) labelled.
DIR/front_variables.png: two design variables (default: the first two) along the front,
against the first objective. Reads DIR/front.json, DIR/front.csv and DIR/evaluations.csv.
With three objectives the third is the colour.
"""
import argparse
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def number(text):
    return float(text) if text not in ("", None) else float("nan")


def non_dominated(points):
    front = []
    for p in points:
        dominated = any(all(q[i] <= p[i] for i in range(len(p))) and q != p for q in points)
        if not dominated:
            front.append(p)
    return sorted(set(front))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("dir")
    parser.add_argument("--variables", nargs=2, metavar="NAME", help="design variables of the second plot")
    args = parser.parse_args()
    try:
        with open(os.path.join(args.dir, "front.json")) as f:
            summary = json.load(f)
        front = read_csv(os.path.join(args.dir, "front.csv"))
        evaluations = read_csv(os.path.join(args.dir, "evaluations.csv"))
    except (OSError, ValueError) as error:
        sys.exit(f"plot_front.py: {error}")

    names = [o["name"] for o in summary["objectives"]]
    labels = [o["label"] for o in summary["objectives"]]
    columns = ["obj_" + n for n in names]
    three = len(names) == 3

    def objectives(rows):
        return [tuple(number(r[c]) for c in columns) for r in rows]

    fig, ax = plt.subplots(figsize=(8, 6))
    ran = [r for r in evaluations if r["status"] == "ok" and r["search"] != "-1"]
    faded = objectives(ran)
    ax.scatter([p[0] for p in faded], [p[1] for p in faded], s=4, color="0.8", label="every evaluated design, feasible or not")
    peer_rows = [r for r in evaluations if r["phase"] == "peer" and r["feasible"] == "1"]
    if peer_rows:
        peer = non_dominated(objectives(peer_rows))
        ax.plot([p[0] for p in peer], [p[1] for p in peer], "s", ms=4, mfc="none", color="tab:orange",
                label=f"NSGA-II front (hypervolume {summary['peer']['hypervolume']:.4g})")
    ours = objectives(front)
    style = dict(c=[p[2] for p in ours], cmap="viridis") if three else dict(color="tab:blue")
    points = ax.scatter([p[0] for p in ours], [p[1] for p in ours], s=18, zorder=3,
                        label=f"front (hypervolume {summary['hypervolume']:.4g})", **style)
    if three:
        fig.colorbar(points, ax=ax, label=labels[2])
    for marker in summary["markers"]:
        o = [marker["objectives"][n] for n in names]
        if o[0] is None:
            continue
        ax.plot(o[0], o[1], "k^", ms=8, zorder=4)
        ax.annotate(marker["name"], (o[0], o[1]), textcoords="offset points", xytext=(6, 4))
    ref = summary["reference_point"]
    ax.plot(ref[0], ref[1], "kx", ms=8)
    ax.annotate("reference point", (ref[0], ref[1]), textcoords="offset points", xytext=(-90, 6))
    shown = ours + (peer if peer_rows else []) + [tuple(ref)]
    lo = [min(p[i] for p in shown) for i in range(2)]
    ax.set_xlim(lo[0] - 0.05 * (ref[0] - lo[0]), ref[0] + 0.05 * (ref[0] - lo[0]))
    ax.set_ylim(lo[1] - 0.05 * (ref[1] - lo[1]), ref[1] + 0.05 * (ref[1] - lo[1]))
    ax.set_xlabel(labels[0] + " (ratio, 1)")
    ax.set_ylabel(labels[1] + " (ratio, 1)")
    ax.set_title(f"{summary['study']}: {len(front)} front points of {summary['evaluations']} evaluations")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="upper center", fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(args.dir, "front.png"), dpi=120)

    variables = [c for c in front[0].keys() if c not in columns and c not in ("search", "eval", "phase")] if front else []
    chosen = args.variables or variables[:2]
    for name in chosen:
        if name not in variables:
            sys.exit(f"plot_front.py: --variables: '{name}' is not a design variable (they are: {', '.join(variables)})")
    if front and chosen:
        fig, axes = plt.subplots(len(chosen), 1, figsize=(8, 3 * len(chosen)), sharex=True)
        axes = axes if len(chosen) > 1 else [axes]
        x = [number(r[columns[0]]) for r in front]
        for ax, name in zip(axes, chosen):
            ax.plot(x, [number(r[name]) for r in front], "o-", ms=3)
            ax.set_ylabel(name)
            ax.grid(True, alpha=0.3)
        axes[-1].set_xlabel(labels[0] + " (ratio, 1)")
        axes[0].set_title("design variables along the front")
        fig.tight_layout()
        fig.savefig(os.path.join(args.dir, "front_variables.png"), dpi=120)
    print(f"Wrote {os.path.join(args.dir, 'front.png')} and front_variables.png")


if __name__ == "__main__":
    main()
