#!/usr/bin/env python3
"""Plot a CSV of numeric columns (as the hydroride commands write them) to a PNG.

The first column (or --x-column) goes on the x-axis and the others (or --columns) are
drawn as lines. Axis labels come from the column names and their unit suffixes:
x_m -> "x [m]", velocity_m_per_s -> "velocity [m/s]", force_N_opening_0.05 ->
"force [N], opening 0.05".

With --psd (for a road CSV x_m,z_left_m,z_right_m) each track's power spectral density
is estimated (Welch: Hann window, 50 % overlap) and drawn on log-log axes against the
ISO 8608 class lines G_d(n) = G_d(n0) (n / n0)^-2, so the road's class can be read off.

    python3 scripts/plot_csv.py road.csv --out road.png --title "class C"
    python3 scripts/plot_csv.py road.csv --psd --out road_psd.png
    python3 scripts/plot_csv.py damper.csv --columns force_N_opening_0.05,force_N_opening_1 \
        --out damper.png
"""

import argparse
import math
import sys

import numpy as np

import plot_style as ps  # the shared look: no tick offsets, long colour cycle, opaque legends

plt = ps.plt
# Unit suffixes of column names (the shared table).
UNITS = ps.UNITS

# ISO 8608 classes: geometric mean G_d(n0) = 4^(k+1) 1e-6 m^3, k = 1 (A) .. 8 (H).
ISO_CLASSES = [(chr(ord("A") + k - 1), 4.0 ** (k + 1) * 1e-6) for k in range(1, 9)]
ISO_N0 = 0.1
ISO_BAND = (0.011, 2.83)


class CsvError(Exception):
    """A problem with the input, reported as one line."""


def split_name(name):
    """(quantity, unit, rest) of a column name; unit is None when it has no known suffix."""
    tokens = name.split("_")
    for i in range(1, len(tokens)):
        for pattern, unit in UNITS:
            if tuple(tokens[i:i + len(pattern)]) == pattern:
                rest = " ".join(tokens[i + len(pattern):])
                return " ".join(tokens[:i]), unit, rest
    return " ".join(tokens), None, ""


def label(name):
    quantity, unit, rest = split_name(name)
    text = quantity if unit is None else f"{quantity} [{unit}]"
    return f"{text}, {rest}" if rest else text


def read_csv(path):
    """Header names and a 2-D array of rows; '#' comments and blank lines are skipped."""
    try:
        with open(path, encoding="utf-8-sig") as handle:
            lines = handle.read().splitlines()
    except OSError as error:
        raise CsvError(f"{path}: cannot read the file ({error.strerror})") from None
    names, rows = None, []
    for number, line in enumerate(lines, start=1):
        text = line.split("#", 1)[0].strip()
        if not text:
            continue
        cells = [cell.strip().strip('"') for cell in text.split(",")]
        if names is None:
            names = cells
            continue
        if len(cells) != len(names):
            raise CsvError(f"{path}: row {number}: {len(cells)} cells, the header has {len(names)}")
        row = []
        for name, cell in zip(names, cells):
            try:
                value = float(cell)
            except ValueError:
                message = f'{path}: row {number}, column {name}: "{cell}" is not a number'
                raise CsvError(message) from None
            row.append(value)
        rows.append(row)
    if names is None:
        raise CsvError(f"{path}: empty file, expected a header row of column names")
    if len(rows) < 2:
        raise CsvError(f"{path}: fewer than 2 data rows, nothing to plot")
    return names, np.array(rows)


