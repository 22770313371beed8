#include "d2k/synth/selection.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include "d2k/synth/pareto.h"

namespace d2k {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
using Indices = std::vector<std::size_t>;

// a fixed-seed source with the interface of d2k::Rng: 53 random bits, the same on every platform
struct TestRng {
  explicit TestRng(std::uint64_t seed) : gen(seed) {}
  double uniform01() { return static_cast<double>(gen() >> 11) * 0x1.0p-53; }
  std::uint64_t uniform_int(std::uint64_t n) { return gen() % n; }
  std::mt19937_64 gen;
};

MetricSpec metric(double min, double max, double afdi, int priority, Comparison op, double thresh) {
  MetricSpec m;
  m.name = "m";
  m.min = min;
  m.max = max;
  m.scale = std::log(2.0) / afdi;
  m.priority = priority;
  m.op = op;
  m.thresh = thresh;
  return m;
}

// counts of n draws of pick(), one slot per index
template <class F>
std::vector<double> histogram(std::size_t slots, int n, F pick) {
  std::vector<double> counts(slots, 0);
  for (int i = 0; i < n; ++i) counts[pick()] += 1;
  return counts;
}

// Pearson's chi-square of counts against probabilities (slots of probability 0 must be empty)
double chi_square(const std::vector<double>& counts, const std::vector<double>& p) {
  double n = 0, chi = 0;
  for (double c : counts) n += c;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p[i] == 0) {
      EXPECT_EQ(counts[i], 0) << i;
      continue;
    }
    chi += (counts[i] - n * p[i]) * (counts[i] - n * p[i]) / (n * p[i]);
  }
  return chi;
}

// the 0.999 quantile of chi-square with 3 and 4 degrees of freedom
constexpr double kChi2Df3 = 16.27;
constexpr double kChi2Df4 = 18.47;

TEST(GroupScoring, ActiveMetricsAndFeasibilityByGroup) {
  const std::vector<MetricSpec> ms = {metric(0, 1, 0.1, 0, Comparison::Ge, 1),
                                      metric(0, 100, -10, 1, Comparison::Le, 50),
                                      metric(0, 10, 1, 0, Comparison::Nop, 0)};
  const GroupScoring g0(ms, SelectionMode::Req, 0), g1(ms, SelectionMode::Req, 1);
  EXPECT_EQ(g0.active(), (Indices{0, 2}));
  EXPECT_EQ(g1.active(), (Indices{0, 1, 2}));
  EXPECT_TRUE(g0.feasible({1, 80, 3}));
  EXPECT_FALSE(g1.feasible({1, 80, 3}));  // group 1 adds mass <= 50
  EXPECT_TRUE(g1.feasible({1, 40, 3}));
  EXPECT_FALSE(g0.feasible({0.9, 40, 3}));
  EXPECT_FALSE(g0.feasible({1, 40, kNaN}));  // a failed metric, even a NOP one
  EXPECT_TRUE(g0.feasible({1, kNaN, 3}));     // metrics of later groups do not count yet
}

TEST(GroupScoring, ReqFitnessIsTheProductOfTheActiveAdjustedFitness) {
  const std::vector<MetricSpec> ms = {metric(0, 1, 0.1, 0, Comparison::Nop, 0),
                                      metric(0, 100, -10, 1, Comparison::Nop, 0)};
  const GroupScoring g0(ms, SelectionMode::Req, 0), g1(ms, SelectionMode::Req, 1);
  // a0(0.3) = 8, a1(20) = 1/4
  EXPECT_NEAR(std::exp(g0.log_fitness({0.3, 20})), 8, 1e-12);
  // group 1: one satisfied group's step (1 + twice the adjusted fitness spread) on top
  const double step = 1 + 2 * (std::log(2.0) / 0.1 * 1 + std::log(2.0) / 10 * 100);
  EXPECT_NEAR(g1.log_fitness({0.3, 20}), step + std::log(2.0), 1e-12);
  EXPECT_EQ(g1.log_fitness({0.3, kNaN}), -kInf);
  std::vector<double> objectives;
  g1.append_objectives({0.3, 20}, objectives);
  ASSERT_EQ(objectives.size(), 2u);
  EXPECT_NEAR(objectives[0], 3 * std::log(2.0), 1e-12);
  EXPECT_NEAR(objectives[1], -2 * std::log(2.0), 1e-12);
}

