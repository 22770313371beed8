// Steady-state selection (tutorial 5.2, pm; glossary: fitness-proportionate selection,
// feasibly-optimal set, elitism): how raw metric values score a design in one requirement
// group, parents by roulette on fitness, deletion with probability inverse to fitness that
// spares the feasibly-optimal set, and decimation of the initial population. See docs/selection.md.
//
// Random draws come from any R with `double uniform01()` returning [0, 1) (d2k::Rng).
#pragma once

#include <cstdint>

#include <algorithm>
#include <cstddef>
#include <optional>
#include <vector>

#include "d2k/synth/metric_spec.h"

namespace d2k {

// how designs are judged in one requirement group: the active metrics are those of groups
// 0..group (weightedSum: all); fitness combines their adjusted fitness by the mode
class GroupScoring {
 public:
  // @pre 0 <= group <= the largest of requirement_groups(metrics, mode)
  GroupScoring(const std::vector<MetricSpec>& metrics, SelectionMode mode, int group);

  int group() const { return group_; }
  // the active metrics, as ascending indices into the metric list
  const std::vector<std::size_t>& active() const { return active_; }

  // raw holds one value per metric, NaN for a failed one

  // every active metric satisfies its `op thresh`
  bool feasible(const std::vector<double>& raw) const;
  // ln fitness: req, lexicographic by requirement: a design that satisfies groups 0..k-1 but
  // not k scores k x a step larger than any spread of adjusted fitness, plus the sum of ln a
  // over the metrics of groups 0..k (fitness = product of their a); so meeting an earlier
  // requirement always outranks doing well on a later one;
  // weightedSum, ln of the sum of a over all metrics. -infinity when the fitness is 0.
  double log_fitness(const std::vector<double>& raw) const;
  // appends ln a of each active metric, the objectives of the feasibly-optimal set
  void append_objectives(const std::vector<double>& raw, std::vector<double>& out) const;

 private:
  std::vector<MetricSpec> metrics_;
  SelectionMode mode_;
  int group_;
  std::vector<std::size_t> active_;
  std::vector<int> group_of_;  // requirement group of each metric
  double group_step_ = 0;      // ln fitness credited per satisfied group: more than any spread of the rest
};

// a population scored in one group, in flat arrays for the O(n^2) feasibly-optimal set
struct PopulationScores {
  std::size_t dims = 0;             // active metrics
  std::vector<double> objectives;   // designs * dims, row-major: ln adjusted fitness (-inf for NaN)
  std::vector<double> log_fitness;  // per design: ln of the mode's fitness (-inf when it is 0)
  std::vector<char> feasible;       // per design: 1 when feasible for the group
};

// scores every design; raw[i] holds design i's metric values
PopulationScores score_population(const GroupScoring& scoring, const std::vector<std::vector<double>>& raw);

// ascending indices of the feasibly-optimal set of a scored population
std::vector<std::size_t> feasibly_optimal_set(const PopulationScores& scores);

// fitness relative to the best design, exp(ln f_i - max ln f) in [0, 1]: the same proportions
// as the fitness itself, without overflow. All 0 when every design's fitness is 0.
std::vector<double> relative_fitness(const std::vector<double>& log_fitness);

// index i with probability weights[i] / sum, for u in [0, 1); uniform over all indices when
// every weight is 0. @pre weights non-empty, finite and non-negative
std::size_t roulette(const std::vector<double>& weights, double u);

// fitness-proportionate choice of a parent. @pre as roulette
template <class R>
std::size_t select_parent(const std::vector<double>& fitness, R& rng) {
  return roulette(fitness, rng.uniform01());
}

// the fittest (largest ln fitness) of `size` designs drawn uniformly with replacement; the
// first drawn wins a tie. @pre log_fitness non-empty, size >= 1
template <class R>
std::size_t tournament(const std::vector<double>& log_fitness, int size, R& rng) {
  std::size_t best = rng.uniform_int(log_fitness.size());
  for (int k = 1; k < size; ++k) {
    const std::size_t i = rng.uniform_int(log_fitness.size());
    if (log_fitness[i] > log_fitness[best]) best = i;
  }
  return best;
}

// fitness sharing by niche: each design's fitness divided by the number of designs in its
// niche (niche[i], e.g. a hash of the module types), so that no one topology takes over the
// parents. For ln fitness, ln of the count is subtracted instead.
std::vector<double> shared_fitness(const std::vector<double>& fitness, const std::vector<std::uint64_t>& niche);
std::vector<double> shared_log_fitness(const std::vector<double>& log_fitness, const std::vector<std::uint64_t>& niche);

// deletion weights, proportional to 1 / fitness: f_min / f_i for designs outside optimal
// (f_min their smallest fitness; designs of fitness 0 then share all the weight) and 0 for
// those in it. Empty when the population holds at most pop_size designs or every one is optimal.
// optimal: indices into fitness (feasibly_optimal_set).
std::vector<double> deletion_weights(const std::vector<double>& fitness, const std::vector<std::size_t>& optimal,
                                     std::size_t pop_size);

// a design to delete, drawn by deletion_weights; none (and no draw) when they are empty
template <class R>
std::optional<std::size_t> select_for_deletion(const std::vector<double>& fitness,
                                               const std::vector<std::size_t>& optimal, std::size_t pop_size,
                                               R& rng) {
  const std::vector<double> weights = deletion_weights(fitness, optimal, pop_size);
  if (weights.empty()) return std::nullopt;
  return roulette(weights, rng.uniform01());
}

// stochastic decimation of the initial population: deletes by select_for_deletion until
// pop_size designs remain or only optimal ones are left; returns the kept indices, ascending.
// optimal stays valid: deleting others never changes the set, and a deleted member leaves it.
template <class R>
std::vector<std::size_t> decimate(const std::vector<double>& fitness, const std::vector<std::size_t>& optimal,
                                  std::size_t pop_size, R& rng) {
  std::vector<std::size_t> kept(fitness.size());
  for (std::size_t i = 0; i < kept.size(); ++i) kept[i] = i;
  std::vector<double> f = fitness;             // fitness of kept[i]
  std::vector<std::size_t> opt = optimal;      // positions in kept
  while (const std::optional<std::size_t> gone = select_for_deletion(f, opt, pop_size, rng)) {
    kept.erase(kept.begin() + static_cast<std::ptrdiff_t>(*gone));
    f.erase(f.begin() + static_cast<std::ptrdiff_t>(*gone));
    // an optimal design may go too when the set alone overfills the population
    opt.erase(std::remove(opt.begin(), opt.end(), *gone), opt.end());
    for (std::size_t& o : opt) o -= o > *gone ? 1 : 0;
  }
  return kept;
}

}  // namespace d2k
