#!/usr/bin/env python3
"""Plots the results of `hydroride sensitivity` or `hydroride uncertainty` in DIR.

sensitivity (DIR/sensitivity.json):
  DIR/sobol_indices.png  per output, first-order and total Sobol indices of every input
                         with their bootstrap 95% intervals, inputs ranked by total index;
  DIR/morris.png         per output, the Morris mu*-sigma plane (mu*: importance; sigma:
                         nonlinearity and interactions; the line sigma = mu* is drawn).
uncertainty (DIR/uncertainty.json, DIR/samples.csv):
  DIR/histograms.png     per output, the histogram of each design over the samples;
  DIR/ecdf.png           per output, the empirical CDF of each design, with the 5/50/95%
                         quantiles marked.

Usage: /usr/bin/python3 scripts/plot_uq.py DIR
"""
import argparse
import csv
import json
import math
import pathlib

import matplotlib

matplotlib.use("Agg")  # files only, no display needed
import matplotlib.pyplot as plt  # noqa: E402  (the backend must be chosen first)
import numpy as np  # noqa: E402


def grid(count):
    columns = min(2, count)
    rows = math.ceil(count / columns)
    figure, axes = plt.subplots(rows, columns, figsize=(6.5 * columns, 4.2 * rows), squeeze=False)
    for extra in axes.flat[count:]:
        extra.set_visible(False)
    return figure, axes.flat


def plot_sobol(result, out):
    sobol = result["sobol"]
    outputs = list(sobol["outputs"].items())
    figure, axes = grid(len(outputs))
    for axis, (name, data) in zip(axes, outputs):
        inputs = sorted(data["indices"], key=lambda i: -data["indices"][i]["total"]["value"])
        x = np.arange(len(inputs))
        for offset, kind, label in ((-0.2, "first", "first-order $S_1$"), (0.2, "total", "total $S_T$")):
            values = np.array([data["indices"][i][kind]["value"] for i in inputs])
            low = np.array([data["indices"][i][kind]["low"] for i in inputs])
            high = np.array([data["indices"][i][kind]["high"] for i in inputs])
            axis.bar(x + offset, values, 0.4, label=label,
                     yerr=[np.maximum(values - low, 0), np.maximum(high - values, 0)], capsize=2)
        axis.set_xticks(x, inputs, rotation=60, ha="right", fontsize=8)
        axis.axhline(0.0, color="black", linewidth=0.5)
        verdict = "converged" if data["converged"] else "NOT converged"
        axis.set_title(f"{name} ({verdict})", fontsize=10)
        axis.set_ylabel("Sobol index (share of variance)")
        axis.legend(fontsize=8)
    figure.suptitle(f"{result['study']}: Sobol indices, {sobol['base_samples']} base samples, "
                    f"{sobol['estimator']}, 95% bootstrap intervals", fontsize=11)
    figure.tight_layout()
    figure.savefig(out / "sobol_indices.png", dpi=110)
    plt.close(figure)


def plot_morris(result, out):
    morris = result["morris"]
    outputs = list(morris["outputs"].items())
    figure, axes = grid(len(outputs))
    for axis, (name, effects) in zip(axes, outputs):
        mu_star = np.array([e["mu_star"] for e in effects.values()])
        sigma = np.array([e["sigma"] for e in effects.values()])
        axis.scatter(mu_star, sigma, s=18)
        for label, m, s in zip(effects, mu_star, sigma):
            axis.annotate(label, (m, s), fontsize=7, xytext=(3, 3), textcoords="offset points")
        top = max(mu_star.max(), sigma.max(), 1e-30) * 1.1
        axis.plot([0, top], [0, top], color="grey", linewidth=0.7, linestyle="--", label="sigma = mu*")
        axis.set_xlim(0, top)
        axis.set_ylim(0, top)
        axis.set_xlabel(f"mu* ({name} per input range)")
        axis.set_ylabel("sigma")
        axis.set_title(name, fontsize=10)
        axis.legend(fontsize=8)
    figure.suptitle(f"{result['study']}: Morris screening, {morris['trajectories']} trajectories, "
                    f"{morris['levels']} levels", fontsize=11)
    figure.tight_layout()
    figure.savefig(out / "morris.png", dpi=110)
    plt.close(figure)


def read_samples(path):
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        columns = {name: [] for name in reader.fieldnames}
        for row in reader:
            for name, value in row.items():
                columns[name].append(float(value) if value != "" else math.nan)
    return {name: np.array(values) for name, values in columns.items()}


def plot_uncertainty(result, out):
    samples = read_samples(out / "samples.csv")
    designs = [d["label"] for d in result["designs"]]
    for kind in ("histograms", "ecdf"):
        figure, axes = grid(len(result["outputs"]))
        for axis, name in zip(axes, result["outputs"]):
            for design, data in zip(designs, result["designs"]):
                values = samples[f"{design}.{name}"]
                values = np.sort(values[~np.isnan(values)])
                if kind == "histograms":
                    axis.hist(values, bins=30, alpha=0.5, label=design)
                    axis.set_ylabel("samples")
                else:
                    line, = axis.step(values, np.arange(1, len(values) + 1) / len(values), where="post",
                                      label=design)
                    for level, q in data["outputs"][name]["quantiles"].items():
                        axis.axvline(q["value"], color=line.get_color(), linewidth=0.6, linestyle=":")
                    axis.set_ylabel("empirical CDF")
            axis.set_xlabel(name)
            axis.legend(fontsize=8)
        title = "histograms" if kind == "histograms" else "empirical CDFs (dotted: 5/50/95% quantiles)"
        figure.suptitle(f"{result['study']}: {result['samples']} samples ({result['sampling']}), {title}",
                        fontsize=11)
        figure.tight_layout()
        figure.savefig(out / f"{kind}.png", dpi=110)
        plt.close(figure)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("dir", type=pathlib.Path)
    args = parser.parse_args()
    if (args.dir / "sensitivity.json").exists():
        result = json.loads((args.dir / "sensitivity.json").read_text())
        if "sobol" in result:
            plot_sobol(result, args.dir)
        if "morris" in result:
            plot_morris(result, args.dir)
    elif (args.dir / "uncertainty.json").exists():
        plot_uncertainty(json.loads((args.dir / "uncertainty.json").read_text()), args.dir)
    else:
        raise SystemExit(f"{args.dir}: no sensitivity.json or uncertainty.json")


if __name__ == "__main__":
    main()
