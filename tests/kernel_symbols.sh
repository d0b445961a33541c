#!/usr/bin/env bash
# The kernel's objects of one path define no symbol whose name does not mention that path's
# namespace (but the C++ runtime's DW.ref.__gxx_personality_v0, the same in every object),
# so none can be confused with another path's or the baseline's copy: an inline
# function or template instantiation of a shared header, emitted out of line in an
# AVX-512 object, is a weak symbol the linker may pick for the baseline code too, which
# then dies with "Illegal instruction" on an older CPU (core/src/kernel_isa.hpp).
#
# Usage: tests/kernel_symbols.sh NM NAMESPACE OBJECT...   (ctest: kernel_symbols_<path>)
set -u
nm=$1
namespace=$2
shift 2
status=0
for object in "$@"; do
  # Every external symbol the object defines (weak, global code and data, unique), by its
  # mangled name, where the namespace appears as <length><name> ("6isa_v4").
  stray=$("$nm" --defined-only --extern-only "$object" | awk '{ print $3 }' |
          grep -v "^DW\.ref\.__gxx_personality_v0$" | grep -v "${#namespace}${namespace}" | c++filt)
  if [[ -n "$stray" ]]; then
    echo "$object defines, with no $namespace in the name:"
    echo "$stray"
    status=1
  fi
done
[[ $status -eq 0 ]] && echo "$# objects: every symbol names $namespace"
exit $status
