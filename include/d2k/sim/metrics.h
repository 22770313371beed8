// The evaluator's metrics, by Darwin2K-style class name. Every evaluation measures all of them;
// the pm picks some by name, and a state-dependent metric's samples are collapsed by its mode.
#pragma once

#include <array>
#include <cmath>
#include <limits>
#include <string>

namespace d2k {

enum class MetricId {
  PathCompletion,         // pathCompletionMetric
  PathError,              // pathErrorMetric
  OrientationError,       // orientationErrorMetric
  ActuatorSaturation,     // actuatorSaturationMetric
  ContinuousSaturation,   // continuousSaturationMetric
  Mass,                   // massMetric
  Energy,                 // energyMetric
  Power,                  // powerMetric
  Time,                   // timeMetric
  Collision,              // collisionMetric
  JointLimit,             // jointLimitMetric
  LinkDeflection,         // linkDeflectionMetric
  Dof,                    // dofMetric
  StartDistance,          // startDistanceMetric
  Count
};
constexpr int kNumMetrics = static_cast<int>(MetricId::Count);

// MIN, MAX, AVG, RMS and INTEGRAL of the tutorial; None for metrics measured once
enum class MetricMode { None, Min, Max, Avg, Rms, Integral };

struct MetricInfo {
  MetricId id;
  const char* name;     // class name written in pm p-files (#metric<N> name)
  const char* unit;     // of one sample, so of the value and of MIN, MAX, AVG and RMS
  const char* meaning;  // one sentence for docs and `d2k eval`
  bool per_step;        // state-dependent: sampled every step, collapsed by a mode
  MetricMode natural;   // the mode `d2k eval` reports first
  const char* integral_unit;  // of INTEGRAL, the unit x s (energyMetric: W -> J); "" when measured once
};

// the unit of the metric collapsed by mode: integral_unit for INTEGRAL, unit otherwise
const char* unit_of(const MetricInfo& info, MetricMode mode);

// every metric, in MetricId order
const std::array<MetricInfo, kNumMetrics>& metric_infos();
// the metric with this class name, or nullptr
const MetricInfo* find_metric(const std::string& name);
// "MIN", ... ; parse_mode accepts those words (any case) and returns false for others
const char* to_string(MetricMode m);
bool parse_mode(const std::string& word, MetricMode& out);

// running statistics of one metric's samples
struct MetricSamples {
  double min = std::numeric_limits<double>::infinity();
  double max = -std::numeric_limits<double>::infinity();
  double sum = 0;       // of samples
  double sum_sq = 0;    // of squared samples
  double integral = 0;  // of sample x dt
  double last = std::numeric_limits<double>::quiet_NaN();
  long count = 0;

  // (comparisons, not std::fmin and std::fmax: the same values, a NaN sample skipped too, but
  // inline rather than two library calls per metric and step)
  void add(double v, double dt) {
    if (v < min) min = v;
    if (v > max) max = v;
    sum += v;
    sum_sq += v * v;
    integral += v * dt;
    last = v;
    ++count;
  }
  // the collapsed value; None gives the last sample; NaN when there is none
  double collapse(MetricMode mode) const;
};

using MetricTable = std::array<MetricSamples, kNumMetrics>;

}  // namespace d2k
