// The kernel path of the process, chosen once: the widest this CPU supports, or the one
// HYDRORIDE_KERNEL asks for (hydroride/kernel_path.hpp). One indirect call per block of
// candidates (a block runs for milliseconds), so the choice costs nothing measurable.
#include <cstdlib>
#include <string>

#include "hydroride/input_error.hpp"
#include "hydroride/kernel_path.hpp"
#include "kernels.hpp"

// Each path's entry points, defined in its objects (core/CMakeLists.txt).
#define HYDRORIDE_DECLARE_KERNEL_PATH(isa)                                                  \
  namespace hydroride::detail::isa {                                                        \
  void run_block_lanes(const Scenario& scenario, Lane* lanes, int count, bool fast);        \
  void run_lone_lane(const Scenario& scenario, Lane& lane, bool fast, TimeSeries* series); \
  }
#if defined(HYDRORIDE_KERNEL_NATIVE)
HYDRORIDE_DECLARE_KERNEL_PATH(isa_native)
#else
HYDRORIDE_DECLARE_KERNEL_PATH(isa_v4)
HYDRORIDE_DECLARE_KERNEL_PATH(isa_v3)
HYDRORIDE_DECLARE_KERNEL_PATH(isa_v2)
#endif
#undef HYDRORIDE_DECLARE_KERNEL_PATH

namespace hydroride::detail {

namespace {

struct Path {
  const char* variable_value;  // what HYDRORIDE_KERNEL says to ask for it
  bool cpu_has;
  KernelEntries entries;
};

const KernelEntries& choose() {
  const char* asked = std::getenv("HYDRORIDE_KERNEL");
#if defined(HYDRORIDE_KERNEL_NATIVE)
  static const KernelEntries native{"native", &isa_native::run_block_lanes, &isa_native::run_lone_lane};
  if (asked != nullptr)
    throw InputError(std::string("HYDRORIDE_KERNEL=") + asked +
                     ": this build has one kernel path, for its own CPU (HYDRORIDE_NATIVE=ON); unset the variable");
  return native;
#else
  __builtin_cpu_init();
  // Widest first. x86-64-v4 is AVX-512 F, BW, CD, DQ and VL; x86-64-v3 is AVX2, FMA, BMI1/2,
  // F16C, LZCNT and MOVBE; GCC's CPUID test checks each level's whole list.
  static const Path paths[] = {
      {"v4", __builtin_cpu_supports("x86-64-v4") != 0,
       {"x86-64-v4", &isa_v4::run_block_lanes, &isa_v4::run_lone_lane}},
      {"v3", __builtin_cpu_supports("x86-64-v3") != 0,
       {"x86-64-v3", &isa_v3::run_block_lanes, &isa_v3::run_lone_lane}},
      {"v2", true, {"x86-64-v2", &isa_v2::run_block_lanes, &isa_v2::run_lone_lane}},
  };
  if (asked == nullptr) {
    for (const Path& path : paths)
      if (path.cpu_has) return path.entries;
  }
  std::string has;
  for (const Path& path : paths) {
    if (path.cpu_has) has += std::string(has.empty() ? "" : ", ") + path.variable_value;
  }
  for (const Path& path : paths) {
    if (std::string(asked) != path.variable_value) continue;
    if (!path.cpu_has)
      throw InputError(std::string("HYDRORIDE_KERNEL=") + asked + ": this CPU lacks the " + path.entries.name +
                       " instructions; it can run " + has);
    return path.entries;
  }
  throw InputError(std::string("HYDRORIDE_KERNEL=") + asked + ": expected v2, v3 or v4 (this CPU can run " + has +
                   "), or leave it unset for the widest");
#endif
}

}  // namespace

const KernelEntries& chosen_kernel() {
  // A function-local static: chosen once, thread-safe; a throw leaves it unset, so a later
  // call throws the same message.
  static const KernelEntries& chosen = choose();
  return chosen;
}

}  // namespace hydroride::detail

namespace hydroride {

std::string kernel_path() { return detail::chosen_kernel().name; }

}  // namespace hydroride
