#!/usr/bin/env bash
# A rank that throws mid-run under `mpirun -np N`: rank 0 prints one line naming the
# rank, every rank exits non-zero, and `--resume` (with RESUME_NP ranks; 1: no mpirun)
# ends with the files of the uninterrupted one-process run. summary.md is left out: it
# says how many evaluations each session made, which a resumed run changes.
# Usage: failing_rank.sh <hydroride> <np> <resume np> <study>
HYDRORIDE=$1 NP=$2 RESUME_NP=$3 STUDY=$4
WORK=$(mktemp -d "${TMPDIR:-/tmp}/hydroride_mpi_fail_np${NP}.XXXXXX")
trap 'rm -rf "$WORK"' EXIT
source "$(dirname "$0")/common.sh"

"$HYDRORIDE" optimize "$STUDY" --out "$WORK/alone" --threads 1 >"$WORK/alone.log" 2>&1 ||
  { cat "$WORK/alone.log" >&2; fail "the one-process run failed"; }

# The last rank throws on its 8th cell, after the reference designs and some searching.
status=0
HYDRORIDE_TEST_FAIL_RANK="$((NP - 1)):8" timeout 120 "${MPIRUN[@]}" -x HYDRORIDE_TEST_FAIL_RANK -np "$NP" \
  "$HYDRORIDE" optimize "$STUDY" --out "$WORK/resumed" --threads 1 >"$WORK/failed.log" 2>&1 || status=$?
cat "$WORK/failed.log" >&2
[ "$status" -ne 124 ] || fail "the job hung after a rank failed"
[ "$status" -ne 0 ] || fail "the job exited 0 although rank $((NP - 1)) failed"
lines=$(grep -c "^hydroride: internal error: rank $((NP - 1)): injected failure" "$WORK/failed.log" || true)
[ "$lines" -eq 1 ] || fail "$lines error lines naming rank $((NP - 1)), expected one"
rows=$(($(wc -l <"$WORK/resumed/evaluations.csv") - 1))
[ "$rows" -gt 0 ] || fail "no evaluation was recorded before the failure"
[ ! -f "$WORK/resumed/best.json" ] || fail "a failed run wrote best.json"

if [ "$RESUME_NP" -gt 1 ]; then
  timeout 120 "${MPIRUN[@]}" -np "$RESUME_NP" "$HYDRORIDE" optimize "$STUDY" --out "$WORK/resumed" --threads 1 \
    --resume >"$WORK/resume.log" 2>&1 || { cat "$WORK/resume.log" >&2; fail "the resumed run failed"; }
else
  "$HYDRORIDE" optimize "$STUDY" --out "$WORK/resumed" --threads 1 --resume >"$WORK/resume.log" 2>&1 ||
    { cat "$WORK/resume.log" >&2; fail "the resumed run failed"; }
fi
SKIP="summary.md" same_outputs "$WORK/alone" "$WORK/resumed"
echo "rank $((NP - 1)) of $NP failed after $rows recorded evaluations; resumed with $RESUME_NP rank(s): same files"
