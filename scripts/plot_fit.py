#!/usr/bin/env python3
"""Plots a damper fit written by `hydroride fit --out DIR`.

One column per valve opening: above, the bench samples and the fitted damper curve,
force against compression velocity, the outliers (the fit's own flag: beyond 3 residual
standard deviations) as red crosses; beneath, the residuals (data - model) with the
+-3 sigma band, on the band's scale: an outlier off that scale is drawn as a red
triangle at the edge with its residual written beside it. The title gives the RMSE of
every sample and of the inliers alone (the outliers dominate the first).
Reads DIR/fit_samples.csv, DIR/fit_curve.csv and DIR/fit.json; writes DIR/fit.png.

Usage: /usr/bin/python3 scripts/plot_fit.py DIR [--out FILE]
"""
import argparse
import pathlib

import numpy as np

import plot_style as ps

PREFIX = "force_N_opening_"
SAMPLE_COLUMNS = ["velocity_m_per_s", "valve_opening", "force_N", "residual_N", "outlier"]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("dir", type=pathlib.Path, help="the --out directory of hydroride fit")
    parser.add_argument("--out", type=pathlib.Path, help="PNG to write (default DIR/fit.png)")
    args = parser.parse_args()

    samples = ps.read_columns(args.dir / "fit_samples.csv", SAMPLE_COLUMNS)
    curve = ps.read_columns(args.dir / "fit_curve.csv", ["velocity_m_per_s"])
    fit_path = args.dir / "fit.json"
    fit = ps.read_json(fit_path)
    rmse, rmse_in, sigma, r2 = (ps.field(fit, fit_path, k) for k in
                                ("rmse_N", "rmse_inliers_N", "residual_sigma_N", "r2"))
    names = [name for name in curve if name.startswith(PREFIX)]
    if not names:
        raise ps.InputError(f"{args.dir / 'fit_curve.csv'}: no {PREFIX}<x> column")
    openings = [float(name[len(PREFIX):]) for name in names]
    sigma_kN = sigma / 1e3

    # Each sample belongs to the curve of the nearest opening (all of them, when the bench
    # swept the opening continuously and the curves stand for quantiles).
    nearest = np.argmin(np.abs(samples["valve_opening"][:, None] - np.array(openings)[None, :]), axis=1)
    outliers = samples["outlier"] > 0.5
    columns = len(openings)
    fig, axes = ps.figure(2, columns, figsize=(3.4 * columns + 1.0, 6.6), sharex=True,
                          gridspec_kw={"height_ratios": [3, 1.5]})
    velocity = curve["velocity_m_per_s"]
    limit = max(6 * sigma_kN, 1e-6)  # the residual panels' half height, kN
    for c, (opening, name) in enumerate(zip(openings, names)):
        top, bottom = axes[0][c], axes[1][c]
        mine = nearest == c
        out, inl = mine & outliers, mine & ~outliers
        v, force, residual = samples["velocity_m_per_s"], samples["force_N"] / 1e3, samples["residual_N"] / 1e3
        top.plot(velocity, curve[name] / 1e3, color="C0", lw=1.5, label="fitted model")
        top.plot(v[inl], force[inl], ".", color="k", ms=4, label="bench data")
        top.plot(v[out], force[out], "x", color="C3", ms=7, mew=1.5, label="outliers (beyond 3σ)")
        top.set_title(f"valve opening $x_e$ = {opening:g}", fontsize=10)
        bottom.axhspan(-3 * sigma_kN, 3 * sigma_kN, color="C0", alpha=0.12, lw=0, label="±3σ")
        bottom.axhline(0.0, color="C0", lw=1)
        bottom.plot(v[inl], residual[inl], ".", color="k", ms=4)
        inside = out & (np.abs(residual) <= limit)
        bottom.plot(v[inside], residual[inside], "x", color="C3", ms=7, mew=1.5)
        for sign, marker in ((1, "^"), (-1, "v")):
            off = out & (sign * residual > limit)
            bottom.plot(v[off], np.full(off.sum(), sign * limit * 0.92), marker, color="C3", ms=6)
            for x, r in zip(v[off], residual[off]):
                bottom.annotate(f"{r:+.0f} kN", (x, sign * limit * 0.92), textcoords="offset points",
                                xytext=(0, -6 * sign), rotation=90, ha="center",
                                va="top" if sign > 0 else "bottom", fontsize=7, color="C3")
        bottom.set_ylim(-limit, limit)
        bottom.set_xlabel("compression velocity [m/s]")
        if c == 0:
            top.set_ylabel("damper force [kN]")
            bottom.set_ylabel("residual [kN]")
            top.legend(loc="upper left")
            bottom.legend(loc="lower left", fontsize=7)
    count, used = int(outliers.sum()), int(fit.get("samples_used", len(outliers)))
    fig.suptitle(
        f"Damper fit: model {fit.get('model', '?')}, loss {fit.get('loss', '?')}, {used} samples\n"
        f"RMSE {rmse_in / 1e3:.3g} kN over the {used - count} inliers, {rmse / 1e3:.3g} kN over every sample "
        f"({count} outliers beyond 3σ, σ = {sigma_kN:.3g} kN); R² = {r2:.4f}", fontsize=11)
    written = []
    ps.save(fig, args.out or args.dir / "fit.png", written)
    ps.report(written)


if __name__ == "__main__":
    ps.run(main, "plot_fit.py")
