#!/usr/bin/env bash
# Strong scaling of the MPI build on this machine: one fixed screen (`simulate` of 128
# controller designs on 16 road seeds, class C, 50 km/h, 40 s each: 2048 runs) alone and
# under mpirun, at 1 and 2 ranks x 1 and 2 OpenMP threads; median wall time of REPEATS
# runs (and the fastest), the per-rank busy time and the messages' cost (bytes and seconds per cell) from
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
              'speed_kmh = 50.0', 'duration_s = 40.0', 'warmup_s = 5.0']
open(sys.argv[1], 'w').write('\n'.join(lines) + '\n')
PY

run() {  # run <ranks> <threads> <out>: prints "wall_s cpu_s"; the log is <out>.log
  local ranks=$1 threads=$2 out=$3
  local command=("$hydroride" simulate "$work/screen.toml" --out "$out" --threads "$threads")
  [ "$ranks" -gt 1 ] && command=(mpirun --oversubscribe --bind-to none -np "$ranks" "${command[@]}")
  # CPU time of the whole job: mpirun waits for its ranks, so theirs is counted.
  /usr/bin/time -f "%e %U %S" -o "$out.time" "${command[@]}" >"$out.log" 2>&1 || { cat "$out.log" >&2; exit 1; }
  read -r wall user sys <"$out.time"
  echo "$wall $(echo "$user + $sys" | bc -l)"
}

# The fixed cost of a job: mpirun starting two ranks that do nothing but print the help.
startup=()
for r in $(seq "$repeats"); do
  /usr/bin/time -f "%e" -o "$work/startup.time" \
    mpirun --oversubscribe --bind-to none -np 2 "$hydroride" --help >/dev/null 2>&1
  startup+=("$(cat "$work/startup.time")")
done

# The configurations take turns, repeat by repeat, so a change in the machine's other
# load falls on all of them alike.
configs=("1 1" "1 2" "2 1" "2 2")
declare -A walls cpus
load_before=$(cut -d' ' -f1-3 /proc/loadavg)
for r in $(seq "$repeats"); do
  for config in "${configs[@]}"; do
    read -r ranks threads <<<"$config"
    out="$work/r${ranks}_t${threads}_$r"
    read -r wall cpu <<<"$(run "$ranks" "$threads" "$out")"
    walls[$config]+="$wall "
    cpus[$config]+="$cpu "
    diff -r "$work/r1_t1_1" "$out" -x '*.log' -x '*.time' >/dev/null ||
      { echo "bench_mpi: ranks $ranks threads $threads: files differ from the one-process run" >&2; exit 1; }
  done
done
load_after=$(cut -d' ' -f1-3 /proc/loadavg)
results=()
for config in "${configs[@]}"; do
  read -r ranks threads <<<"$config"
  echo "bench_mpi: $ranks rank(s) x $threads thread(s): ${walls[$config]}s" >&2
  results+=("$ranks $threads ${walls[$config]}| ${cpus[$config]}| $work/r${ranks}_t${threads}_$repeats.log")
done

/usr/bin/python3 - "$repeats" "results/bench/mpi_scaling.json" "${startup[*]}" "$load_before" "$load_after" \
  "${results[@]}" <<'PY'
import json, os, re, statistics, sys
repeats, target, startup, load_before, load_after, rows = (int(sys.argv[1]), sys.argv[2], sys.argv[3], sys.argv[4],
                                                           sys.argv[5], sys.argv[6:])
startup = [float(t) for t in startup.split()]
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
                  r'receiving, round trip to an idle rank beyond the computation ([\d.]+) s', text)
    out['per_remote_cell'] = {'bytes_out': int(m.group(1)), 'bytes_back': int(m.group(2)),
                              'rank0_messaging_s': float(m.group(3)),
                              'idle_round_trip_beyond_computation_s': float(m.group(4))}
    m = re.search(r'scenarios: (\d+) sent, (\d+) bytes, ([\d.]+) s', text)
    out['scenarios'] = {'sent': int(m.group(1)), 'bytes': int(m.group(2)), 'seconds': float(m.group(3))}
    return out
configs = []
for row in rows:
    head, cpu, log = [part.strip() for part in row.split('|')]
    ranks, threads, *times = head.split()
    times = [float(t) for t in times]
    cpu = [float(t) for t in cpu.split()]
    entry = {'ranks': int(ranks), 'threads_per_rank': int(threads), 'wall_s': times,
             'median_wall_s': statistics.median(times), 'min_wall_s': min(times), 'cpu_s': cpu,
             'median_cpu_s': statistics.median(cpu)}
    cluster = report(log)
    if cluster:
        entry['cluster_report_last_run'] = cluster
    configs.append(entry)
base, base_min = configs[0]['median_wall_s'], configs[0]['min_wall_s']
for c in configs:
    c['speedup'] = base / c['median_wall_s']
    c['efficiency'] = c['speedup'] / (c['ranks'] * c['threads_per_rank'])
    c['speedup_of_min'] = base_min / c['min_wall_s']
cpu_model = next((l.split(':', 1)[1].strip() for l in open('/proc/cpuinfo') if l.startswith('model name')), 'unknown')
result = {
    'workload': 'simulate: 128 controller designs x 16 seeds of class C at 50 km/h, 40 s each (2048 runs), '
                '--threads per rank; wall and CPU time of the whole command (start-up, roads, files included)',
    'repeats': repeats,
    'mpirun_startup_s': {'wall_s': startup, 'median_s': statistics.median(startup),
                         'what': 'mpirun -np 2 hydroride --help: the fixed cost of a 2-rank job'},
    'machine': {'cores': os.cpu_count(), 'cpu_model': cpu_model,
                'load_average_before': load_before, 'load_average_after': load_after,
                'note': 'MPI over shared memory on one host; the load averages before and after say how quiet the machine was (they lag by about a minute)'},
    'configurations': configs,
}
os.makedirs(os.path.dirname(target), exist_ok=True)
with open(target, 'w') as f:
    json.dump(result, f, indent=2)
    f.write('\n')
print(json.dumps(result, indent=2))
PY
