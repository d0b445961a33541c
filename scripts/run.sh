#!/usr/bin/env bash
# The main job: installs what is missing, builds, and runs the paper's comparison
# (studies/paper.toml) on the embedded reference truck, with plots, into results/paper/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
build/app/hydroride simulate studies/paper.toml --out results/paper --timeseries --record-every 5
# Debian's python3, where the set-up installed matplotlib and numpy.
/usr/bin/python3 scripts/plot_simulation.py results/paper
