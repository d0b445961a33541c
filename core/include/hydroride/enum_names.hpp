// An enum's names as files and reports spell them, listed once in the enum's order and
// read both ways: one list where a name switch and a parser used to have to agree.
// The names are string literals, so name() can hand out a C string.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

namespace hydroride {

template <class Enum, std::size_t N>
struct EnumNames {
  std::array<std::string_view, N> names;  // names[k] names Enum(k)

  constexpr const char* name(Enum value) const { return names[static_cast<std::size_t>(value)].data(); }
  constexpr std::optional<Enum> parse(std::string_view text) const {
    for (std::size_t k = 0; k < N; ++k) {
      if (names[k] == text) return static_cast<Enum>(k);
    }
    return std::nullopt;
  }
};

}  // namespace hydroride
