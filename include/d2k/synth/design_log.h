// Every design a synthesis run evaluated, in evaluation order (RUN/designs.l, a population file
// appended after every batch): entry N is row N of evaluations.csv, so any evaluated design
// comes back by its index, as `RUN#N` wherever a configuration file is read.
#pragma once

#include <cstdint>
#include <string>

#include "d2k/model/configuration.h"
#include "d2k/synth/individual.h"

namespace d2k {

inline constexpr char kDesignLogName[] = "designs.l";

// the entry of evaluation `index`: a comment line naming the index and the birth, then the
// population entry (its metrics unless one of them is NaN)
std::string design_log_entry(std::int64_t index, const Individual& ind);

// the first n entries of a design log's text (a resume cuts the batch in flight off)
// @throws InputError naming file when it holds fewer
std::string design_log_prefix(const std::string& text, std::int64_t n, const std::string& file);

// the configuration of evaluation `index` of the run in run_dir
// @throws InputError when run_dir has no designs.l or it holds no such entry
Configuration read_logged_design(const std::string& run_dir, std::int64_t index);

// `RUN#N` (a run folder and an evaluation index) as read_logged_design gives it; any other
// name as a configuration file (a file named like that wins)
// @throws InputError as read_logged_design or read_configuration
Configuration read_design(const std::string& spec);

}  // namespace d2k
