// The namespace the batched kernel's inline code and templates live in. The kernel is
// compiled once per path (x86-64-v2, -v3, -v4; core/CMakeLists.txt), each object with
// HYDRORIDE_KERNEL_ISA set to its own name (isa_v4, ...), so the copies GCC emits of an
// inline function or a template the inliner left out of line are distinct symbols per path:
// the linker, which keeps one copy of a symbol, cannot hand the baseline code (or an older
// CPU's path) the AVX-512 one. Every other file of core sees isa_base, the baseline's own
// copies. An inline namespace: callers write detail::step_inputs whatever the path.
// Types shared across paths (Lane, LaneConfig: lane.hpp) stay outside it.
#pragma once

#if !defined(HYDRORIDE_KERNEL_ISA)
#define HYDRORIDE_KERNEL_ISA isa_base
#endif
