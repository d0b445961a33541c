// Dominance, the non-dominated subset and the archive, on hand-made cases and on random
// sets checked against a brute-force definition: a point is kept when no other point
// dominates it and no earlier (lower-id) point equals it.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include "hydroride/optimize/pareto/pareto_archive.hpp"

namespace {

using namespace hydroride::optimize;
using Points = std::vector<std::vector<double>>;

// Dominance written out from the definition, independently of the library.
bool brute_dominates(const std::vector<double>& a, const std::vector<double>& b) {
  bool all_le = true, one_lt = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    all_le = all_le && a[i] <= b[i];
    one_lt = one_lt || a[i] < b[i];
  }
  return all_le && one_lt;
}

// Indices (ascending) of the points kept: no dominator and no equal point earlier.
std::vector<std::size_t> brute_front(const Points& p) {
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i < p.size(); ++i) {
    bool keep = true;
    for (std::size_t j = 0; j < p.size(); ++j) {
      if (brute_dominates(p[j], p[i])) keep = false;
      if (j < i && p[j] == p[i]) keep = false;
    }
    if (keep) kept.push_back(i);
  }
  return kept;
}

// Random points on a coarse grid, so that ties in one objective and exact duplicates
// are frequent; some sets are drawn near a front so that most points survive.
Points random_points(std::mt19937_64& rng, std::size_t n, std::size_t m, bool near_front) {
  Points p(n, std::vector<double>(m));
  for (auto& q : p) {
    double sum = 0.0;
    for (auto& v : q) {
      v = static_cast<double>(rng() % 8);
      sum += v;
    }
    if (near_front) q.back() = std::max(0.0, 7.0 * static_cast<double>(m - 1) / 2.0 - (sum - q.back())) +
                               static_cast<double>(rng() % 2);
  }
  return p;
}

std::vector<std::int64_t> ids_of(const ParetoArchive& archive) {
  std::vector<std::int64_t> ids;
  for (const auto& e : archive.entries()) ids.push_back(e.id);
  return ids;
}

}  // namespace

TEST_CASE("dominance follows the definition for minimisation") {
  CHECK(dominates({1, 2}, {2, 3}));
  CHECK(dominates({1, 2}, {1, 3}));  // equal in one, better in the other
  CHECK_FALSE(dominates({1, 2}, {1, 2}));  // equal points do not dominate
  CHECK_FALSE(dominates({1, 3}, {2, 2}));  // incomparable
  CHECK_FALSE(dominates({2, 2}, {1, 3}));
  CHECK_FALSE(dominates({2, 3}, {1, 2}));
  CHECK(dominates({0, 0, 0}, {0, 0, 1e-300}));
  CHECK_FALSE(dominates({-0.0, 1}, {0.0, 1}));  // -0 equals +0
  REQUIRE_THROWS_WITH(dominates({1, 2}, {1, 2, 3}), Catch::Contains("sizes 2 and 3"));
}

TEST_CASE("non_dominated on a hand-made set keeps the first of duplicates") {
  const Points p = {{3, 1}, {1, 3}, {2, 2}, {2, 3}, {1, 3}, {4, 0}, {3, 1}, {5, 5}};
  // (2,3) is dominated by (2,2) and (1,3); (5,5) by all; indices 4 and 6 repeat 1 and 0.
  CHECK(non_dominated(p) == std::vector<std::size_t>{0, 1, 2, 5});
  CHECK(non_dominated({}).empty());
  CHECK(non_dominated({{7, 7, 7}}) == std::vector<std::size_t>{0});
  REQUIRE_THROWS_WITH(non_dominated({{1, 2}, {1}}), Catch::Contains("expected 2"));
  REQUIRE_THROWS_WITH(non_dominated({{1, std::numeric_limits<double>::quiet_NaN()}}),
                      Catch::Contains("must be finite"));
}

TEST_CASE("non_dominated equals the brute-force front on random sets in 2, 3 and 4 objectives") {
  std::mt19937_64 rng(20240607);
  for (std::size_t m : {2u, 3u, 4u}) {
    for (int trial = 0; trial < 60; ++trial) {
      const Points p = random_points(rng, 1 + rng() % 80, m, trial % 2 == 0);
      INFO("m = " << m << ", trial " << trial);
      const auto kept = non_dominated(p);
      CHECK(kept == brute_front(p));
    }
  }
}

TEST_CASE("the archive removes what a new point dominates and rejects what is dominated") {
  ParetoArchive archive(2);
  CHECK(archive.insert(10, {2, 2}));
  CHECK_FALSE(archive.insert(11, {3, 3}));  // dominated
  CHECK(archive.insert(12, {1, 4}));        // incomparable
  CHECK(archive.insert(13, {4, 1}));
  CHECK(ids_of(archive) == std::vector<std::int64_t>{10, 12, 13});
  CHECK(archive.insert(14, {1, 1}));        // dominates all three
  CHECK(ids_of(archive) == std::vector<std::int64_t>{14});
  CHECK(archive.contains(14));
  CHECK_FALSE(archive.contains(10));
  CHECK(archive.entries().front().objectives == std::vector<double>{1, 1});
}

