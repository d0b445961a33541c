// Screen, weighted sums, epsilon and Chebyshev sweeps, ends: the subproblems are NLopt
// searches (search.hpp) over scalarisations of the objectives, run concurrently and
// batched by the broker.
#include "hydroride/optimize/pareto/pareto_method.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <stdexcept>
#include <thread>

#include "hydroride/optimize/common/batch_broker.hpp"
#include "hydroride/optimize/common/algorithms.hpp"
#include "hydroride/optimize/pareto/pareto_archive.hpp"
#include "hydroride/optimize/common/search.hpp"
#include "hydroride/optimize/common/space_filling.hpp"

namespace hydroride::optimize {

namespace {

constexpr double kAugmentation = 0.01;  // rho of the augmented weighted sum
// Weight of the squared excess over an epsilon bound or a constraint. Smooth penalties
// rather than constraints: NLopt's COBYLA, and AUGLAG, given them as constraints, were
// seen to trade them for the objective and end far outside them (on ZDT1 with f1 >= 0.25
// the front's hypervolume fell 3% short), while a penalised BOBYQA stays within about
// gradient / (2 x this) of the limit, close enough for a front point.
constexpr double kBoundPenalty = 1000.0;

// Maps objectives to [0, 1] over a front: 0 at its best value, 1 at its worst.
struct Normaliser {
  std::vector<double> ideal, scale;

  double operator()(int i, double f) const { return (f - ideal[i]) / scale[i]; }
};

Normaliser normaliser_of(const std::vector<EvaluatedPoint>& points, int objectives) {
  std::vector<int> basis = feasible_front(points);
  if (basis.empty()) {  // nothing feasible yet: span what ran
    for (std::size_t k = 0; k < points.size(); ++k) {
      if (points[k].score.ran) basis.push_back(static_cast<int>(k));
    }
  }
  Normaliser n;
  n.ideal.assign(objectives, 0.0);
  n.scale.assign(objectives, 1.0);
  if (basis.empty()) return n;
  for (int i = 0; i < objectives; ++i) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const int k : basis) {
      lo = std::min(lo, points[k].score.objectives[i]);
      hi = std::max(hi, points[k].score.objectives[i]);
    }
    n.ideal[i] = lo;
    // A front flat in one objective still needs a scale: its own magnitude.
    n.scale[i] = hi > lo ? hi - lo : std::max(1e-12, std::abs(lo));
  }
  return n;
}

// One subproblem: its scalarisation of a MultiScore into what NLopt minimises.
struct Subproblem {
  SubproblemReport report;
  std::vector<double> weights;    // weighted and end: per objective
  int minimised = 0;              // epsilon: the objective minimised
  std::vector<double> bounds;     // epsilon: per objective, normalised (NaN: not bounded)
  std::vector<double> reference;  // chebyshev: the reference point, normalised
  Normaliser normaliser;
  double failure_objective = 1e4;
  double constraint_penalty = 0.0, constraint_margin = 0.0;  // from the settings

  // NLopt sees no constraints: the study's constraints and the bounds are penalties.
  Score score(const MultiScore& m) const {
    Score s;
    s.ran = m.ran;
    if (!m.ran) {
      s.objective = failure_objective;
      return s;
    }
    if (report.kind == "weighted" || report.kind == "end") {
      for (std::size_t i = 0; i < weights.size(); ++i)
        s.objective += (weights[i] + kAugmentation) * normaliser(static_cast<int>(i), m.objectives[i]);
    } else if (report.kind == "chebyshev") {
      // Pascoletti-Serafini along (1, ..., 1): the largest distance past the reference
      // point, so that the search moves toward the ideal, not along the front.
      double worst = -std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < reference.size(); ++i) {
        const double n = normaliser(static_cast<int>(i), m.objectives[i]);
        worst = std::max(worst, n - reference[i]);
        s.objective += kAugmentation * n;
      }
      s.objective += worst;
    } else {
      s.objective = normaliser(minimised, m.objectives[minimised]);
      for (std::size_t i = 0; i < bounds.size(); ++i) {
        if (std::isnan(bounds[i])) continue;
        const double n = normaliser(static_cast<int>(i), m.objectives[i]);
        const double excess = std::max(0.0, n - bounds[i]);
        // The augmentation again: of two points equal in a, the one lower in b wins.
        s.objective += kAugmentation * n + kBoundPenalty * excess * excess;
      }
    }
    // The study's constraints as penalties too, each from a little inside its limit, so
    // that the penalised optimum lies on the feasible side.
    for (const double g : m.constraints) {
      const double excess = std::max(0.0, g + constraint_margin);
      s.objective += constraint_penalty * excess * excess;
    }
    s.feasible = s.ran;
    return s;
  }
};

