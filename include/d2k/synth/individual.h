// One design of the pm's population, with what its evaluation gave.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "d2k/model/configuration.h"

namespace d2k {

struct Individual {
  Configuration config;
  std::vector<double> raw;  // one value per pm metric, NaN when the evaluation failed
  std::uint64_t birth = 0;  // creation index
  bool failed = false;
  std::string reason;       // of a failed or incomplete evaluation
  double seconds = 0;       // wall clock of its evaluation (not kept in checkpoints)
};

}  // namespace d2k
