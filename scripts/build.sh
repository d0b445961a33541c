#!/usr/bin/env bash
# Configures and builds hydroride in build/ (or build-sanitize/ with --sanitize, or
# build-mpi/ with --mpi: the MPI build's hydroride alone, which is all its tests run).
# Usage: scripts/build.sh [--sanitize | --mpi]
set -euo pipefail
cd "$(dirname "$0")/.."
"$(pwd)/scripts/setup.sh" "$@"

build_dir=build
flags=(-DCMAKE_BUILD_TYPE=Release)
targets=()
if [ "${1:-}" = "--sanitize" ]; then
  build_dir=build-sanitize
  flags=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DHYDRORIDE_SANITIZE=ON)
elif [ "${1:-}" = "--mpi" ]; then
  build_dir=build-mpi
  flags=(-DCMAKE_BUILD_TYPE=Release -DHYDRORIDE_MPI=ON -DHYDRORIDE_BUILD_TESTS=OFF)
  targets=(--target hydroride)
fi
# A compiler cache, where the machine has one, makes a rebuild of unchanged sources cheap.
command -v ccache >/dev/null && flags+=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S . -B "$build_dir" "${flags[@]}" >/dev/null
cmake --build "$build_dir" --parallel "$(nproc)" "${targets[@]}"
