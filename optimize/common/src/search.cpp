// One NLopt search (global phase, then polish), with the callbacks that keep exceptions
// inside and the AUGLAG wrapping for algorithms that cannot take constraints.
#include "hydroride/optimize/common/search.hpp"

#include <cmath>
#include <exception>
#include <random>

#include "hydroride/optimize/common/algorithms.hpp"

namespace hydroride::optimize {

namespace {

AlgorithmInfo algorithm(const std::string& name) {
  std::string why;
  const auto info = find_algorithm(name, why);
  if (!info) throw std::invalid_argument(name + ": " + why);
  return *info;
}

// What the callbacks share for one phase.
struct Phase {
  PointSource* source = nullptr;
  nlopt::opt* top = nullptr;  // the optimiser NLopt runs; force_stop reaches its children
  std::string name, algorithm;
  double stop_value = 0.0;    // returned once the phase is stopping
  std::exception_ptr error;
  bool stopping = false;
  SearchOutcome* outcome = nullptr;
};

// Evaluates through the source, tracks the best point, and turns a stop request or an
// exception into force_stop: NLopt itself must never see one.
bool score_point(Phase& phase, unsigned n, const double* x, Score& score) {
  if (phase.stopping) return false;
  try {
    if (phase.source->should_stop()) {
      phase.stopping = true;
      phase.top->force_stop();
      return false;
    }
    const std::vector<double> unit(x, x + n);
    score = phase.source->evaluate(unit, phase.name, phase.algorithm);
    SearchOutcome& out = *phase.outcome;
    if (!out.has_best || better(score, out.best_score)) {
      out.has_best = true;
      out.best = unit;
      out.best_score = score;
    }
    return true;
  } catch (...) {
    phase.error = std::current_exception();
    phase.stopping = true;
    phase.top->force_stop();
    return false;
  }
}

double objective_callback(unsigned n, const double* x, double* gradient, void* data) {
  (void)gradient;  // derivative-free algorithms only
  Phase& phase = *static_cast<Phase*>(data);
  Score score;
  return score_point(phase, n, x, score) ? score.objective : phase.stop_value;
}

void constraints_callback(unsigned m, double* result, unsigned n, const double* x, double* gradient,
                          void* data) {
  (void)gradient;
  Phase& phase = *static_cast<Phase*>(data);
  Score score;
  const bool ok = score_point(phase, n, x, score);
  for (unsigned k = 0; k < m; ++k) result[k] = ok ? score.constraints[k] : 1.0;
}

// The algorithm alone, with its own settings (and MLSL's local optimiser).
nlopt::opt plain_optimizer(const AlgorithmInfo& info, unsigned n, const SearchSettings& s, int max_evaluations,
                           double xtol_rel, double ftol_rel) {
  nlopt::opt opt(info.id, n);
  opt.set_lower_bounds(0.0);
  opt.set_upper_bounds(1.0);
  opt.set_maxeval(max_evaluations);
  if (xtol_rel > 0.0) opt.set_xtol_rel(xtol_rel);
  if (ftol_rel > 0.0) opt.set_ftol_rel(ftol_rel);
  if (info.takes_population && s.population > 0) opt.set_population(static_cast<unsigned>(s.population));
  if (!info.global) opt.set_initial_step(s.local_step);
  if (info.needs_local) {
    nlopt::opt local = plain_optimizer(algorithm(s.local), n, s, s.local_evaluations > 0 ? s.local_evaluations : 0,
                                       s.local_xtol_rel, 0.0);
    opt.set_local_optimizer(local);
  }
  return opt;
}

// The optimiser for one phase: the algorithm itself when it can take the constraints
// (or there are none), else AUGLAG around it. A local subsidiary converges by its
// tolerance, so AUGLAG can update its multipliers and penalty between runs; a global one
// would spend whatever it is given, so it gets 1/auglag_rounds of the budget per run.
nlopt::opt phase_optimizer(const AlgorithmInfo& info, unsigned n, bool constrained, const SearchSettings& s,
                           int max_evaluations, double xtol_rel, double ftol_rel, std::string& label) {
  if (!constrained || info.native_constraints) {
    label = info.name;
    return plain_optimizer(info, n, s, max_evaluations, xtol_rel, ftol_rel);
  }
  label = "AUGLAG(" + info.name + ")";
  const int share = info.global ? std::max(1, max_evaluations / s.auglag_rounds) : max_evaluations;
  nlopt::opt inner = plain_optimizer(info, n, s, share, xtol_rel, ftol_rel);
  nlopt::opt outer(nlopt::AUGLAG, n);
  outer.set_lower_bounds(0.0);
  outer.set_upper_bounds(1.0);
  outer.set_maxeval(max_evaluations);
  if (xtol_rel > 0.0) outer.set_xtol_rel(xtol_rel);
  if (ftol_rel > 0.0) outer.set_ftol_rel(ftol_rel);
  if (!info.global) outer.set_initial_step(s.local_step);
  outer.set_local_optimizer(inner);
  return outer;
}

// Runs `opt` from x and returns NLopt's result text; rethrows a callback's exception.
std::string run_phase(nlopt::opt& opt, Phase& phase, int constraint_count, std::vector<double> x) {
  phase.top = &opt;
  opt.set_min_objective(objective_callback, &phase);
  if (constraint_count > 0)
    opt.add_inequality_mconstraint(constraints_callback, &phase, std::vector<double>(constraint_count, 0.0));
  std::string result;
  try {
    double f = 0.0;
    result = nlopt_result_to_string(static_cast<nlopt_result>(opt.optimize(x, f)));
  } catch (const nlopt::forced_stop&) {
    result = "FORCED_STOP";
  } catch (const nlopt::roundoff_limited&) {
    result = "ROUNDOFF_LIMITED";  // the best point so far stands
  } catch (...) {
    if (!phase.error) throw;
  }
  if (phase.error) std::rethrow_exception(phase.error);
  return result;
}

// splitmix64: decorrelates consecutive seeds before they seed a generator.
std::uint64_t mix(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

}  // namespace

std::vector<SearchSpec> plan_searches(const SearchSettings& settings, const std::vector<double>& start) {
  std::vector<SearchSpec> plan;
  for (const auto& name : settings.algorithms) {
    const int runs = algorithm(name).repeatable ? settings.searches : 1;
    for (int k = 0; k < runs; ++k) {
      SearchSpec spec;
      spec.id = static_cast<int>(plan.size());
      spec.algorithm = name;
      spec.seed = settings.seed + static_cast<std::uint64_t>(spec.id);
      spec.start = start;
      if (k > 0) {
        std::mt19937_64 random(mix(spec.seed));
        // 53 random bits to [0, 1): the same on every platform, unlike std distributions.
        for (double& u : spec.start) u = static_cast<double>(random() >> 11) * 0x1.0p-53;
      }
      plan.push_back(std::move(spec));
    }
  }
  return plan;
}

SearchOutcome run_search(const SearchSpec& spec, const SearchSettings& settings, int constraint_count,
                         PointSource& source) {
  const unsigned n = static_cast<unsigned>(spec.start.size());
  const bool constrained = constraint_count > 0;
  SearchOutcome outcome;
  Phase global;
  global.source = &source;
  global.name = "global";
  global.outcome = &outcome;
  global.stop_value = HUGE_VAL;
  nlopt::srand(spec.seed);
  nlopt::opt opt = phase_optimizer(algorithm(spec.algorithm), n, constrained, settings, settings.max_evaluations,
                                   settings.xtol_rel, settings.ftol_rel, outcome.global_algorithm);
  global.algorithm = outcome.global_algorithm;
  outcome.global_result = run_phase(opt, global, constraint_count, spec.start);
  if (global.stopping || settings.local == "none" || settings.local_evaluations == 0 || !outcome.has_best)
    return outcome;

  Phase local = global;
  local.name = "local";
  local.error = nullptr;
  nlopt::srand(spec.seed);
  nlopt::opt polish = phase_optimizer(algorithm(settings.local), n, constrained, settings, settings.local_evaluations,
                                      settings.local_xtol_rel, 0.0, outcome.local_algorithm);
  local.algorithm = outcome.local_algorithm;
  outcome.local_result = run_phase(polish, local, constraint_count, outcome.best);
  return outcome;
}

}  // namespace hydroride::optimize
