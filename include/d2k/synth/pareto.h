// The Pareto-optimal and feasibly-optimal sets (tutorial glossary). Points are rows of a flat
// row-major array, one objective per column, larger is better (ln adjusted fitness in the pm).
#pragma once

#include <cstddef>
#include <vector>

namespace d2k {

// true when a is at least b in every objective and larger in one; equal points do not
// dominate each other. a and b point at dims objectives each.
bool dominates(const double* a, const double* b, std::size_t dims);

// ascending indices of the points no other candidate dominates, over the candidates only;
// equal points are all kept. points holds n * dims numbers (dims >= 1, no NaN), candidates n
// flags (nonzero = candidate); empty candidates means every point.
// O(n^2 dims) time, no allocation beyond the result.
std::vector<std::size_t> pareto_set(const std::vector<double>& points, std::size_t dims,
                                    const std::vector<char>& candidates = {});

// the feasibly-optimal set: the Pareto set over the feasible points, or over all points when
// none is feasible, with one point (the first) of each group of equal points. feasible holds
// one flag per point.
std::vector<std::size_t> feasibly_optimal_set(const std::vector<double>& points, std::size_t dims,
                                              const std::vector<char>& feasible);

}  // namespace d2k
