// Which build of the batched kernel this process runs. The kernel (the simulator's hot
// loop) is compiled for three x86-64 levels: x86-64-v2 (SSE4.2, any x86-64 of the last
// fifteen years), x86-64-v3 (AVX2 and FMA) and x86-64-v4 (AVX-512); the rest of the
// program is built for x86-64-v2. At the first simulation the widest path the CPU supports
// is chosen (CPUID), once for the process; the environment variable HYDRORIDE_KERNEL=v2,
// v3 or v4 asks for a lower one (tests, benchmarks). Every path gives the same numbers bit
// for bit (docs/architecture.md, "Kernel paths"). A build with HYDRORIDE_NATIVE has one
// path, "native", and accepts no HYDRORIDE_KERNEL.
#pragma once

#include <string>

namespace hydroride {

// The path's name: "x86-64-v4", "x86-64-v3", "x86-64-v2" or "native". Chooses it at the
// first call (thread-safe). Throws InputError (one line naming HYDRORIDE_KERNEL, its value
// and what was expected) when the variable names no path, or one this CPU or this build
// does not have; every later call throws the same.
std::string kernel_path();

}  // namespace hydroride
