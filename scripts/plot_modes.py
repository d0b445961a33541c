#!/usr/bin/env python3
"""Plots the frequency responses written by `hydroride modes`.

For every operating point (scenario, controller) in DIR/frequency_response.csv it
draws, on log-log axes, the body accelerations (heave, pitch, roll), each body point's
vertical acceleration, the front-left and rear-left suspension travel and dynamic tyre
load, per metre of road height, one line per input pattern (in phase, left/right
anti-phase, front left wheel alone), with the modes of DIR/modes.json marked:
DIR/frequency_response_<scenario>_<controller>.png.

Usage: plot_modes.py DIR
"""
import argparse
import csv
import json
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_rows(path):
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        return reader.fieldnames, list(reader)


def panels(columns):
    fixed = [
        ("heave_acc_mps2_per_m", "heave acc. [(m/s$^2$)/m]"),
        ("pitch_acc_radps2_per_m", "pitch acc. [(rad/s$^2$)/m]"),
        ("roll_acc_radps2_per_m", "roll acc. [(rad/s$^2$)/m]"),
    ]
    points = [(c, c.replace("_vertical_acc_mps2_per_m", "") + " vertical acc. [(m/s$^2$)/m]")
              for c in columns if c.endswith("_vertical_acc_mps2_per_m")]
    corners = [
        ("front_left_travel_m_per_m", "front left travel [m/m]"),
        ("rear_left_travel_m_per_m", "rear left travel [m/m]"),
        ("front_left_dyn_tyre_load_N_per_m", "front left tyre load [N/m]"),
        ("rear_left_dyn_tyre_load_N_per_m", "rear left tyre load [N/m]"),
    ]
    return fixed + points + corners


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("dir", type=pathlib.Path)
    args = parser.parse_args()
    columns, rows = read_rows(args.dir / "frequency_response.csv")
    modes = {}
    modes_file = args.dir / "modes.json"
    if modes_file.exists():
        for op in json.loads(modes_file.read_text())["operating_points"]:
            modes[(op["scenario"], op["controller"])] = op["modes"]
    groups = {}
    for row in rows:
        groups.setdefault((row["scenario"], row["controller"]), {}).setdefault(row["input"], []).append(row)
    for (scenario, controller), inputs in groups.items():
        chosen = panels(columns)
        cols = 3
        nrows = (len(chosen) + cols - 1) // cols
        fig, axes = plt.subplots(nrows, cols, figsize=(4.2 * cols, 3.0 * nrows), squeeze=False)
        for ax, (column, label) in zip(axes.flat, chosen):
            # A symmetric input leaves the antisymmetric outputs at round-off; leave those
            # points out (below 1e-9 of the panel's largest value) rather than plot 1e-30.
            top = max(float(r[column]) for series in inputs.values() for r in series)
            for name, series in inputs.items():
                f = [float(r["frequency_Hz"]) for r in series]
                y = [float(r[column]) if float(r[column]) > 1e-9 * top else float("nan") for r in series]
                ax.loglog(f, y, label=name.replace("_", " "))
            for mode in modes.get((scenario, controller), []):
                if mode["frequency_Hz"] > 0 and not mode["real_eigenvalue"]:
                    ax.axvline(mode["frequency_Hz"], color="0.8", lw=0.6, zorder=0)
            ax.set_title(label, fontsize=9)
            ax.set_xlabel("frequency [Hz]", fontsize=8)
            ax.grid(True, which="both", lw=0.3)
        for ax in list(axes.flat)[len(chosen):]:
            ax.axis("off")
        axes.flat[0].legend(fontsize=7)
        fig.suptitle(f"{scenario} / {controller}: response per metre of road (grey: modes)")
        fig.tight_layout()
        out = args.dir / f"frequency_response_{scenario}_{controller}.png"
        fig.savefig(out, dpi=110)
        plt.close(fig)
        print(f"Wrote {out}")


if __name__ == "__main__":
    main()
