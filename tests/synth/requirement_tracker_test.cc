#include "d2k/synth/requirement_tracker.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <map>

namespace d2k {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

MetricSpec metric(int priority, Comparison op, double thresh) {
  MetricSpec m;
  m.name = "m";
  m.min = 0;
  m.max = 100;
  m.scale = 0.1;
  m.priority = priority;
  m.op = op;
  m.thresh = thresh;
  return m;
}

// three groups: completion >= 1, then mass <= 10, then speed > 0
PmSettings three_groups() {
  PmSettings s;
  s.metrics = {metric(0, Comparison::Ge, 1), metric(4, Comparison::Le, 10), metric(9, Comparison::Gt, 0)};
  s.min_limit = 5;
  s.stage_limit = 7;
  s.max_individuals = 100;
  return s;
}

// feeds designs until the tracker stops (or limit), recording every non-trivial event
std::map<std::int64_t, TrackerEvent> run(RequirementTracker& t, const std::function<std::vector<double>(int)>& design,
                                         int limit = 1000) {
  std::map<std::int64_t, TrackerEvent> events;
  for (int i = 0; i < limit && !t.stopped(); ++i) {
    const TrackerEvent e = t.observe(i, design(i));
    if (e.advanced || e.stop) events[i] = e;
  }
  return events;
}

TEST(RequirementTracker, AdvancesThroughThreeGroupsAtTheRightEvaluations) {
  RequirementTracker t(three_groups());
  EXPECT_EQ(t.group(), 0);
  EXPECT_EQ(t.last_group(), 2);
  // the scripted designs: none feasible until 3; group 1's first feasible at 12; group 2's at 18
  auto design = [](int i) -> std::vector<double> {
    const double completion = i >= 3 ? 1 : 0.5;
    const double mass = i >= 12 ? 8 : 20;
    const double speed = i >= 18 ? 1 : 0;
    return {completion, mass, speed};
  };
  const auto events = run(t, design);
  ASSERT_EQ(events.size(), 3u);
  // group 0: first feasible at 3, minLimit = 5 more evaluations -> advance with evaluation 8
  ASSERT_TRUE(events.count(8));
  EXPECT_TRUE(events.at(8).advanced);
  EXPECT_TRUE(events.at(8).refill);
  EXPECT_EQ(events.at(8).group, 1);
  EXPECT_FALSE(events.at(8).stop);
  // group 1 begins at 9; first feasible at 12 -> advance with 17
  ASSERT_TRUE(events.count(17));
  EXPECT_TRUE(events.at(17).advanced);
  EXPECT_EQ(events.at(17).group, 2);
  // last group begins at 18, feasible at once; stageLimit = 7 more -> stop with 25
  ASSERT_TRUE(events.count(25));
  EXPECT_FALSE(events.at(25).advanced);
  EXPECT_EQ(events.at(25).stop, StopReason::GroupsDone);
  EXPECT_EQ(events.at(25).group, 2);
  EXPECT_EQ(t.group_start(), 18);
  EXPECT_EQ(t.first_feasible(), 18);
}

TEST(RequirementTracker, ClockOfANewGroupStartsAfterTheAdvance) {
  // every design meets every requirement: each group still waits minLimit after its own start
  PmSettings s = three_groups();
  s.fill_at_start_of_group = false;
  RequirementTracker t(s);
  const auto events = run(t, [](int) { return std::vector<double>{1, 5, 1}; });
  ASSERT_EQ(events.size(), 3u);
  EXPECT_TRUE(events.at(5).advanced);   // feasible at 0, +5
  EXPECT_FALSE(events.at(5).refill);
  EXPECT_TRUE(events.at(11).advanced);  // group 1 begins at 6, +5
  EXPECT_EQ(events.at(19).stop, StopReason::GroupsDone);  // group 2 begins at 12, +7
}

TEST(RequirementTracker, GivesUpAfterMaxIndividualsInOneGroup) {
  PmSettings s = three_groups();
  s.max_individuals = 10;
  RequirementTracker t(s);
  // group 0 met at 0 (advance at 5); group 1 never: 10 evaluations from 6 end with 15
  const auto events = run(t, [](int) { return std::vector<double>{1, 50, 1}; });
  ASSERT_EQ(events.size(), 2u);
  EXPECT_TRUE(events.at(5).advanced);
  EXPECT_EQ(events.at(15).stop, StopReason::GroupTimeout);
  EXPECT_EQ(events.at(15).group, 1);
}

TEST(RequirementTracker, StopAtMaxCountsEveryEvaluation) {
  PmSettings s = three_groups();
  s.max_individuals = 10;
  s.stop_at_max = true;
  RequirementTracker t(s);
  const auto events = run(t, [](int) { return std::vector<double>{1, 50, 1}; });
  ASSERT_EQ(events.size(), 2u);
  EXPECT_TRUE(events.at(5).advanced);
  EXPECT_EQ(events.at(9).stop, StopReason::MaxIndividuals);
}

TEST(RequirementTracker, DebugLimitStopsEvenWhileAdvancing) {
  PmSettings s = three_groups();
  s.debug_limit = 6;
  RequirementTracker t(s);
  const auto events = run(t, [](int) { return std::vector<double>{1, 5, 1}; });
  ASSERT_EQ(events.size(), 1u);
  EXPECT_TRUE(events.at(5).advanced);
  EXPECT_EQ(events.at(5).stop, StopReason::DebugLimit);
  EXPECT_TRUE(t.stopped());
}

TEST(RequirementTracker, StartsInReqStartGroupWithEveryEarlierRequirement) {
  PmSettings s = three_groups();
  s.req_start_group = 2;
  RequirementTracker t(s);
  EXPECT_EQ(t.group(), 2);
  // speed > 0 alone is not enough: completion and mass count too
  EXPECT_FALSE(t.scoring().feasible({0.5, 5, 1}));
  EXPECT_TRUE(t.scoring().feasible({1, 5, 1}));
  const auto events = run(t, [](int i) { return std::vector<double>{i >= 4 ? 1.0 : 0.5, 5, 1}; });
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events.at(11).stop, StopReason::GroupsDone);  // feasible at 4, +7
}

