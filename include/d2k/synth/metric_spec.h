// One metric of the population manager (tutorial 5.2, pm, the #metric<N> variables): how its
// raw values become standardized and adjusted fitness, and when a value meets its requirement.
#pragma once

#include <string>
#include <vector>

#include "d2k/io/pfile.h"
#include "d2k/sim/metrics.h"

namespace d2k {

// how the pm turns metric values into selection (pm `selectionMode`); cdf and mdf are refused
enum class SelectionMode {
  WeightedSum,  // fitness = sum of the metrics' adjusted fitness
  Req,          // Requirement Prioritization: product over the active groups' metrics
};

// the feasibility test of a metric (#metric<N> `op`); Nop: no threshold
enum class Comparison { Eq, Ne, Lt, Le, Ge, Gt, Nop };

// largest |scale * s| a metric may reach over [min, max]: sums over the metrics stay finite
constexpr double kMaxFitnessExponent = 1e300;

struct MetricSpec {
  std::string name;                // class name of the metric (`name`)
  MetricMode mode = MetricMode::None;  // `mode`; None when not given
  double min = 0;                  // raw units, lower clip bound of the raw value (`min`)
  double max = 0;                  // raw units, upper clip bound (`max`)
  double scale = 0;                // 1/raw units, a = exp(scale * s); ln 2 / afdi when afdi is given
  int priority = 0;                // requirement priority; smaller numbers form earlier groups
  Comparison op = Comparison::Nop; // feasibility test `raw op thresh`
  double thresh = 0;               // raw units, acceptance threshold (unused when op is Nop)
};

// standardized fitness s: the raw value clipped to [min, max]; NaN (a failed evaluation) stays NaN
double standardized_fitness(const MetricSpec& m, double raw);

// adjusted fitness a = exp(scale * s); 0 for NaN, worse than any value a real design can get
double adjusted_fitness(const MetricSpec& m, double raw);

// ln a = scale * s, the form selection works in (products become sums and never overflow);
// -infinity for NaN
double log_adjusted_fitness(const MetricSpec& m, double raw);

// true when the unclipped raw value passes `raw op thresh`; Nop passes any number; NaN fails
// every test, Nop included
bool satisfies(const MetricSpec& m, double raw);

// the metric's column in evaluations.csv and summary.json: name, or name.MODE
std::string metric_column(const MetricSpec& m);

// "==", "<=", ..., "NOP"
const char* to_string(Comparison op);

// how far raw is inside its requirement, in raw units: positive (or 0 at the threshold) when
// met, negative when missed by that much; NaN for NOP
double requirement_margin(const MetricSpec& m, double raw);

// the requirement group of each metric: in req mode the distinct priority numbers ranked from
// the smallest (group 0); in weightedSum mode every metric is in group 0
std::vector<int> requirement_groups(const std::vector<MetricSpec>& metrics, SelectionMode mode);

// reads the metric in context ctx (`metric3`); priority is required when mode is Req
// @throws InputError for a missing name/min/max, neither or both of afdi and scale, afdi 0,
//   max < min, |scale| * max(|min|, |max|) over kMaxFitnessExponent, an unknown op, a missing
//   thresh when op is not NOP, or a missing priority in req mode
MetricSpec read_metric_spec(const PFile& p, const std::string& ctx, SelectionMode mode);

}  // namespace d2k
