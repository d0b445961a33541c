#!/usr/bin/env python3
"""Rainflow range-mean matrix of one run (a `simulate --timeseries` CSV).

    scripts/plot_rainflow.py RUN.csv [--column twist_load_N] [--from-s 5] [--bins 24 16]
                             [--hydroride build/app/hydroride] [--out RUN_rainflow.png]

The counting is the simulator's own (`hydroride rainflow`, ASTM E1049-85 5.4.4, the
residue as half cycles); this script only draws the matrix it writes: cycle counts by
range (vertical) and mean (horizontal) on a log colour scale, with the cycles summed per
range bin beside it. --from-s leaves the warm-up out (the metrics count from warmup_s).
"""
import argparse
import csv
import math
import os
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.colors as colors  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("csv", help="a time series CSV of `hydroride simulate --timeseries`")
    parser.add_argument("--column", default="twist_load_N", help="the column to count (default twist_load_N)")
    parser.add_argument("--from-s", type=float, default=None, help="count rows at or after this time (s)")
    parser.add_argument("--bins", type=int, nargs=2, default=[24, 16], metavar=("RANGE", "MEAN"),
                        help="range and mean bins (default 24 16)")
    parser.add_argument("--hydroride", default=os.path.join(here, "..", "build", "app", "hydroride"),
                        help="the hydroride binary (default build/app/hydroride)")
    parser.add_argument("--out", default=None, help="the PNG (default: next to the CSV, _rainflow_<column>.png)")
    args = parser.parse_args()
    out = args.out or os.path.splitext(args.csv)[0] + "_rainflow_" + args.column + ".png"

    with tempfile.TemporaryDirectory() as tmp:
        matrix_csv = os.path.join(tmp, args.column + "_matrix.csv")  # rainflow writes DIR/<column>_matrix.csv
        command = [args.hydroride, "rainflow", args.csv, "--column", args.column, "--range-bins",
                   str(args.bins[0]), "--mean-bins", str(args.bins[1]), "--out", tmp]
        if args.from_s is not None:
            command += ["--from-s", str(args.from_s)]
        run = subprocess.run(command, capture_output=True, text=True)
        if run.returncode != 0:
            sys.exit("plot_rainflow.py: " + (run.stderr.strip() or "hydroride rainflow failed"))
        summary = run.stdout.splitlines()[0]
        with open(matrix_csv, newline="") as f:
            rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    means = [float(h[len("mean_"):]) for h in header[2:]]
    range_edges = [float(body[0][0])] + [float(r[1]) for r in body]
    counts = [[float(x) for x in r[2:]] for r in body]
    mean_step = (means[1] - means[0]) if len(means) > 1 else 1.0
    mean_edges = [means[0] - mean_step / 2] + [m + mean_step / 2 for m in means]

    unit = args.column.rsplit("_", 1)[-1] if "_" in args.column else ""
    peak = max(max(r) for r in counts)
    fig, (ax, side) = plt.subplots(1, 2, figsize=(10, 6), gridspec_kw={"width_ratios": [4, 1]}, sharey=True)
    masked = [[c if c > 0 else math.nan for c in r] for r in counts]
    mesh = ax.pcolormesh(mean_edges, range_edges, masked, norm=colors.LogNorm(vmin=0.5, vmax=max(peak, 1.0)),
                         cmap="viridis", shading="flat")
    fig.colorbar(mesh, ax=side, label="cycles (half cycles count 0.5)")
    ax.set_xlabel(f"cycle mean ({unit})")
    ax.set_ylabel(f"cycle range ({unit})")
    ax.set_title(f"{os.path.basename(args.csv)}: rainflow of {args.column}", fontsize=10)
    per_range = [sum(r) for r in counts]
    centres = [(a + b) / 2 for a, b in zip(range_edges, range_edges[1:])]
    side.barh(centres, per_range, height=(range_edges[1] - range_edges[0]) * 0.9, color="tab:blue")
    side.set_xscale("log")
    side.set_xlabel("cycles per range bin")
    fig.text(0.01, 0.01, summary, fontsize=8)
    fig.tight_layout(rect=(0, 0.03, 1, 1))
    fig.savefig(out, dpi=120)
    print("Wrote " + out)


if __name__ == "__main__":
    main()
