#include "d2k/synth/requirement_tracker.h"

#include <algorithm>
#include <cassert>

namespace d2k {

namespace {

int last_group_of(const PmSettings& s) {
  const std::vector<int> groups = requirement_groups(s.metrics, s.selection_mode);
  assert(!groups.empty());
  return *std::max_element(groups.begin(), groups.end());
}

int start_group_of(const PmSettings& s) { return s.selection_mode == SelectionMode::Req ? s.req_start_group : 0; }

}  // namespace

RequirementTracker::RequirementTracker(const PmSettings& settings)
    : settings_(settings),
      last_group_(last_group_of(settings)),
      scoring_(settings.metrics, settings.selection_mode, start_group_of(settings)) {}

RequirementTracker::RequirementTracker(const PmSettings& settings, const TrackerState& state)
    : settings_(settings),
      last_group_(last_group_of(settings)),
      scoring_(settings.metrics, settings.selection_mode, state.group),
      next_index_(state.next_index),
      group_start_(state.group_start),
      first_feasible_(state.first_feasible),
      stopped_(state.stopped) {}

TrackerEvent RequirementTracker::observe(std::int64_t index, const std::vector<double>& raw) {
  assert(!stopped_ && index == next_index_);
  next_index_ = index + 1;
  if (!first_feasible_ && scoring_.feasible(raw)) first_feasible_ = index;

  TrackerEvent e;
  const bool req = settings_.selection_mode == SelectionMode::Req;
  if (req && first_feasible_) {
    const std::int64_t after = index - *first_feasible_;  // evaluations since the first feasible one
    if (group() == last_group_) {
      if (after >= settings_.stage_limit) e.stop = StopReason::GroupsDone;
    } else if (after >= settings_.min_limit) {
      scoring_ = GroupScoring(settings_.metrics, settings_.selection_mode, group() + 1);
      group_start_ = index + 1;
      first_feasible_.reset();
      e.advanced = true;
      e.refill = settings_.fill_at_start_of_group;
    }
  }
  const std::int64_t total = index + 1;
  if (!e.stop && !e.advanced && req && !settings_.stop_at_max &&
      index - group_start_ + 1 >= settings_.max_individuals) {
    e.stop = StopReason::GroupTimeout;
  }
  if (!e.stop && (!req || settings_.stop_at_max) && total >= settings_.max_individuals) {
    e.stop = StopReason::MaxIndividuals;
  }
  if (!e.stop && settings_.debug_limit > 0 && total >= settings_.debug_limit) e.stop = StopReason::DebugLimit;
  e.group = group();
  stopped_ = e.stop.has_value();
  return e;
}

}  // namespace d2k
