#include "d2k/sim/evaluation_json.h"

namespace d2k {
namespace {
constexpr MetricMode kModes[] = {MetricMode::Min, MetricMode::Max, MetricMode::Avg, MetricMode::Rms,
                                 MetricMode::Integral};
}  // namespace

nlohmann::json metrics_json(const Evaluation& e) {
  nlohmann::json out = nlohmann::json::object();
  for (const MetricInfo& info : metric_registry().items()) {
    static const MetricSamples none;
    const MetricSamples& s = e.samples(info.id) ? *e.samples(info.id) : none;
    nlohmann::json m = {{"unit", info.unit}};
    if (info.per_step) {
      // each mode its own unit: MIN..RMS are in the samples' unit, INTEGRAL in unit x s
      for (MetricMode mode : kModes) m["units"][to_string(mode)] = unit_of(info, mode);
    }
    if (!e.ok()) {
      m["value"] = nullptr;
    } else if (info.per_step) {
      for (MetricMode mode : kModes) m[to_string(mode)] = s.collapse(mode);
    } else {
      m["value"] = s.collapse(MetricMode::None);
    }
    out[info.name] = m;
  }
  return out;
}

nlohmann::json evaluation_json(const Evaluation& e) {
  return {{"status", to_string(e.status)}, {"reason", e.reason}, {"completed", e.completed},
          {"sim_time", e.sim_time},        {"steps", e.steps},   {"metrics", metrics_json(e)}};
}

}  // namespace d2k
