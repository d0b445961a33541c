// The "a..b" reader (integer_range.hpp).
#include "hydroride/studies/integer_range.hpp"

#include <cstdio>

namespace hydroride::studies {

std::optional<IntegerRange> integer_range(const std::string& text) {
  if (text.find("..") == std::string::npos) return std::nullopt;
  IntegerRange range;
  char rest = 0;  // anything after b makes the scan read a third item
  if (std::sscanf(text.c_str(), "%lld..%lld%c", &range.first, &range.last, &rest) != 2) return std::nullopt;
  return range;
}

}  // namespace hydroride::studies
