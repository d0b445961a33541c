#!/usr/bin/env python3
"""Plots the time series written by `hydroride simulate --timeseries`.

For every scenario folder under DIR it draws the body accelerations at the centre of
gravity (heave, pitch, roll) over time and their power spectral densities, one line per
controller, like the paper's figures 9 to 13: DIR/<scenario>_time.png and
DIR/<scenario>_psd.png. A scenario set's folder holds one road, its first member; the
titles name it. The warm-up (the scenario's warmup_s, which no metric counts) is left
out of both plots.

The warm-up and the road come from the study file: --study, else studies/<DIR's name>.toml
of the repository when there is one (results/paper -> studies/paper.toml).

Usage: plot_simulation.py DIR [--study FILE] [--controllers passive,skyhook,compensated_skyhook]
"""
import argparse
import pathlib
import sys
import tomllib

import numpy as np

import plot_style as ps

SIGNALS = [  # column, panel title, PSD unit
    ("heave_acc_mps2", "heave", "(m/s²)²/Hz"),
    ("pitch_acc_radps2", "pitch", "(rad/s²)²/Hz"),
    ("roll_acc_radps2", "roll", "(rad/s²)²/Hz"),
]
SEGMENT_S = 10.0     # Welch segments: 0.1 Hz resolution
CONTENT_DECADES = 6  # the PSD axes show the 6 decades below the largest density


def merged_study(path, seen=()):
    """The study's tables with its includes beneath them (the file's own keys win)."""
    path = pathlib.Path(path).resolve()
    if path in seen:
        raise ps.InputError(f"{path}: includes itself")
    try:
        own = tomllib.loads(path.read_text())
    except OSError as error:
        raise ps.InputError(f"{path}: cannot read the study ({error.strerror})") from None
    except tomllib.TOMLDecodeError as error:
        raise ps.InputError(f"{path}: not TOML ({error})") from None
    merged = {}
    for include in own.get("include", []):
        deep_merge(merged, merged_study(path.parent / include, seen + (path,)))
    deep_merge(merged, own)
    return merged


def deep_merge(into, table):
    for key, value in table.items():
        if isinstance(value, dict) and isinstance(into.get(key), dict):
            deep_merge(into[key], value)
        else:
            into[key] = value


def first_of(grid_value):
    """The first value of a grid axis: "1..16" -> 1, [a, b] -> a."""
    if isinstance(grid_value, str) and ".." in grid_value:
        return int(grid_value.split("..")[0])
    if isinstance(grid_value, list) and grid_value:
        return grid_value[0]
    return grid_value


def recorded_runs(study):
    """{folder: (road shown, members in the folder's set or 1, warm-up in s)}."""
    scenarios, sets, runs = study.get("scenario", {}), study.get("scenario_set", {}), {}
    for name, table in scenarios.items():
        runs[name] = (name, 1, float(table.get("warmup_s", 0.0)))
    for name, table in sets.items():
        template = scenarios.get(table.get("template"), {})
        grid = table.get("grid", {})
        first = {key: first_of(value) for key, value in grid.items()}
        members = 1
        for value in grid.values():
            if isinstance(value, str) and ".." in value:
                low, high = value.split("..")
                members *= int(high) - int(low) + 1
            elif isinstance(value, list):
                members *= len(value)
        road = table.get("template", name) + "".join(f"/{k}={v}" for k, v in first.items())
        warmup = float(first.get("warmup_s", template.get("warmup_s", 0.0)))
        runs[name] = (road, members, warmup)
    return runs


