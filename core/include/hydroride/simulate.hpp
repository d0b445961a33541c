// The simulator (docs/model.md sections 2, 5, 6, 7): a candidate design driven through a
// scenario by fixed-step RK4 with zero-order-hold control, reduced to metrics as it
// runs. A batch of candidates advances in lockstep, in blocks spread over threads;
// each candidate's numbers are the same whatever batch, block or thread it runs in.
#pragma once

#include <string>
#include <vector>

#include "hydroride/controller.hpp"
#include "hydroride/metrics.hpp"
#include "hydroride/scenario.hpp"
#include "hydroride/vehicle.hpp"

namespace hydroride {

// One full design: the truck with its struts, and the controller driving the valves.
struct Candidate {
  TruckParams truck;
  ControllerParams controller;
};

// A recorded run: one row per step, columns named with units.
struct TimeSeries {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
};

// Simulates one candidate; fills `series` (if given) with every step.
RunResult simulate(const Scenario& scenario, const Candidate& candidate,
                   TimeSeries* series = nullptr);

// Simulates every candidate; threads <= 0 means all cores. Results in input order.
std::vector<RunResult> simulate_batch(const Scenario& scenario,
                                      const std::vector<Candidate>& candidates, int threads = 0);

// Number of candidates that advance together in one block.
inline constexpr int kBlockSize = 16;

}  // namespace hydroride
