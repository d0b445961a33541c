#!/usr/bin/env python3
"""Fewer, longer roads or more, shorter ones: which gives the narrower interval for the
same simulated time (CPU time is proportional to it)?

Runs `hydroride simulate` on class C at 50 km/h, loaded, passive against the
compensated skyhook, with sets of N roads of T seconds (5 s of each is warm-up) at a
fixed budget of N x T simulated seconds, each set repeated on disjoint road seeds. For
each (N, T) it reports the mean half-width of the 95% interval of the paired
improvement and of the passive metric, over the repeats. Writes
results/robust/road_length_tradeoff.json.

Usage: road_length_tradeoff.py [--binary build/app/hydroride] [--budget-s 320] [--repeats 6]
"""
import argparse
import csv
import json
import pathlib
import subprocess
import tempfile
import time

METRICS = ["rms_heave_acc_mps2", "rms_pitch_acc_radps2", "rms_roll_acc_radps2", "iso2631_wk_rms_mps2"]


def study_text(budget_s, repeats, lengths):
    lines = ['include = ["%s"]' % (pathlib.Path(__file__).resolve().parent.parent / "studies" / "scenarios.toml"),
             "[study]", 'controllers = ["passive", "compensated_skyhook"]']
    sets, next_seed = [], 1000
    body = []
    for length in lengths:
        roads = int(round(budget_s / length))
        for r in range(repeats):
            name = "n%d_t%d_r%d" % (roads, length, r)
            sets.append(name)
            body += ["[scenario_set.%s]" % name, 'template = "class_c_50kmh"',
                     'grid = { seed = "%d..%d", duration_s = [%.1f] }' % (next_seed, next_seed + roads - 1, length)]
            next_seed += roads
    lines.append("scenarios = [%s]" % ", ".join('"%s"' % s for s in sets))
    lines += ["[controller.passive]", "[controller.compensated_skyhook]"]
    return "\n".join(lines + body) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--binary", default="build/app/hydroride")
    parser.add_argument("--budget-s", type=float, default=320.0)
    parser.add_argument("--repeats", type=int, default=6)
    parser.add_argument("--out", default="results/robust/road_length_tradeoff.json")
    args = parser.parse_args()
    lengths = [10, 20, 40, 80]
    with tempfile.TemporaryDirectory() as tmp:
        study = pathlib.Path(tmp) / "tradeoff.toml"
        study.write_text(study_text(args.budget_s, args.repeats, lengths))
        start = time.time()
        subprocess.run([args.binary, "simulate", str(study), "--out", tmp + "/out"], check=True,
                       stdout=subprocess.DEVNULL)
        wall = time.time() - start
        with open(tmp + "/out/comparison.csv", newline="") as f:
            rows = list(csv.DictReader(f))
    result = {"budget_simulated_s": args.budget_s, "repeats": args.repeats, "wall_s": wall, "sets": []}
    for length in lengths:
        roads = int(round(args.budget_s / length))
        entry = {"roads": roads, "road_s": length, "window_s": length - 5.0, "metrics": {}}
        for metric in METRICS:
            improvement, passive, means = [], [], []
            for r in range(args.repeats):
                name = "n%d_t%d_r%d" % (roads, length, r)
                for row in rows:
                    if row["scenario"] != name or row["metric"] != metric:
                        continue
                    if row["controller"] == "compensated_skyhook":
                        improvement.append((float(row["improvement_ci95_high_pct"]) -
                                            float(row["improvement_ci95_low_pct"])) / 2)
                        means.append(float(row["improvement_over_passive_pct"]))
                    else:
                        passive.append((float(row["value_ci95_high"]) - float(row["value_ci95_low"])) / 2 /
                                       float(row["value"]))
            spread = (sum((m - sum(means) / len(means)) ** 2 for m in means) / (len(means) - 1)) ** 0.5
            entry["metrics"][metric] = {
                "improvement_half_width_pct": sum(improvement) / len(improvement),
                "passive_half_width_relative": sum(passive) / len(passive),
                "improvement_mean_pct": sum(means) / len(means),
                "improvement_spread_between_repeats_pct": spread,
            }
        result["sets"].append(entry)
    out = pathlib.Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(result, indent=2) + "\n")
    print("budget %.0f simulated s per set, %d repeats; half-width of the 95%% interval of the paired improvement "
          "(percentage points), and of passive's mean (relative):" % (args.budget_s, args.repeats))
    print("%-14s" % "roads x s" + "".join("%26s" % m for m in METRICS))
    for entry in result["sets"]:
        cells = ["%8.2f pp / %5.1f%%" % (v["improvement_half_width_pct"], 100 * v["passive_half_width_relative"])
                 for v in entry["metrics"].values()]
        print("%-14s" % ("%d x %d" % (entry["roads"], entry["road_s"])) + "".join("%26s" % c for c in cells))
    print("wrote", out)


if __name__ == "__main__":
    main()
