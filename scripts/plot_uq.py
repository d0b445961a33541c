#!/usr/bin/env python3
"""Plots the results of `hydroride sensitivity` or `hydroride uncertainty` in DIR.

sensitivity (DIR/sensitivity.json):
  DIR/sobol_indices.png  per output, first-order and total Sobol indices of every input
                         with their bootstrap 95% intervals, inputs ranked by total index;
  DIR/morris.png         per output, the Morris mu*-sigma plane (mu*: importance; sigma:
                         nonlinearity and interactions; the line sigma = mu* is drawn),
                         both in the output's unit, the labels placed clear of each other.
uncertainty (DIR/uncertainty.json, DIR/samples.csv):
  DIR/histograms.png     per output, the histogram of each design over the samples;
  DIR/ecdf.png           per output, the empirical CDF of each design, with the 5/50/95%
                         quantiles marked.
Every panel is titled with the metric's name and unit.

Usage: /usr/bin/python3 scripts/plot_uq.py DIR
"""
import argparse
import math
import pathlib

import numpy as np

import plot_style as ps


def grid(count):
    columns = min(2, count)
    rows = math.ceil(count / columns)
    fig, axes = ps.figure(rows, columns, figsize=(6.5 * columns, 4.4 * rows))
    for extra in axes.flat[count:]:
        extra.set_visible(False)
    return fig, axes.flat


def plot_sobol(result, path, written):
    sobol = ps.field(result, path, "sobol")
    outputs = list(ps.field(sobol, path, "outputs").items())
    fig, axes = grid(len(outputs))
    for axis, (name, data) in zip(axes, outputs):
        indices = data["indices"]
        inputs = sorted(indices, key=lambda i: -indices[i]["total"]["value"])
        x = np.arange(len(inputs))
        for k, (offset, kind, text) in enumerate(((-0.2, "first", "first-order $S_1$"),
                                                 (0.2, "total", "total $S_T$"))):
            values = np.array([indices[i][kind]["value"] for i in inputs])
            low = np.array([indices[i][kind]["low"] for i in inputs])
            high = np.array([indices[i][kind]["high"] for i in inputs])
            axis.bar(x + offset, values, 0.4, label=text, color=ps.COLOURS[k],
                     yerr=[np.maximum(values - low, 0), np.maximum(high - values, 0)], capsize=2)
        axis.set_xticks(x, [i.replace("_", " ") for i in inputs], rotation=50, ha="right", fontsize=8)
        axis.axhline(0.0, color="black", linewidth=0.5)
        verdict = "converged" if data.get("converged") else "NOT converged"
        axis.set_title(f"{ps.label(name)} ({verdict})", fontsize=10)
        axis.set_ylabel("Sobol index [share of the variance]")
        axis.legend()
    fig.suptitle(f"{result.get('study', '')}: Sobol indices, {sobol['base_samples']} base samples, "
                 f"{sobol['estimator']} estimator, 95% bootstrap intervals", fontsize=11)
    ps.save(fig, path.parent / "sobol_indices.png", written)


def plot_morris(result, path, written):
    morris = ps.field(result, path, "morris")
    outputs = list(ps.field(morris, path, "outputs").items())
    fig, axes = grid(len(outputs))
    placed = []
    for axis, (name, effects) in zip(axes, outputs):
        order = sorted(effects, key=lambda i: -effects[i]["mu_star"])  # the important labelled first
        mu_star = np.array([effects[i]["mu_star"] for i in order])
        sigma = np.array([effects[i]["sigma"] for i in order])
        axis.scatter(mu_star, sigma, s=18, color=ps.COLOURS[0], zorder=3)
        top = max(mu_star.max(), sigma.max(), 1e-30) * 1.15
        axis.plot([0, top], [0, top], color="grey", linewidth=0.7, linestyle="--", label="σ = μ*")
        axis.set_xlim(0, top)
        axis.set_ylim(0, top)
        unit = ps.unit_of(name)
        axis.set_xlabel(f"μ*, mean |elementary effect| [{unit}]")
        axis.set_ylabel(f"σ of the elementary effects [{unit}]")
        axis.set_title(ps.label(name), fontsize=10)
        axis.legend(loc="upper left")
        placed.append((axis, mu_star, sigma, [i.replace("_", " ") for i in order]))
    fig.suptitle(f"{result.get('study', '')}: Morris screening, {morris['trajectories']} trajectories, "
                 f"{morris['levels']} levels (effects over each input's whole range)", fontsize=11)
    for axis, mu_star, sigma, texts in placed:
        ps.label_points(axis, mu_star, sigma, texts)
    ps.save(fig, path.parent / "morris.png", written)


def plot_uncertainty(result, path, written):
    samples_path = path.parent / "samples.csv"
    designs = ps.field(result, path, "designs")
    outputs = ps.field(result, path, "outputs")
    columns = [f"{d['label']}.{name}" for d in designs for name in outputs]
    samples = ps.read_columns(samples_path, columns)
    for kind in ("histograms", "ecdf"):
        fig, axes = grid(len(outputs))
        for axis, name in zip(axes, outputs):
            every = np.concatenate([samples[f"{d['label']}.{name}"] for d in designs])
            edges = np.histogram_bin_edges(every[np.isfinite(every)], bins=30)
            for k, design in enumerate(designs):
                values = samples[f"{design['label']}.{name}"]
                values = np.sort(values[np.isfinite(values)])
                colour = ps.COLOURS[k % len(ps.COLOURS)]
                if kind == "histograms":
                    axis.hist(values, bins=edges, alpha=0.35, color=colour)
                    axis.hist(values, bins=edges, histtype="step", color=colour, lw=1.2, label=design["label"])
                    axis.set_ylabel("samples per bin")
                else:
                    axis.step(values, np.arange(1, len(values) + 1) / len(values), where="post", color=colour,
                              label=design["label"])
                    for q in design["outputs"][name]["quantiles"].values():
                        axis.axvline(q["value"], color=colour, linewidth=0.7, linestyle=":")
                    axis.set_ylabel("empirical CDF")
            axis.set_xlabel(ps.label(name))
            axis.legend(title="design", title_fontsize=8)
        title = "histograms" if kind == "histograms" else "empirical CDFs (dotted: 5/50/95% quantiles)"
        fig.suptitle(f"{result.get('study', '')}: {result['samples']} samples ({result['sampling']}), {title}",
                     fontsize=11)
        ps.save(fig, path.parent / f"{kind}.png", written)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("dir", type=pathlib.Path, help="the --out directory of hydroride sensitivity or uncertainty")
    args = parser.parse_args()
    written = []
    if (args.dir / "sensitivity.json").exists():
        path = args.dir / "sensitivity.json"
        result = ps.read_json(path)
        if "sobol" in result:
            plot_sobol(result, path, written)
        if "morris" in result:
            plot_morris(result, path, written)
    elif (args.dir / "uncertainty.json").exists():
        path = args.dir / "uncertainty.json"
        plot_uncertainty(ps.read_json(path), path, written)
    else:
        raise ps.InputError(f"{args.dir}: no sensitivity.json or uncertainty.json")
    ps.report(written)


if __name__ == "__main__":
    ps.run(main, "plot_uq.py")
