// The NSGA-II peer of a front study: pagmo2's nsga2 (Deb et al. 2002) over the unit
// cube, every population evaluated as one batch by the caller. A front study runs it
// beside its own scalarised searches and compares the fronts.
//
// Contract:
// - The decision space is [0, 1]^dimension (closed: pagmo's crossover and mutation can
//   reach the bounds); the caller maps unit points to designs.
// - evaluate receives one batch per population: the initial population (generation 0,
//   population points), then the population's offspring once per generation
//   (population points each). pagmo's batch fitness path (a problem with
//   batch_fitness, nsga2::set_bfe with member_bfe) guarantees no point is evaluated
//   alone. It returns one vector of `objectives` values per point, in order, every one
//   minimised and finite. An infeasible point is the caller's to score: return finite
//   objectives it chooses (e.g. a penalty worse than any feasible point) and remember
//   it as infeasible; NaN or infinity is refused with std::runtime_error, because
//   pagmo's non-dominated sorting cannot order them. What evaluate throws propagates out
//   of run_nsga2.
// - The initial population is settings.initial_points (each in [0, 1]^dimension, at
//   most population of them) completed by a Latin hypercube seeded with settings.seed
//   (space_filling.hpp), so it is bit-identical on every platform. The generations are
//   pagmo's, seeded with settings.seed: the same settings and the same objective values
//   give the same points on the same standard library (pagmo draws through
//   std::uniform_real_distribution, whose algorithm is the library's).
// - pagmo requires population >= 5 and a multiple of 4, so at least 8.
// - Without pagmo2 in the build (CMake option HYDRORIDE_WITH_PAGMO off, or pagmo not
//   found) nsga2_available() is false and run_nsga2 throws std::runtime_error.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

namespace hydroride::optimize {

// Defaults are pagmo's nsga2 defaults, except the size of the run.
struct Nsga2Settings {
  int population = 100;      // a multiple of 4, >= 8
  int generations = 100;     // >= 0; the run evaluates population * (generations + 1) points
  std::uint32_t seed = 1;    // pagmo's seeds are unsigned int
  double crossover_probability = 0.95;         // SBX, in [0, 1)
  double crossover_distribution_index = 10.0;  // eta_c, in [1, 100]
  double mutation_probability = 0.01;          // polynomial mutation per variable, in [0, 1]
  double mutation_distribution_index = 50.0;   // eta_m, in [1, 100]
  std::vector<std::vector<double>> initial_points;  // optional first members of the initial population
};

using BatchObjectives =
    std::function<std::vector<std::vector<double>>(const std::vector<std::vector<double>>& unit_points)>;

struct Nsga2Evaluation {
  int generation = 0;  // 0 for the initial population, g for the offspring of generation g
  std::vector<double> unit;
  std::vector<double> objectives;
};

struct Nsga2Result {
  std::vector<Nsga2Evaluation> evaluations;  // every evaluated point, in evaluation order
  // The population after the last generation (its members are among the evaluations).
  std::vector<std::vector<double>> final_unit;
  std::vector<std::vector<double>> final_objectives;
};

bool nsga2_available();

// Throws std::invalid_argument for settings or sizes out of range (the message names
// the setting), std::runtime_error for a bad answer of evaluate.
Nsga2Result run_nsga2(const Nsga2Settings& settings, int dimension, int objectives, const BatchObjectives& evaluate);

}  // namespace hydroride::optimize
