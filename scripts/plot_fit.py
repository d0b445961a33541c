#!/usr/bin/env python3
"""Plots a damper fit written by `hydroride fit --out DIR`.

One column per valve opening: above, the bench samples (gross outliers, beyond 3 residual
standard deviations, as red crosses) and the fitted damper curve, force against
compression velocity; beneath, the residuals (data - model) with the +-3 sigma band.
Reads DIR/fit_samples.csv, DIR/fit_curve.csv and DIR/fit.json; writes DIR/fit.png.

Usage: /usr/bin/python3 scripts/plot_fit.py DIR [--out FILE]
"""
import argparse
import csv
import json
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

PREFIX = "force_N_opening_"


def read_columns(path):
    with open(path, newline="") as f:
        rows = [row for row in csv.reader(f) if row and not row[0].startswith("#")]
    header, data = rows[0], np.array(rows[1:], dtype=float)
    return {name: data[:, k] for k, name in enumerate(header)}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("dir", type=pathlib.Path)
    parser.add_argument("--out", type=pathlib.Path, help="PNG to write (default DIR/fit.png)")
    args = parser.parse_args()

    samples = read_columns(args.dir / "fit_samples.csv")
    curve = read_columns(args.dir / "fit_curve.csv")
    fit = json.loads((args.dir / "fit.json").read_text())
    openings = [float(name[len(PREFIX):]) for name in curve if name.startswith(PREFIX)]
    names = [name for name in curve if name.startswith(PREFIX)]
    sigma_kN = fit["residual_sigma_N"] / 1e3

    # Each sample belongs to the curve of the nearest opening (all of them, when the bench
    # swept the opening continuously and the curves stand for quantiles).
    nearest = np.argmin(np.abs(samples["valve_opening"][:, None] - np.array(openings)[None, :]), axis=1)
    columns = len(openings)
    figure, axes = plt.subplots(2, columns, figsize=(3.6 * columns + 1.0, 6.5), sharex=True,
                                gridspec_kw={"height_ratios": [3, 1.4]}, squeeze=False)
    velocity = curve["velocity_m_per_s"]
    for c, (x, name) in enumerate(zip(openings, names)):
        top, bottom = axes[0][c], axes[1][c]
        mine = nearest == c
        outlier = mine & (samples["outlier"] > 0.5)
        inlier = mine & ~outlier
        top.plot(velocity, curve[name] / 1e3, color="C0", lw=1.5, label="fitted model")
        top.plot(samples["velocity_m_per_s"][inlier], samples["force_N"][inlier] / 1e3, ".", color="k",
                 ms=4, label="bench data")
        top.plot(samples["velocity_m_per_s"][outlier], samples["force_N"][outlier] / 1e3, "x", color="C3",
                 ms=6, label="outliers (> 3 s)")
        top.set_title(f"valve opening x_e = {x:g}")
        top.grid(alpha=0.3)
        bottom.axhspan(-3 * sigma_kN, 3 * sigma_kN, color="C0", alpha=0.12, lw=0)
        bottom.axhline(0.0, color="C0", lw=1)
        bottom.plot(samples["velocity_m_per_s"][inlier], samples["residual_N"][inlier] / 1e3, ".", color="k", ms=4)
        # The band, not the outliers, sets the scale: the outliers are pinned to its edge.
        limit = max(6 * sigma_kN, 1e-6)
        clipped = np.clip(samples["residual_N"][outlier] / 1e3, -limit, limit)
        bottom.plot(samples["velocity_m_per_s"][outlier], clipped, "x", color="C3", ms=6)
        bottom.set_ylim(-limit * 1.1, limit * 1.1)
        bottom.set_xlabel("compression velocity v [m/s]")
        bottom.grid(alpha=0.3)
        if c == 0:
            top.set_ylabel("damper force [kN]")
            bottom.set_ylabel("residual [kN]")
            top.legend(loc="upper left", fontsize=8)
    figure.suptitle(
        f"Damper fit, model {fit['model']}, loss {fit['loss']}: RMSE {fit['rmse_N'] / 1e3:.3g} kN "
        f"({fit['rmse_inliers_N'] / 1e3:.3g} kN within 3 s), R$^2$ = {fit['r2']:.5f}, "
        f"s = {sigma_kN:.3g} kN, {fit['samples_used']} samples")
    figure.tight_layout()
    out = args.out or args.dir / "fit.png"
    figure.savefig(out, dpi=110)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
