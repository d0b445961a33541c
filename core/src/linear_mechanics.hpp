// The linear model's truck (linear_model.hpp) read off a prepared lane: the masses, the
// corner geometry, the springs' rates at the static strokes and the tyres, without the
// dampers and the law. linear_truck() and the clipped LQ law's design (lq_gain.cpp)
// share it.
#pragma once

#include "hydroride/linear_model.hpp"
#include "lane.hpp"

namespace hydroride::detail {

void fill_linear_mechanics(const LaneConfig& c, LinearTruck& t);

}  // namespace hydroride::detail
