"""Study.evaluate gives the command line's numbers bit for bit.

- the paper study's controllers against `hydroride simulate`'s metrics.json (full length);
- designs of a design study against `hydroride simulate` with the design's values --set;
- every design `hydroride optimize` logs in evaluations.csv (17 significant digits, so the
  values read back are the ones it ran) against the same designs through Python: metrics,
  status, objective, constraints and feasibility; on a test study and on every shipped
  design study, the spectral screen among them;
- every sample `hydroride sensitivity` and `hydroride uncertainty` log against
  Study.evaluate_samples on the same rows: metrics, status and outputs, on the shipped
  sensitivity and uncertainty studies.
"""
import csv
import math
import os
import unittest

import numpy as np

from common import cli, hydroride, read_json, same_bits, scratch, set_args, source

TINY = source("tests", "mpi", "tiny_study.toml")
DESIGN = source("python", "tests", "design_study.toml")


class PaperStudy(unittest.TestCase):
    def test_evaluate_equals_simulate_metrics_json(self):
        out = scratch("paper")
        cli("simulate", source("studies", "paper.toml"), "--out", out)
        expected = read_json(os.path.join(out, "metrics.json"))

        study = hydroride.Study(source("studies", "paper.toml"))
        result = study.evaluate()
        self.assertEqual(result.candidate_names, ["passive", "skyhook", "compensated_skyhook"])
        # The paper study's sets expand as in the CLI: the same scenarios, in its order.
        self.assertEqual(result.scenario_names, list(expected.keys()))
        self.assertEqual(result.metrics.shape, (3, len(expected), len(result.metric_names)))
        compared = 0
        for c, controller in enumerate(result.candidate_names):
            for s, scenario in enumerate(result.scenario_names):
                cell = expected[scenario][controller]
                self.assertEqual(result.status[c, s], cell["status"])
                self.assertEqual(result.reason[c, s], cell["reason"])
                names = [k for k in cell if k not in ("status", "reason")]
                self.assertEqual(names, result.metric_names)
                for m, name in enumerate(result.metric_names):
                    self.assertTrue(same_bits(result.metrics[c, s, m], cell[name]),
                                    "%s/%s/%s: %r != %r" % (scenario, controller, name,
                                                            result.metrics[c, s, m], cell[name]))
                    compared += 1
        self.assertEqual(compared, 3 * len(expected) * len(result.metric_names))

    def test_sets_reach_the_runs(self):
        # A value given through sets changes the numbers exactly as --set does.
        # (class_c_50kmh is the template of the study's set of roads, whose members take
        # their seeds from the set.)
        sets = {"scenario.class_c_50kmh.duration_s": 6, "strut.front.precharge_Pa": 3.1e6,
                "scenario.class_c_50kmh.speed_kmh": np.int64(40), "scenario.class_c_50kmh.road_class": "D"}
        out = scratch("paper_sets")
        cli("simulate", source("studies", "paper.toml"), "--out", out, *set_args(sets))
        expected = read_json(os.path.join(out, "metrics.json"))
        result = hydroride.Study(source("studies", "paper.toml"), sets=sets).evaluate(controllers=["skyhook"])
        plain = hydroride.Study(source("studies", "paper.toml")).evaluate(controllers=["skyhook"])
        self.assertFalse(same_bits(result.metrics[0, 0, 0], plain.metrics[0, 0, 0]))
        for m, name in enumerate(result.metric_names):
            self.assertTrue(same_bits(result.metrics[0, 0, m], expected["class_c_50kmh/seed=1"]["skyhook"][name]), name)


class DesignStudy(unittest.TestCase):
    def test_design_equals_simulate_with_the_values_set(self):
        study = hydroride.Study(TINY)
        self.assertEqual(study.variable_names, ["c_sky_front", "k_roll"])
        X = np.array([[2.345678e5, 0.7], [1.0e6, 1.9]])
        result = study.evaluate(X)
        for row in range(len(X)):
            out = scratch("tiny_design_%d" % row)
            sets = {"controller.compensated_skyhook.c_sky_front_Nspm": float(X[row, 0]),
                    "controller.compensated_skyhook.k_roll": float(X[row, 1])}
            cli("simulate", TINY, "--out", out, *set_args(sets))
            expected = read_json(os.path.join(out, "metrics.json"))
            for s, scenario in enumerate(result.scenario_names):
                cell = expected[scenario]["compensated_skyhook"]
                self.assertEqual(result.status[row, s], cell["status"])
                for m, name in enumerate(result.metric_names):
                    self.assertTrue(same_bits(result.metrics[row, s, m], cell[name]),
                                    "row %d %s %s" % (row, scenario, name))

    def test_evaluate_equals_optimize_evaluations_csv(self):
        checked, feasible = assert_evaluate_equals_log(self, DESIGN, {})
        self.assertGreater(checked, 100)
        # Both kinds of point were compared.
        self.assertTrue(feasible.any() and not feasible.all(), feasible)


# Every shipped study that evaluates designs, each with a short search (the numbers of a
# design do not depend on the budget that asked for it). screen_spectral is a spectral
# study: its rows are the linear model's, seed-free.
SHORT_SEARCH = {"optimize.searches": 1, "optimize.max_evaluations": 3, "optimize.local_evaluations": 2}


