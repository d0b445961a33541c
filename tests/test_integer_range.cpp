// The one reader of "a..b" (a set's grid axis, [validation] seeds): exactly two integers
// around "..", nothing else, inclusive.
#include <catch2/catch.hpp>

#include "hydroride/studies/integer_range.hpp"

using hydroride::studies::integer_range;

TEST_CASE("a..b reads as its two ends, inclusive") {
  const auto range = integer_range("101..116");
  REQUIRE(range);
  CHECK(range->first == 101);
  CHECK(range->last == 116);
  CHECK(range->count() == 16.0);
  const auto negative = integer_range("-3..-1");
  REQUIRE(negative);
  CHECK(negative->first == -3);
  CHECK(negative->count() == 3.0);
  // Reversed ends read; refusing them is the key's own check (it says why).
  CHECK(integer_range("8..1")->count() == -6.0);
}

TEST_CASE("any other text is no range") {
  for (const char* text : {"", "5", "1..", "..8", "1..8x", "1...8", "a..b", "1.5..8", "1-8"}) {
    INFO(text);
    CHECK_FALSE(integer_range(text));
  }
}
