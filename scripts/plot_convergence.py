#!/usr/bin/env python3
"""Plots how a design study converged, from the evaluations.csv `hydroride optimize` writes.

Three panels, into DIR/convergence.png (or --out):
  1. every evaluation's objective in the order they were made (feasible points in their
     search's colour and marker, infeasible ones grey, failed runs left out), with the
     best feasible objective so far over the whole run and the reference design's;
  2. the best feasible objective so far of each search against its own evaluations
     (one colour and line style per search: 14 searches never share a style);
  3. the design variables of the best feasible point so far, each scaled to its range
     over the run, against the evaluations.
evaluations.csv is git-ignored: `hydroride optimize STUDY --out DIR` writes it again.

Usage: /usr/bin/python3 scripts/plot_convergence.py DIR [--out FILE]
"""
import argparse
import math
import pathlib

import numpy as np

import plot_style as ps

REQUIRED = ["search", "eval", "phase", "algorithm", "objective", "feasible", "status"]


def best_so_far(values, feasible):
    best, out = math.inf, []
    for value, ok in zip(values, feasible):
        if ok and value < best:
            best = value
        out.append(best if math.isfinite(best) else np.nan)
    return np.array(out)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("dir", type=pathlib.Path, help="the --out directory of hydroride optimize")
    parser.add_argument("--out", type=pathlib.Path, help="PNG to write (default DIR/convergence.png)")
    args = parser.parse_args()

    path = args.dir / "evaluations.csv"
    header, rows = ps.read_csv(path, REQUIRED)
    variables = header[header.index("algorithm") + 1:header.index("objective")]
    reference = [r for r in rows if r["phase"] == "reference"]
    every_search = ps.numbers(path, rows, "search")
    runs = [r for r, s in zip(rows, every_search) if s >= 0]
    if not runs:
        raise ps.InputError(f"{path}: no search evaluations to plot")
    objective = ps.numbers(path, runs, "objective")
    feasible = np.array([r["feasible"] == "1" for r in runs])
    ran = np.array([r["status"] == "ok" for r in runs])
    search = ps.numbers(path, runs, "search").astype(int)
    order = np.arange(len(runs))
    searches = sorted(set(search))
    looks = {s: ps.style(k) for k, s in enumerate(searches)}
    reference_objective = float(ps.numbers(path, reference, "objective")[0]) if reference else None

    fig, axes = ps.figure(3, 1, figsize=(11, 12))
    ax = axes[0][0]
    ax.scatter(order[ran & ~feasible], objective[ran & ~feasible], s=4, color="0.78", label="infeasible",
               rasterized=True)
    for s in searches:
        mine = feasible & (search == s)
        if mine.any():
            ax.scatter(order[mine], objective[mine], s=7, color=looks[s]["color"], marker=looks[s]["marker"],
                       rasterized=True)
    ax.plot(order, best_so_far(objective, feasible), color="black", lw=1.6, label="best feasible so far")
    if reference_objective is not None:
        ax.axhline(reference_objective, color="black", ls="--", lw=1, label=f"reference ({reference_objective:g})")
    if feasible.any():
        low = np.nanmin(objective[feasible])
        top = reference_objective if reference_objective is not None else np.nanmax(objective[feasible])
        ax.set_ylim(low - 0.05 * (top - low), top + 0.25 * (top - low))
    ax.set_xlabel("evaluation (in the order they were made)")
    ax.set_ylabel("objective [1] (lower is better)")
    ax.set_title(f"{args.dir.name}: {len(runs)} evaluations in {len(searches)} searches "
                 "(feasible points in their search's colour and marker)")
    ax.legend(loc="upper right")

    ax = axes[1][0]
    for s in searches:
        mine = [r for r, own in zip(runs, search) if own == s]
        evals = ps.numbers(path, mine, "eval")
        curve = best_so_far(ps.numbers(path, mine, "objective"), [r["feasible"] == "1" for r in mine])
        if np.isfinite(curve).any():
            ax.step(evals + 1, curve, where="post", lw=1.3, color=looks[s]["color"], linestyle=looks[s]["linestyle"],
                    label=f"{s}: {mine[0]['algorithm']}")
    if reference_objective is not None:
        ax.axhline(reference_objective, color="black", ls="--", lw=1)
    if feasible.any():
        ax.set_ylim(axes[0][0].get_ylim())
    ax.set_xscale("log")  # most of a search's progress is in its first tens of evaluations
    ps.plain_log_ticks(ax.xaxis)
    ax.set_xlabel("evaluation within the search (counted from 1, log axis)")
    ax.set_ylabel("best feasible objective so far [1]")
    ax.set_title("each search on its own (searches without a feasible point not drawn)", fontsize=10)
    ax.legend(loc="center left", bbox_to_anchor=(1.01, 0.5), title="search: algorithm", title_fontsize=8)

    ax = axes[2][0]
    best, current, best_rows = math.inf, None, []
    for r, ok, value in zip(runs, feasible, objective):
        if ok and value < best:
            best, current = value, r
        best_rows.append(current)
    for k, name in enumerate(variables):
        column = ps.numbers(path, runs, name)
        # A gain searched over decades is placed in its range by its logarithm.
        logarithmic = ps.spans_decades(column)
        to_scale = np.log10 if logarithmic else (lambda v: v)
        low, high = to_scale(np.nanmin(column)), to_scale(np.nanmax(column))
        span = high - low if high > low else 1.0
        trace = np.array([(to_scale(float(b[name])) - low) / span if b else np.nan for b in best_rows])
        look = ps.style(k)
        ax.plot(order, trace, lw=1.3, color=look["color"], linestyle=look["linestyle"], label=name.replace("_", " ") + (" (log)" if logarithmic else ""))
    ax.set_ylim(-0.05, 1.05)
    ax.set_xlabel("evaluation (in the order they were made)")
    ax.set_ylabel("best design so far: each variable over its range\nin the run (of its log where it spans decades)")
    ax.legend(loc="center left", bbox_to_anchor=(1.01, 0.5), title="design variable", title_fontsize=8)

    written = []
    ps.save(fig, args.out or args.dir / "convergence.png", written)
    ps.report(written)


if __name__ == "__main__":
    ps.run(main, "plot_convergence.py")
