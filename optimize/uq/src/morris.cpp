// Morris trajectories on OpenTURNS' generator, and their elementary effects.
#include "hydroride/optimize/uq/morris.hpp"

#include <cmath>
#include <numeric>
#include <stdexcept>

namespace hydroride::optimize::uq {

namespace {

// A uniformly random integer in [0, n).
OT::UnsignedInteger random_below(OT::UnsignedInteger n) {
  return OT::RandomGenerator::IntegerGenerate(1, n)[0];
}

}  // namespace

OT::Sample morris_unit_design(int dimension, const MorrisSettings& settings) {
  if (settings.trajectories < 2) throw std::invalid_argument("Morris needs at least 2 trajectories");
  if (settings.levels < 2 || settings.levels % 2 != 0) throw std::invalid_argument("Morris needs an even number of levels >= 2");
  if (dimension < 1) throw std::invalid_argument("Morris needs at least one input");
  OT::RandomGenerator::SetSeed(settings.seed);
  const int d = dimension, p = settings.levels;
  const double step = 1.0 / (p - 1);
  const int jump = p / 2;  // Delta = p / (2 (p - 1)) = jump grid steps
  OT::Sample design(static_cast<OT::UnsignedInteger>(settings.trajectories) * (d + 1), d);
  for (int t = 0; t < settings.trajectories; ++t) {
    // Each input moves between levels k and k + jump, k in [0, p - jump): up or down.
    std::vector<int> low(d), start(d);
    std::vector<bool> up(d);
    for (int i = 0; i < d; ++i) {
      low[i] = static_cast<int>(random_below(p - jump));
      up[i] = random_below(2) == 0;
      start[i] = up[i] ? low[i] : low[i] + jump;
    }
    std::vector<int> order(d);
    std::iota(order.begin(), order.end(), 0);
    for (int i = d - 1; i > 0; --i) std::swap(order[i], order[random_below(i + 1)]);  // Fisher-Yates
    std::vector<int> level = start;
    const OT::UnsignedInteger first = static_cast<OT::UnsignedInteger>(t) * (d + 1);
    for (int i = 0; i < d; ++i) design(first, i) = level[i] * step;
    for (int j = 0; j < d; ++j) {
      const int i = order[j];
      level[i] = up[i] ? low[i] + jump : low[i];
      for (int k = 0; k < d; ++k) design(first + j + 1, k) = level[k] * step;
    }
  }
  return design;
}

OT::Sample morris_design(const OT::Distribution& distribution, const OT::Sample& unit_design) {
  const OT::UnsignedInteger d = unit_design.getDimension();
  OT::Sample design(unit_design.getSize(), d);
  for (OT::UnsignedInteger i = 0; i < d; ++i) {
    const OT::Distribution marginal = distribution.getMarginal(i);
    const OT::Interval range = marginal.getRange();
    const bool bounded = range.getFiniteLowerBound()[0] && range.getFiniteUpperBound()[0];
    for (OT::UnsignedInteger row = 0; row < design.getSize(); ++row) {
      const double u = bounded ? unit_design(row, i) : 0.005 + 0.99 * unit_design(row, i);
      design(row, i) = marginal.computeQuantile(u)[0];
    }
  }
  design.setDescription(distribution.getDescription());
  return design;
}

MorrisResult morris_effects(const OT::Sample& unit_design, const OT::Sample& outputs,
                            const std::vector<std::string>& inputs) {
  const OT::UnsignedInteger d = unit_design.getDimension();
  if (inputs.size() != d || outputs.getSize() != unit_design.getSize() || unit_design.getSize() % (d + 1) != 0)
    throw std::invalid_argument("the Morris design and its outputs do not match");
  const OT::UnsignedInteger r = unit_design.getSize() / (d + 1);
  MorrisResult result;
  result.inputs = inputs;
  result.evaluations = static_cast<int>(unit_design.getSize());
  for (OT::UnsignedInteger o = 0; o < outputs.getDimension(); ++o) {
    MorrisOutput out;
    out.name = outputs.getDescription()[o];
    std::vector<std::vector<double>> effects(d);
    for (OT::UnsignedInteger t = 0; t < r; ++t) {
      for (OT::UnsignedInteger j = 0; j < d; ++j) {
        const OT::UnsignedInteger before = t * (d + 1) + j, after = before + 1;
        OT::UnsignedInteger moved = d;
        for (OT::UnsignedInteger i = 0; i < d; ++i) {
          if (unit_design(after, i) != unit_design(before, i)) moved = i;
        }
        if (moved == d) throw std::invalid_argument("a Morris step that moves no input");
        const double dy = outputs(after, o) - outputs(before, o);
        if (!std::isfinite(dy)) throw std::invalid_argument("the model answered a non-finite value in trajectory " + std::to_string(t));
        effects[moved].push_back(dy / (unit_design(after, moved) - unit_design(before, moved)));
      }
    }
    for (OT::UnsignedInteger i = 0; i < d; ++i) {
      const auto& e = effects[i];
      const double n = static_cast<double>(e.size());
      MorrisEffect effect;
      for (const double v : e) {
        effect.mu += v / n;
        effect.mu_star += std::abs(v) / n;
      }
      double squares = 0.0;
      for (const double v : e) squares += (v - effect.mu) * (v - effect.mu);
      effect.sigma = std::sqrt(squares / (n - 1.0));
      out.effects.push_back(effect);
    }
    result.outputs.push_back(std::move(out));
  }
  return result;
}

MorrisResult morris_analysis(const OT::Distribution& distribution, const OT::Function& model,
                             const MorrisSettings& settings) {
  const OT::Sample unit = morris_unit_design(static_cast<int>(distribution.getDimension()), settings);
  const OT::Sample outputs = model(morris_design(distribution, unit));
  std::vector<std::string> inputs;
  for (OT::UnsignedInteger i = 0; i < unit.getDimension(); ++i) inputs.push_back(distribution.getDescription()[i]);
  return morris_effects(unit, outputs, inputs);
}

}  // namespace hydroride::optimize::uq
