#!/usr/bin/env python3
"""Plot one run of the paper study from Python: strut forces and body accelerations.

Study.simulate returns the run's time series as numpy arrays (the columns of `hydroride
simulate --timeseries`). The compensated skyhook on the long-slope bump by default.

    PYTHONPATH=build/python /usr/bin/python3 scripts/examples/plot_run.py --out run.png
    ... --scenario class_c_50kmh --controller passive --quick
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import hydroride  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
CORNERS = ("front_left", "front_right", "rear_left", "rear_right")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--study", default=os.path.join(HERE, "..", "..", "studies", "paper.toml"))
    parser.add_argument("--scenario", default="long_slope_30kmh")
    parser.add_argument("--controller", default="compensated_skyhook")
    parser.add_argument("--out", default="results/examples/plot_run.png", help="PNG to write")
    parser.add_argument("--quick", action="store_true", help="6 s scenarios")
    args = parser.parse_args()

    sets = {"scenario.%s.duration_s" % args.scenario: 6.0} if args.quick else {}
    study = hydroride.Study(args.study, sets=sets)
    run = study.simulate(scenario=args.scenario, controller=args.controller, record_every=2)
    t = run["time_s"]

    fig, (forces, body) = plt.subplots(2, 1, sharex=True, figsize=(9, 7))
    for corner in CORNERS:
        forces.plot(t, run[corner + "_strut_force_N"] / 1e3, lw=0.8, ls="--" if "right" in corner else "-",
                    label=corner.replace("_", " "))
    forces.set_ylabel("strut force [kN]")
    forces.legend(ncol=4, fontsize=8)
    forces.set_title("%s on %s (%s)" % (args.controller, args.scenario, os.path.basename(args.study)))
    body.plot(t, run["heave_acc_mps2"], lw=0.8, label="heave [m/s²]")
    body.plot(t, run["pitch_acc_radps2"], lw=0.8, label="pitch [rad/s²]")
    body.plot(t, run["roll_acc_radps2"], lw=0.8, label="roll [rad/s²]")
    body.set_ylabel("body acceleration")
    body.set_xlabel("time [s]")
    body.legend(ncol=3, fontsize=8)
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    fig.savefig(args.out, dpi=120)
    print("wrote %s (%d samples of %d columns)" % (args.out, len(t), len(run)))


if __name__ == "__main__":
    main()
