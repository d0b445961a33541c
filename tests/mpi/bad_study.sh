#!/usr/bin/env bash
# A bad study under `mpirun -np N`: one error line (from rank 0), every rank exits
# non-zero, and the job ends well within the timeout (no rank left waiting).
# Usage: bad_study.sh <hydroride> <np>
HYDRORIDE=$1 NP=$2
WORK=$(mktemp -d "${TMPDIR:-/tmp}/hydroride_mpi_bad_np${NP}.XXXXXX")
trap 'rm -rf "$WORK"' EXIT
source "$(dirname "$0")/common.sh"

printf '[study]\ncontrollers = ["passive"]\n[controller.passive]\npassive_opening = "wide"\n' >"$WORK/bad.toml"
# Each rank records its own exit code; mpirun is told not to kill the others when the
# first one exits non-zero, so every rank's code is seen.
status=0
timeout 60 "${MPIRUN[@]}" --mca orte_abort_on_non_zero_status 0 -np "$NP" \
  bash -c '"$0" simulate "$1" --out "$2/out" --threads 1 2>>"$2/stderr.$OMPI_COMM_WORLD_RANK"; echo $? >"$2/code.$OMPI_COMM_WORLD_RANK"' \
  "$HYDRORIDE" "$WORK/bad.toml" "$WORK" >"$WORK/mpirun.log" 2>&1 || status=$?
[ "$status" -ne 124 ] || fail "mpirun -np $NP hung on a bad study (killed after 60 s)"
for rank in $(seq 0 $((NP - 1))); do
  [ -f "$WORK/code.$rank" ] || fail "rank $rank recorded no exit code"
  code=$(cat "$WORK/code.$rank")
  [ "$code" -ne 0 ] || fail "rank $rank exited 0 on a bad study"
done
errors=$(cat "$WORK"/stderr.* | grep -c '^hydroride: error:' || true)
cat "$WORK"/stderr.* >&2
[ "$errors" -eq 1 ] || fail "$errors error lines, expected one (from rank 0)"
grep -q 'passive_opening' "$WORK/stderr.0" || fail "rank 0's error does not name the key"
echo "bad study under mpirun -np $NP: one error line, exit codes $(cat "$WORK"/code.* | tr '\n' ' ')"
