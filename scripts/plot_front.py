#!/usr/bin/env python3
"""Plots of a `hydroride pareto` run directory.

    scripts/plot_front.py DIR [--variables NAME NAME]

DIR/front.png: the front (and the NSGA-II peer's, when it ran) over every evaluated
design, faded, with the marker designs (passive, skyhook, the paper's) labelled; on the
left up to the reference point, on the right the fronts close up.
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

    ran = [r for r in evaluations if r["status"] == "ok" and r["search"] != "-1"]
    faded = objectives(ran)
    peer_rows = [r for r in evaluations if r["phase"] == "peer" and r["feasible"] == "1"]
    peer = non_dominated(objectives(peer_rows)) if peer_rows else []
    ours = objectives(front)
    ref = summary["reference_point"]

    def draw(ax, legend):
        ax.scatter([p[0] for p in faded], [p[1] for p in faded], s=4, color="0.8",
                   label="every evaluated design, feasible or not")
        if peer:
            ax.plot([p[0] for p in peer], [p[1] for p in peer], "s", ms=4, mfc="none", color="tab:orange",
                    label=f"NSGA-II front (hypervolume {summary['peer']['hypervolume']:.4g})")
        style = dict(c=[p[2] for p in ours], cmap="viridis") if three else dict(color="tab:blue")
        points = ax.scatter([p[0] for p in ours], [p[1] for p in ours], s=18, zorder=3,
                            label=f"front (hypervolume {summary['hypervolume']:.4g})", **style)
        for marker in summary["markers"]:
            o = [marker["objectives"][n] for n in names]
            if o[0] is None:
                continue
            ax.plot(o[0], o[1], "k^", ms=8, zorder=4)
            ax.annotate(marker["name"], (o[0], o[1]), textcoords="offset points", xytext=(6, 4))
        ax.plot(ref[0], ref[1], "kx", ms=8)
        ax.annotate("reference point", (ref[0], ref[1]), textcoords="offset points", xytext=(-90, 6))
        ax.set_xlabel(labels[0] + " (ratio, 1)")
        ax.set_ylabel(labels[1] + " (ratio, 1)")
        ax.grid(True, alpha=0.3)
        if legend:
            ax.legend(loc="upper center", fontsize=8)
        return points

    # Left: everything up to the reference point; right: the fronts close up, where the
    # method and the peer differ by a few per cent.
    fig, (whole, close) = plt.subplots(1, 2, figsize=(14, 6))
    points = draw(whole, legend=True)
    draw(close, legend=False)
    if three:
        fig.colorbar(points, ax=close, label=labels[2])
    shown = ours + peer + [tuple(ref)]
    lo = [min(p[i] for p in shown) for i in range(2)]
    whole.set_xlim(lo[0] - 0.05 * (ref[0] - lo[0]), ref[0] + 0.05 * (ref[0] - lo[0]))
    whole.set_ylim(lo[1] - 0.05 * (ref[1] - lo[1]), ref[1] + 0.05 * (ref[1] - lo[1]))
    fronts = ours + peer
    if fronts:
        for i, limits in enumerate((close.set_xlim, close.set_ylim)):
            low, high = min(p[i] for p in fronts), max(p[i] for p in fronts)
            pad = 0.1 * (high - low) if high > low else 0.01 * max(abs(low), 1e-12)
            limits(low - pad, high + pad)
    whole.set_title(f"{summary['study']}: {len(front)} front points of {summary['evaluations']} evaluations")
    close.set_title("the fronts close up")
    fig.tight_layout()
    fig.savefig(os.path.join(args.dir, "front.png"), dpi=110)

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
