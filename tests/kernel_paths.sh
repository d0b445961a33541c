#!/usr/bin/env bash
# The shipped paper study gives the same metrics.json, byte for byte, on every kernel path
# this CPU has (HYDRORIDE_KERNEL=v4, v3, v2), and a path it lacks or a bad value is refused
# with one line naming the variable and exit code 2.
#
# Usage: tests/kernel_paths.sh BINARY SOURCE_DIR   (registered in ctest as kernel_paths)
set -u
binary=$1
study=$2/studies/paper.toml
# shellcheck source=shell_checks.sh
source "$(dirname "$0")/shell_checks.sh"

ran=()
for path in v4 v3 v2; do
  HYDRORIDE_KERNEL=$path "$binary" bench --help >/dev/null 2>"$scratch/$path.refused"
  code=$?
  if [[ $code -eq 2 ]] && grep -q "^hydroride: error: HYDRORIDE_KERNEL=$path: this CPU lacks" "$scratch/$path.refused"; then
    echo "$path: this CPU lacks it (refused, as it should be)"
    continue
  fi
  [[ $code -eq 0 ]] || { fail "HYDRORIDE_KERNEL=$path: exit $code: $(cat "$scratch/$path.refused")"; continue; }
  if ! HYDRORIDE_KERNEL=$path "$binary" simulate "$study" --out "$scratch/$path" >/dev/null 2>"$scratch/$path.err"; then
    fail "simulate on $path: $(tail -1 "$scratch/$path.err")"
    continue
  fi
  ran+=("$path")
done
[[ ${#ran[@]} -ge 1 ]] || fail "no path ran"
for path in "${ran[@]:1}"; do
  if cmp -s "$scratch/${ran[0]}/metrics.json" "$scratch/$path/metrics.json"; then
    echo "$path: metrics.json identical to ${ran[0]}'s"
  else
    fail "$path: metrics.json differs from ${ran[0]}'s"
    diff "$scratch/${ran[0]}/metrics.json" "$scratch/$path/metrics.json" | head -5
  fi
done

# A value that names no path, and (where the CPU lacks it) one it lacks: one line, exit 2.
HYDRORIDE_KERNEL=avx9 "$binary" bench --help >/dev/null 2>"$scratch/bad.err"
code=$?
if [[ $code -ne 2 ]] || [[ $(wc -l <"$scratch/bad.err") -ne 1 ]] ||
   ! grep -q "^hydroride: error: HYDRORIDE_KERNEL=avx9: expected v2, v3 or v4" "$scratch/bad.err"; then
  fail "HYDRORIDE_KERNEL=avx9: exit $code, stderr: $(cat "$scratch/bad.err")"
fi
[[ $failures -eq 0 ]] && echo "kernel paths: ${ran[*]} agree bit for bit"
exit $((failures > 0))
