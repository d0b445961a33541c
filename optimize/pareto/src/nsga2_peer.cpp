// The NSGA-II peer on pagmo2: a unit-cube problem whose batch_fitness hands every
// population to the caller's batch evaluator and records what it evaluated. Compiled
// only when the build has pagmo2 (HYDRORIDE_HAVE_PAGMO).
#include "hydroride/optimize/pareto/nsga2_peer.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/batch_evaluators/member_bfe.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/types.hpp>

#include "hydroride/optimize/common/space_filling.hpp"

namespace hydroride::optimize {

namespace {

// What every copy of the problem shares: pagmo copies a problem into each population
// and algorithm, so the state lives outside it.
struct BatchRecorder {
  std::size_t dimension = 0, objectives = 0;
  const BatchObjectives* evaluate = nullptr;
  int batches = 0;
  std::vector<Nsga2Evaluation> evaluations;

  // Evaluates a batch of unit points and returns the objectives flattened, as pagmo
  // wants them.
  pagmo::vector_double run(std::vector<std::vector<double>> points) {
    const int generation = batches++;
    const auto answer = (*evaluate)(points);
    if (answer.size() != points.size()) {
      throw std::runtime_error("nsga2: the batch evaluator returned " + std::to_string(answer.size()) +
                               " objective vectors for " + std::to_string(points.size()) + " points");
    }
    pagmo::vector_double flat;
    flat.reserve(points.size() * objectives);
    for (std::size_t k = 0; k < points.size(); ++k) {
      if (answer[k].size() != objectives) {
        throw std::runtime_error("nsga2: the batch evaluator returned " + std::to_string(answer[k].size()) +
                                 " objectives for point " + std::to_string(k) + ", expected " +
                                 std::to_string(objectives));
      }
      for (const double f : answer[k]) {
        if (!std::isfinite(f)) {
          throw std::runtime_error("nsga2: the batch evaluator returned a non-finite objective for point " +
                                   std::to_string(k) + " of batch " + std::to_string(generation) +
                                   "; score an infeasible point with finite penalty objectives");
        }
      }
      flat.insert(flat.end(), answer[k].begin(), answer[k].end());
      evaluations.push_back(Nsga2Evaluation{generation, std::move(points[k]), answer[k]});
    }
    return flat;
  }
};

// A pagmo user-defined problem over [0, 1]^dimension. pagmo wants it default-
// constructible and copyable; copies share the recorder.
struct UnitCubeProblem {
  BatchRecorder* recorder = nullptr;

  pagmo::vector_double fitness(const pagmo::vector_double& x) const { return recorder->run({x}); }

  pagmo::vector_double batch_fitness(const pagmo::vector_double& flat) const {
    const std::size_t n = recorder->dimension;
    std::vector<std::vector<double>> points;
    for (std::size_t at = 0; at < flat.size(); at += n) {
      points.emplace_back(flat.begin() + static_cast<std::ptrdiff_t>(at),
                          flat.begin() + static_cast<std::ptrdiff_t>(at + n));
    }
    return recorder->run(std::move(points));
  }

  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {pagmo::vector_double(recorder->dimension, 0.0), pagmo::vector_double(recorder->dimension, 1.0)};
  }
  pagmo::vector_double::size_type get_nobj() const { return recorder->objectives; }
  std::string get_name() const { return "hydroride unit-cube batch objectives"; }
};

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("nsga2: " + what);
}

void check(const Nsga2Settings& s, int dimension, int objectives) {
  require(dimension >= 1, "dimension = " + std::to_string(dimension) + ": must be >= 1");
  require(objectives >= 2, "objectives = " + std::to_string(objectives) + ": must be >= 2");
  require(s.population >= 8 && s.population % 4 == 0,
          "population = " + std::to_string(s.population) +
              ": pagmo's NSGA-II needs a multiple of 4 of at least 8 (it pairs parents four by four)");
  require(s.generations >= 0, "generations = " + std::to_string(s.generations) + ": must be >= 0");
  require(s.crossover_probability >= 0.0 && s.crossover_probability < 1.0,
          "crossover_probability = " + std::to_string(s.crossover_probability) + ": must be in [0, 1)");
  require(s.mutation_probability >= 0.0 && s.mutation_probability <= 1.0,
          "mutation_probability = " + std::to_string(s.mutation_probability) + ": must be in [0, 1]");
  require(s.crossover_distribution_index >= 1.0 && s.crossover_distribution_index <= 100.0,
          "crossover_distribution_index = " + std::to_string(s.crossover_distribution_index) +
              ": must be in [1, 100]");
  require(s.mutation_distribution_index >= 1.0 && s.mutation_distribution_index <= 100.0,
          "mutation_distribution_index = " + std::to_string(s.mutation_distribution_index) +
              ": must be in [1, 100]");
  require(s.initial_points.size() <= static_cast<std::size_t>(s.population),
          "initial_points has " + std::to_string(s.initial_points.size()) + " points, more than population = " +
              std::to_string(s.population));
  for (std::size_t k = 0; k < s.initial_points.size(); ++k) {
    const auto& p = s.initial_points[k];
    require(p.size() == static_cast<std::size_t>(dimension),
            "initial_points[" + std::to_string(k) + "] has " + std::to_string(p.size()) +
                " coordinates, expected " + std::to_string(dimension));
    for (const double u : p) {
      require(u >= 0.0 && u <= 1.0, "initial_points[" + std::to_string(k) + "] has a coordinate " +
                                        std::to_string(u) + " outside [0, 1]");
    }
  }
}

}  // namespace

bool nsga2_available() { return true; }

Nsga2Result run_nsga2(const Nsga2Settings& settings, int dimension, int objectives,
                      const BatchObjectives& evaluate) {
  check(settings, dimension, objectives);
  if (!evaluate) throw std::invalid_argument("nsga2: no batch evaluator");

  BatchRecorder recorder;
  recorder.dimension = static_cast<std::size_t>(dimension);
  recorder.objectives = static_cast<std::size_t>(objectives);
  recorder.evaluate = &evaluate;

  // The initial population, evaluated as one batch here rather than by pagmo's random
  // initialisation, so its points are the same on every platform.
  std::vector<std::vector<double>> initial = settings.initial_points;
  const int missing = settings.population - static_cast<int>(initial.size());
  if (missing > 0) {
    const Eigen::MatrixXd design = latin_hypercube(dimension, missing, settings.seed);
    for (int c = 0; c < missing; ++c) {
      initial.emplace_back(design.col(c).data(), design.col(c).data() + dimension);
    }
  }
  const pagmo::problem problem{UnitCubeProblem{&recorder}};
  pagmo::population population{problem, 0u, settings.seed};
  const pagmo::vector_double f = recorder.run(initial);
  for (std::size_t k = 0; k < initial.size(); ++k) {
    const auto begin = f.begin() + static_cast<std::ptrdiff_t>(k * recorder.objectives);
    population.push_back(initial[k], pagmo::vector_double(begin, begin + objectives));
  }

  pagmo::nsga2 algorithm(static_cast<unsigned>(settings.generations), settings.crossover_probability,
                         settings.crossover_distribution_index, settings.mutation_probability,
                         settings.mutation_distribution_index, settings.seed);
  algorithm.set_bfe(pagmo::bfe{pagmo::member_bfe{}});
  if (settings.generations > 0) population = algorithm.evolve(population);

  Nsga2Result result;
  result.evaluations = std::move(recorder.evaluations);
  result.final_unit = population.get_x();
  result.final_objectives = population.get_f();
  return result;
}

}  // namespace hydroride::optimize