class ShippedStudies(unittest.TestCase):
    def check(self, name):
        checked, _ = assert_evaluate_equals_log(self, source("studies", name + ".toml"), SHORT_SEARCH)
        self.assertGreater(checked, 0)

    def test_tune_gains(self):
        self.check("tune_gains")

    def test_size_orifices(self):
        self.check("size_orifices")

    def test_precharge(self):
        self.check("precharge")

    def test_screen_spectral(self):
        self.check("screen_spectral")
        # Seed-free: every member of a set of roads has one answer.
        study = hydroride.Study(source("studies", "screen_spectral.toml"))
        result = study.evaluate(np.array([[v.start for v in study.variables]]))
        heave = result.metric("rms_heave_acc_mps2")[0]
        loaded = [s for s, name in enumerate(result.scenario_names) if name.startswith("class_c_50kmh/seed=")]
        self.assertGreater(len(loaded), 1)
        self.assertTrue(all(same_bits(heave[s], heave[loaded[0]]) for s in loaded), heave)

    def test_full_design(self):
        self.check("full_design")


class ShippedSampleStudies(unittest.TestCase):
    def test_sensitivity_full_design(self):
        # Short designs of both methods (a sample's numbers do not depend on how many
        # others were drawn): 2 x 14 Morris rows and 16 x 15 Sobol rows.
        checked = assert_samples_equal_log(self, "sensitivity", "sensitivity_full_design",
                                           {"sensitivity.morris_trajectories": 2, "sensitivity.sobol_samples": 16})
        self.assertEqual(checked, 2 * 14 + 16 * 15)

    def test_uncertainty_full_design(self):
        checked = assert_samples_equal_log(self, "uncertainty", "uncertainty_full_design", {"uncertainty.samples": 20})
        self.assertEqual(checked, 20)


def assert_samples_equal_log(test, command, name, sets):
    """Runs `hydroride <command>` on the shipped study and evaluates every sample it logged
    through Study.evaluate_samples: outputs, status and metrics bit for bit. Returns the
    number of samples compared."""
    study_path = source("studies", name + ".toml")
    out = scratch(command + "_" + name)
    cli(command, study_path, "--out", out, *set_args(sets))
    with open(os.path.join(out, "evaluations.csv")) as f:
        rows = [r for r in csv.DictReader(f)]
    study = hydroride.Study(study_path, sets=sets)
    inputs = study.sample_inputs
    test.assertGreater(len(inputs), 0)
    result = study.evaluate_samples(np.array([[float(r[name]) for name in inputs] for r in rows]))
    test.assertEqual(result.scenario_names, study.design_scenarios)
    for k, r in enumerate(rows):
        test.assertEqual(all(result.status[k] == "ok"), r["status"] == "ok", "status of row %d" % k)
        for o, output in enumerate(result.output_names):
            test.assertTrue(same_bits(result.outputs[k, o], logged_number(r["obj_" + output])),
                            "%s row %d %s: %r != %r" % (name, k, output, result.outputs[k, o], r["obj_" + output]))
        for s, scenario in enumerate(result.scenario_names):
            for m, metric in enumerate(result.metric_names):
                test.assertTrue(same_bits(result.metrics[k, s, m], logged_number(r["%s.%s" % (scenario, metric)])),
                                "%s row %d %s %s" % (name, k, scenario, metric))
    return len(rows)


def logged_number(text):
    """A number of evaluations.csv: empty (or nan) where the run gave none."""
    return float(text) if text not in ("", "nan") else math.nan


def assert_evaluate_equals_log(test, study_path, sets):
    """Runs `hydroride optimize` on the study and evaluates every design it logged through
    Study.evaluate: metrics, status, objective, constraints and feasibility bit for bit.
    Returns the number of metric cells compared and the feasibility of the rows."""
    out = scratch("optimize_" + os.path.basename(study_path))
    cli("optimize", study_path, "--out", out, *set_args(sets))
    with open(os.path.join(out, "evaluations.csv")) as f:
        rows = [r for r in csv.DictReader(f)]
    designs = [r for r in rows if r["phase"] not in ("reference", "passive")]
    test.assertGreaterEqual(len(designs), 3, study_path)
    study = hydroride.Study(study_path, sets=sets)
    X = np.array([[float(r[name]) for name in study.variable_names] for r in designs])
    result = study.evaluate(X)
    constraint_names = result.constraint_names
    test.assertEqual(constraint_names, study.constraint_names)
    checked = 0
    for k, r in enumerate(designs):
        test.assertTrue(same_bits(result.objective[k], float(r["objective"])), "objective of row %d" % k)
        test.assertEqual(bool(result.feasible[k]), r["feasible"] in ("1", "true", "yes"),
                         "feasible of row %d: %r" % (k, r["feasible"]))
        for c, name in enumerate(constraint_names):
            test.assertTrue(same_bits(result.constraints[k, c], float(r["constraint." + name])))
        test.assertEqual(all(result.status[k] == "ok"), r["status"] == "ok")
        for s, scenario in enumerate(result.scenario_names):
            for m, metric in enumerate(result.metric_names):
                value = logged_number(r["%s.%s" % (scenario, metric)])
                test.assertTrue(same_bits(result.metrics[k, s, m], value),
                                "%s row %d %s %s: %r != %r" % (study_path, k, scenario, metric,
                                                               result.metrics[k, s, m], value))
                checked += 1
    return checked, result.feasible


if __name__ == "__main__":
    unittest.main()
