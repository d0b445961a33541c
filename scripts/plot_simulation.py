#!/usr/bin/env python3
"""Plots the time series written by `hydroride simulate --timeseries`.

For every scenario folder under DIR it draws the body accelerations over time
(heave, pitch, roll) and their power spectral densities, one line per controller,
like the paper's figures 9 to 13: DIR/<scenario>_time.png and DIR/<scenario>_psd.png.

Usage: plot_simulation.py DIR [--controllers passive,skyhook,compensated_skyhook]
"""
import argparse
import csv
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

SIGNALS = [
    ("heave_acc_mps2", "vertical acceleration [m/s$^2$]", "m$^2$/s$^4$/Hz"),
    ("pitch_acc_radps2", "pitch acceleration [rad/s$^2$]", "rad$^2$/s$^4$/Hz"),
    ("roll_acc_radps2", "roll acceleration [rad/s$^2$]", "rad$^2$/s$^4$/Hz"),
]


def read_series(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, data = rows[0], np.array(rows[1:], dtype=float)
    return {name: data[:, k] for k, name in enumerate(header)}


def welch_psd(signal, dt, segment_s=10.0):
    """One-sided PSD by averaged Hann-windowed periodograms with 50 % overlap."""
    n = min(len(signal), int(round(segment_s / dt)))
    window = np.hanning(n)
    scale = 1.0 / (np.sum(window ** 2) / dt)
    step = n // 2
    spectra = []
    for start in range(0, len(signal) - n + 1, step):
        segment = signal[start:start + n] - np.mean(signal[start:start + n])
        spectrum = np.abs(np.fft.rfft(segment * window)) ** 2 * scale
        spectrum[1:-1] *= 2.0
        spectra.append(spectrum)
    return np.fft.rfftfreq(n, dt), np.mean(spectra, axis=0)


def plot_scenario(folder, controllers):
    series = {c: read_series(folder / f"{c}.csv") for c in controllers if (folder / f"{c}.csv").exists()}
    if not series:
        return []
    fig_t, axes_t = plt.subplots(3, 1, figsize=(10, 8), sharex=True)
    fig_f, axes_f = plt.subplots(3, 1, figsize=(10, 8), sharex=True)
    for controller, data in series.items():
        t = data["time_s"]
        dt = t[1] - t[0]
        for k, (column, label, psd_unit) in enumerate(SIGNALS):
            axes_t[k].plot(t, data[column], lw=0.6, label=controller)
            axes_t[k].set_ylabel(label)
            f, p = welch_psd(data[column], dt)
            if np.any(p[1:] > 0):
                axes_f[k].semilogy(f[1:], p[1:], lw=0.9, label=controller)
            else:  # e.g. no roll on a road that is the same on both tracks
                axes_f[k].text(0.5, 0.5, "identically zero", transform=axes_f[k].transAxes, ha="center")
            axes_f[k].set_ylabel(f"PSD [{psd_unit}]")
    axes_t[-1].set_xlabel("time [s]")
    axes_f[-1].set_xlabel("frequency [Hz]")
    axes_f[-1].set_xlim(0, 20)
    for axes in (axes_t, axes_f):
        axes[0].legend(loc="upper right")
        for ax in axes:
            ax.grid(True, alpha=0.3)
    fig_t.suptitle(f"{folder.name}: body accelerations at the CG")
    fig_f.suptitle(f"{folder.name}: power spectral densities")
    outputs = [folder.parent / f"{folder.name}_time.png", folder.parent / f"{folder.name}_psd.png"]
    for fig, out in zip((fig_t, fig_f), outputs):
        fig.tight_layout()
        fig.savefig(out, dpi=110)
        plt.close(fig)
    return outputs


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("dir", type=pathlib.Path, help="output folder of `hydroride simulate --timeseries`")
    parser.add_argument("--controllers", default="passive,skyhook,compensated_skyhook",
                        help="comma-separated controllers to compare")
    args = parser.parse_args()
    controllers = [c for c in args.controllers.split(",") if c]
    written = []
    for folder in sorted(p for p in args.dir.iterdir() if p.is_dir()):
        written += plot_scenario(folder, controllers)
    if not written:
        raise SystemExit(f"plot_simulation.py: no time series under {args.dir} (run simulate with --timeseries)")
    for path in written:
        print(f"wrote {path}")


if __name__ == "__main__":
    main()
