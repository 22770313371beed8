// The outcome of evaluating one design on its task (tutorial: evaluateConfiguration).
#pragma once

#include <string>
#include <vector>

#include "d2k/sim/metrics.h"

namespace d2k {

struct Evaluation {
  enum class Status {
    Ok,      // simulated to the end, completed or not
    Failed,  // the design could not be simulated: the reason says why; every metric is NaN
  };
  Status status = Status::Ok;
  std::string reason;      // why it failed, or why the task stopped short (stuck, timeout); empty when completed
  MetricTable metrics;     // samples of every built-in metric
  std::vector<MetricSamples> plugin_metrics;  // of plugin_metrics(), in order; empty when failed
  bool completed = false;  // every path of every group was followed to its end
  double sim_time = 0;     // s, simulated
  long steps = 0;

  bool ok() const { return status == Status::Ok; }
  // the metric collapsed by mode (NaN when failed)
  double value(MetricId id, MetricMode mode) const;
  // the samples of a metric, built-in or a plugin's; nullptr for a plugin's when failed
  const MetricSamples* samples(MetricId id) const;
};

const char* to_string(Evaluation::Status s);

}  // namespace d2k