def welch_psd(z, dx):
    """One-sided PSD of a uniformly sampled signal: frequencies (1/x unit) and density."""
    # Segments long enough to resolve the bottom of the ISO 8608 band (about n_min / 2).
    wanted = 2 ** math.ceil(math.log2(1.0 / (0.5 * ISO_BAND[0] * dx)))
    segment = min(wanted, 2 ** int(math.floor(math.log2(len(z)))))
    window = np.hanning(segment + 1)[:-1]  # periodic Hann
    scale = 2.0 * dx / np.sum(window ** 2)
    total, count = np.zeros(segment // 2 + 1), 0
    for first in range(0, len(z) - segment + 1, segment // 2):
        piece = z[first:first + segment]
        spectrum = np.fft.rfft(window * (piece - piece.mean()))
        total += scale * np.abs(spectrum) ** 2
        count += 1
    frequency = np.fft.rfftfreq(segment, dx)
    return frequency[1:], total[1:] / count


def plot_lines(figure, x_name, x, series):
    """One panel per unit, so forces, pressures and rates each get a readable scale."""
    groups = {}
    for name, y in series:
        groups.setdefault(split_name(name)[1], []).append((name, y))
    axes = figure.subplots(len(groups), 1, sharex=True, squeeze=False)[:, 0]
    for ax, members in zip(axes, groups.values()):
        parts = [split_name(name) for name, _ in members]
        shared = len({(q, u) for q, u, _ in parts}) == 1
        quantity, unit, _ = parts[0]
        # 6e5 N drawn as 600 kN, 0.02 m as 20 mm: no exponent above the axis.
        factor, unit = ps.display_scale(unit, np.concatenate([y for _, y in members]))
        for (name, y), (q, _, rest) in zip(members, parts):
            text = (rest or q) if shared else (f"{q}, {rest}" if rest else q)
            ax.plot(x, y / factor, linewidth=1.0, label=text)
        if not shared:  # one unit, several quantities: name them (a few) on the axis
            names = list(dict.fromkeys(q for q, _, _ in parts))
            quantity = ", ".join(names) if len(names) <= 3 else "value"
        ax.set_ylabel(quantity if unit is None else f"{quantity} [{unit}]")
        if len(members) > 1 or parts[0][2]:
            ax.legend()
        ax.grid(True, alpha=0.3)
    axes[-1].set_xlabel(label(x_name))
    return axes[0]


def plot_psd(figure, x_name, x, series):
    ax = figure.subplots()
    steps = np.diff(x)
    dx = float(np.mean(steps))
    if dx <= 0 or np.max(np.abs(steps - dx)) > 1e-6 * dx:
        raise CsvError(f"--psd needs {x_name} uniformly spaced and increasing")
    x_unit = split_name(x_name)[1]
    road = x_unit == "m" and all(split_name(name)[1] == "m" for name, _ in series)
    lows, highs = [], []
    for name, y in series:
        n, psd = welch_psd(y, dx)
        ax.loglog(n, psd, linewidth=1.0, label=label(name))
        inside = (n >= ISO_BAND[0]) & (n <= ISO_BAND[1]) & (psd > 0)
        if np.any(inside):
            lows.append(psd[inside].min())
            highs.append(psd[inside].max())
    if road:
        ax.set_xlabel("spatial frequency n [cycles/m]")
        ax.set_ylabel("PSD G_d(n) [m³]")
        n_line = np.geomspace(ISO_BAND[0], ISO_BAND[1], 50)
        for letter, gd in ISO_CLASSES:
            ax.loglog(n_line, gd * (n_line / ISO_N0) ** -2, color="0.6", linestyle="--",
                      linewidth=0.7)
            ax.text(ISO_BAND[1] * 1.05, gd * (ISO_BAND[1] / ISO_N0) ** -2, letter, color="0.4",
                    fontsize=8, va="center")
        if lows:
            ax.set_ylim(min(lows) / 10.0, max(highs) * 10.0)
        ax.set_xlim(ISO_BAND[0] / 2.0, ISO_BAND[1] * 2.0)
    else:
        unit = f"1/{x_unit}" if x_unit else "1/x"
        ax.set_xlabel(f"frequency [{unit}]")
        ax.set_ylabel("PSD")
    ax.legend()
    ax.grid(True, which="both", alpha=0.3)
    return ax


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("csv", help="CSV file with a header row of column names")
    parser.add_argument("--out", required=True, help="PNG file to write")
    parser.add_argument("--title", default=None, help="plot title (default: the CSV file name)")
    parser.add_argument("--columns", action="append", default=None,
                        help="columns to draw, comma-separated or repeated (default: all but x)")
    parser.add_argument("--x-column", default=None,
                        help="column on the x-axis (default: the first)")
    parser.add_argument("--psd", action="store_true",
                        help="draw the power spectral density of each column (road profiles)")
    args = parser.parse_args(argv)

    try:
        names, data = read_csv(args.csv)
        available = f"(columns: {', '.join(names)})"
        x_name = args.x_column or names[0]
        if x_name not in names:
            raise CsvError(f"--x-column {x_name}: not a column of {args.csv} {available}")
        wanted = [c.strip() for group in (args.columns or []) for c in group.split(",")]
        wanted = [c for c in wanted if c] or [name for name in names if name != x_name]
        for name in wanted:
            if name not in names:
                raise CsvError(f"--columns {name}: not a column of {args.csv} {available}")
        if not wanted:
            raise CsvError(f"{args.csv}: no column to draw besides {x_name}")
        x = data[:, names.index(x_name)]
        series = [(name, data[:, names.index(name)]) for name in wanted]
        panels = 1 if args.psd else len({split_name(name)[1] for name in wanted})
        figure = plt.figure(figsize=(9, max(5.5, 3.0 * panels)), layout="constrained")
        top = (plot_psd if args.psd else plot_lines)(figure, x_name, x, series)
    except CsvError as error:
        print(f"plot_csv: error: {error}", file=sys.stderr)
        return 2
    top.set_title(args.title if args.title is not None else args.csv)
    written = []
    try:
        ps.save(figure, args.out, written)
    except ps.InputError as error:
        print(f"plot_csv: error: {error}", file=sys.stderr)
        return 2
    ps.report(written)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
