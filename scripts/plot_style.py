"""The look and the plumbing every hydroride plot script shares.

Labels come from the column names: the project's columns carry their unit as a suffix
(`heave_acc_mps2`, `precharge_front_Pa`, `twist_del_N`), so `label("rms_heave_acc_mps2")`
is "RMS heave acceleration [m/s²]" and a value in Pa or N is drawn in MPa or kN
(`display_scale`). The style: no tick offsets, long colour cycles (colour x line style),
legends on an opaque box, figures laid out so nothing is clipped, PNGs written whole.
Bad input ends a script with one line on stderr and exit code 2 (`InputError`, `run`).
"""
import csv
import json
import math
import os
import pathlib
import shutil
import sys
import traceback

import matplotlib

matplotlib.use("Agg")  # files only, no display needed
import matplotlib.pyplot as plt  # noqa: E402  (the backend must be chosen first)
import numpy as np  # noqa: E402
from cycler import cycler  # noqa: E402

REPOSITORY = pathlib.Path(__file__).resolve().parent.parent

# The ten colours of tab10, then again with other line styles: 40 series before a repeat.
COLOURS = list(plt.get_cmap("tab10").colors)
LINE_STYLES = ["-", "--", "-.", ":"]
MARKERS = ["o", "s", "^", "v", "D", "P", "X", "<", ">", "*"]

plt.rcParams.update({
    "axes.formatter.useoffset": False,      # no "+2.6e6" beside an axis
    "axes.formatter.use_mathtext": True,
    "axes.formatter.limits": (-5, 9),       # plain numbers, no "x10^6" above an axis
    "axes.grid": True,
    "grid.alpha": 0.3,
    "axes.prop_cycle": cycler(linestyle=LINE_STYLES) * cycler(color=COLOURS),
    "legend.framealpha": 0.92,
    "legend.facecolor": "white",
    "legend.edgecolor": "0.6",
    "legend.fontsize": 8,
    "figure.dpi": 110,
    "savefig.dpi": 120,
})


class InputError(Exception):
    """Bad input: reported as one line, exit code 2."""


# Unit suffixes of column names as token sequences, longest first where they overlap.
UNITS = [
    (("m", "per", "s2"), "m/s²"), (("m", "per", "s"), "m/s"),
    (("rad", "per", "s2"), "rad/s²"), (("rad", "per", "s"), "rad/s"),
    (("cycles", "per", "m"), "cycles/m"),
    (("mps175",), "m/s^1.75"), (("mps2",), "m/s²"), (("mps",), "m/s"),
    (("radps2",), "rad/s²"), (("radps",), "rad/s"),
    (("Nspm",), "N s/m"), (("Npm",), "N/m"), (("Nm",), "N m"), (("kgm2",), "kg m²"),
    (("m3",), "m³"), (("m2",), "m²"), (("mm",), "mm"), (("MPa",), "MPa"), (("Pa",), "Pa"),
    (("kN",), "kN"), (("N",), "N"), (("m",), "m"), (("s",), "s"), (("kg",), "kg"),
    (("J",), "J"), (("W",), "W"), (("K",), "K"), (("rad",), "rad"), (("deg",), "deg"),
    (("Hz",), "Hz"), (("kmh",), "km/h"),
]

# Words of metric names spelled out for a reader.
WORDS = {
    "rms": "RMS", "acc": "acceleration", "dyn": "dynamic", "del": "DEL", "vdv": "VDV",
    "iso2631": "ISO 2631", "wk": "Wk-weighted", "sky": "sky", "fl": "FL", "fr": "FR",
    "rl": "RL", "rr": "RR", "cg": "CG", "1000km": "1000 km",
}

# Whole quantities whose words alone would not say it.
NAMES = {
    "iso2631_wk_rms": "ISO 2631 Wk-weighted RMS acceleration",
    "vdv": "vibration dose value (VDV)",
    "c_sky_front": "skyhook gain front", "c_sky_rear": "skyhook gain rear",
}

# Dimensionless metrics: their unit is 1.
DIMENSIONLESS = ("_ratio", "_use", "_fraction", "_hits", "_per_hour", "_per_1000km", "_opening")


def split_name(name):
    """(quantity words, unit or None, what follows the unit) of a column name."""
    tokens = name.split("_")
    for i in range(1, len(tokens)):
        for pattern, unit in UNITS:
            if tuple(tokens[i:i + len(pattern)]) == pattern:
                return tokens[:i], unit, tokens[i + len(pattern):]
    return tokens, None, []


def words(tokens):
    return " ".join(WORDS.get(t.lower(), t) for t in tokens)


def unit_of(name):
    """The unit of a column (None when it has none, "1" when it is a ratio)."""
    quantity, unit, rest = split_name(name)
    if unit is None and any(name.endswith(s) for s in DIMENSIONLESS):
        return "1"
    if unit is not None and rest[:2] == ["per", "m"]:  # a response per metre of road
        return f"({unit})/m" if "/" in unit else f"{unit}/m"
    return unit


