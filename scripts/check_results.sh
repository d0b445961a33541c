#!/usr/bin/env bash
# Runs the shipped commands behind results/ again, into a scratch directory, and compares
# every file they write, wall-clock times aside (the rules of tests/mpi/common.sh), with
# the committed results or with what another build of hydroride writes: the check that a
# change to the code changed no number. Plots are matplotlib's and are not compared.
# Usage: scripts/check_results.sh [--all] [--binary B] [--against OLD]
#   --binary B     the hydroride to check (default build/app/hydroride)
#   --against OLD  compare with OLD's outputs of the same commands, not with results/
#   default set:   paper, fit, modes, tune_gains, size_orifices, precharge, screen_spectral (minutes)
#   --all:         also full_design (about 8 min on 2 cores), the two Pareto fronts, the
#                  sensitivity study (about 4 min), the uncertainty study, the road-length
#                  trade-off and the Python tuning example: every committed result but
#                  results/bench, whose figures are this machine's speed, not the model's
set -euo pipefail
cd "$(dirname "$0")/.."
HYDRORIDE=build/app/hydroride
against=""
all=false
while [ $# -gt 0 ]; do
  case "$1" in
    --all) all=true ;;
    --binary) HYDRORIDE=$2; shift ;;
    --against) against=$2; shift ;;
    *) echo "check_results: unknown argument $1" >&2; exit 2 ;;
  esac
  shift
done
WORK=$(mktemp -d /tmp/hydroride_check_results.XXXXXX)
export HYDRORIDE WORK
source tests/mpi/common.sh
status=0

# produce <binary> <dir>: every shipped command, its outputs under <dir>/<result path>.
produce() {
  local binary=$1 dir=$2 study
  run() { echo "+ $binary $*" >&2; "$binary" "$@" > "$dir.log" 2>&1 || { cat "$dir.log" >&2; status=1; }; }
  # A shipped Python script, on the Python module built beside <binary>.
  run_python() {
    local module; module=$(cd "$(dirname "$1")/../python" && pwd); shift
    echo "+ python3 $*" >&2
    PYTHONPATH="$module" /usr/bin/python3 "$@" > "$dir.log" 2>&1 || { cat "$dir.log" >&2; status=1; }
  }
  run simulate studies/paper.toml --out "$dir/paper" --timeseries --record-every 5
  run fit studies/bench/front_bench.csv --axle front --model full --loss huber:2000 --out "$dir/fit"
  run modes studies/modes.toml --out "$dir/modes" --compare-seeds 32
  for study in tune_gains size_orifices precharge; do run optimize "studies/$study.toml" --out "$dir/optimize/$study"; done
  run optimize studies/screen_spectral.toml --out "$dir/screen_spectral"
  if $all; then
    run optimize studies/full_design.toml --out "$dir/optimize/full_design"
    for study in pareto_ride_attitude pareto_ride_frame; do run pareto "studies/$study.toml" --out "$dir/pareto/$study"; done
    run sensitivity studies/sensitivity_full_design.toml --out "$dir/sensitivity/full_design"
    run uncertainty studies/uncertainty_full_design.toml --design results/optimize/full_design/best.json \
      --baseline study --out "$dir/uncertainty/full_design"
    mkdir -p "$dir/robust"
    run_python "$binary" scripts/road_length_tradeoff.py --binary "$binary" --out "$dir/robust/road_length_tradeoff.json"
    run_python "$binary" scripts/examples/tune_skyhook_scipy.py --out "$dir/examples/tune_skyhook"
  fi
}

# compare <reference dir> <new dir>: every non-plot file of the reference against the new one.
compare() {
  local reference=$1 fresh=$2 file
  while IFS= read -r file; do
    case "$file" in *.png | *.svg | *hydroride.lock | *.log) continue ;; esac
    if [ ! -f "$fresh/$file" ]; then
      echo "MISSING $fresh/$file" >&2; status=1; continue
    fi
    if cmp -s <(without_times "$reference/$file") <(without_times "$fresh/$file"); then
      echo "same    $file"
    else
      echo "DIFFERS $file" >&2; status=1
    fi
  done < <(cd "$reference" && find . -type f | sed 's|^\./||' | sort)
}

produce "$HYDRORIDE" "$WORK/new"
if [ -n "$against" ]; then
  produce "$against" "$WORK/old"
  compare "$WORK/old" "$WORK/new"
else
  for dir in paper fit modes optimize/tune_gains optimize/size_orifices optimize/precharge screen_spectral; do
    compare "results/$dir" "$WORK/new/$dir"
  done
  if $all; then
    for dir in optimize/full_design pareto/pareto_ride_attitude pareto/pareto_ride_frame sensitivity/full_design \
               uncertainty/full_design robust examples/tune_skyhook; do
      compare "results/$dir" "$WORK/new/$dir"
    done
  fi
fi
if [ $status -eq 0 ]; then echo "check_results: every compared file is the same"; else echo "check_results: some files differ" >&2; fi
[ $status -eq 0 ] && rm -rf "$WORK"
exit $status
