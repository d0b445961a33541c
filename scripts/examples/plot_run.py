#!/usr/bin/env python3
"""Plot one run of the paper study from Python: strut forces and body accelerations.

Study.simulate returns the run's time series as numpy arrays (the columns of `hydroride
simulate --timeseries`). The compensated skyhook on the long-slope bump by default.

    PYTHONPATH=build/python /usr/bin/python3 scripts/examples/plot_run.py --out run.png
    ... --scenario class_c_50kmh --controller passive --quick
"""
import argparse
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, ".."))  # the shared plot style of scripts/
import plot_style as ps  # noqa: E402  (sets the Agg backend)

import hydroride  # noqa: E402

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
    try:  # a bad study, scenario or controller: hydroride's one-line message
        study = hydroride.Study(args.study, sets=sets)
        run = study.simulate(scenario=args.scenario, controller=args.controller, record_every=2)
    except ValueError as error:
        raise ps.InputError(str(error)) from None
    t = run["time_s"]

    # Forces, the heave acceleration (m/s²) and the angular ones (rad/s²) each on an axis of
    # their own: one axis for m/s² and rad/s² would read as if they compared.
    fig, axes = ps.figure(3, 1, figsize=(9.5, 8.5), sharex=True, gridspec_kw={"height_ratios": [1.3, 1, 1]})
    forces, heave, angular = axes[:, 0]
    for k, corner in enumerate(CORNERS):
        forces.plot(t, run[corner + "_strut_force_N"] / 1e3, lw=0.9, color=ps.COLOURS[k // 2],
                    ls="--" if "right" in corner else "-", label=corner.replace("_", " "))
    forces.set_ylabel("strut force [kN]")
    forces.legend(ncol=4, loc="upper right")
    forces.set_title("%s on %s (%s)" % (args.controller, args.scenario, os.path.basename(args.study)))
    heave.plot(t, run["heave_acc_mps2"], lw=0.9, color=ps.COLOURS[2])
    heave.set_ylabel(ps.label("heave_acc_mps2"))
    angular.plot(t, run["pitch_acc_radps2"], lw=0.9, color=ps.COLOURS[3], label="pitch")
    angular.plot(t, run["roll_acc_radps2"], lw=0.9, color=ps.COLOURS[4], label="roll")
    angular.set_ylabel("body angular acceleration [rad/s²]")
    angular.set_xlabel("time [s]")
    angular.legend(ncol=2, loc="upper right")
    written = []
    ps.save(fig, args.out, written)
    print("wrote %s (%d samples of %d columns)" % (args.out, len(t), len(run)))

if __name__ == "__main__":
    ps.run(main, "plot_run.py")
