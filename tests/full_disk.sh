#!/usr/bin/env bash
# Every command that writes, under a file-size limit (ulimit -f, 1 KiB: as a full file
# system is to a writer, a write that fails with an OS error): one line on stderr naming
# the file and the error, exit code 2, no claim on stdout to have written it, and no
# half file in its place (the previous one, or none).
#
# Usage: tests/full_disk.sh BINARY SOURCE_DIR   (registered in ctest as full_disk)
set -u
binary=$1
source_dir=$2
study=$source_dir/tests/mpi/tiny_study.toml
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
failures=0

# expect NAME FILE_PATTERN COMMAND...: run COMMAND under the limit; FILE_PATTERN is the
# file (an extended regular expression) the error must name.
expect() {
  local name=$1 pattern=$2
  shift 2
  local out=$scratch/$name.out err=$scratch/$name.err code
  # The limit applies to the command's own files only: stdout and stderr go to files
  # opened before it is set, which are not extended past it (they stay small).
  (ulimit -f 1; exec "$binary" "$@") >"$out" 2>"$err"
  code=$?
  local lines
  lines=$(wc -l <"$err")
  if [[ $code -ne 2 ]] || [[ $lines -ne 1 ]] ||
     ! grep -Eq "^hydroride: error: ($pattern): cannot (write the file|write|append a row) \(File too large\)$" "$err" ||
     grep -Eqi '(^|[^a-z])(wrote|written to)' "$out"; then
    echo "FAIL $name: exit $code, $lines lines on stderr:"
    cat "$err"
    echo "stdout:"
    cat "$out"
    failures=$((failures + 1))
  else
    echo "ok   $name: $(cat "$err")"
  fi
}

cd "$scratch" || exit 1

expect simulate "sim/metrics\.json" simulate "$study" --out sim
[[ -e sim/metrics.json ]] && { echo "FAIL simulate: a metrics.json was left"; failures=$((failures + 1)); }
expect simulate_timeseries "ts/short_[a-z_]+/[a-z_]+\.csv" simulate "$study" --timeseries --out ts --threads 1

# A fresh run fails on its log; a finished run resumed fails on its first result file,
# and the previous one stays whole.
expect optimize "opt/evaluations\.csv" optimize "$study" --out opt --threads 1
"$binary" optimize "$study" --out opt_done --threads 1 >/dev/null 2>&1 || { echo "FAIL optimize set-up"; exit 1; }
cp opt_done/best.json best_before.json
expect optimize_resume "opt_done/best\.json" optimize "$study" --out opt_done --threads 1 --resume
cmp -s opt_done/best.json best_before.json || { echo "FAIL optimize_resume: best.json changed"; failures=$((failures + 1)); }

expect pareto "par/evaluations\.csv" pareto "$study" --out par --threads 1
"$binary" pareto "$study" --out par_done --threads 1 >/dev/null 2>&1 || { echo "FAIL pareto set-up"; exit 1; }
cp par_done/front.csv front_before.csv
expect pareto_resume "par_done/front\.csv" pareto "$study" --out par_done --threads 1 --resume
cmp -s par_done/front.csv front_before.csv || { echo "FAIL pareto_resume: front.csv changed"; failures=$((failures + 1)); }

expect bench_data "bench_data/bench\.csv" bench-data --axle front --out bench_data
"$binary" bench-data --axle front --out bench_ok >/dev/null || { echo "FAIL bench-data set-up"; exit 1; }
expect fit "fit/fit\.json" fit bench_ok/bench.csv --axle front --out fit
expect strut "strut/strut_rear_force_velocity\.csv" strut --axle rear --curve force-velocity --out strut
expect road "road/road\.csv" road --road-class C --length-m 100 --road-dx-m 0.05 --seed 1 --out road
expect road_opencrg "road\.crg" road --road-class C --length-m 100 --road-dx-m 0.05 --seed 1 --to-opencrg road.crg
[[ -e road.crg ]] && { echo "FAIL road_opencrg: a road.crg was left"; failures=$((failures + 1)); }
expect bench "bench/bench\.json" bench --candidates 1 --repeats 1 --threads 1 --out bench
# rainflow and modes (issue 29.2: they wrote with unchecked streams and said "Wrote").
"$binary" road --road-class C --length-m 2000 --road-dx-m 0.05 --seed 1 --out signal >/dev/null || { echo "FAIL rainflow set-up"; exit 1; }
expect rainflow "cycles/z_left_m_cycles\.csv" rainflow signal/road.csv --column z_left_m --time-column x_m --out cycles
expect modes "modes/modes\.json" modes "$source_dir/studies/modes.toml" --out modes

leftovers=$(find . -name '.*.hydroride-tmp.*' | wc -l)
[[ $leftovers -ne 0 ]] && { echo "FAIL: $leftovers temporary files left behind"; failures=$((failures + 1)); }
echo "$failures failures"
[[ $failures -eq 0 ]]
