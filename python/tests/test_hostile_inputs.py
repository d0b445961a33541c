"""Issue 29's Python cases: hostile input is a ValueError with one line, before any work.

A key of 50 000 parts, a thread count past the machine, 10^6 and 10^7 rows of designs and
a path with a NUL: each is refused up front, never a segfault, an abort inside the
parallel region, a MemoryError or another file opened.
"""
import os
import unittest

import numpy as np

from common import hydroride, scratch, source

DESIGN = source("python", "tests", "design_study.toml")


class HostileInputs(unittest.TestCase):
    def test_deep_key_is_refused_before_the_parser(self):
        path = os.path.join(scratch("deep_key"), "deep.toml")
        with open(path, "w") as f:
            f.write(".".join(["k"] * 50000) + " = 1\n")
        with self.assertRaises(ValueError) as raised:
            hydroride.Study(path)
        self.assertIn(path + ":1: a key of more than 64 dotted parts", str(raised.exception))

    def test_threads_past_the_machine(self):
        study = hydroride.Study(DESIGN)
        x = np.array([study.start])
        for threads in (100000, 1000, -1):
            with self.assertRaises(ValueError) as raised:
                study.evaluate(x, threads=threads)
            self.assertIn("threads = %d: must be 0 (all cores) or 1.." % threads, str(raised.exception))

    def test_a_million_rows_and_ten_million_are_refused_with_the_estimate(self):
        study = hydroride.Study(DESIGN)
        for rows in (10 ** 6, 10 ** 7):
            x = np.tile(np.array(study.start), (rows, 1))
            with self.assertRaises(ValueError) as raised:
                study.evaluate(x)
            message = str(raised.exception)
            self.assertIn("evaluate: X of %d rows" % rows, message)
            self.assertIn("past the budget of 1e+06 runs (raise it with budget=%d)" % (2 * rows // 10 ** 6), message)
            self.assertNotIn("\n", message)

    def test_path_with_a_nul_is_not_cut(self):
        with self.assertRaises(ValueError) as raised:
            hydroride.Study(DESIGN + "\0.ignored")
        self.assertIn("contains a NUL byte", str(raised.exception))


if __name__ == "__main__":
    unittest.main()
