#!/usr/bin/env bash
# Strong scaling of the MPI build on this machine: one fixed screen (`simulate` of 128
# controller designs on 16 road seeds, class C, 50 km/h, 20 s each: 2048 runs) alone and
# under mpirun, at 1 and 2 ranks x 1 and 2 OpenMP threads; median wall time of REPEATS
# runs, the per-rank busy time and the messages' cost (bytes and seconds per cell) from
# the cluster report. Every configuration's files must equal the one-process run's.
# Writes results/bench/mpi_scaling.json. Run it on a quiet machine.
# Usage: scripts/bench_mpi.sh [REPEATS]
set -euo pipefail
cd "$(dirname "$0")/.."
repeats=${1:-3}
scripts/build.sh --mpi >/dev/null
hydroride=build-mpi/app/hydroride
work=$(mktemp -d "${TMPDIR:-/tmp}/hydroride_bench_mpi.XXXXXX")
trap 'rm -rf "$work"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1

# The screen: passive plus 127 compensated-skyhook designs spread over the gains by an
# additive recurrence (the same designs on every run), on 16 seeds of the same road.
/usr/bin/python3 - "$work/screen.toml" <<'PY'
import sys
lines = ['[study]', 'controllers = [' + ', '.join(f'"c{k:03d}"' for k in range(128)) + ']']
lines += ['[controller.c000]', 'law = "passive"']
for k in range(1, 128):
    u = [(0.5 + step * k) % 1.0 for step in (0.6180339887, 0.7548776662, 0.5698402910, 0.8191725134)]
    lines += [f'[controller.c{k:03d}]', 'law = "compensated_skyhook"',
              f'c_sky_front_Nspm = {1.0e5 + 4.0e5 * u[0]:.6g}', f'c_sky_rear_Nspm = {2.0e5 + 8.0e5 * u[1]:.6g}',
              f'k_pitch = {0.5 + u[2]:.6g}', f'k_roll = {0.5 + u[3]:.6g}']
for seed in range(1, 17):
    lines += [f'[scenario.seed_{seed:02d}]', 'road = "iso8608"', 'road_class = "C"', f'seed = {seed}',
              'speed_kmh = 50.0', 'duration_s = 20.0', 'warmup_s = 2.0']
open(sys.argv[1], 'w').write('\n'.join(lines) + '\n')
PY

run() {  # run <ranks> <threads> <out>: prints the wall time (s); the log is <out>.log
  local ranks=$1 threads=$2 out=$3 start end
  local command=("$hydroride" simulate "$work/screen.toml" --out "$out" --threads "$threads")
  [ "$ranks" -gt 1 ] && command=(mpirun --oversubscribe --bind-to none -np "$ranks" "${command[@]}")
  start=$(date +%s.%N)
  "${command[@]}" >"$out.log" 2>&1 || { cat "$out.log" >&2; exit 1; }
  end=$(date +%s.%N)
  echo "$end - $start" | bc -l
}

results=()
for config in "1 1" "1 2" "2 1" "2 2"; do
  read -r ranks threads <<<"$config"
  times=()
  for r in $(seq "$repeats"); do
    out="$work/r${ranks}_t${threads}_$r"
    times+=("$(run "$ranks" "$threads" "$out")")
    diff -r "$work/r1_t1_1" "$out" -x '*.log' >/dev/null ||
      { echo "bench_mpi: ranks $ranks threads $threads: files differ from the one-process run" >&2; exit 1; }
  done
  echo "bench_mpi: $ranks rank(s) x $threads thread(s): ${times[*]} s" >&2
  results+=("$ranks $threads ${times[*]} | $out.log")
done

/usr/bin/python3 - "$repeats" "results/bench/mpi_scaling.json" "${results[@]}" <<'PY'
import json, os, re, statistics, sys
repeats, target, rows = int(sys.argv[1]), sys.argv[2], sys.argv[3:]
def report(log):
    text = open(log).read()
    out = {}
    m = re.search(r'cluster: (\d+) ranks, (\d+) batches, ([\d.]+) s in batches', text)
    if not m:
        return None
    out['batch_wall_s'] = float(m.group(3))
    out['ranks'] = [{'rank': int(r), 'cells': int(c), 'busy_s': float(b)}
                    for r, c, b in re.findall(r'rank (\d+): (\d+) cells, busy ([\d.]+) s', text)]
    m = re.search(r'per remote cell: (\d+) bytes out, (\d+) bytes back, rank 0 busy ([\d.]+) s sending and '
                  r'receiving, round trip beyond the computation ([\d.]+) s', text)
    out['per_remote_cell'] = {'bytes_out': int(m.group(1)), 'bytes_back': int(m.group(2)),
                              'rank0_messaging_s': float(m.group(3)), 'round_trip_overhead_s': float(m.group(4))}
    m = re.search(r'scenarios: (\d+) sent, (\d+) bytes, ([\d.]+) s', text)
    out['scenarios'] = {'sent': int(m.group(1)), 'bytes': int(m.group(2)), 'seconds': float(m.group(3))}
    return out
configs = []
for row in rows:
    head, log = row.split(' | ')
    ranks, threads, *times = head.split()
    times = [float(t) for t in times]
    entry = {'ranks': int(ranks), 'threads_per_rank': int(threads), 'wall_s': times,
             'median_wall_s': statistics.median(times)}
    cluster = report(log)
    if cluster:
        entry['cluster_report_last_run'] = cluster
    configs.append(entry)
base = configs[0]['median_wall_s']
for c in configs:
    c['speedup'] = base / c['median_wall_s']
    c['efficiency'] = c['speedup'] / (c['ranks'] * c['threads_per_rank'])
cpu = next((l.split(':', 1)[1].strip() for l in open('/proc/cpuinfo') if l.startswith('model name')), 'unknown')
result = {
    'workload': 'simulate: 128 controller designs x 16 seeds of class C at 50 km/h, 20 s each (2048 runs), '
                '--threads per rank; wall time of the whole command (start-up, roads, files included)',
    'repeats': repeats,
    'machine': {'cores': os.cpu_count(), 'cpu_model': cpu,
                'note': 'shared with other builds while measured; MPI over shared memory on one host'},
    'configurations': configs,
}
os.makedirs(os.path.dirname(target), exist_ok=True)
with open(target, 'w') as f:
    json.dump(result, f, indent=2)
    f.write('\n')
print(json.dumps(result, indent=2))
PY
