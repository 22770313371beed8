#include "d2k/synth/selection.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <unordered_map>

#include "d2k/synth/pareto.h"

namespace d2k {

namespace {
constexpr double kMinusInfinity = -std::numeric_limits<double>::infinity();
}  // namespace

GroupScoring::GroupScoring(const std::vector<MetricSpec>& metrics, SelectionMode mode, int group)
    : metrics_(metrics), mode_(mode), group_(group) {
  const std::vector<int> groups = requirement_groups(metrics, mode);
  for (std::size_t i = 0; i < groups.size(); ++i) {
    if (groups[i] <= group) active_.push_back(i);
  }
  group_of_ = groups;
  for (const MetricSpec& m : metrics) group_step_ += 2 * std::abs(m.scale) * std::max(std::abs(m.min), std::abs(m.max));
  group_step_ += 1;
  assert(group >= 0 && !groups.empty() && group <= *std::max_element(groups.begin(), groups.end()));
}

bool GroupScoring::feasible(const std::vector<double>& raw) const {
  assert(raw.size() == metrics_.size());
  for (std::size_t i : active_) {
    if (!satisfies(metrics_[i], raw[i])) return false;
  }
  return true;
}

double GroupScoring::log_fitness(const std::vector<double>& raw) const {
  assert(raw.size() == metrics_.size());
  if (mode_ == SelectionMode::Req) {
    // the first group of 0..group_ the design does not satisfy
    int reached = group_;
    for (int k = 0; k < group_ && reached == group_; ++k) {
      for (std::size_t i : active_) {
        if (group_of_[i] == k && !satisfies(metrics_[i], raw[i])) {
          reached = k;
          break;
        }
      }
    }
    double sum = reached * group_step_;
    for (std::size_t i : active_) {
      if (group_of_[i] <= reached) sum += log_adjusted_fitness(metrics_[i], raw[i]);
    }
    return sum;
  }
  // ln sum exp(x), shifted by the largest x so that no term overflows
  double top = kMinusInfinity;
  for (std::size_t i : active_) top = std::max(top, log_adjusted_fitness(metrics_[i], raw[i]));
  if (top == kMinusInfinity) return top;
  double sum = 0;
  for (std::size_t i : active_) sum += std::exp(log_adjusted_fitness(metrics_[i], raw[i]) - top);
  return top + std::log(sum);
}

void GroupScoring::append_objectives(const std::vector<double>& raw, std::vector<double>& out) const {
  assert(raw.size() == metrics_.size());
  for (std::size_t i : active_) out.push_back(log_adjusted_fitness(metrics_[i], raw[i]));
}

PopulationScores score_population(const GroupScoring& scoring, const std::vector<std::vector<double>>& raw) {
  PopulationScores s;
  s.dims = scoring.active().size();
  s.objectives.reserve(raw.size() * s.dims);
  s.log_fitness.reserve(raw.size());
  s.feasible.reserve(raw.size());
  for (const std::vector<double>& r : raw) {
    scoring.append_objectives(r, s.objectives);
    s.log_fitness.push_back(scoring.log_fitness(r));
    s.feasible.push_back(scoring.feasible(r) ? 1 : 0);
  }
  return s;
}

std::vector<std::size_t> feasibly_optimal_set(const PopulationScores& scores) {
  return feasibly_optimal_set(scores.objectives, scores.dims, scores.feasible);
}

std::vector<double> relative_fitness(const std::vector<double>& log_fitness) {
  double top = kMinusInfinity;
  for (double f : log_fitness) top = std::max(top, f);
  std::vector<double> out(log_fitness.size(), 0.0);
  if (top == kMinusInfinity) return out;
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = std::exp(log_fitness[i] - top);
  return out;
}

namespace {

std::vector<double> niche_counts(const std::vector<std::uint64_t>& niche) {
  std::unordered_map<std::uint64_t, int> count;
  for (std::uint64_t k : niche) ++count[k];
  std::vector<double> out(niche.size());
  for (std::size_t i = 0; i < niche.size(); ++i) out[i] = count[niche[i]];
  return out;
}

}  // namespace

std::vector<double> shared_fitness(const std::vector<double>& fitness, const std::vector<std::uint64_t>& niche) {
  assert(fitness.size() == niche.size());
  const std::vector<double> count = niche_counts(niche);
  std::vector<double> out(fitness.size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = fitness[i] / count[i];
  return out;
}

std::vector<double> shared_log_fitness(const std::vector<double>& log_fitness, const std::vector<std::uint64_t>& niche) {
  assert(log_fitness.size() == niche.size());
  const std::vector<double> count = niche_counts(niche);
  std::vector<double> out(log_fitness.size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = log_fitness[i] - std::log(count[i]);
  return out;
}

std::size_t roulette(const std::vector<double>& weights, double u) {
  assert(!weights.empty() && u >= 0 && u < 1);
  double total = 0;
  for (double w : weights) {
    assert(w >= 0 && std::isfinite(w));
    total += w;
  }
  if (!(total > 0)) return std::min(weights.size() - 1, static_cast<std::size_t>(u * weights.size()));
  const double target = u * total;
  double sum = 0;
  std::size_t last = 0;  // the last index of positive weight: where rounding leaves target
  for (std::size_t i = 0; i < weights.size(); ++i) {
    if (weights[i] <= 0) continue;
    sum += weights[i];
    last = i;
    if (target < sum) return i;
  }
  return last;
}

std::vector<double> deletion_weights(const std::vector<double>& fitness, const std::vector<std::size_t>& optimal,
                                     std::size_t pop_size) {
  const std::size_t n = fitness.size();
  if (n <= pop_size) return {};
  // optimal designs weigh 0; the others are marked -1 until weighed
  std::vector<double> weights(n, -1.0);
  for (std::size_t o : optimal) {
    assert(o < n);
    weights[o] = 0;
  }
  double least = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    if (weights[i] < 0) least = std::min(least, fitness[i]);
  }
  if (least == std::numeric_limits<double>::infinity()) {
    // the set alone overfills the population (ties are common while every design scores the
    // same): its members then leave like any other, or the population would grow without bound
    for (std::size_t i = 0; i < n; ++i) weights[i] = -1.0;
    for (std::size_t i = 0; i < n; ++i) least = std::min(least, fitness[i]);
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (weights[i] == 0) continue;
    if (least == 0) {
      weights[i] = fitness[i] == 0 ? 1 : 0;
    } else {
      weights[i] = least / fitness[i];
    }
  }
  return weights;
}

}  // namespace d2k
