#!/usr/bin/env python3
"""The cost of going through Python: a batch of 64 designs through Study.evaluate against
the same batch through the same C++ facade with no Python (build/python/hydroride_python_bench,
which runs it twice per turn and reports the second, warm run).

The study is studies/tune_gains.toml (4 gains, 4 scenarios of 15 to 40 s, every metric,
objective and constraints). The designs are a fixed scrambled grid inside the bounds. The
Python and C++ timings take turns, REPEATS of each, so both see the same spells of a
shared machine; the medians of wall and of CPU time (all threads of the process, which
other processes move less) are compared. Both sides evaluate the reference design once
before timing. Writes results/bench/python.json.

    PYTHONPATH=build/python /usr/bin/python3 scripts/bench_python.py [--repeats 11] [--designs 64]
"""
import argparse
import json
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
sys.path.insert(0, os.path.join(ROOT, "build", "python"))
import hydroride  # noqa: E402


def designs(study, count):
    """A deterministic spread over the bounds (golden-ratio steps), in the variables' scales."""
    steps = np.array([0.6180339887, 0.7548776662, 0.5698402910, 0.8191725134])[: len(study.variables)]
    u = np.mod(0.5 + np.outer(np.arange(1, count + 1), steps), 1.0)
    X = np.empty_like(u)
    for i, v in enumerate(study.variables):
        if v.scale == "log":
            X[:, i] = v.lower * (v.upper / v.lower) ** u[:, i]
        else:
            X[:, i] = v.lower + (v.upper - v.lower) * u[:, i]
    return X


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--study", default=os.path.join(ROOT, "studies", "tune_gains.toml"))
    parser.add_argument("--designs", type=int, default=64)
    parser.add_argument("--repeats", type=int, default=11)
    parser.add_argument("--out", default=os.path.join(ROOT, "results", "bench", "python.json"))
    parser.add_argument("--bench-binary", default=os.path.join(ROOT, "build", "python", "hydroride_python_bench"))
    args = parser.parse_args()

    study = hydroride.Study(args.study)
    X = designs(study, args.designs)
    with tempfile.NamedTemporaryFile("w", suffix=".csv", delete=False) as f:
        for row in X:
            f.write(",".join(repr(float(v)) for v in row) + "\n")
        designs_file = f.name

    study.evaluate(X[:0])  # the reference design, once
    load_before = os.getloadavg()[0]
    python_s, cpp_s, python_cpu_s, cpp_cpu_s = [], [], [], []
    objective_sums = set()
    for _ in range(args.repeats):
        start, cpu_start = time.perf_counter(), time.process_time()
        result = study.evaluate(X)
        python_cpu_s.append(time.process_time() - cpu_start)
        python_s.append(time.perf_counter() - start)
        total = 0.0
        for value in result.objective:  # in order, as the C++ side adds them
            total += float(value)
        objective_sums.add(total)
        done = subprocess.run([args.bench_binary, args.study, designs_file, "2"], capture_output=True, text=True,
                              check=True)
        timing = json.loads(done.stdout)
        cpp_s.append(timing["wall_s"][-1])  # the second: a warm process, as Python is
        cpp_cpu_s.append(timing["cpu_s"][-1])
        objective_sums.add(float(timing["objective_sum"]))
    os.unlink(designs_file)
    if len(objective_sums) != 1:
        raise SystemExit("the Python and C++ batches disagree: objective sums %s" % sorted(objective_sums))

    py_median, cpp_median = statistics.median(python_s), statistics.median(cpp_s)
    py_cpu, cpp_cpu = statistics.median(python_cpu_s), statistics.median(cpp_cpu_s)
    report = {
        "study": os.path.relpath(args.study, ROOT),
        "designs": args.designs,
        "scenarios": result.scenario_names,
        "repeats": args.repeats,
        "threads": os.cpu_count(),
        "python_median_s": py_median,
        "cpp_median_s": cpp_median,
        "python_over_cpp": py_median / cpp_median,
        "python_cpu_median_s": py_cpu,
        "cpp_cpu_median_s": cpp_cpu,
        "python_over_cpp_cpu": py_cpu / cpp_cpu,
        "load_average_1min_before_after": [load_before, os.getloadavg()[0]],
        "python_s": python_s,
        "cpp_s": cpp_s,
        "python_cpu_s": python_cpu_s,
        "cpp_cpu_s": cpp_cpu_s,
        "same_objectives": True,
        "host": platform.processor() or platform.machine(),
    }
    os.makedirs(os.path.dirname(args.out), exist_ok=True)
    with open(args.out, "w") as f:
        json.dump(report, f, indent=2)
        f.write("\n")
    print("%d designs x %d scenarios, median of %d: wall Python %.4f s, C++ %.4f s (Python / C++ = %.4f); "
          "CPU Python %.4f s, C++ %.4f s (%.4f)"
          % (args.designs, len(result.scenario_names), args.repeats, py_median, cpp_median, py_median / cpp_median,
             py_cpu, cpp_cpu, py_cpu / cpp_cpu))
    print("wrote %s" % args.out)


if __name__ == "__main__":
    main()