using PointBroker = detail::BatchBroker<PointRequest, MultiScore>;

// A subproblem's points for NLopt: memoised (a local search may return to a point), the
// rest through the broker.
class SubproblemPoints final : public PointSource {
 public:
  SubproblemPoints(Subproblem& subproblem, PointBroker& broker) : subproblem_(subproblem), broker_(broker) {}

  Score evaluate(const std::vector<double>& unit, const std::string&, const std::string& algorithm) override {
    if (const auto seen = memo_.find(unit); seen != memo_.end()) return seen->second;
    PointRequest request;
    request.search = subproblem_.report.search;
    request.eval = subproblem_.report.evaluations++;
    request.phase = subproblem_.report.kind;
    request.algorithm = algorithm;
    request.unit = unit;
    const Score score = subproblem_.score(broker_.submit(std::move(request), subproblem_.report.search));
    memo_.emplace(unit, score);
    return score;
  }
  bool should_stop() override { return false; }

 private:
  Subproblem& subproblem_;
  PointBroker& broker_;
  std::map<std::vector<double>, Score> memo_;
};

void sort_points(std::vector<EvaluatedPoint>& points) {
  std::stable_sort(points.begin(), points.end(), [](const EvaluatedPoint& a, const EvaluatedPoint& b) {
    return a.request.search != b.request.search ? a.request.search < b.request.search
                                                : a.request.eval < b.request.eval;
  });
}

// The evaluated point the subproblem scores best: where its search starts.
std::vector<double> best_start(const Subproblem& subproblem, const std::vector<EvaluatedPoint>& points,
                               int dimension) {
  const EvaluatedPoint* best = nullptr;
  Score best_score;
  for (const auto& p : points) {
    const Score s = subproblem.score(p.score);
    if (!best || better(s, best_score)) {
      best = &p;
      best_score = s;
    }
  }
  return best ? best->request.unit : std::vector<double>(dimension, 0.5);
}

// Runs the subproblems at once, each in its own thread, their points batched; appends
// every evaluation to `points`.
void run_stage(std::vector<Subproblem>& stage, int evaluations, const ParetoMethodSettings& settings,
               BatchObjectiveSource& source, std::vector<EvaluatedPoint>& points) {
  if (stage.empty()) return;
  std::vector<std::vector<double>> starts;
  for (const auto& sub : stage) starts.push_back(best_start(sub, points, settings.dimension));
  PointBroker broker(
      [&](std::vector<PointRequest>& batch) {
        auto scores = source.evaluate(batch);
        for (std::size_t k = 0; k < batch.size(); ++k) points.push_back({batch[k], scores[k]});
        return scores;
      },
      static_cast<int>(stage.size()));
  SearchSettings search_settings;
  search_settings.local = "none";
  search_settings.max_evaluations = evaluations;
  search_settings.xtol_rel = settings.xtol_rel;
  search_settings.local_step = settings.local_step;
  std::vector<std::unique_ptr<SubproblemPoints>> sources;
  for (auto& sub : stage) sources.push_back(std::make_unique<SubproblemPoints>(sub, broker));
  std::vector<std::exception_ptr> errors(stage.size());
  std::vector<std::thread> threads;
  for (std::size_t k = 0; k < stage.size(); ++k) {
    threads.emplace_back([&, k] {
      try {
        SearchSpec spec;
        spec.id = stage[k].report.search;
        spec.algorithm = stage[k].report.algorithm;
        spec.seed = settings.seed + static_cast<std::uint64_t>(spec.id);
        spec.start = starts[k];
        const SearchOutcome outcome =
            run_search(spec, search_settings, 0, *sources[k]);
        stage[k].report.algorithm = outcome.global_algorithm;
        stage[k].report.result = outcome.global_result;
      } catch (...) {
        errors[k] = std::current_exception();
      }
      broker.leave();
    });
  }
  broker.serve(nullptr);
  for (auto& t : threads) t.join();
  for (const auto& error : errors) {
    if (error) std::rethrow_exception(error);
  }
  sort_points(points);
}

// The weight vectors of the simplex lattice with `divisions` steps: all w with
// w_i = k_i / divisions, sum k_i = divisions.
std::vector<std::vector<double>> weight_lattice(int objectives, int divisions) {
  std::vector<std::vector<double>> out;
  std::vector<int> k(objectives, 0);
  // Enumerate compositions of `divisions` into `objectives` parts, first part largest first.
  std::function<void(int, int)> fill = [&](int i, int left) {
    if (i == objectives - 1) {
      k[i] = left;
      std::vector<double> w(objectives);
      for (int j = 0; j < objectives; ++j) w[j] = static_cast<double>(k[j]) / divisions;
      out.push_back(w);
      return;
    }
    for (int v = left; v >= 0; --v) {
      k[i] = v;
      fill(i + 1, left - v);
    }
  };
  fill(0, divisions);
  return out;
}