// Requirement Prioritization is lexicographic: meeting group 0 beats any group-1 score
TEST(GroupScoring, MeetingAnEarlierRequirementOutranksALaterScore) {
  const std::vector<MetricSpec> ms = {metric(0, 1, 0.1, 0, Comparison::Ge, 1),
                                      metric(0, 100, -0.5, 1, Comparison::Le, 1)};
  const GroupScoring g1(ms, SelectionMode::Req, 1);
  // completes (1) but saturates badly (100) versus stops at once (0) with no effort (0)
  EXPECT_GT(g1.log_fitness({1, 100}), g1.log_fitness({0, 0}));
  // among designs that fail group 0, only group 0 counts
  EXPECT_EQ(g1.log_fitness({0.5, 0}), g1.log_fitness({0.5, 100}));
}

TEST(GroupScoring, WeightedSumFitnessIsTheSumOfAdjustedFitness) {
  const std::vector<MetricSpec> ms = {metric(0, 1, 0.1, 0, Comparison::Nop, 0),
                                      metric(0, 100, -10, 5, Comparison::Nop, 0)};
  const GroupScoring g(ms, SelectionMode::WeightedSum, 0);
  EXPECT_EQ(g.active(), (Indices{0, 1}));  // one group: priorities do not matter
  EXPECT_NEAR(std::exp(g.log_fitness({0.3, 20})), 8.25, 1e-12);
  EXPECT_NEAR(std::exp(g.log_fitness({0.3, kNaN})), 8, 1e-12);  // a failed metric adds 0
  EXPECT_EQ(g.log_fitness({kNaN, kNaN}), -kInf);
  // no overflow: a0 = e^2000 is not a double, its logarithm is
  const std::vector<MetricSpec> big = {metric(0, 1, std::log(2.0) / 2000, 0, Comparison::Nop, 0),
                                       metric(0, 1, std::log(2.0) / 1000, 0, Comparison::Nop, 0)};
  EXPECT_NEAR(GroupScoring(big, SelectionMode::WeightedSum, 0).log_fitness({1, 1}), 2000, 1e-9);
}

TEST(GroupScoring, ScoresAPopulationAndFindsItsOptimalSet) {
  const std::vector<MetricSpec> ms = {metric(0, 1, 0.1, 0, Comparison::Ge, 1),
                                      metric(0, 100, -10, 0, Comparison::Nop, 0)};
  const GroupScoring g(ms, SelectionMode::Req, 0);
  const PopulationScores s = score_population(g, {{0.5, 10}, {1, 60}, {1, 30}, {0.9, 5}, {kNaN, 1}});
  EXPECT_EQ(s.dims, 2u);
  EXPECT_EQ(s.feasible, (std::vector<char>{0, 1, 1, 0, 0}));
  EXPECT_EQ(s.objectives.size(), 10u);
  EXPECT_EQ(s.log_fitness[4], -kInf);
  // feasible ones only: design 2 (lighter) dominates design 1
  EXPECT_EQ(feasibly_optimal_set(s), (Indices{2}));
  // none feasible: over all; a failed evaluation (all NaN) is dominated
  const PopulationScores t = score_population(g, {{0.5, 10}, {0.2, 60}, {0.9, 5}, {kNaN, kNaN}});
  EXPECT_EQ(feasibly_optimal_set(t), (Indices{2}));
  // designs 0 and 2 trade completion for mass
  const PopulationScores u = score_population(g, {{0.5, 1}, {0.2, 60}, {0.9, 5}, {kNaN, kNaN}});
  EXPECT_EQ(feasibly_optimal_set(u), (Indices{0, 2}));
  // NaN is the worst value of its own metric only: the lightest design stays optimal
  const PopulationScores v = score_population(g, {{0.5, 10}, {0.9, 5}, {kNaN, 1}});
  EXPECT_EQ(feasibly_optimal_set(v), (Indices{1, 2}));
}

