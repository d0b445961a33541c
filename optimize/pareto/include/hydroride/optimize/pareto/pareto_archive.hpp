// Pareto dominance for minimisation, the non-dominated subset of a point set, and an
// incremental archive of every non-dominated point seen during a front study.
//
// Contract:
// - Every objective is minimised. a dominates b when a_i <= b_i for every i and
//   a_i < b_i for at least one i. Equal points do not dominate each other.
// - Objective vectors hold any number m >= 1 of finite values (a front study uses 2
//   or 3); every function checks sizes and finiteness and throws std::invalid_argument.
//   Infeasible points are not the archive's business: the caller leaves them out.
// - Exact duplicates (every objective equal, so -0 equals +0) count once: non_dominated keeps
//   the first index, the archive the lowest id.
// - The archive is deterministic: its content after any sequence of inserts is the
//   non-dominated subset of the inserted points, each duplicate group represented by
//   its lowest id, listed in ascending id order. So it depends on the set of inserted
//   (id, objectives) pairs only, not on their order.
#pragma once

#include <cstddef>
#include <cstdint>
#include <unordered_set>
#include <vector>

namespace hydroride::optimize {

// True when a dominates b (minimisation). Throws when the sizes differ or are zero.
bool dominates(const std::vector<double>& a, const std::vector<double>& b);

// Indices of the points no other point dominates, ascending; of exactly equal points
// only the first index is kept. O(n^2 m), fine for a few thousand points.
std::vector<std::size_t> non_dominated(const std::vector<std::vector<double>>& points);

class ParetoArchive {
 public:
  struct Entry {
    std::int64_t id = 0;
    std::vector<double> objectives;
  };

  explicit ParetoArchive(int objective_count);

  // Offers a point. Returns true when it is in the archive afterwards (it is neither
  // dominated by nor a duplicate of an archived point with a lower id); the archived
  // points it dominates, or the higher-id duplicate it replaces, are removed. An id may
  // be offered only once (throws otherwise), so a resumed study rebuilds a fresh archive.
  bool insert(std::int64_t id, const std::vector<double>& objectives);

  // The archived points in ascending id order.
  const std::vector<Entry>& entries() const { return entries_; }
  std::size_t size() const { return entries_.size(); }
  int objective_count() const { return objective_count_; }
  bool contains(std::int64_t id) const;

 private:
  int objective_count_;
  std::vector<Entry> entries_;              // sorted by id
  std::unordered_set<std::int64_t> offered_;  // every id ever inserted
};

}  // namespace hydroride::optimize
