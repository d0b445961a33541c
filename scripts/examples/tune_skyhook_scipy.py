#!/usr/bin/env python3
"""Tune the two skyhook gains of the reference truck with scipy, through hydroride.Study.

A screen of an 8 x 8 grid of gains in one batch (one Study.evaluate call, all cores), then
scipy.optimize.minimize (Nelder-Mead) from the grid's best feasible point. The search runs
in log10(gain), where the study's variables are log-scaled; a design that breaks a
constraint is penalised by its violation. Writes OUT/tuned.json and OUT/tuned.png.

    PYTHONPATH=build/python /usr/bin/python3 scripts/examples/tune_skyhook_scipy.py
    ... --quick     # 4 s scenarios, 4 x 4 grid, 15 steps: a few seconds (the CI's run)
"""
import argparse
import json
import os
import sys

import numpy as np
from scipy.optimize import minimize

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, ".."))  # the shared plot style of scripts/
import plot_style as ps  # noqa: E402  (sets the Agg backend)

import hydroride  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--out", default="results/examples/tune_skyhook", help="output directory")
    parser.add_argument("--quick", action="store_true", help="short scenarios and a small search")
    args = parser.parse_args()

    sets = {}
    if args.quick:
        sets = {"scenario.class_c_50kmh.duration_s": 4.0, "scenario.class_c_50kmh.warmup_s": 1.0,
                "scenario.class_c_50kmh_empty.duration_s": 4.0, "scenario.class_c_50kmh_empty.warmup_s": 1.0}
    study = hydroride.Study(os.path.join(HERE, "skyhook_two_gains.toml"), sets=sets)
    print(study)
    for v in study.variables:
        print("  ", v)
    lower, upper = study.bounds[:, 0], study.bounds[:, 1]
    log_lower, log_upper = np.log10(lower), np.log10(upper)

    def gains_of(log_gains):
        """Gains in N s/m from log10 gains, inside the bounds (10**log10(b) may miss b by an ulp)."""
        return np.clip(10.0 ** np.asarray(log_gains), lower, upper)

    # The screen: every grid point in one batch.
    points = 4 if args.quick else 8
    axes = [np.linspace(lo, hi, points) for lo, hi in zip(log_lower, log_upper)]
    grid = np.array([[a, b] for a in axes[0] for b in axes[1]])
    screen = study.evaluate(gains_of(grid))
    penalised = np.where(screen.feasible, screen.objective, screen.objective + 10 * screen.violation)
    best = int(np.argmin(penalised))
    print("screen: %d designs, best %s objective %.4f (feasible: %s)"
          % (len(grid), gains_of(grid[best]), screen.objective[best], screen.feasible[best]))

    # Nelder-Mead from the screen's best, one design per call.
    path = []

    def cost(log_gains):
        log_gains = np.clip(log_gains, log_lower, log_upper)
        r = study.evaluate(gains_of(log_gains).reshape(1, -1))
        value = float(r.objective[0] + (0.0 if r.feasible[0] else 10 * r.violation[0]))
        path.append(log_gains.copy())
        return value

    found = minimize(cost, grid[best], method="Nelder-Mead",
                     bounds=list(zip(log_lower, log_upper)),
                     options={"maxfev": 15 if args.quick else 80, "xatol": 1e-3, "fatol": 1e-5})
    gains = gains_of(np.clip(found.x, log_lower, log_upper))
    final = study.evaluate(gains.reshape(1, -1))
    start = study.evaluate(study.start.reshape(1, -1))
    print("Nelder-Mead: %d evaluations, gains %s N s/m, objective %.4f (the study's start: %.4f), feasible %s"
          % (found.nfev, np.array2string(gains, precision=4), final.objective[0], start.objective[0],
             bool(final.feasible[0])))

    os.makedirs(args.out, exist_ok=True)
    summary = {
        "study": os.path.relpath(study.path), "sets": sets, "variables": study.variable_names,
        "tuned": dict(zip(study.variable_names, gains.tolist())),
        "objective": float(final.objective[0]), "feasible": bool(final.feasible[0]),
        "start_objective": float(start.objective[0]), "evaluations": int(found.nfev) + len(grid),
        "metrics": {s: dict(zip(final.metric_names, final.metrics[0, k].tolist()))
                    for k, s in enumerate(final.scenario_names)},
    }
    with open(os.path.join(args.out, "tuned.json"), "w") as f:
        json.dump(summary, f, indent=2)

    # On the gains themselves (kN s/m, log axes), not on their log10: the axes read as gains.
    fig, axes_grid = ps.figure(1, 1, figsize=(6.8, 5.6))
    ax = axes_grid[0][0]
    shape = (points, points)
    front_kN, rear_kN = 10.0 ** axes[0] / 1e3, 10.0 ** axes[1] / 1e3
    image = ax.contourf(rear_kN, front_kN, screen.objective.reshape(shape), levels=20, cmap="viridis")
    fig.colorbar(image, ax=ax, label="objective [1] (passive = 2, lower is better)")
    infeasible = ~screen.feasible
    grid_kN = 10.0 ** grid / 1e3
    # Dark-edged light markers: they stand out on the dark and the light end of the map and
    # in the legend's white box alike.
    ax.plot(grid_kN[infeasible, 1], grid_kN[infeasible, 0], "x", color="tab:red", mew=1.5, ms=7,
            label="screen: infeasible", clip_on=False)  # the grid's edge points drawn whole
    track = 10.0 ** np.array(path) / 1e3
    ax.plot(track[:, 1], track[:, 0], ".-", color="tab:orange", mec="black", mew=0.4, lw=0.9, ms=5,
            label="Nelder-Mead steps")
    ax.plot(gains[1] / 1e3, gains[0] / 1e3, "*", color="white", mec="black", mew=1.0, ms=16, label="tuned")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ps.plain_log_ticks(ax.xaxis)
    ps.plain_log_ticks(ax.yaxis)
    ax.grid(False)
    ax.set_xlabel("skyhook gain rear, c_sky_rear [kN s/m]")
    ax.set_ylabel("skyhook gain front, c_sky_front [kN s/m]")
    ax.set_title("Skyhook gains: Wk-weighted heave + pitch over passive's")
    ax.legend(loc="upper right")
    written = []
    ps.save(fig, os.path.join(args.out, "tuned.png"), written)
    print("wrote %s and %s" % (os.path.join(args.out, "tuned.json"), written[0]))

if __name__ == "__main__":
    main()
