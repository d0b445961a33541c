#!/usr/bin/env bash
# The program on older CPUs, emulated by qemu-user: on a Haswell (AVX2, no AVX-512) and on
# a Nehalem (SSE4.2, no AVX) it runs a short study with no "Illegal instruction" and the
# metrics of the run on this machine, byte for byte; `bench` names the path each took
# (x86-64-v3, x86-64-v2); and a path the emulated CPU lacks is refused (exit 2, one line).
#
# Usage: tests/kernel_qemu.sh BINARY SOURCE_DIR QEMU   (ctest: kernel_qemu)
set -u
binary=$1
study=$2/tests/mpi/tiny_study.toml
qemu=$3
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
failures=0
fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}

env -u HYDRORIDE_KERNEL "$binary" simulate "$study" --out "$scratch/here" >/dev/null || fail "the run on this machine"
for cpu_path_lacks in Haswell:x86-64-v3:v4 Nehalem:x86-64-v2:v3; do
  IFS=: read -r cpu path lacks <<<"$cpu_path_lacks"
  run() { env -u HYDRORIDE_KERNEL "$qemu" -cpu "$cpu" "$binary" "$@" 2>>"$scratch/$cpu.err"; }
  if ! run simulate "$study" --out "$scratch/$cpu" >/dev/null; then
    fail "$cpu: simulate failed: $(grep -v "^qemu-x86_64: warning" "$scratch/$cpu.err" | tail -1)"
    continue
  fi
  cmp -s "$scratch/here/metrics.json" "$scratch/$cpu/metrics.json" || fail "$cpu: metrics.json differs from this machine's"
  run bench --candidates 8 --repeats 1 --threads 1 --out "$scratch/$cpu.bench" >/dev/null || fail "$cpu: bench failed"
  took=$(python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["kernel_path"])' "$scratch/$cpu.bench/bench.json" 2>/dev/null)
  [[ "$took" == "$path" ]] || fail "$cpu: bench took path '$took', expected $path"
  HYDRORIDE_KERNEL=$lacks "$qemu" -cpu "$cpu" "$binary" bench --help >/dev/null 2>"$scratch/$cpu.refused"
  code=$?
  refusal=$(grep -v "^qemu-x86_64: warning" "$scratch/$cpu.refused")
  if [[ $code -ne 2 ]] || [[ $(wc -l <<<"$refusal") -ne 1 ]] ||
     ! grep -q "^hydroride: error: HYDRORIDE_KERNEL=$lacks: this CPU lacks the x86-64-$lacks instructions" <<<"$refusal"; then
    fail "$cpu: HYDRORIDE_KERNEL=$lacks: exit $code, stderr: $refusal"
  fi
  echo "$cpu: took $took; metrics.json identical to this machine's; HYDRORIDE_KERNEL=$lacks refused"
done
exit $((failures > 0))
