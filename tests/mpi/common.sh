# Shared by the MPI tests: how hydroride runs alone and under mpirun, and how two output
# directories are compared. Sourced; needs HYDRORIDE (the binary) and WORK (a scratch
# directory) set.
set -euo pipefail

# mpirun may run as root in CI containers; two or three ranks share the two cores.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
MPIRUN=(mpirun --oversubscribe --bind-to none)

fail() {
  echo "FAIL: $*" >&2
  exit 1
}

# The content of an output file with its wall-clock fields removed: those differ between
# any two runs, MPI or not. evaluations.csv: its last column, time_s. summary.md: the
# "... s in all (last session ... s)" phrase, the CPU time, and the sensitivity summary's
# "(... replayed from evaluations.csv), ... s." session time. Every other byte must be identical.
# A JSON result's "version" and "commit" (which build wrote it) go too, so results stay
# comparable across builds and with the committed results/, which predate the fields.
# (A new command whose files hold times adds its rule here.)
without_times() {
  local file=$1
  case "$file" in
    *.csv)
      if head -n 1 "$file" | grep -q ',time_s$'; then sed 's/,[^,]*$//' "$file"; else cat "$file"; fi ;;
    *summary.md)
      sed -E -e 's/[0-9.]+ s in all \(last session [0-9.]+ s\)/<time>/' \
        -e 's/CPU time of the last session [0-9.]+ s/<cpu time>/' \
        -e 's/(replayed from evaluations\.csv\), )[0-9.]+ s\./\1<time>./' \
        -e 's/^(Speed of this session:).*/\1 <speed>/' \
        -e 's/^(Cost of this session:).*/\1 <cost>/' "$file" ;;
    *.json)
      # The version, commit and kernel path that wrote a run are not its numbers; nor is the trade-off
      # study's wall time.
      /usr/bin/python3 -c 'import json, sys
d = json.load(open(sys.argv[1]))
if isinstance(d, dict):
    for key in ("version", "commit", "kernel_path", "wall_s"):
        d.pop(key, None)
print(json.dumps(d, indent=1))' "$file" ;;
    *)
      cat "$file" ;;
  esac
}

# Fails unless both directories hold the same files with the same content (times aside).
# Files named in $SKIP (space-separated) are left out of the content comparison.
same_outputs() {
  local a=$1 b=$2
  diff <(cd "$a" && find . -type f | sort) <(cd "$b" && find . -type f | sort) >&2 ||
    fail "$a and $b hold different files"
  local file
  while IFS= read -r file; do
    case " ${SKIP:-} " in *" ${file#./} "*) continue ;; esac
    # The run directory's lock names the process that held it (run_lock.hpp).
    case "$file" in */hydroride.lock) continue ;; esac
    cmp -s <(without_times "$a/$file") <(without_times "$b/$file") || {
      diff <(without_times "$a/$file") <(without_times "$b/$file") | head -n 20 >&2
      fail "$file differs between $a and $b"
    }
  done < <(cd "$a" && find . -type f | sort)
}
