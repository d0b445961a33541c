#!/usr/bin/env bash
# The test command: installs what is missing, builds, and runs every test through ctest.
# Usage: scripts/test.sh [--sanitize | --mpi]   (--sanitize: AddressSanitizer + UBSan
# build; --mpi: the MPI build in build-mpi/ and its tests, the runs under mpirun)
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh "$@"
build_dir=build
[ "${1:-}" = "--sanitize" ] && build_dir=build-sanitize
[ "${1:-}" = "--mpi" ] && build_dir=build-mpi
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1
ctest --test-dir "$build_dir" --output-on-failure --parallel "$(nproc)"
