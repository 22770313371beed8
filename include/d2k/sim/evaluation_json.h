// An evaluation's metrics as JSON, the shape `d2k eval --json` prints and OUT/summary.json
// repeats: {"<metric>": {"unit": ..., "value": v}} for metrics measured once, and MIN, MAX,
// AVG, RMS, INTEGRAL for those sampled every step; null values when the evaluation failed.
#pragma once

#include <nlohmann/json.hpp>

#include "d2k/sim/evaluation.h"

namespace d2k {

nlohmann::json metrics_json(const Evaluation& e);

// status, reason, completed, sim_time, steps and metrics
nlohmann::json evaluation_json(const Evaluation& e);

}  // namespace d2k