def welch_psd(signal, dt):
    """One-sided PSD by averaged Hann-windowed periodograms with 50 % overlap."""
    n = min(len(signal), int(round(SEGMENT_S / dt)))
    window = np.hanning(n)
    scale = dt / np.sum(window ** 2)
    spectra = []
    for start in range(0, len(signal) - n + 1, n // 2):
        segment = signal[start:start + n] - np.mean(signal[start:start + n])
        spectrum = np.abs(np.fft.rfft(segment * window)) ** 2 * scale
        spectrum[1:-1] *= 2.0
        spectra.append(spectrum)
    return np.fft.rfftfreq(n, dt)[1:], np.mean(spectra, axis=0)[1:]


def plot_scenario(folder, controllers, run, written):
    paths = [folder / f"{c}.csv" for c in controllers]
    series = {c: ps.read_columns(p, ["time_s"] + [s[0] for s in SIGNALS])
              for c, p in zip(controllers, paths) if p.exists()}
    if not series:
        return
    road, members, warmup = run if run else (folder.name, 1, 0.0)
    if folder.name == road:
        shown = folder.name
    else:
        shown = f"{folder.name}: the road {road} (the first of the set's {members})"
    after = f"after the {warmup:g} s warm-up" if warmup > 0 else "from the start (no warm-up)"
    if run is None:
        after = "from the start (warm-up unknown: give --study)"

    # A signal that is zero for every controller (roll on a road the same on both tracks)
    # gets no panel; the title says so.
    signals = [sig for sig in SIGNALS if any(np.any(d[sig[0]] != 0.0) for d in series.values())]
    zero = [title for column, title, _ in SIGNALS if (column, title, _) not in signals]
    if zero:
        after += f"; {' and '.join(zero)} identically zero (not drawn)"
    if not signals:
        return
    height = 1.2 + 2.45 * len(signals)
    fig_t, axes_t = ps.figure(len(signals), 1, figsize=(10, height), sharex=True)
    fig_f, axes_f = ps.figure(len(signals), 1, figsize=(10, height), sharex=True)
    axes_t, axes_f = axes_t[:, 0], axes_f[:, 0]
    top_psd = {column: 0.0 for column, _, _ in signals}
    highest = 0.0
    for k, (controller, data) in enumerate(series.items()):
        look = ps.style(k)
        t = data["time_s"]
        kept = t >= warmup
        dt = t[1] - t[0]
        for ax_t, ax_f, (column, title, psd_unit) in zip(axes_t, axes_f, signals):
            y = data[column][kept]
            ax_t.plot(t[kept], y, lw=0.7, color=look["color"], label=controller)
            f, p = welch_psd(y, dt)
            if np.any(p > 0):
                ax_f.loglog(f, p, lw=1.0, color=look["color"], label=controller)
                peak = p.max()
                top_psd[column] = max(top_psd[column], peak)
                content = f[p > peak * 10.0 ** -CONTENT_DECADES]
                highest = max(highest, content.max())
            ax_t.set_ylabel(ps.label(column))
            ax_f.set_ylabel(f"PSD [{psd_unit}]")
    for ax_t, ax_f, (column, title, _) in zip(axes_t, axes_f, signals):
        ax_t.set_title(f"{title} acceleration", fontsize=10)
        ax_f.set_title(f"{title} acceleration", fontsize=10)
        if top_psd[column] > 0:
            ax_f.set_ylim(top_psd[column] * 10.0 ** -CONTENT_DECADES, top_psd[column] * 3.0)
        ax_f.grid(True, which="both", alpha=0.25)
    axes_t[-1].set_xlabel("time [s]")
    axes_f[-1].set_xlabel("frequency [Hz]")
    if highest > 0:
        axes_f[-1].set_xlim(1.0 / SEGMENT_S, highest)
    for axes in (axes_t, axes_f):
        axes[0].legend(loc="upper right", ncol=len(series))
    fig_t.suptitle(f"{shown}\nbody accelerations at the CG, {after}")
    fig_f.suptitle(f"{shown}\npower spectral densities (Welch, {SEGMENT_S:g} s Hann segments), {after}")
    ps.save(fig_t, folder.parent / f"{folder.name}_time.png", written)
    ps.save(fig_f, folder.parent / f"{folder.name}_psd.png", written)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("dir", type=pathlib.Path, help="output folder of `hydroride simulate --timeseries`")
    parser.add_argument("--study", type=pathlib.Path, help="the study file that wrote DIR (warm-up, roads)")
    parser.add_argument("--controllers", default="passive,skyhook,compensated_skyhook",
                        help="comma-separated controllers to compare")
    args = parser.parse_args()
    if not args.dir.is_dir():
        raise ps.InputError(f"{args.dir}: no such directory")
    study = args.study
    if study is None:
        guess = ps.REPOSITORY / "studies" / f"{args.dir.resolve().name}.toml"
        if guess.exists():
            study = guess
            print(f"plot_simulation.py: warm-up and roads from {guess}", file=sys.stderr)
    runs = recorded_runs(merged_study(study)) if study else {}
    controllers = [c for c in args.controllers.split(",") if c]
    written = []
    for folder in sorted(p for p in args.dir.iterdir() if p.is_dir()):
        plot_scenario(folder, controllers, runs.get(folder.name) if study else None, written)
    if not written:
        raise ps.InputError(f"{args.dir}: no time series (run simulate with --timeseries)")
    ps.report(written)


if __name__ == "__main__":
    ps.run(main, "plot_simulation.py")
