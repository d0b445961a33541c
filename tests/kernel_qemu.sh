#!/usr/bin/env bash
# The program on older CPUs, emulated by qemu-user: on a Haswell (AVX2, no AVX-512) and on
# a Nehalem (SSE4.2, no AVX) it runs a short study with no "Illegal instruction" and the
# metrics of the run on this machine, byte for byte; a study run's run.json names the
# path each took (x86-64-v3, x86-64-v2); and a path the emulated CPU lacks is refused
# (exit 2, one line).
# The Nehalem's reference is this machine's run with glibc told to pick its libm variants
# for a CPU without FMA or AVX (GLIBC_TUNABLES): glibc chooses among its own builds of
# pow, exp, sin, ... by CPUID, and those differ in the last bit between the FMA build and
# the SSE2 one. That is the C library's choice, whatever hydroride's kernel path
# (docs/architecture.md, "Kernel paths").
#
# Usage: tests/kernel_qemu.sh BINARY SOURCE_DIR QEMU   (ctest: kernel_qemu)
set -u
binary=$1
study=$2/tests/mpi/tiny_study.toml
qemu=$3
# shellcheck source=shell_checks.sh
source "$(dirname "$0")/shell_checks.sh"

env -u HYDRORIDE_KERNEL "$binary" simulate "$study" --out "$scratch/here" >/dev/null || fail "the run on this machine"
no_fma=glibc.cpu.hwcaps=-AVX,-AVX2,-FMA,-FMA4,-AVX512F,-AVX512DQ,-AVX512BW,-AVX512VL,-AVX512CD,-BMI1,-BMI2,-LZCNT,-MOVBE
GLIBC_TUNABLES=$no_fma HYDRORIDE_KERNEL=v2 "$binary" simulate "$study" --out "$scratch/here_sse2" >/dev/null ||
  fail "the run on this machine with SSE2 libm"
for cpu_path_lacks_reference in Haswell:x86-64-v3:v4:here Nehalem:x86-64-v2:v3:here_sse2; do
  IFS=: read -r cpu path lacks reference <<<"$cpu_path_lacks_reference"
  run() { env -u HYDRORIDE_KERNEL "$qemu" -cpu "$cpu" "$binary" "$@" 2>>"$scratch/$cpu.err"; }
  if ! run simulate "$study" --out "$scratch/$cpu" >/dev/null; then
    fail "$cpu: simulate failed: $(grep -v "^qemu-x86_64: warning" "$scratch/$cpu.err" | tail -1)"
    continue
  fi
  same="metrics.json identical to this machine's ($reference)"
  cmp -s "$scratch/$reference/metrics.json" "$scratch/$cpu/metrics.json" || {
    fail "$cpu: metrics.json differs from this machine's ($reference)"
    same="metrics.json DIFFERS"
  }
  run optimize "$study" --out "$scratch/$cpu.optimize" >/dev/null || fail "$cpu: optimize failed"
  took=$(python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["kernel_path"])' "$scratch/$cpu.optimize/run.json" 2>/dev/null)
  [[ "$took" == "$path" ]] || fail "$cpu: the run took path '$took', expected $path"
  HYDRORIDE_KERNEL=$lacks "$qemu" -cpu "$cpu" "$binary" bench --help >/dev/null 2>"$scratch/$cpu.refused"
  code=$?
  refusal=$(grep -v "^qemu-x86_64: warning" "$scratch/$cpu.refused")
  if [[ $code -ne 2 ]] || [[ $(wc -l <<<"$refusal") -ne 1 ]] ||
     ! grep -q "^hydroride: error: HYDRORIDE_KERNEL=$lacks: this CPU lacks the x86-64-$lacks instructions" <<<"$refusal"; then
    fail "$cpu: HYDRORIDE_KERNEL=$lacks: exit $code, stderr: $refusal"
  fi
  echo "$cpu: took $took; $same; HYDRORIDE_KERNEL=$lacks refused"
done
exit $((failures > 0))