TEST(RequirementTracker, FailedDesignsAreNeverFeasible) {
  PmSettings s = three_groups();
  s.metrics = {metric(0, Comparison::Nop, 0)};
  s.max_individuals = 4;
  RequirementTracker t(s);
  const auto events = run(t, [](int) { return std::vector<double>{kNaN}; });
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events.at(3).stop, StopReason::GroupTimeout);
  EXPECT_FALSE(t.first_feasible());
}

TEST(RequirementTracker, WeightedSumOnlyCountsToMaxIndividuals) {
  PmSettings s = three_groups();
  s.selection_mode = SelectionMode::WeightedSum;
  s.max_individuals = 30;
  RequirementTracker t(s);
  EXPECT_EQ(t.last_group(), 0);
  const auto events = run(t, [](int) { return std::vector<double>{1, 5, 1}; });
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events.at(29).stop, StopReason::MaxIndividuals);
}

}  // namespace
}  // namespace d2k

namespace d2k {
namespace {

// a tracker rebuilt from state() at any evaluation goes on exactly as the original
TEST(RequirementTracker, ContinuesFromItsStateAsIfNeverStopped) {
  auto design = [](int i) -> std::vector<double> { return {i >= 3 ? 1.0 : 0.5, i >= 12 ? 8.0 : 20.0, i >= 18 ? 1.0 : 0.0}; };
  RequirementTracker whole(three_groups());
  std::vector<TrackerEvent> expected;
  for (int i = 0; !whole.stopped(); ++i) expected.push_back(whole.observe(i, design(i)));
  for (int cut : {0, 4, 9, 13, 20}) {
    SCOPED_TRACE(cut);
    RequirementTracker first(three_groups());
    for (int i = 0; i < cut; ++i) first.observe(i, design(i));
    RequirementTracker second(three_groups(), first.state());
    EXPECT_EQ(second.group(), first.group());
    for (int i = cut; i < static_cast<int>(expected.size()); ++i) {
      const TrackerEvent e = second.observe(i, design(i));
      EXPECT_EQ(e.group, expected[i].group) << i;
      EXPECT_EQ(e.advanced, expected[i].advanced) << i;
      EXPECT_EQ(e.stop, expected[i].stop) << i;
    }
    EXPECT_TRUE(second.stopped());
    EXPECT_EQ(second.first_feasible(), whole.first_feasible());
  }
}

}  // namespace
}  // namespace d2k
