"""Bad input raises ValueError with a clear one-line message, and never crashes.

Where the command line takes the same input, the message is the one it prints.
"""
import os
import unittest

import numpy as np

from common import cli_error, hydroride, scratch, source

TINY = source("tests", "mpi", "tiny_study.toml")
PAPER = source("studies", "paper.toml")


class StudyErrors(unittest.TestCase):
    def test_missing_study_file(self):
        missing = os.path.join(scratch("missing"), "no_such_study.toml")
        with self.assertRaises(ValueError) as raised:
            hydroride.Study(missing)
        self.assertEqual(str(raised.exception), missing + ": cannot open the file")

    def test_bad_study_is_the_command_lines_message(self):
        bad = os.path.join(scratch("bad_study"), "bad.toml")
        with open(bad, "w") as f:
            f.write('include = ["%s"]\n[scenario.class_c_50kmh]\nspeed_kmh = -5\n' % source("studies", "scenarios.toml"))
            f.write('[study]\ncontrollers = ["passive"]\nscenarios = ["class_c_50kmh"]\n[controller.passive]\n')
        expected = cli_error("simulate", bad, "--out", scratch("bad_study_out"))
        with self.assertRaises(ValueError) as raised:
            hydroride.Study(bad)
        self.assertEqual(str(raised.exception), expected)
        self.assertIn("speed_kmh", expected)

    def test_bad_set_is_the_command_lines_message(self):
        expected = cli_error("simulate", PAPER, "--out", scratch("bad_set"), "--set", "strut.front.precharge_Pa=-2e6")
        with self.assertRaises(ValueError) as raised:
            hydroride.Study(PAPER, sets={"strut.front.precharge_Pa": -2e6})
        self.assertEqual(str(raised.exception), expected)
        with self.assertRaises(ValueError) as raised:
            hydroride.Study(PAPER, sets={"strut.front.no_such_key_m": 1.0})
        self.assertIn("no_such_key_m", str(raised.exception))

    def test_sets_of_the_wrong_type(self):
        with self.assertRaises(TypeError):
            hydroride.Study(PAPER, sets=["strut.front.precharge_Pa=3e6"])
        with self.assertRaises(TypeError):
            hydroride.Study(PAPER, sets={"strut.front.precharge_Pa": object()})


class DesignErrors(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.study = hydroride.Study(TINY, sets={"scenario.short_c.duration_s": 1.0,
                                                "scenario.short_d_empty.duration_s": 1.0})

    def check(self, X, *fragments):
        with self.assertRaises(ValueError) as raised:
            self.study.evaluate(X)
        message = str(raised.exception)
        self.assertNotIn("\n", message)
        for fragment in fragments:
            self.assertIn(fragment, message)

    def test_wrong_shapes(self):
        self.check(np.array([3e5, 1.0]), "shape (2,)", "2-D", "reshape(1, -1)")
        self.check(np.ones((2, 3)) * 1e5, "shape (2, 3)", "expected 2 columns")
        self.check(np.ones((2, 2, 1)), "shape (2, 2, 1)", "2-D")
        self.check([["a", "b"]], "X: expected a 2-D array of numbers")

    def test_nan_and_out_of_bounds(self):
        self.check(np.array([[3e5, 1.0], [3e5, np.nan]]), "X[1, 1] (k_roll) = nan", "finite", "[0, 2]")
        self.check(np.array([[np.inf, 1.0]]), "X[0, 0] (c_sky_front) = inf")
        self.check(np.array([[5e4, 1.0]]), "X[0, 0] (c_sky_front) = 50000", "[100000, 3000000]")

    def test_x_on_a_study_without_design(self):
        with self.assertRaises(ValueError) as raised:
            hydroride.Study(PAPER).evaluate(np.ones((1, 2)))
        self.assertIn("no [optimize] table", str(raised.exception))

    def test_samples_errors(self):
        uq = hydroride.Study(source("studies", "uncertainty_full_design.toml"))
        for X, fragments in [
                (np.ones((1, 4)), ["shape (1, 4)", "expected 3 columns, one per sample input"]),
                (np.array([[250.0, 1.0, 1.0]]), ["X[0, 0] (gas_temperature) = 250", "[283, 318]"]),
                (np.array([[293.0, np.nan, 1.0]]), ["X[0, 1] (payload) = nan", "finite"])]:
            with self.assertRaises(ValueError) as raised:
                uq.evaluate_samples(X)
            message = str(raised.exception)
            self.assertNotIn("\n", message)
            for fragment in fragments:
                self.assertIn(fragment, message)
        with self.assertRaises(ValueError) as raised:
            hydroride.Study(PAPER).evaluate_samples(np.ones((1, 1)))
        self.assertIn("no [optimize] and [uncertain.<name>] tables", str(raised.exception))

    def test_simulate_errors(self):
        with self.assertRaises(ValueError) as raised:
            self.study.simulate(scenario="no_such_scenario")
        self.assertIn("short_c/seed=3, short_c/seed=5, short_d_empty", str(raised.exception))
        with self.assertRaises(ValueError) as raised:
            self.study.simulate(controller="no_such_controller")
        self.assertIn("passive, skyhook, compensated_skyhook", str(raised.exception))
        with self.assertRaises(ValueError) as raised:
            self.study.simulate([3e5, np.nan])
        self.assertIn("k_roll", str(raised.exception))
        with self.assertRaises(ValueError):
            self.study.simulate([3e5, 1.0], controller="passive")

    def test_the_study_still_works_after_errors(self):
        result = self.study.evaluate(np.array([[3e5, 1.0]]))
        self.assertTrue((result.status == "ok").all())
        self.assertTrue(np.isfinite(result.metrics).all())


if __name__ == "__main__":
    unittest.main()
