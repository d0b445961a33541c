#!/usr/bin/env bash
# The kernel paths timed against a -march=native build, in turns: each round runs
# `hydroride bench` once per contender (the dispatched binary on each path it can take,
# HYDRORIDE_KERNEL=v4, v3, v2, and the native build), the order rotating from round to
# round so that each sees the same spells of a shared machine. Writes
# results/bench/kernel_paths.json (every sample, the medians, the load before and after
# each run) and prints the medians. Run on a quiet machine; the load is recorded either way.
# Usage: scripts/bench_kernels.sh [NATIVE_BINARY] [ROUNDS]
#   NATIVE_BINARY: a hydroride built with -DHYDRORIDE_NATIVE=ON (default: builds one in
#   build-native/); the dispatched binary is build/app/hydroride (scripts/build.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
native=${1:-}
rounds=${2:-5}
if [[ -z "$native" ]]; then
  cmake -S . -B build-native -DCMAKE_BUILD_TYPE=Release -DHYDRORIDE_NATIVE=ON -DHYDRORIDE_BUILD_TESTS=OFF >/dev/null
  cmake --build build-native --parallel "$(nproc)" --target hydroride
  native=build-native/app/hydroride
fi
dispatched=build/app/hydroride
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
contenders=(native v4 v3 v2)
for ((round = 0; round < rounds; ++round)); do
  for ((k = 0; k < ${#contenders[@]}; ++k)); do
    who=${contenders[$(((k + round) % ${#contenders[@]}))]}
    out=$scratch/$who.$round
    cut -d' ' -f1 /proc/loadavg >"$out.load_before"
    if [[ $who == native ]]; then
      env -u HYDRORIDE_KERNEL "$native" bench --candidates 256 --repeats 3 --out "$out" >/dev/null
    else
      HYDRORIDE_KERNEL=$who "$dispatched" bench --candidates 256 --repeats 3 --out "$out" >/dev/null
    fi
    cut -d' ' -f1 /proc/loadavg >"$out.load_after"
    echo "round $((round + 1))/$rounds: $who done" >&2
  done
done
python3 - "$scratch" "$rounds" "$native" <<'PY'
import json, pathlib, statistics, sys
scratch, rounds, native = pathlib.Path(sys.argv[1]), int(sys.argv[2]), sys.argv[3]
keys = ["evals_per_s_1_thread", "evals_per_s_all_threads", "cpu_ms_per_eval_1_thread"]
result = {"what": "hydroride bench --candidates 256 --repeats 3, once per contender per round, in turns "
                  "(order rotating); the native build is " + native,
          "rounds": rounds, "contenders": {}}
for who in ["native", "v4", "v3", "v2"]:
    runs = [json.loads((scratch / f"{who}.{r}" / "bench.json").read_text()) for r in range(rounds)]
    result["contenders"][who] = {
        "kernel_path": runs[0].get("kernel_path", "native (main build, no kernel_path field)"),
        "samples": {k: [run[k] for run in runs] for k in keys},
        "load_average_1min_before_after": [[float((scratch / f"{who}.{r}.load_{w}").read_text()) for w in ("before", "after")]
                                           for r in range(rounds)],
        "median": {k: statistics.median(run[k] for run in runs) for k in keys}}
native_rate = result["contenders"]["native"]["median"]["evals_per_s_1_thread"]
for who, c in result["contenders"].items():
    c["median"]["rate_vs_native_1_thread"] = c["median"]["evals_per_s_1_thread"] / native_rate
loads = [x for c in result["contenders"].values() for pair in c["load_average_1min_before_after"] for x in pair]
result["load_average_1min_median"] = statistics.median(loads)
out = pathlib.Path("results/bench/kernel_paths.json")
tmp = out.with_suffix(".json.tmp")
tmp.write_text(json.dumps(result, indent=2) + "\n")
tmp.replace(out)
print(f"{'contender':10} {'path':12} {'evals/s 1 thread':>17} {'all threads':>12} {'vs native':>10}")
for who, c in result["contenders"].items():
    m = c["median"]
    print(f"{who:10} {c['kernel_path'][:12]:12} {m['evals_per_s_1_thread']:17.1f} {m['evals_per_s_all_threads']:12.1f} "
          f"{m['rate_vs_native_1_thread']:10.3f}")
print(f"1-minute load average over the runs: median {result['load_average_1min_median']:.2f} on {len(loads) // 2} runs")
print(f"Wrote {out}")
PY
