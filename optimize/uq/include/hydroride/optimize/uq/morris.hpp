// Morris elementary-effects screening (Morris 1991; mu* of Campolongo et al. 2007), for
// many inputs at a cost of r (d + 1) model runs. OpenTURNS 1.20 does not ship Morris
// (it lives in the separate `otmorris` module), so the trajectories are built here, with
// OpenTURNS' seeded generator, and mapped to the inputs' distributions by their quantile
// functions.
//
// In the unit cube, each of r trajectories starts on a random point of the p-level grid
// {0, 1/(p-1), ..., 1} and moves one input at a time, in a random order, by
// Delta = p / (2 (p - 1)), up or down at random (staying in [0, 1]). The elementary
// effect of input i is EE_i = (y(after) - y(before)) / (u_after - u_before): the change of
// the output per whole range of the input in probability. Per input: mu (mean of EE),
// mu* (mean of |EE|: the importance), sigma (standard deviation of EE, n - 1: nonlinearity
// and interactions). A unit level u becomes the input's quantile at u (bounded inputs),
// or at 0.005 + 0.99 u for inputs unbounded on either side (no infinite step).
//
// Deterministic for a seed. Throws std::invalid_argument for r < 2, p < 2 or odd p (the
// study reader checks the user's values first, naming the keys), and when the model
// answers a non-finite value.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <openturns/OT.hxx>

namespace hydroride::optimize::uq {

struct MorrisSettings {
  int trajectories = 20;  // r
  int levels = 4;         // p, even
  std::uint64_t seed = 1;
};

struct MorrisEffect {
  double mu = 0, mu_star = 0, sigma = 0;
};

struct MorrisOutput {
  std::string name;
  std::vector<MorrisEffect> effects;  // per input
};

struct MorrisResult {
  std::vector<std::string> inputs;
  std::vector<MorrisOutput> outputs;
  int evaluations = 0;  // r (d + 1)
};

// The trajectories in the unit cube: r (d + 1) rows, trajectory t at rows t (d + 1) ...
OT::Sample morris_unit_design(int dimension, const MorrisSettings& settings);
// The unit design mapped to `distribution`'s marginals (independent inputs).
OT::Sample morris_design(const OT::Distribution& distribution, const OT::Sample& unit_design);
// The effects of every output, from the unit design and the model's answers to it.
MorrisResult morris_effects(const OT::Sample& unit_design, const OT::Sample& outputs,
                            const std::vector<std::string>& inputs);
// All three steps, the model called once on the whole design.
MorrisResult morris_analysis(const OT::Distribution& distribution, const OT::Function& model,
                             const MorrisSettings& settings);

}  // namespace hydroride::optimize::uq