void check_settings(const ParetoMethodSettings& s) {
  if (s.dimension < 1) throw std::invalid_argument("pareto: the design needs at least one variable");
  if (s.objectives < 2 || s.objectives > 3)
    throw std::invalid_argument("pareto: 2 or 3 objectives, not " + std::to_string(s.objectives));
  if (s.epsilon_objective < 0 || s.epsilon_objective >= s.objectives)
    throw std::invalid_argument("pareto: epsilon_objective out of range");
  if (!(s.constraint_penalty > 0.0)) throw std::invalid_argument("pareto: the constraint penalty must be positive");
  if (!(s.constraint_margin >= 0.0)) throw std::invalid_argument("pareto: the constraint margin must be >= 0");
  for (const auto* name : {&s.weighted_algorithm, &s.epsilon_algorithm, &s.chebyshev_algorithm}) {
    std::string why;
    const auto info = find_algorithm(*name, why);
    if (!info) throw std::invalid_argument(*name + ": " + why);
    if (info->needs_local) throw std::invalid_argument(*name + ": not offered for subproblems (it needs a local optimiser)");
  }
}

}  // namespace

const char* sampler_name(Sampler sampler) { return sampler == Sampler::sobol ? "sobol" : "latin_hypercube"; }

std::vector<int> feasible_front(const std::vector<EvaluatedPoint>& points) {
  std::vector<int> feasible;
  std::vector<std::vector<double>> objectives;
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (!points[k].score.feasible) continue;
    feasible.push_back(static_cast<int>(k));
    objectives.push_back(points[k].score.objectives);
  }
  std::vector<int> front;
  for (const std::size_t j : non_dominated(objectives)) front.push_back(feasible[j]);
  std::stable_sort(front.begin(), front.end(), [&](int a, int b) {
    return points[a].score.objectives < points[b].score.objectives;
  });
  return front;
}

double planned_evaluations(const ParetoMethodSettings& s) {
  // The simplex lattice of H divisions over m objectives has C(H + m - 1, m - 1) points.
  const auto lattice = [&](int divisions) {
    double points = 1.0;
    for (int j = 1; j < s.objectives; ++j) points = points * (divisions + j) / j;
    return points;
  };
  const auto or_default = [&](int evaluations) { return evaluations > 0 ? evaluations : s.subproblem_evaluations; };
  double total = s.screen_points;
  if (s.weight_divisions > 0) total += lattice(s.weight_divisions) * or_default(s.weighted_evaluations);
  if (s.epsilon_bounds > 0)
    total += std::pow(s.epsilon_bounds, s.objectives - 1) * s.epsilon_sweeps * s.subproblem_evaluations;
  if (s.chebyshev_divisions > 0)
    total += lattice(s.chebyshev_divisions) * s.chebyshev_sweeps * or_default(s.chebyshev_evaluations);
  if (s.end_evaluations > 0) total += static_cast<double>(s.objectives) * s.end_evaluations;
  return total;
}

