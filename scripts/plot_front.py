#!/usr/bin/env python3
"""Plots of a `hydroride pareto` run directory.

    scripts/plot_front.py DIR [--variables NAME NAME] [--study FILE]

DIR/front.png: the front (and the NSGA-II peer's, when it ran) over every evaluated
design, faded, the front points of either that break a constraint on the validation roads
crossed out, with the marker designs (passive, skyhook, the paper's) labelled; on the
left everything up to the reference point, markers included, on the right the fronts
close up. Each axis names its objective, the metric's unit and its reference (1 = the
reference design). DIR/front_variables.png: design variables (default: the first two)
along the front, against the first objective; a variable the study searches on a log
scale is drawn on a log axis, in its display unit (MPa, kN s/m, mm). With three
objectives the third is the colour. Reads DIR/front.json, DIR/front.csv and, when it is
there, DIR/evaluations.csv (git-ignored: without it the faded cloud is left out, and the
peer's front too unless front.json keeps it). The variables' scales come from the study: --study, else
studies/<study name>.toml of the repository.
"""
import argparse
import pathlib
import sys
import tomllib

import numpy as np

import plot_style as ps


def non_dominated(points):
    front = [p for p in points
             if not any(all(q[i] <= p[i] for i in range(len(p))) and q != p for q in points)]
    return sorted(set(front))


def objective_label(objective):
    """"ride: ISO 2631 Wk-weighted RMS acceleration [m/s²] over passive's (1 = passive)"."""
    name, reference = objective["name"], objective.get("reference", "")
    text = objective.get("label", name).split(": ", 1)[-1]
    if reference and text.endswith(f" / {reference}"):
        text = text[:-len(f" / {reference}")]
    if text.startswith("rms(") and text.endswith(")"):
        metrics = [m.strip() for m in text[4:-1].split(",")]
        text = "RMS of\n" + ",\n".join(ps.label(m) for m in metrics) + ",\neach"
    else:
        text = ps.label(text) + "\n"
    return f"{name}: {text} over {reference}'s (1 = {reference})" if reference else f"{name}: {text}"


