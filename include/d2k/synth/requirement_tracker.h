// The run's clock (tutorial 5.2, pm: minLimit, stageLimit, maxIndividuals, stopAtMax, debugLimit,
// reqStartGroup, fillAtStartOfGroup): when Requirement Prioritization advances to the next
// requirement group and when the run stops. The state machine is in docs/selection.md.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "d2k/synth/pm_settings.h"
#include "d2k/synth/selection.h"

namespace d2k {

enum class StopReason {
  GroupsDone,      // req: stageLimit evaluations after the first design feasible for the last group
  GroupTimeout,    // req without stopAtMax: maxIndividuals evaluations in the current group
  MaxIndividuals,  // weightedSum, or stopAtMax: maxIndividuals evaluations in all
  DebugLimit,      // debugLimit evaluations in all (when debugLimit > 0)
};

// what one evaluation changed; advanced and stop may both be set
struct TrackerEvent {
  bool advanced = false;           // the run moved to the next group with this evaluation
  bool refill = false;             // advanced with fillAtStartOfGroup: the caller refills the population
  int group = 0;                   // the group in force for the next evaluation
  std::optional<StopReason> stop;  // the run ends with this evaluation
};

// where the clock stands, for a checkpoint
struct TrackerState {
  int group = 0;                                // requirement group in force
  std::int64_t next_index = 0;                  // index of the next evaluation
  std::int64_t group_start = 0;                 // index of the group's first evaluation
  std::optional<std::int64_t> first_feasible;   // of the first design feasible for the group
  bool stopped = false;
};

class RequirementTracker {
 public:
  // starts in group reqStartGroup (req mode; weightedSum has the one group 0)
  explicit RequirementTracker(const PmSettings& settings);
  // continues from a saved state
  // @pre state.group is one of the settings' groups, state came from state() under these settings
  RequirementTracker(const PmSettings& settings, const TrackerState& state);

  // counts one finished evaluation. index: 0 for the run's first evaluation (initial population
  // included), then consecutive; raw holds one value per metric (NaN for a failed one).
  // @pre not stopped, index consecutive
  TrackerEvent observe(std::int64_t index, const std::vector<double>& raw);

  int group() const { return scoring_.group(); }
  int last_group() const { return last_group_; }
  // how the current group scores designs
  const GroupScoring& scoring() const { return scoring_; }
  // index of the current group's first evaluation
  std::int64_t group_start() const { return group_start_; }
  // index of the first design feasible for the current group evaluated since it began
  std::optional<std::int64_t> first_feasible() const { return first_feasible_; }
  bool stopped() const { return stopped_; }
  TrackerState state() const { return {group(), next_index_, group_start_, first_feasible_, stopped_}; }

 private:
  PmSettings settings_;
  int last_group_ = 0;
  GroupScoring scoring_;
  std::int64_t next_index_ = 0;
  std::int64_t group_start_ = 0;
  std::optional<std::int64_t> first_feasible_;
  bool stopped_ = false;
};

}  // namespace d2k
