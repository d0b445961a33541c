#!/usr/bin/env bash
# `hydroride <command> <study> ...` under `mpirun -np N` writes the same files as the
# one-process run, byte for byte (wall-clock fields aside, see common.sh).
# Usage: same_outputs.sh <hydroride> <np> <command> <study> [more arguments]
HYDRORIDE=$1 NP=$2 COMMAND=$3 STUDY=$4
shift 4
WORK=$(mktemp -d "${TMPDIR:-/tmp}/hydroride_mpi_${COMMAND}_np${NP}.XXXXXX")
trap 'rm -rf "$WORK"' EXIT
source "$(dirname "$0")/common.sh"

"$HYDRORIDE" "$COMMAND" "$STUDY" --out "$WORK/alone" --threads 1 "$@" >"$WORK/alone.log" 2>&1 ||
  { cat "$WORK/alone.log" >&2; fail "the one-process run failed"; }
timeout 300 "${MPIRUN[@]}" -np "$NP" "$HYDRORIDE" "$COMMAND" "$STUDY" --out "$WORK/mpi" --threads 1 "$@" \
  >"$WORK/mpi.log" 2>&1 || { cat "$WORK/mpi.log" >&2; fail "the run under mpirun -np $NP failed"; }
grep -q "hydroride: cluster: $NP ranks" "$WORK/mpi.log" ||
  { cat "$WORK/mpi.log" >&2; fail "the run under mpirun did not spread its work over $NP ranks"; }
grep -qE "hydroride: cluster: rank [1-9][0-9]*: [1-9][0-9]* cells" "$WORK/mpi.log" ||
  { cat "$WORK/mpi.log" >&2; fail "no rank but rank 0 ran a cell"; }
same_outputs "$WORK/alone" "$WORK/mpi"
grep "hydroride: cluster:" "$WORK/mpi.log"
echo "same files: $COMMAND alone and under mpirun -np $NP"
