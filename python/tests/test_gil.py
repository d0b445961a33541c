"""Study.evaluate releases the GIL: a second Python thread makes progress while it runs.

A counter thread spins in pure Python. Were the GIL held through the batch, it could not
run a single bytecode until evaluate returned, and would count (almost) nothing during it.
"""
import threading
import time
import unittest

import numpy as np

from common import hydroride, source


class GilReleased(unittest.TestCase):
    def test_counter_thread_runs_during_evaluate(self):
        study = hydroride.Study(source("tests", "mpi", "tiny_study.toml"),
                                sets={"scenario.short_c.duration_s": 20.0})
        rng = np.random.default_rng(7)
        X = np.column_stack([10 ** rng.uniform(5, np.log10(3e6), 48), rng.uniform(0, 2, 48)])
        study.evaluate(X[:1])  # the reference design, once, outside the timed call

        count = [0]
        stop = threading.Event()

        def counter():
            while not stop.is_set():
                count[0] += 1

        thread = threading.Thread(target=counter)
        thread.start()
        try:
            time.sleep(0.05)
            before = count[0]
            start = time.perf_counter()
            study.evaluate(X, threads=1)
            elapsed = time.perf_counter() - start
            during = count[0] - before
        finally:
            stop.set()
            thread.join()
        # The counter's own rate, for the message: what it did in the same time alone.
        rate_before = before / 0.05
        self.assertGreater(elapsed, 0.1, "the batch must last long enough to tell")
        self.assertGreater(during, 10000,
                           "the counter advanced %d times in %.3f s of evaluate (alone it counts %.0f/s)"
                           % (during, elapsed, rate_before))


if __name__ == "__main__":
    unittest.main()
