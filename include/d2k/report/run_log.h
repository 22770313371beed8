// The evaluation log of a synthesis run (DIR/evaluations.csv, written by the pm): one row per
// evaluation, in evaluation order. Columns: index, birth, group, status, feasible_group,
// feasible_all, one per pm metric (name, or name.MODE), optionally modules (the design's module
// types), reason.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace d2k {

constexpr std::uintmax_t kMaxRunLogBytes = std::uintmax_t{1} << 30;  // larger logs are refused
constexpr std::size_t kMaxRunLogMetrics = 1000;                     // metric columns at most

struct RunLogRow {
  std::int64_t index = 0;            // evaluation number, from 0
  std::uint64_t birth = 0;           // creation index of the design
  int group = 0;                     // requirement group after this evaluation
  bool ok = false;                   // status `ok`; false for `failed`
  bool feasible = false;             // met the requirements of its group (feasible_group)
  bool feasible_all = false;         // met every requirement of every group
  std::vector<double> metrics;       // raw values in the pm's metric order; NaN when failed
  std::vector<std::string> modules;  // module types in configuration order (empty without the column)
  std::string reason;                // why a failed or incomplete evaluation stopped
};

struct RunLog {
  std::vector<std::string> metrics;  // metric column names, e.g. "actuatorSaturationMetric.MAX"
  bool has_modules = false;          // the log has the modules column
  std::vector<RunLogRow> rows;
};

// file names the text in messages
// @throws InputError "file:line:col: expected X, found Y" for a header that is not the pm's,
//   a row with another number of fields, or a field that is not of its column's kind
RunLog parse_run_log(const std::string& text, const std::string& file);
// @throws InputError as parse_run_log, or when the file cannot be read or is larger than
//   kMaxRunLogBytes
RunLog read_run_log(const std::string& path);

}  // namespace d2k
