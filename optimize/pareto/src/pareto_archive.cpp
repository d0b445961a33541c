// Dominance, the non-dominated subset and the incremental Pareto archive.
#include "hydroride/optimize/pareto/pareto_archive.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace hydroride::optimize {

namespace {

void check_objectives(const std::vector<double>& f, std::size_t expected, const char* what) {
  if (f.size() != expected || expected == 0) {
    throw std::invalid_argument(std::string(what) + ": an objective vector has " + std::to_string(f.size()) +
                                " values, expected " + std::to_string(expected) + " (at least 1)");
  }
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (!std::isfinite(f[i])) {
      throw std::invalid_argument(std::string(what) + ": objective " + std::to_string(i) + " = " +
                                  std::to_string(f[i]) + ": must be finite (leave infeasible points out)");
    }
  }
}

// Unchecked dominance of equal-sized vectors.
bool dominates_unchecked(const std::vector<double>& a, const std::vector<double>& b) {
  bool strictly_better_somewhere = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i] > b[i]) return false;
    if (a[i] < b[i]) strictly_better_somewhere = true;
  }
  return strictly_better_somewhere;
}

}  // namespace

bool dominates(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.empty() || a.size() != b.size()) {
    throw std::invalid_argument("dominates: objective vectors of sizes " + std::to_string(a.size()) + " and " +
                                std::to_string(b.size()) + ": must be equal and non-zero");
  }
  return dominates_unchecked(a, b);
}

std::vector<std::size_t> non_dominated(const std::vector<std::vector<double>>& points) {
  if (points.empty()) return {};
  const std::size_t m = points.front().size();
  for (const auto& p : points) check_objectives(p, m, "non_dominated");
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i < points.size(); ++i) {
    bool keep = true;
    for (std::size_t j = 0; j < points.size() && keep; ++j) {
      if (j == i) continue;
      // An earlier exact duplicate stands for this point.
      if (dominates_unchecked(points[j], points[i]) || (j < i && points[j] == points[i])) keep = false;
    }
    if (keep) kept.push_back(i);
  }
  return kept;
}

ParetoArchive::ParetoArchive(int objective_count) : objective_count_(objective_count) {
  if (objective_count < 1) {
    throw std::invalid_argument("ParetoArchive: objective_count = " + std::to_string(objective_count) +
                                ": must be >= 1");
  }
}

bool ParetoArchive::insert(std::int64_t id, const std::vector<double>& objectives) {
  check_objectives(objectives, static_cast<std::size_t>(objective_count_), "ParetoArchive::insert");
  if (!offered_.insert(id).second) {
    throw std::invalid_argument("ParetoArchive::insert: id " + std::to_string(id) + " was already offered");
  }
  // The entries are mutually non-dominated, so the new point is either rejected (an
  // entry dominates it, or equals it with a lower id) or it enters and removes every
  // entry it dominates and the higher-id entry it equals.
  for (const Entry& e : entries_) {
    if (dominates_unchecked(e.objectives, objectives)) return false;
    if (e.objectives == objectives && e.id < id) return false;
  }
  std::erase_if(entries_, [&](const Entry& e) {
    return dominates_unchecked(objectives, e.objectives) || e.objectives == objectives;
  });
  const auto at = std::lower_bound(entries_.begin(), entries_.end(), id,
                                   [](const Entry& e, std::int64_t v) { return e.id < v; });
  entries_.insert(at, Entry{id, objectives});
  return true;
}

bool ParetoArchive::contains(std::int64_t id) const {
  const auto at = std::lower_bound(entries_.begin(), entries_.end(), id,
                                   [](const Entry& e, std::int64_t v) { return e.id < v; });
  return at != entries_.end() && at->id == id;
}

}  // namespace hydroride::optimize
