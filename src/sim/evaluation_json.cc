#include "d2k/sim/evaluation_json.h"

namespace d2k {

nlohmann::json metrics_json(const Evaluation& e) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& info : metric_infos()) {
    const MetricSamples& s = e.metrics[static_cast<int>(info.id)];
    nlohmann::json m = {{"unit", info.unit}};
    if (!e.ok()) {
      m["value"] = nullptr;
    } else if (info.per_step) {
      for (MetricMode mode : {MetricMode::Min, MetricMode::Max, MetricMode::Avg, MetricMode::Rms, MetricMode::Integral})
        m[to_string(mode)] = s.collapse(mode);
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