TEST_CASE("the archive keeps the lowest id of duplicates, whatever the order") {
  ParetoArchive late_low(2);
  CHECK(late_low.insert(5, {1, 2}));
  CHECK(late_low.insert(3, {1, 2}));        // same point, lower id: replaces 5
  CHECK_FALSE(late_low.insert(8, {1, 2}));  // higher id: rejected
  CHECK(ids_of(late_low) == std::vector<std::int64_t>{3});
  ParetoArchive early_low(2);
  CHECK(early_low.insert(3, {1, 2}));
  CHECK_FALSE(early_low.insert(5, {1, 2}));
  CHECK(ids_of(early_low) == std::vector<std::int64_t>{3});
}

TEST_CASE("the archive validates ids, sizes and values") {
  ParetoArchive archive(3);
  CHECK(archive.objective_count() == 3);
  REQUIRE(archive.insert(1, {1, 2, 3}));
  REQUIRE_THROWS_WITH(archive.insert(1, {0, 0, 0}), Catch::Contains("id 1 was already offered"));
  REQUIRE_FALSE(archive.insert(2, {2, 2, 3}));
  // A rejected id stays spent too.
  REQUIRE_THROWS_WITH(archive.insert(2, {0, 0, 0}), Catch::Contains("id 2 was already offered"));
  REQUIRE_THROWS_WITH(archive.insert(3, {1, 2}), Catch::Contains("expected 3"));
  REQUIRE_THROWS_WITH(archive.insert(4, {1, 2, std::numeric_limits<double>::infinity()}),
                      Catch::Contains("must be finite"));
  REQUIRE_THROWS_WITH(ParetoArchive(0), Catch::Contains("objective_count = 0"));
}

TEST_CASE("on random streams the archive is the brute-force front of everything inserted") {
  std::mt19937_64 rng(77);
  for (std::size_t m : {2u, 3u}) {
    for (int trial = 0; trial < 40; ++trial) {
      INFO("m = " << m << ", trial " << trial);
      const std::size_t n = 1 + rng() % 120;
      const Points p = random_points(rng, n, m, trial % 2 == 1);
      // Ids are a random permutation, so lowest id is not insertion order.
      std::vector<std::int64_t> id(n);
      for (std::size_t i = 0; i < n; ++i) id[i] = static_cast<std::int64_t>(i);
      std::shuffle(id.begin(), id.end(), rng);

      ParetoArchive archive(static_cast<int>(m));
      bool answers_membership = true, mutually_non_dominated = true;
      for (std::size_t i = 0; i < n; ++i) {
        const bool kept = archive.insert(id[i], p[i]);
        // insert's answer is membership right after the insert.
        answers_membership = answers_membership && kept == archive.contains(id[i]);
        // The archive stays mutually non-dominated after every step.
        for (const auto& a : archive.entries())
          for (const auto& b : archive.entries())
            mutually_non_dominated = mutually_non_dominated && !brute_dominates(a.objectives, b.objectives);
      }
      CHECK(answers_membership);
      CHECK(mutually_non_dominated);

      // Expected content: the brute-force front with points ordered by id, so that
      // "earliest duplicate" means "lowest id".
      Points by_id(n);
      for (std::size_t i = 0; i < n; ++i) by_id[static_cast<std::size_t>(id[i])] = p[i];
      std::vector<std::int64_t> expected;
      for (const std::size_t k : brute_front(by_id)) expected.push_back(static_cast<std::int64_t>(k));
      CHECK(ids_of(archive) == expected);

      // No inserted point dominates an archived one.
      bool undominated = true;
      for (const auto& e : archive.entries())
        for (const auto& q : p) undominated = undominated && !brute_dominates(q, e.objectives);
      CHECK(undominated);

      // Another insertion order of the same (id, point) pairs gives the same archive.
      std::vector<std::size_t> order(n);
      for (std::size_t i = 0; i < n; ++i) order[i] = i;
      std::shuffle(order.begin(), order.end(), rng);
      ParetoArchive reordered(static_cast<int>(m));
      for (const std::size_t i : order) reordered.insert(id[i], p[i]);
      REQUIRE(reordered.size() == archive.size());
      for (std::size_t k = 0; k < archive.size(); ++k) {
        CHECK(reordered.entries()[k].id == archive.entries()[k].id);
        CHECK(reordered.entries()[k].objectives == archive.entries()[k].objectives);
      }
    }
  }
}
