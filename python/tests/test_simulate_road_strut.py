"""Study.simulate, road() and strut_curve() give the command line's data.

The command line writes time series with 9 significant digits and strut curves with 10,
so those are compared as the same text; road profiles are written in their shortest
exact form, so those are compared bit for bit.
"""
import csv
import os
import unittest

import numpy as np

from common import cli, hydroride, same_bits, scratch, set_args, source

PAPER = source("studies", "paper.toml")
TINY = source("tests", "mpi", "tiny_study.toml")
SHORT = {"scenario.class_c_50kmh.duration_s": 6, "scenario.long_slope_30kmh.duration_s": 6}


def read_columns(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    return rows[0], [[float(v) for v in row] for row in rows[1:]]


class Simulate(unittest.TestCase):
    def test_series_equals_timeseries_csv(self):
        out = scratch("timeseries")
        cli("simulate", PAPER, "--out", out, "--timeseries", *set_args(SHORT))
        header, rows = read_columns(os.path.join(out, "long_slope_30kmh", "compensated_skyhook.csv"))
        series = hydroride.Study(PAPER, sets=SHORT).simulate(scenario="long_slope_30kmh",
                                                             controller="compensated_skyhook")
        self.assertEqual(list(series.keys()), header)
        self.assertIn("front_left_strut_force_N", series)
        self.assertEqual(len(series["time_s"]), len(rows))
        for k, name in enumerate(header):
            column = series[name]
            self.assertEqual(column.dtype, np.float64)
            for r in range(0, len(rows), 97):
                self.assertEqual(float("%.9g" % column[r]), rows[r][k], "%s row %d" % (name, r))

    def test_design_run_is_the_controller_with_the_values_set(self):
        values = [4.5e5, 1.3]
        designed = hydroride.Study(TINY).simulate(values, scenario="short_c/seed=3", record_every=10)
        sets = {"controller.compensated_skyhook.c_sky_front_Nspm": values[0],
                "controller.compensated_skyhook.k_roll": values[1]}
        plain = hydroride.Study(TINY, sets=sets).simulate(scenario="short_c/seed=3", controller="compensated_skyhook",
                                                          record_every=10)
        other = hydroride.Study(TINY).simulate([1.0e5, 0.0], scenario="short_c/seed=3", record_every=10)
        self.assertEqual(len(designed["time_s"]), 200)  # 2000 steps of 1 ms, every 10th
        np.testing.assert_array_equal(designed["heave_acc_mps2"], plain["heave_acc_mps2"])
        self.assertFalse(np.array_equal(designed["heave_acc_mps2"], other["heave_acc_mps2"]))


class Road(unittest.TestCase):
    def test_road_equals_the_command(self):
        path = os.path.join(scratch("road"), "road.csv")  # road writes DIR/road.csv
        cli("road", "--road-class", "B", "--length-m", "200", "--road-dx-m", "0.05", "--seed", "3",
            "--tyre-envelope-m", "0.3", "--out", scratch("road"))
        header, rows = read_columns(path)
        road = hydroride.road(road_class="B", length_m=200, dx_m=0.05, seed=3, envelope_m=0.3)
        self.assertEqual(list(road.keys()), header)
        self.assertEqual(len(road["x_m"]), len(rows))
        for k, name in enumerate(header):
            self.assertTrue(all(same_bits(a, row[k]) for a, row in zip(road[name], rows)), name)

    def test_long_slope(self):
        road = hydroride.road(profile="long-slope", length_m=40, dx_m=0.01, height_m=0.2, wavelength_m=5,
                              start_m=10)
        peak = np.argmax(road["z_left_m"])
        self.assertAlmostEqual(road["x_m"][peak], 12.5, places=9)
        self.assertAlmostEqual(road["z_left_m"][peak], 0.2, places=12)

    def test_road_errors_name_the_python_argument(self):
        with self.assertRaises(ValueError) as raised:
            hydroride.road(dx_m=0)
        self.assertEqual(str(raised.exception), "dx_m = 0: must be > 0")
        with self.assertRaises(ValueError) as raised:
            hydroride.road(profile="long-slope", seed=2)
        self.assertEqual(str(raised.exception), "seed does not apply to profile long-slope")
        with self.assertRaises(ValueError) as raised:
            hydroride.road(road_class="Z")
        self.assertIn("road_class", str(raised.exception))


class Strut(unittest.TestCase):
    def test_curves_equal_the_command(self):
        for axle, curve in (("rear", "force-velocity"), ("front", "force-stroke")):
            # strut writes DIR/strut_<axle>_<curve>.csv
            path = os.path.join(scratch("strut"), "strut_%s_%s.csv" % (axle, curve.replace("-", "_")))
            cli("strut", "--axle", axle, "--curve", curve, "--points", "41", "--set",
                "strut.%s.precharge_Pa=3.2e6" % axle, "--out", scratch("strut"))
            header, rows = read_columns(path)
            data = hydroride.strut_curve(axle, curve, points=41, sets={"strut.%s.precharge_Pa" % axle: 3.2e6})
            self.assertEqual(list(data["columns"].keys()), header)
            for k, name in enumerate(header):
                for r, row in enumerate(rows):
                    self.assertEqual(float("%.10g" % data["columns"][name][r]), row[k], "%s %s" % (curve, name))
            self.assertTrue(data["feasible"])
            self.assertEqual(sorted(c["name"] for c in data["load_cases"]), ["empty", "loaded"])
            self.assertTrue(all(c["feasible"] and 0 < c["stroke_use"] < 1 for c in data["load_cases"]))

    def test_strut_errors(self):
        with self.assertRaises(ValueError) as raised:
            hydroride.strut_curve("front", points=2)
        self.assertEqual(str(raised.exception), "points 2: must be >= 3")
        with self.assertRaises(ValueError) as raised:
            hydroride.strut_curve("middle")
        self.assertIn("axle middle", str(raised.exception))


class Docstrings(unittest.TestCase):
    def test_everything_public_has_a_docstring(self):
        self.assertIn("Study.evaluate", hydroride.__doc__)
        for name in ("Study", "Evaluation", "DesignVariable", "road", "strut_curve"):
            self.assertGreater(len(getattr(hydroride, name).__doc__ or ""), 40, name)
        for cls in (hydroride.Study, hydroride.Evaluation, hydroride.DesignVariable):
            for attr, value in vars(cls).items():
                if attr.startswith("_"):
                    continue
                self.assertTrue((getattr(value, "__doc__", None) or "").strip(), "%s.%s" % (cls.__name__, attr))


if __name__ == "__main__":
    unittest.main()
