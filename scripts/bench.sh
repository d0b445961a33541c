#!/usr/bin/env bash
# The benchmark: builds (tuned for this machine), then times the batched evaluator on the
# reference scenario and writes results/bench/bench.json. Run it on a quiet machine.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
build/app/hydroride bench --candidates 256 --repeats 5 --out results/bench "$@"