ParetoMethodResult run_pareto_method(const ParetoMethodSettings& settings, BatchObjectiveSource& source) {
  check_settings(settings);
  ParetoMethodResult result;
  auto& points = result.points;

  if (settings.screen_points > 0) {
    const Eigen::MatrixXd design =
        settings.sampler == Sampler::sobol
            ? shifted_sobol_points(settings.dimension, settings.screen_points, settings.seed)
            : latin_hypercube(settings.dimension, settings.screen_points, settings.seed);
    for (int first = 0; first < settings.screen_points; first += settings.screen_batch) {
      std::vector<PointRequest> batch;
      for (int k = first; k < std::min(settings.screen_points, first + settings.screen_batch); ++k)
        batch.push_back({0, k, "screen", sampler_name(settings.sampler),
                         std::vector<double>(design.col(k).data(), design.col(k).data() + design.rows())});
      const auto scores = source.evaluate(batch);
      for (std::size_t k = 0; k < batch.size(); ++k) points.push_back({batch[k], scores[k]});
    }
  }

  int next_search = 1;
  auto make = [&](const std::string& kind, const std::string& algorithm, const Normaliser& n) {
    Subproblem sub;
    sub.report.search = next_search++;
    sub.report.kind = kind;
    sub.report.algorithm = algorithm;
    sub.normaliser = n;
    sub.failure_objective = settings.failure_objective;
    sub.constraint_penalty = settings.constraint_penalty;
    sub.constraint_margin = settings.constraint_margin;
    return sub;
  };

  std::vector<Subproblem> weighted;
  if (settings.weight_divisions > 0) {
    const Normaliser n = normaliser_of(points, settings.objectives);
    for (const auto& w : weight_lattice(settings.objectives, settings.weight_divisions)) {
      Subproblem sub = make("weighted", settings.weighted_algorithm, n);
      sub.weights = w;
      sub.report.parameters = w;
      weighted.push_back(std::move(sub));
    }
    run_stage(weighted, settings.weighted_evaluations > 0 ? settings.weighted_evaluations : settings.subproblem_evaluations,
              settings, source, points);
  }

  // Each sweep starts from the archive the one before left, with the bounds spread over
  // the front as it now stands: a local search that stalled restarts from the best
  // point any search has found near its bound since.
  std::vector<Subproblem> epsilon;
  for (int sweep = 0; settings.epsilon_bounds > 0 && sweep < settings.epsilon_sweeps; ++sweep) {
    const Normaliser n = normaliser_of(points, settings.objectives);
    const int bounded = settings.objectives - 1;
    const int J = settings.epsilon_bounds;
    int cells = 1;
    for (int b = 0; b < bounded; ++b) cells *= J;
    std::vector<Subproblem> stage;
    for (int cell = 0; cell < cells; ++cell) {
      Subproblem sub = make("epsilon", settings.epsilon_algorithm, n);
      sub.minimised = settings.epsilon_objective;
      sub.bounds.assign(settings.objectives, std::numeric_limits<double>::quiet_NaN());
      int rest = cell;
      for (int i = 0; i < settings.objectives; ++i) {
        if (i == sub.minimised) continue;
        // Cell centres of the front's span, stretched below its best end so that every
        // sweep also pushes that end further instead of only filling in between.
        const double reach = settings.epsilon_reach;
        sub.bounds[i] = -reach + (1.0 + reach) * (rest % J + 0.5) / J;
        rest /= J;
      }
      sub.report.parameters = sub.bounds;
      stage.push_back(std::move(sub));
    }
    run_stage(stage, settings.subproblem_evaluations, settings, source, points);
    for (auto& sub : stage) epsilon.push_back(std::move(sub));
  }

  // Chebyshev sweeps: reference points on the lattice of the normalised front's
  // simplex, stretched by the reach beyond both ends, each subproblem pushing the front
  // toward the ideal where the ray through its reference point crosses it.
  std::vector<Subproblem> chebyshev;
  for (int sweep = 0; settings.chebyshev_divisions > 0 && sweep < settings.chebyshev_sweeps; ++sweep) {
    const Normaliser n = normaliser_of(points, settings.objectives);
    std::vector<Subproblem> stage;
    const double reach = settings.chebyshev_reach;
    for (const auto& w : weight_lattice(settings.objectives, settings.chebyshev_divisions)) {
      Subproblem sub = make("chebyshev", settings.chebyshev_algorithm, n);
      for (const double wi : w) sub.reference.push_back(-reach + (1.0 + 2.0 * reach) * wi);
      sub.report.parameters = sub.reference;
      stage.push_back(std::move(sub));
    }
    const int budget =
        settings.chebyshev_evaluations > 0 ? settings.chebyshev_evaluations : settings.subproblem_evaluations;
    run_stage(stage, budget, settings, source, points);
    for (auto& sub : stage) chebyshev.push_back(std::move(sub));
  }

  // The ends: each objective minimised (with the augmentation) from the best point the
  // archive has for it, with a budget of its own: the end points bound the most area.
  std::vector<Subproblem> ends;
  if (settings.end_evaluations > 0) {
    const Normaliser n = normaliser_of(points, settings.objectives);
    for (int i = 0; i < settings.objectives; ++i) {
      Subproblem sub = make("end", settings.weighted_algorithm, n);
      sub.weights.assign(settings.objectives, 0.0);
      sub.weights[i] = 1.0;
      sub.report.parameters = sub.weights;
      ends.push_back(std::move(sub));
    }
    run_stage(ends, settings.end_evaluations, settings, source, points);
  }

  for (auto* stage : {&weighted, &epsilon, &chebyshev, &ends}) {
    for (auto& sub : *stage) result.subproblems.push_back(sub.report);
  }
  result.front = feasible_front(points);
  return result;
}

}  // namespace hydroride::optimize
