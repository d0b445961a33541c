#!/usr/bin/env bash
# Configures and builds hydroride in build/ (or build-sanitize/ with --sanitize).
# Usage: scripts/build.sh [--sanitize]
set -euo pipefail
cd "$(dirname "$0")/.."
"$(pwd)/scripts/setup.sh"

build_dir=build
flags=(-DCMAKE_BUILD_TYPE=Release)
if [ "${1:-}" = "--sanitize" ]; then
  build_dir=build-sanitize
  flags=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DHYDRORIDE_SANITIZE=ON)
fi
cmake -S . -B "$build_dir" "${flags[@]}" >/dev/null
cmake --build "$build_dir" --parallel "$(nproc)"
