// The "a..b" of a study file (a set's grid axis, [validation] seeds): the integers a to b,
// inclusive, both written out, nothing before or after. One reader, so every key that
// takes a range takes the same text.
#pragma once

#include <optional>
#include <string>

namespace hydroride::studies {

struct IntegerRange {
  long long first = 0, last = 0;  // inclusive; last >= first is the caller's check
  double count() const { return static_cast<double>(last) - static_cast<double>(first) + 1.0; }
};

// The range "a..b" reads as, or nothing for any other text ("1..", "1..8x", "a..b", "5").
std::optional<IntegerRange> integer_range(const std::string& text);

}  // namespace hydroride::studies
