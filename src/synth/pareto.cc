#include "d2k/synth/pareto.h"

#include <algorithm>
#include <cassert>

namespace d2k {

bool dominates(const double* a, const double* b, std::size_t dims) {
  bool larger = false;
  for (std::size_t k = 0; k < dims; ++k) {
    if (a[k] < b[k]) return false;
    if (a[k] > b[k]) larger = true;
  }
  return larger;
}

std::vector<std::size_t> pareto_set(const std::vector<double>& points, std::size_t dims,
                                    const std::vector<char>& candidates) {
  assert(dims >= 1);
  const std::size_t n = points.size() / dims;
  assert(points.size() == n * dims);
  assert(candidates.empty() || candidates.size() == n);
  auto is_candidate = [&](std::size_t i) { return candidates.empty() || candidates[i] != 0; };
  std::vector<std::size_t> set;
  for (std::size_t i = 0; i < n; ++i) {
    if (!is_candidate(i)) continue;
    const double* p = points.data() + i * dims;
    bool dominated = false;
    for (std::size_t j = 0; j < n && !dominated; ++j) {
      dominated = j != i && is_candidate(j) && dominates(points.data() + j * dims, p, dims);
    }
    if (!dominated) set.push_back(i);
  }
  return set;
}

std::vector<std::size_t> feasibly_optimal_set(const std::vector<double>& points, std::size_t dims,
                                              const std::vector<char>& feasible) {
  const bool any = std::any_of(feasible.begin(), feasible.end(), [](char f) { return f != 0; });
  const std::vector<std::size_t> set = any ? pareto_set(points, dims, feasible) : pareto_set(points, dims);
  // of equal points only the first: copies of one score are not all spared from deletion
  std::vector<std::size_t> distinct;
  for (std::size_t i : set) {
    const double* p = points.data() + i * dims;
    const bool seen = std::any_of(distinct.begin(), distinct.end(), [&](std::size_t j) {
      return std::equal(p, p + dims, points.data() + j * dims);
    });
    if (!seen) distinct.push_back(i);
  }
  return distinct;
}

}  // namespace d2k
