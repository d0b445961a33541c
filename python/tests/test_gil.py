"""Study.evaluate releases the GIL: a second Python thread makes progress while it runs.

A counter thread spins in pure Python and notes the time every 2000 counts. Were the GIL
held through the batch, it could not run a single bytecode between the moment the batch
starts and the moment it returns, so none of its notes would fall inside the batch (a
thread waiting for the GIL only gets it back at the switches before and after). With the
GIL released it runs on the other core throughout.
"""
import threading
import time
import unittest

import numpy as np

from common import hydroride, source


class GilReleased(unittest.TestCase):
    def test_counter_thread_runs_during_evaluate(self):
        study = hydroride.Study(source("tests", "mpi", "tiny_study.toml"),
                                sets={"scenario.short_c.duration_s": 40.0})
        rng = np.random.default_rng(7)
        X = np.column_stack([10 ** rng.uniform(5, np.log10(3e6), 48), rng.uniform(0, 2, 48)])
        study.evaluate(X[:1])  # the reference design, once, outside the timed call

        stamps = []
        stop = threading.Event()

        def counter():
            count = 0
            while not stop.is_set():
                count += 1
                if count % 2000 == 0:
                    stamps.append(time.perf_counter())

        thread = threading.Thread(target=counter)
        thread.start()
        try:
            time.sleep(0.05)
            start = time.perf_counter()
            study.evaluate(X, threads=1)
            end = time.perf_counter()
        finally:
            stop.set()
            thread.join()
        elapsed = end - start
        # The middle 80 % of the batch, away from the GIL switches at its two ends.
        low, high = start + 0.1 * elapsed, end - 0.1 * elapsed
        inside = [t for t in stamps if low < t < high]
        self.assertGreater(elapsed, 0.05, "the batch must last long enough to tell")
        self.assertGreater(len(inside), 20, "%d of the counter's %d notes fall inside the %.3f s batch"
                           % (len(inside), len(stamps), elapsed))
        # And throughout it, not in one burst.
        edges = [low] + inside + [high]
        widest_gap = max(b - a for a, b in zip(edges, edges[1:]))
        self.assertLess(widest_gap, 0.3 * elapsed, "the counter stalled for %.3f s of %.3f s"
                        % (widest_gap, elapsed))


if __name__ == "__main__":
    unittest.main()
