// Two fronts judged alike: mutual dominance, hypervolume and the validation side on
// hand-made fronts whose every figure is counted on paper.
#include <catch2/catch.hpp>

#include <stdexcept>
#include <vector>

#include "hydroride/optimize/pareto/front_comparison.hpp"

using namespace hydroride::optimize;

namespace {

// Ours: a staircase of three; with reference (5, 5) its hypervolume is
// 1 x 1 + 2 x 3 + 1 x 4 = 11.
const std::vector<std::vector<double>> kOurs = {{1, 4}, {2, 2}, {4, 1}};
// The peer: (2.5, 2.5) lies behind our (2, 2) and (1, 5) behind our (1, 4); its (3, 0.5)
// is behind nothing and dominates our (4, 1); (1.5, 3.5) neither.
const std::vector<std::vector<double>> kPeer = {{1.5, 3.5}, {2.5, 2.5}, {3, 0.5}, {1, 5}};

FrontSide side(const std::vector<std::vector<double>>& points, const std::vector<bool>& feasible) {
  FrontSide s;
  s.training = points;
  s.validated = true;
  s.validation = points;
  s.validation_feasible = feasible;
  return s;
}

}  // namespace

TEST_CASE("dominated_count counts each dominated point once, and no equal point") {
  CHECK(dominated_count(kOurs, kPeer) == 2);
  CHECK(dominated_count(kPeer, kOurs) == 1);
  // A point equal to one of the other front's is not dominated by it.
  CHECK(dominated_count({{2, 2}}, {{2, 2}}) == 0);
  // Two points that both dominate one count it once.
  CHECK(dominated_count({{1, 1}, {0.5, 1.5}}, {{2, 2}}) == 1);
  CHECK(dominated_count({}, kOurs) == 0);
}

TEST_CASE("compare_fronts judges both fronts on training and validation roads") {
  // On the validation roads the peer's (3, 0.5) breaks a constraint: it leaves the peer's
  // front there, and our (4, 1) is no longer dominated.
  const auto c = compare_fronts(side(kOurs, {true, true, true}), side(kPeer, {true, true, false, true}), {5, 5});
  REQUIRE(c.ran);
  CHECK(c.ours.points == 3);
  CHECK(c.ours.hypervolume == Approx(11.0).epsilon(1e-12));
  CHECK(c.ours.dominated_by_other == 1);
  CHECK(c.peer.points == 4);
  CHECK(c.peer.dominated_by_other == 2);
  // The peer: (1, 5) adds nothing (on the reference's edge); the staircase (1.5, 3.5),
  // (2.5, 2.5), (3, 0.5) gives 1 x 1.5 + 0.5 x 2.5 + 2 x 4.5 = 11.75.
  CHECK(c.peer.hypervolume == Approx(11.75).epsilon(1e-12));
  REQUIRE(c.ours.validated);
  CHECK(c.ours.validation_feasible == 3);
  CHECK(c.ours.validation_points == 3);
  CHECK(c.ours.validation_dominated_by_other == 0);
  CHECK(c.ours.validation_hypervolume == Approx(11.0).epsilon(1e-12));
  CHECK(c.peer.validation_feasible == 3);
  CHECK(c.peer.validation_points == 3);
  CHECK(c.peer.validation_dominated_by_other == 2);
  // Without (3, 0.5): 1 x 1.5 + 2.5 x 2.5 = 7.75.
  CHECK(c.peer.validation_hypervolume == Approx(7.75).epsilon(1e-12));
}

TEST_CASE("compare_fronts without validation leaves that side out, and checks the sizes") {
  FrontSide ours, peer;
  ours.training = kOurs;
  peer.training = kPeer;
  const auto c = compare_fronts(ours, peer, {5, 5});
  CHECK_FALSE(c.ours.validated);
  CHECK(c.peer.dominated_by_other == 2);
  ours.validated = peer.validated = true;
  ours.validation = kOurs;
  REQUIRE_THROWS_AS(compare_fronts(ours, peer, {5, 5}), std::invalid_argument);
}