TEST(Selection, RelativeFitnessKeepsProportionsWithoutOverflow) {
  const std::vector<double> f = relative_fitness({1000 + std::log(1.0), 1000 + std::log(2.0), 1000 + std::log(4.0)});
  EXPECT_NEAR(f[0], 0.25, 1e-12);
  EXPECT_NEAR(f[1], 0.5, 1e-12);
  EXPECT_EQ(f[2], 1);
  EXPECT_EQ(relative_fitness({-kInf, 0}), (std::vector<double>{0, 1}));
  EXPECT_EQ(relative_fitness({-kInf, -kInf}), (std::vector<double>{0, 0}));
}

TEST(Selection, RouletteBoundaries) {
  const std::vector<double> w = {0, 1, 0, 3, 0};
  EXPECT_EQ(roulette(w, 0), 1u);
  EXPECT_EQ(roulette(w, 0.2499), 1u);
  EXPECT_EQ(roulette(w, 0.25), 3u);
  EXPECT_EQ(roulette(w, std::nextafter(1.0, 0.0)), 3u);  // never a zero weight at the end
  // all zero: uniform
  EXPECT_EQ(roulette({0, 0, 0, 0}, 0), 0u);
  EXPECT_EQ(roulette({0, 0, 0, 0}, 0.5), 2u);
  EXPECT_EQ(roulette({0, 0, 0, 0}, std::nextafter(1.0, 0.0)), 3u);
}

TEST(Selection, ParentsAreDrawnInProportionToFitness) {
  TestRng rng(42);
  const std::vector<double> fitness = {1, 2, 3, 4, 0};
  const std::vector<double> counts = histogram(5, 100000, [&] { return select_parent(fitness, rng); });
  EXPECT_LT(chi_square(counts, {0.1, 0.2, 0.3, 0.4, 0}), kChi2Df3);
  // every design failed: uniform
  const std::vector<double> none(5, 0);
  const std::vector<double> uniform = histogram(5, 100000, [&] { return select_parent(none, rng); });
  EXPECT_LT(chi_square(uniform, {0.2, 0.2, 0.2, 0.2, 0.2}), kChi2Df4);
}

TEST(Selection, DeletionIsInverseToFitnessAndSparesTheOptimalSet) {
  const std::vector<double> fitness = {1, 0.5, 0.25, 1, 0.125};
  const Indices optimal = {3, 4};  // 4 may be optimal in another objective despite its fitness
  const std::vector<double> w = deletion_weights(fitness, optimal, 4);
  EXPECT_EQ(w, (std::vector<double>{0.25, 0.5, 1, 0, 0}));
  TestRng rng(7);
  const std::vector<double> counts =
      histogram(5, 100000, [&] { return *select_for_deletion(fitness, optimal, 4, rng); });
  EXPECT_LT(chi_square(counts, {1.0 / 7, 2.0 / 7, 4.0 / 7, 0, 0}), kChi2Df3);
}

TEST(Selection, ZeroFitnessDesignsGoFirst) {
  EXPECT_EQ(deletion_weights({1, 0, 0.5, 0}, {}, 1), (std::vector<double>{0, 1, 0, 1}));
  EXPECT_EQ(deletion_weights({1, 0, 0.5, 0}, {1}, 1), (std::vector<double>{0, 0, 0, 1}));
}

TEST(Selection, NoDeletionAtOrBelowThePopulationSize) {
  TestRng rng(1);
  const std::vector<double> fitness = {1, 0.5, 0.25};
  EXPECT_FALSE(select_for_deletion(fitness, {}, 3, rng));
  EXPECT_FALSE(select_for_deletion(fitness, {}, 5, rng));
  // an optimal set that alone overfills the population is not protected: no unbounded growth
  EXPECT_TRUE(select_for_deletion(fitness, {0, 1, 2}, 2, rng));
  EXPECT_EQ(select_for_deletion(fitness, {0, 2}, 2, rng), std::optional<std::size_t>(1));
  EXPECT_TRUE(deletion_weights(fitness, {}, 3).empty());
}