def quantity(name):
    """The words of a column without its unit: "RMS heave acceleration"."""
    tokens, unit, rest = split_name(name)
    if unit is not None and rest[:2] == ["per", "m"]:
        rest = rest[2:]
    text = NAMES.get("_".join(tokens)) or words(tokens)
    return f"{text}, {words(rest)}" if rest else text


def label(name, unit=None):
    """An axis label: "RMS heave acceleration [m/s²]"; unit overrides the column's own."""
    unit = unit or unit_of(name)
    return quantity(name) if unit is None else f"{quantity(name)} [{unit}]"


# Prefixes a value is drawn with, by its SI unit: the largest not above the data.
PREFIXES = {
    "N": [(1e6, "MN"), (1e3, "kN"), (1.0, "N")],
    "Pa": [(1e6, "MPa"), (1e3, "kPa"), (1.0, "Pa")],
    "N s/m": [(1e6, "MN s/m"), (1e3, "kN s/m"), (1.0, "N s/m")],
    "N m": [(1e6, "MN m"), (1e3, "kN m"), (1.0, "N m")],
    "J": [(1e6, "MJ"), (1e3, "kJ"), (1.0, "J")],
    "m": [(1.0, "m"), (1e-3, "mm")],
}


def display_scale(unit, values):
    """(factor, unit) to draw values in: 2.6e6 Pa as 2.6 MPa, 0.004 m as 4 mm."""
    finite = np.abs(np.asarray(values, dtype=float))
    finite = finite[np.isfinite(finite) & (finite > 0)]
    if unit not in PREFIXES or finite.size == 0:
        return 1.0, unit
    typical = float(np.median(finite))
    for factor, name in PREFIXES[unit]:
        if typical >= factor:
            return factor, name
    return PREFIXES[unit][-1]


def scaled(name, values):
    """Values of a column in their display unit, and the axis label that says so."""
    values = np.asarray(values, dtype=float)
    factor, unit = display_scale(unit_of(name), values)
    return values / factor, label(name, unit)


def spans_decades(values, decades=1.5):
    """True when positive values span more than `decades` powers of ten (draw them on log)."""
    values = np.asarray(values, dtype=float)
    values = values[np.isfinite(values)]
    return values.size > 1 and values.min() > 0 and math.log10(values.max() / values.min()) > decades


