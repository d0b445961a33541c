#!/usr/bin/env python3
"""Plots the frequency responses written by `hydroride modes`.

For every operating point (scenario, controller) in DIR/frequency_response.csv it
draws, on log-log axes, the body accelerations (heave, pitch, roll), each body point's
vertical acceleration, the front-left and rear-left suspension travel and dynamic tyre
load, per metre of road height, one line per input pattern (in phase, left/right
anti-phase, front left wheel alone), with the modes of DIR/modes.json marked (grey
lines) and listed in the spare panel: DIR/frequency_response_<scenario>_<controller>.png.

Usage: plot_modes.py DIR
"""
import argparse
import pathlib

import numpy as np

import plot_style as ps

# A response per metre of road below this is round-off (a physical one is above 1e-3).
ROUND_OFF = 1e-9
CORNER_COLUMNS = ["front_left_travel_m_per_m", "rear_left_travel_m_per_m",
                  "front_left_dyn_tyre_load_N_per_m", "rear_left_dyn_tyre_load_N_per_m"]


def panels(columns):
    body = ["heave_acc_mps2_per_m", "pitch_acc_radps2_per_m", "roll_acc_radps2_per_m"]
    points = [c for c in columns if c.endswith("_vertical_acc_mps2_per_m")]
    return [c for c in body + points + CORNER_COLUMNS if c in columns]


def modes_of(path):
    """{(scenario, controller): modes} of modes.json, or {} without one."""
    if not path.exists():
        return {}
    data = ps.read_json(path)
    return {(op["scenario"], op["controller"]): op["modes"] for op in ps.field(data, path, "operating_points")}


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("dir", type=pathlib.Path, help="the --out directory of hydroride modes")
    args = parser.parse_args()
    path = args.dir / "frequency_response.csv"
    columns, rows = ps.read_csv(path, ["scenario", "controller", "input", "frequency_Hz"])
    chosen = panels(columns)
    if not chosen:
        raise ps.InputError(f"{path}: none of the response columns (e.g. heave_acc_mps2_per_m)")
    modes = modes_of(args.dir / "modes.json")
    groups = {}
    for row in rows:
        groups.setdefault((row["scenario"], row["controller"]), {}).setdefault(row["input"], []).append(row)
    written = []
    for (scenario, controller), inputs in groups.items():
        cols = 3
        nrows = (len(chosen) + 1 + cols - 1) // cols  # one panel more: the list of modes
        fig, axes = ps.figure(nrows, cols, figsize=(4.3 * cols, 3.1 * nrows))
        these = [m for m in modes.get((scenario, controller), []) if m["frequency_Hz"] > 0
                 and not m["real_eigenvalue"]]
        for ax, column in zip(axes.flat, chosen):
            values = {name: ps.numbers(path, series, column) for name, series in inputs.items()}
            # A symmetric input leaves the antisymmetric outputs at round-off; leave those
            # points out (below 1e-9 of the panel's largest value) rather than plot 1e-30.
            top = max(np.nanmax(v) for v in values.values())
            if top < ROUND_OFF:  # e.g. roll under a law that cancels it: no curve of round-off
                ax.text(0.5, 0.5, f"zero to round-off\n(largest value {top:.1g})", transform=ax.transAxes,
                        ha="center", va="center")
                ax.set_xscale("log")
                ax.set_xlim(min(ps.numbers(path, s, "frequency_Hz").min() for s in inputs.values()),
                            max(ps.numbers(path, s, "frequency_Hz").max() for s in inputs.values()))
                ax.set_yticks([])
                values = {}
            for k, (name, series) in enumerate(inputs.items() if values else []):
                f = ps.numbers(path, series, "frequency_Hz")
                y = np.where(values[name] > 1e-9 * top, values[name], np.nan)
                ax.loglog(f, y, color=ps.style(k)["color"], lw=1.2, label=name.replace("_", " "))
            for mode in these:
                ax.axvline(mode["frequency_Hz"], color="0.65", lw=0.6, zorder=0)
            ax.set_title(ps.label(column), fontsize=9)
            ax.set_xlabel("frequency [Hz]", fontsize=8)
            ax.grid(True, which="both", lw=0.3)
        spare = list(axes.flat)[len(chosen):]
        for ax in spare:
            ax.axis("off")
        axes.flat[0].legend(title="road input", fontsize=7, title_fontsize=7)
        if these and spare:
            lines = [f"{m['name']}: {m['frequency_Hz']:.2f} Hz, ζ = {m['damping_ratio']:.2f}" for m in these]
            spare[0].text(0.02, 0.98, "modes (grey lines)\n" + "\n".join(lines), transform=spare[0].transAxes,
                          va="top", fontsize=8, family="monospace")
        fig.suptitle(f"{scenario} / {controller}: response per metre of road height")
        ps.save(fig, args.dir / f"frequency_response_{scenario}_{controller}.png", written)
    ps.report(written)


if __name__ == "__main__":
    ps.run(main, "plot_modes.py")