// random two-objective populations decimated from initPopSize to popSize
TEST(Selection, DecimationKeepsTheOptimalSetAndReachesThePopulationSize) {
  TestRng rng(2024);
  const std::vector<MetricSpec> ms = {metric(0, 1, 0.1, 0, Comparison::Ge, 0.9),
                                      metric(0, 100, -10, 0, Comparison::Nop, 0)};
  const GroupScoring g(ms, SelectionMode::Req, 0);
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<std::vector<double>> raw(1000);
    for (auto& r : raw) r = {rng.uniform01(), 100 * rng.uniform01()};
    raw[17][0] = kNaN;
    const PopulationScores s = score_population(g, raw);
    const Indices optimal = feasibly_optimal_set(s);
    const Indices kept = decimate(relative_fitness(s.log_fitness), optimal, 100, rng);
    EXPECT_EQ(kept.size(), 100u);
    EXPECT_TRUE(std::is_sorted(kept.begin(), kept.end()));
    EXPECT_TRUE(std::includes(kept.begin(), kept.end(), optimal.begin(), optimal.end()));
    EXPECT_FALSE(std::binary_search(kept.begin(), kept.end(), std::size_t{17}));  // the failed one goes first
  }
  // more optimal designs than room: the others go first, then optimal ones until it fits
  const Indices few = decimate(std::vector<double>{1, 0.5, 0.2, 0.9}, {0, 3}, 1, rng);
  ASSERT_EQ(few.size(), 1u);
  EXPECT_TRUE(few[0] == 0 || few[0] == 3);
  // nothing to do
  EXPECT_EQ(decimate(std::vector<double>{1, 0.5}, {}, 2, rng), (Indices{0, 1}));
}

// same seed, same survivors
TEST(Selection, DecimationIsDeterministic) {
  std::vector<double> fitness(300);
  for (std::size_t i = 0; i < fitness.size(); ++i) fitness[i] = 1.0 / (1 + i % 17);
  TestRng a(5), b(5);
  EXPECT_EQ(decimate(fitness, {3, 40}, 30, a), decimate(fitness, {3, 40}, 30, b));
}

// binary tournament: the better of two uniform draws, so the best of n designs wins with
// probability 1 - ((n-1)/n)^2 and the worst only when drawn twice, 1/n^2
TEST(Selection, TournamentPicksTheFitterOfItsDraws) {
  const std::vector<double> log_f = {-3, 0, -1, -kInf};
  TestRng rng(5);
  std::vector<int> wins(4, 0);
  const int n = 40000;
  for (int i = 0; i < n; ++i) ++wins[tournament(log_f, 2, rng)];
  EXPECT_NEAR(wins[1] / double(n), 1 - 9.0 / 16, 0.01);
  EXPECT_NEAR(wins[3] / double(n), 1.0 / 16, 0.01);
  // size 1 is a uniform draw, a large tournament nearly always the best
  std::fill(wins.begin(), wins.end(), 0);
  for (int i = 0; i < n; ++i) ++wins[tournament(log_f, 1, rng)];
  for (int w : wins) EXPECT_NEAR(w / double(n), 0.25, 0.01);
  int best = 0;
  for (int i = 0; i < 1000; ++i) best += tournament(log_f, 30, rng) == 1;
  EXPECT_GE(best, 999);
}

TEST(Selection, SharingDividesFitnessByTheNicheSize) {
  const std::vector<std::uint64_t> niche = {7, 7, 7, 9};
  EXPECT_EQ(shared_fitness({3, 6, 0, 2}, niche), (std::vector<double>{1, 2, 0, 2}));
  const std::vector<double> shared = shared_log_fitness({0, 1, -kInf, 0.5}, niche);
  EXPECT_DOUBLE_EQ(shared[0], -std::log(3.0));
  EXPECT_DOUBLE_EQ(shared[1], 1 - std::log(3.0));
  EXPECT_EQ(shared[2], -kInf);
  EXPECT_DOUBLE_EQ(shared[3], 0.5);
}

}  // namespace
}  // namespace d2k
