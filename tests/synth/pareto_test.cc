#include "d2k/synth/pareto.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <random>

namespace d2k {
namespace {

using Indices = std::vector<std::size_t>;
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(Pareto, Dominance) {
  const double a[] = {2, 4}, b[] = {2, 3}, c[] = {3, 1};
  EXPECT_TRUE(dominates(a, b, 2));   // equal in one, larger in the other
  EXPECT_FALSE(dominates(b, a, 2));
  EXPECT_FALSE(dominates(a, a, 2));  // equal points do not dominate
  EXPECT_FALSE(dominates(a, c, 2));  // better in one, worse in the other
  EXPECT_FALSE(dominates(c, a, 2));
}

TEST(Pareto, TwoDimensionalSetKeepsTies) {
  const std::vector<double> points = {
      1, 5,  // 0 kept
      2, 4,  // 1 kept
      3, 3,  // 2 kept
      2, 2,  // 3 dominated by 1 and 2
      3, 3,  // 4 equal to 2: both kept
      0, 5,  // 5 dominated by 0 (equal in one objective)
      4, 1,  // 6 kept
  };
  EXPECT_EQ(pareto_set(points, 2), (Indices{0, 1, 2, 4, 6}));
  // over candidates only: without 1 and 2, point 3 is dominated by 4 alone
  EXPECT_EQ(pareto_set(points, 2, {1, 0, 0, 1, 1, 1, 1}), (Indices{0, 4, 6}));
  EXPECT_EQ(pareto_set(points, 2, {0, 0, 0, 1, 0, 1, 0}), (Indices{3, 5}));
  EXPECT_EQ(pareto_set(points, 2, {0, 0, 0, 0, 0, 0, 0}), (Indices{}));
}

TEST(Pareto, ThreeDimensionalSet) {
  const std::vector<double> points = {
      1,   0,   0,    // 0 dominated by 5
      0,   1,   0,    // 1 dominated by 5
      0,   0,   1,    // 2 kept: best in z
      0.5, 0.5, 0.5,  // 3 kept
      0.4, 0.4, 0.4,  // 4 dominated by 3
      1,   1,   0,    // 5 kept
      1,   1,   0,    // 6 equal to 5: kept
  };
  EXPECT_EQ(pareto_set(points, 3), (Indices{2, 3, 5, 6}));
  // feasible points only
  EXPECT_EQ(feasibly_optimal_set(points, 3, {1, 1, 0, 0, 1, 0, 0}), (Indices{0, 1, 4}));
  // none feasible: over all, and of the equal points 5 and 6 only the first
  EXPECT_EQ(feasibly_optimal_set(points, 3, {0, 0, 0, 0, 0, 0, 0}), (Indices{2, 3, 5}));
  EXPECT_EQ(feasibly_optimal_set(points, 3, {0, 0, 0, 0, 0, 1, 1}), (Indices{5}));
  // one feasible point is the whole set, however poor
  EXPECT_EQ(feasibly_optimal_set(points, 3, {0, 0, 0, 0, 1, 0, 0}), (Indices{4}));
}

TEST(Pareto, FailedObjectivesAreDominated) {
  // -inf is the ln adjusted fitness of a failed evaluation
  const std::vector<double> points = {-kInf, 3, 1, 3, -kInf, -kInf, -kInf, -kInf};
  EXPECT_EQ(pareto_set(points, 2), (Indices{1}));
  EXPECT_EQ(pareto_set(points, 2, {1, 0, 1, 1}), (Indices{0}));
  EXPECT_EQ(pareto_set(points, 2, {0, 0, 1, 1}), (Indices{2, 3}));
}

TEST(Pareto, SingleObjectiveKeepsEveryBest) {
  EXPECT_EQ(pareto_set({1, 7, 3, 7, 7}, 1), (Indices{1, 3, 4}));
}

// cross-check against the definition on random integer points (many ties)
TEST(Pareto, MatchesTheDefinitionOnRandomPoints) {
  std::mt19937_64 gen(7);
  for (int trial = 0; trial < 200; ++trial) {
    const std::size_t n = 1 + gen() % 40, dims = 1 + gen() % 4;
    std::vector<double> points(n * dims);
    for (double& v : points) v = static_cast<double>(gen() % 5);
    std::vector<char> candidates(n);
    for (char& c : candidates) c = gen() % 3 != 0;
    Indices expected;
    for (std::size_t i = 0; i < n; ++i) {
      if (!candidates[i]) continue;
      bool dominated = false;
      for (std::size_t j = 0; j < n; ++j) {
        if (!candidates[j]) continue;
        bool all_ge = true, one_gt = false;
        for (std::size_t k = 0; k < dims; ++k) {
          all_ge = all_ge && points[j * dims + k] >= points[i * dims + k];
          one_gt = one_gt || points[j * dims + k] > points[i * dims + k];
        }
        dominated = dominated || (all_ge && one_gt);
      }
      if (!dominated) expected.push_back(i);
    }
    EXPECT_EQ(pareto_set(points, dims, candidates), expected) << trial;
  }
}

}  // namespace
}  // namespace d2k