def design_scales(study_path):
    """{variable: "log" | "linear"} of the study's [design.<name>] tables ({} without a study)."""
    if study_path is None or not study_path.exists():
        return {}
    try:
        study = tomllib.loads(study_path.read_text())
    except (OSError, tomllib.TOMLDecodeError) as error:
        raise ps.InputError(f"{study_path}: cannot read the study ({error})") from None
    return {name: table.get("scale", "linear") for name, table in study.get("design", {}).items()}


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("dir", type=pathlib.Path, help="the --out directory of hydroride pareto")
    parser.add_argument("--variables", nargs="+", metavar="NAME", help="design variables of the second plot")
    parser.add_argument("--study", type=pathlib.Path, help="the study file (the variables' scales)")
    args = parser.parse_args()
    summary_path = args.dir / "front.json"
    summary = ps.read_json(summary_path)
    objectives = ps.field(summary, summary_path, "objectives")
    names = [o["name"] for o in objectives]
    columns = ["obj_" + n for n in names]
    header, front = ps.read_csv(args.dir / "front.csv", columns)
    evaluations_path = args.dir / "evaluations.csv"
    evaluations = ps.read_csv(evaluations_path, columns + ["status", "search", "phase", "feasible"])[1] \
        if evaluations_path.exists() else []
    if not evaluations:
        print(f"plot_front.py: no {evaluations_path}: the evaluated designs left out",
              file=sys.stderr)
    three = len(names) == 3
    ref = ps.field(summary, summary_path, "reference_point")

    def points_of(rows, path):
        return list(zip(*(ps.numbers(path, rows, c) for c in columns))) if rows else []

    faded = points_of([r for r in evaluations if r["status"] == "ok" and r["search"] != "-1"], evaluations_path)
    peer_summary = summary.get("peer", {})
    if "points" in peer_summary:  # the peer's front as front.json keeps it, validated like ours
        peer = [tuple(p["objectives"][n] for n in names) for p in peer_summary["points"]]
    else:
        peer_rows = [r for r in evaluations if r["phase"] == "peer" and r["feasible"] == "1"]
        peer = non_dominated(points_of(peer_rows, evaluations_path))
    ours = points_of(front, args.dir / "front.csv")
    # Front points (ours and the peer's) that break a constraint on the validation roads.
    broken = [tuple(p["objectives"][n] for n in names)
              for p in summary.get("points", []) + peer_summary.get("points", [])
              if p.get("validation", {}).get("feasible") is False]
    markers = [(m["name"], [m["objectives"][n] for n in names]) for m in summary.get("markers", [])
               if m["objectives"].get(names[0]) is not None]

    def held(points):
        """", 12 of 40 feasible on validation" for front.json points that were validated."""
        flags = [p["validation"]["feasible"] for p in points if "validation" in p]
        return f", {sum(flags)} of {len(flags)} feasible on validation" if flags else ""

    def draw(ax, whole_view):
        if faded:
            ax.scatter([p[0] for p in faded], [p[1] for p in faded], s=4, color="0.8",
                       label="every evaluated design, feasible or not")
        if peer:
            ax.plot([p[0] for p in peer], [p[1] for p in peer], "s", ms=4, mfc="none", color="tab:orange",
                    label=f"NSGA-II front (hypervolume {summary['peer']['hypervolume']:.4g}"
                    f"{held(peer_summary.get('points', []))})")
        look = dict(c=[p[2] for p in ours], cmap="viridis") if three else dict(color="tab:blue")
        points = ax.scatter([p[0] for p in ours], [p[1] for p in ours], s=18, zorder=3,
                            label=f"front (hypervolume {summary['hypervolume']:.4g}{held(summary.get('points', []))})",
                            **look)
        if broken:
            ax.plot([p[0] for p in broken], [p[1] for p in broken], "x", ms=7, color="tab:red", zorder=4,
                    label=f"{len(broken)} front points that break a constraint on the validation roads")
        for name, o in markers:
            # The whole view's limits hold every marker: drawn unclipped, none is cut in half.
            ax.plot(o[0], o[1], "k^", ms=8, zorder=4, clip_on=not whole_view)
            if not whole_view:  # the whole view places its labels once its limits are set
                ax.annotate(name, (o[0], o[1]), textcoords="offset points", xytext=(6, 4))
        ax.plot(ref[0], ref[1], "kx", ms=8, clip_on=not whole_view)
        ax.annotate("reference point", (ref[0], ref[1]), textcoords="offset points", xytext=(-6, 6), ha="right")
        ax.set_xlabel(objective_label(objectives[0]))
        ax.set_ylabel(objective_label(objectives[1]))
        if whole_view:
            ax.legend(loc="upper center")
        return points

    # Left: everything up to the reference point, the markers inside; right: the fronts
    # close up, where the method and the peer differ by a few per cent.
    fig, axes = ps.figure(1, 2, figsize=(14.5, 6.4))
    whole, close = axes[0]
    points = draw(whole, whole_view=True)
    if three:
        fig.colorbar(points, ax=close, label=objective_label(objectives[2]))
    fronts = ours + peer
    shown = fronts + [tuple(o) for _, o in markers] + [tuple(ref)]
    for i, limits in enumerate((whole.set_xlim, whole.set_ylim)):
        low = min(p[i] for p in shown)
        high = max(p[i] for p in shown)
        limits(low - 0.06 * (high - low), high + 0.06 * (high - low))
    if markers:
        ps.label_points(whole, [o[0] for _, o in markers], [o[1] for _, o in markers],
                        [name for name, _ in markers], fontsize=9)
    draw(close, whole_view=False)
    if fronts:
        for i, limits in enumerate((close.set_xlim, close.set_ylim)):
            low, high = min(p[i] for p in fronts), max(p[i] for p in fronts)
            pad = 0.1 * (high - low) if high > low else 0.01 * max(abs(low), 1e-12)
            limits(low - pad, high + pad)
    if not evaluations:  # the figure says what it leaves out, not only stderr
        left_out = "the evaluated designs" if peer or "peer" not in summary else \
            "the evaluated designs\nand the NSGA-II front"
        whole.text(0.99, 0.01, f"evaluations.csv not present: {left_out} are not drawn",
                   transform=whole.transAxes, ha="right", va="bottom", fontsize=8, color="0.35")
    whole.set_title(f"{summary['study']}: {len(front)} front points of {summary['evaluations']} evaluations")
    close.set_title("the fronts close up (markers outside it not shown)")
    written = []
    ps.save(fig, args.dir / "front.png", written)

    variables = [c for c in header if c not in columns and c not in ("search", "eval", "phase")]
    chosen = args.variables or variables[:2]
    for name in chosen:
        if name not in variables:
            raise ps.InputError(f"--variables: '{name}' is not a design variable (they are: {', '.join(variables)})")
    if front and chosen:
        study = args.study or ps.REPOSITORY / "studies" / f"{summary['study']}.toml"
        scales = design_scales(study)
        fig, axes = ps.figure(len(chosen), 1, figsize=(8.5, 2.9 * len(chosen) + 0.6), sharex=True)
        axes = axes[:, 0]
        x = ps.numbers(args.dir / "front.csv", front, columns[0])
        order = np.argsort(x)
        for k, (ax, name) in enumerate(zip(axes, chosen)):
            y, text = ps.scaled(name, ps.numbers(args.dir / "front.csv", front, name))
            ax.plot(x[order], y[order], "o-", ms=3, lw=1, color=ps.COLOURS[k % len(ps.COLOURS)])
            logarithmic = scales.get(name) == "log" or (not scales and ps.spans_decades(y, 1.0))
            if logarithmic and np.all(y > 0):
                ax.set_yscale("log")
                ps.plain_log_ticks(ax.yaxis, y)
                text += " (log axis)"
            ax.set_ylabel(text)
            ax.grid(True, which="both", alpha=0.25)
        axes[-1].set_xlabel(objective_label(objectives[0]))
        axes[0].set_title(f"{summary['study']}: design variables along the front, by the first objective")
        ps.save(fig, args.dir / "front_variables.png", written)
    ps.report(written)


if __name__ == "__main__":
    ps.run(main, "plot_front.py")
