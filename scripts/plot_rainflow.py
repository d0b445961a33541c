#!/usr/bin/env python3
"""Rainflow range-mean matrix of one run (a `simulate --timeseries` CSV).

    scripts/plot_rainflow.py RUN.csv [--column twist_load_N] [--from-s 5] [--bins 24 16]
                             [--hydroride PATH] [--out RUN_rainflow_<column>.png]

The counting is the simulator's own (`hydroride rainflow`, ASTM E1049-85 5.4.4, the
residue as half cycles); this script only draws the matrix it writes: cycle counts by
range (vertical) and mean (horizontal) on a log colour scale, with the cycles summed per
range bin beside it, and the DEL line hydroride prints beneath. --from-s leaves the
warm-up out (the metrics count from warmup_s).

The binary: --hydroride PATH, else the HYDRORIDE environment variable, else hydroride on
PATH, else build/app/hydroride of this repository.
"""
import argparse
import math
import pathlib
import subprocess
import tempfile

import matplotlib.colors as colors

import plot_style as ps


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("csv", type=pathlib.Path, help="a time series CSV of `hydroride simulate --timeseries`")
    parser.add_argument("--column", default="twist_load_N", help="the column to count (default twist_load_N)")
    parser.add_argument("--from-s", type=float, default=None, help="count rows at or after this time (s)")
    parser.add_argument("--bins", type=int, nargs=2, default=[24, 16], metavar=("RANGE", "MEAN"),
                        help="range and mean bins (default 24 16)")
    parser.add_argument("--hydroride", help="the hydroride binary (default: $HYDRORIDE, PATH, build/app/hydroride)")
    parser.add_argument("--out", type=pathlib.Path, default=None,
                        help="the PNG (default: next to the CSV, <csv stem>_rainflow_<column>.png)")
    args = parser.parse_args()
    if not args.csv.is_file():
        raise ps.InputError(f"{args.csv}: no such file")
    binary = ps.find_hydroride(args.hydroride)
    out = args.out or args.csv.with_name(f"{args.csv.stem}_rainflow_{args.column}.png")

    with tempfile.TemporaryDirectory() as tmp:
        matrix_csv = pathlib.Path(tmp) / f"{args.column}_matrix.csv"  # rainflow writes DIR/<column>_matrix.csv
        command = [binary, "rainflow", str(args.csv), "--column", args.column, "--range-bins",
                   str(args.bins[0]), "--mean-bins", str(args.bins[1]), "--out", tmp]
        if args.from_s is not None:
            command += ["--from-s", str(args.from_s)]
        run = subprocess.run(command, capture_output=True, text=True)
        if run.returncode != 0:
            lines = (run.stderr.strip() or f"hydroride rainflow failed (exit {run.returncode})").splitlines()
            raise ps.InputError(lines[0])
        printed = run.stdout.splitlines()
        summary = next((line for line in printed if "DEL" in line), printed[0] if printed else "")
        if not matrix_csv.is_file():
            raise ps.InputError(f"hydroride rainflow wrote no matrix CSV at {matrix_csv}")
        header, body = ps.read_csv(matrix_csv)
        body = [[row[name] for name in header] for row in body]
    if len(header) < 3 or not body:
        raise ps.InputError(f"hydroride rainflow: an empty matrix for {args.column}")
    means = [float(h[len("mean_"):]) for h in header[2:]]
    range_edges = [float(body[0][0])] + [float(r[1]) for r in body]
    counts = [[float(x) for x in r[2:]] for r in body]
    mean_step = (means[1] - means[0]) if len(means) > 1 else 1.0
    mean_edges = [means[0] - mean_step / 2] + [m + mean_step / 2 for m in means]

    # Forces in kN, moments in kN m: the matrix's axes read without exponents.
    factor, unit = ps.display_scale(ps.unit_of(args.column), [abs(v) for v in range_edges + mean_edges])
    range_edges = [v / factor for v in range_edges]
    mean_edges = [v / factor for v in mean_edges]
    peak = max(max(r) for r in counts)
    fig, axes = ps.figure(1, 2, figsize=(10.5, 6.2), gridspec_kw={"width_ratios": [4, 1.3]}, sharey=True)
    ax, side = axes[0]
    masked = [[c if c > 0 else math.nan for c in r] for r in counts]
    ax.grid(False)  # a grid over the cells would hide them
    mesh = ax.pcolormesh(mean_edges, range_edges, masked, norm=colors.LogNorm(vmin=0.5, vmax=max(peak, 1.0)),
                         cmap="viridis", shading="flat")
    fig.colorbar(mesh, ax=side, label="cycles per bin (a half cycle counts 0.5)")
    ax.set_xlabel(f"cycle mean, {ps.label(args.column, unit)}")
    ax.set_ylabel(f"cycle range, {ps.label(args.column, unit)}")
    window = f" from {args.from_s:g} s" if args.from_s is not None else ""
    ax.set_title(f"{args.csv.parent.name}/{args.csv.name}{window}: rainflow of {args.column}", fontsize=10)
    per_range = [sum(r) for r in counts]
    centres = [(a + b) / 2 for a, b in zip(range_edges, range_edges[1:])]
    side.barh(centres, per_range, height=(range_edges[1] - range_edges[0]) * 0.9, color="tab:blue")
    side.set_xscale("log")
    side.set_xlabel("cycles per range bin")
    fig.supxlabel(summary, fontsize=8)
    written = []
    ps.save(fig, out, written)
    ps.report(written)


if __name__ == "__main__":
    ps.run(main, "plot_rainflow.py")
