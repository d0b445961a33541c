#!/usr/bin/env python3
"""Plots how a design study converged, from the evaluations.csv `hydroride optimize` writes.

Three panels, into DIR/convergence.png (or --out):
  1. every evaluation's objective in the order they were made (feasible points coloured
     by search, infeasible ones grey, failed runs left out), with the best feasible
     objective so far over the whole run and the reference design's objective;
  2. the best feasible objective so far of each search against its own evaluations;
  3. the design variables of the best feasible point so far, each scaled to its range
     over the run, against the evaluations.

Usage: /usr/bin/python3 scripts/plot_convergence.py DIR [--out FILE]
"""
import argparse
import csv
import math
import pathlib

import matplotlib

matplotlib.use("Agg")  # files only, no display needed
import matplotlib.pyplot as plt  # noqa: E402  (the backend must be chosen first)
import numpy as np  # noqa: E402


def read_rows(path):
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        return reader.fieldnames, list(reader)


def variable_columns(header):
    """The design variables sit between `algorithm` and `objective`."""
    return header[header.index("algorithm") + 1:header.index("objective")]


def best_so_far(values, feasible):
    best, out = math.inf, []
    for value, ok in zip(values, feasible):
        if ok and value < best:
            best = value
        out.append(best if math.isfinite(best) else np.nan)
    return np.array(out)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("dir", type=pathlib.Path, help="the --out directory of hydroride optimize")
    parser.add_argument("--out", type=pathlib.Path, help="PNG to write (default DIR/convergence.png)")
    args = parser.parse_args()

    header, rows = read_rows(args.dir / "evaluations.csv")
    variables = variable_columns(header)
    reference = [r for r in rows if r["phase"] == "reference"]
    runs = [r for r in rows if int(r["search"]) >= 0]
    if not runs:
        raise SystemExit(f"{args.dir}/evaluations.csv: no search evaluations to plot")
    objective = np.array([float(r["objective"]) for r in runs])
    feasible = np.array([r["feasible"] == "1" for r in runs])
    ran = np.array([r["status"] == "ok" for r in runs])
    search = np.array([int(r["search"]) for r in runs])
    order = np.arange(len(runs))

    fig, axes = plt.subplots(3, 1, figsize=(10, 11))
    ax = axes[0]
    ax.scatter(order[ran & ~feasible], objective[ran & ~feasible], s=4, color="0.75", label="infeasible")
    ax.scatter(order[feasible], objective[feasible], s=5, c=search[feasible], cmap="tab20",
               label="feasible (colour: search)")
    ax.plot(order, best_so_far(objective, feasible), color="black", lw=1.5, label="best feasible so far")
    if reference:
        ax.axhline(float(reference[0]["objective"]), color="black", ls="--", lw=1, label="reference")
    if feasible.any():
        low = np.nanmin(objective[feasible])
        top = float(reference[0]["objective"]) if reference else np.nanmax(objective[feasible])
        ax.set_ylim(low - 0.05 * (top - low), top + 0.25 * (top - low))
    ax.set_xlabel("evaluation (in the order they were made)")
    ax.set_ylabel("objective (lower is better)")
    ax.set_title(f"{args.dir.name}: {len(runs)} evaluations in {search.max() + 1} searches")
    ax.legend(loc="upper right", fontsize=8)

    ax = axes[1]
    for s in sorted(set(search)):
        mine = [r for r in runs if int(r["search"]) == s]
        evals = np.array([int(r["eval"]) for r in mine])
        values = np.array([float(r["objective"]) for r in mine])
        ok = np.array([r["feasible"] == "1" for r in mine])
        curve = best_so_far(values, ok)
        if np.isfinite(curve).any():
            ax.step(evals, curve, where="post", lw=1, label=f"{s}: {mine[0]['algorithm']}")
    if reference:
        ax.axhline(float(reference[0]["objective"]), color="black", ls="--", lw=1)
    if feasible.any():
        ax.set_ylim(axes[0].get_ylim())
    ax.set_xlabel("evaluation within the search")
    ax.set_ylabel("best feasible objective so far")
    ax.legend(loc="upper right", fontsize=7, ncol=2)

    ax = axes[2]
    best, current, best_rows = math.inf, None, []
    for r, ok, value in zip(runs, feasible, objective):
        if ok and value < best:
            best, current = value, r
        best_rows.append(current)
    for name in variables:
        column = np.array([float(r[name]) for r in runs])
        low, high = np.nanmin(column), np.nanmax(column)
        span = high - low if high > low else 1.0
        trace = np.array([(float(b[name]) - low) / span if b else np.nan for b in best_rows])
        ax.plot(order, trace, lw=1.2, label=name)
    ax.set_ylim(-0.05, 1.05)
    ax.set_xlabel("evaluation (in the order they were made)")
    ax.set_ylabel("best design so far\n(each variable over its range in the run)")
    ax.legend(loc="upper right", fontsize=7, ncol=2)

    fig.tight_layout()
    out = args.out or args.dir / "convergence.png"
    fig.savefig(out, dpi=110)
    print(f"Wrote {out}")


if __name__ == "__main__":
    main()