def style(k):
    """Line style k of a long cycle: colour first, then line style and marker."""
    return {"color": COLOURS[k % len(COLOURS)], "linestyle": LINE_STYLES[(k // len(COLOURS)) % len(LINE_STYLES)],
            "marker": MARKERS[(k // len(COLOURS)) % len(MARKERS)]}


def figure(rows=1, columns=1, **keywords):
    """plt.subplots with the constrained layout (titles, labels and colour bars fit)."""
    keywords.setdefault("squeeze", False)
    return plt.subplots(rows, columns, layout="constrained", **keywords)


def save(fig, path, written):
    """Writes a PNG whole (a temporary file renamed over it) and notes its path."""
    path = pathlib.Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    temporary = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    try:
        fig.savefig(temporary, format="png", bbox_inches="tight", pad_inches=0.1)
        os.replace(temporary, path)
    except OSError as error:
        temporary.unlink(missing_ok=True)
        raise InputError(f"{path}: cannot write the plot ({error.strerror})") from None
    finally:
        plt.close(fig)
    written.append(path)


def report(written):
    for path in written:
        print(f"wrote {path}")


def read_csv(path, required=()):
    """The header and rows (dicts of strings) of a CSV; '#' lines are comments."""
    path = pathlib.Path(path)
    try:
        with open(path, newline="", encoding="utf-8-sig") as handle:
            lines = [line for line in handle if line.strip() and not line.startswith("#")]
    except OSError as error:
        raise InputError(f"{path}: cannot read the file ({error.strerror})") from None
    reader = csv.DictReader(lines)
    if not reader.fieldnames:
        raise InputError(f"{path}: empty file, expected a header row of column names")
    rows = list(reader)
    missing = [name for name in required if name not in reader.fieldnames]
    if missing:
        raise InputError(f"{path}: no column {', '.join(missing)} (it has {', '.join(reader.fieldnames)})")
    return list(reader.fieldnames), rows


def numbers(path, rows, name):
    """One column of read_csv's rows as floats (an empty cell is NaN)."""
    try:
        return np.array([float(r[name]) if r[name] not in ("", None) else math.nan for r in rows])
    except ValueError:
        bad = next(r[name] for r in rows if not _is_number(r[name]))
        raise InputError(f'{path}: column {name}: "{bad}" is not a number') from None


def _is_number(text):
    try:
        float(text)
        return True
    except (TypeError, ValueError):
        return text in ("", None)


def read_columns(path, required=()):
    """A CSV of numbers as {column: array}."""
    header, rows = read_csv(path, required)
    if not rows:
        raise InputError(f"{path}: no data rows")
    return {name: numbers(path, rows, name) for name in header}


def read_json(path):
    path = pathlib.Path(path)
    try:
        return json.loads(path.read_text())
    except OSError as error:
        raise InputError(f"{path}: cannot read the file ({error.strerror})") from None
    except ValueError as error:
        raise InputError(f"{path}: not JSON ({error})") from None


def field(data, path, *keys):
    """data[k0][k1]... with a one-line error naming the file and the missing key."""
    for k in keys:
        try:
            data = data[k]
        except (KeyError, IndexError, TypeError):
            raise InputError(f"{path}: no \"{'.'.join(str(x) for x in keys)}\"") from None
    return data


def find_hydroride(given):
    """The hydroride binary: --hydroride, else $HYDRORIDE, else PATH, else the build tree's."""
    for source, candidate in (("--hydroride", given), ("HYDRORIDE", os.environ.get("HYDRORIDE"))):
        if candidate:
            found = shutil.which(candidate)
            if not found:
                raise InputError(f"{source} {candidate}: no such executable")
            return found
    found = shutil.which("hydroride") or shutil.which(str(REPOSITORY / "build" / "app" / "hydroride"))
    if not found:
        raise InputError(f"no hydroride binary: give --hydroride PATH, set HYDRORIDE or put it on PATH "
                         f"(not in {REPOSITORY / 'build' / 'app'} either)")
    return found


def run(main, script):
    """Runs main(); bad input is one line and exit 2, an internal fault exit 3."""
    try:
        code = main()
    except InputError as error:
        print(f"{script}: error: {error}", file=sys.stderr)
        sys.exit(2)
    except Exception:  # a fault of the script, not of its input: keep the trace
        traceback.print_exc()
        sys.exit(3)
    sys.exit(code or 0)


def label_points(ax, x, y, texts, fontsize=7):
    """Labels scattered points without overlaps: each label (in the order given, the
    important first) takes the nearest free place of a few rings around its point, with a
    leader line when it sits away from it. Call once the axes' limits are final."""
    fig = ax.figure
    fig.canvas.draw()  # the layout settles: pixel positions hold from here on
    renderer = fig.canvas.get_renderer()
    to_pixels = ax.transData.transform
    frame = ax.get_window_extent(renderer)
    points = [to_pixels((a, b)) for a, b in zip(x, y)]
    taken = [matplotlib.transforms.Bbox.from_extents(px - 4, py - 4, px + 4, py + 4) for px, py in points]
    scale = fig.dpi / 72.0
    rings = [(r, a) for r in (5, 12, 20, 30, 42, 56) for a in range(0, 360, 30)]
    for (a, b), text in zip(zip(x, y), texts):
        best = None
        for radius, angle in rings:
            dx, dy = radius * math.cos(math.radians(angle)), radius * math.sin(math.radians(angle))
            ha = "left" if dx > 1 else "right" if dx < -1 else "center"
            va = "bottom" if dy > 1 else "top" if dy < -1 else "center"
            trial = ax.annotate(text, (a, b), xytext=(dx, dy), textcoords="offset points", fontsize=fontsize,
                                ha=ha, va=va)
            box = trial.get_window_extent(renderer).padded(1.5 * scale)
            trial.remove()
            overlap = sum(box.overlaps(t) for t in taken) + (0 if frame.contains(box.x0, box.y0)
                                                              and frame.contains(box.x1, box.y1) else 1)
            if best is None or overlap < best[0]:
                best = (overlap, dx, dy, ha, va, box)
            if overlap == 0:
                break
        _, dx, dy, ha, va, box = best
        leader = dict(arrowstyle="-", color="0.5", lw=0.5, shrinkA=0, shrinkB=2) if math.hypot(dx, dy) > 10 else None
        ax.annotate(text, (a, b), xytext=(dx, dy), textcoords="offset points", fontsize=fontsize, ha=ha, va=va,
                    arrowprops=leader)
        taken.append(box)


def plain_log_ticks(axis, values=None):
    """Ticks of a log axis at 1, 2 and 5 of each decade (every integer when the values span
    about a decade or less), written as plain numbers (200, not 2x10^2)."""
    subs = (1.0, 2.0, 5.0) if values is None or spans_decades(values, 1.2) else tuple(range(1, 10))
    axis.set_major_locator(matplotlib.ticker.LogLocator(base=10, subs=subs))
    axis.set_major_formatter(matplotlib.ticker.FuncFormatter(lambda value, _: f"{value:g}"))
    axis.set_minor_formatter(matplotlib.ticker.NullFormatter())
