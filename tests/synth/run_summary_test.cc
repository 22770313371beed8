// The end of a run said plainly: the verdict names what fails and by how much, the table
// carries metric names, units, requirements and margins, summary.json the same facts.
#include "d2k/synth/run_summary.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>

namespace d2k {
namespace {

MetricSpec metric(const std::string& name, MetricMode mode, int priority, Comparison op, double thresh) {
  MetricSpec m;
  m.name = name;
  m.mode = mode;
  m.min = 0;
  m.max = 10;
  m.scale = -1;
  m.priority = priority;
  m.op = op;
  m.thresh = thresh;
  return m;
}

Individual member(std::uint64_t birth, std::vector<double> raw) {
  Individual i;
  i.birth = birth;
  i.raw = std::move(raw);
  return i;
}

// completion >= 1 (group 0), saturation MAX <= 1 (group 1), mass NOP (group 2)
SynthSummary two_designs(double saturation_a, double saturation_b) {
  SynthSummary s;
  s.metrics = {metric("pathCompletionMetric", MetricMode::None, 0, Comparison::Ge, 1),
               metric("actuatorSaturationMetric", MetricMode::Max, 1, Comparison::Le, 1),
               metric("massMetric", MetricMode::None, 2, Comparison::Nop, 0)};
  s.metrics[0].scale = 1;
  s.population = {member(12, {1, saturation_a, 24.125}), member(40, {1, saturation_b, 30}), member(41, {0.5, 0.2, 9})};
  s.optimal = {0, 1};
  s.evaluations = 1200;
  s.group = 1;
  s.last_group = 2;
  for (std::size_t i : s.optimal) {
    ExportedDesign d;
    d.member = i;
    d.file = "optimal/design" + std::to_string(s.population[i].birth) + ".l";
    d.mjcf = "optimal/design" + std::to_string(s.population[i].birth) + ".xml";
    d.feasible = s.population[i].raw[1] <= 1;
    d.evaluation.metrics[static_cast<int>(MetricId::Mass)].add(s.population[i].raw[2], 0);
    s.feasible = s.feasible || d.feasible;
    s.designs.push_back(d);
  }
  return s;
}

TEST(RunSummary, AFeasibleRunNamesItsLightestDesign) {
  SynthSummary s = two_designs(0.9, 0.8);
  s.first_feasible = 412;
  EXPECT_EQ(run_verdict(s), "feasible: 2 designs meet every requirement (the first at evaluation 412); lightest "
                            "optimal/design12.l, 24.1 kg");
}

TEST(RunSummary, AnInfeasibleRunNamesTheFailingRequirementAndAMargin) {
  const SynthSummary s = two_designs(1.34, 1.5);
  EXPECT_EQ(run_verdict(s), "not feasible: the best design (design12) fails actuatorSaturationMetric MAX 1.34, "
                            "required <= 1 (group 1); try --budget 2400 or another --seed");
  const std::string table = optimal_table(s);
  EXPECT_NE(table.find("actuatorSaturationMetric.MAX (-)"), std::string::npos) << table;
  EXPECT_NE(table.find("massMetric (kg)"), std::string::npos) << table;
  EXPECT_NE(table.find("<= 1"), std::string::npos) << table;
  EXPECT_NE(table.find("1.34 (-0.34)"), std::string::npos) << table;
  EXPECT_NE(table.find("1 (+0)"), std::string::npos) << table;
  EXPECT_NE(table.find("optimal/design40.l, optimal/design40.xml"), std::string::npos) << table;
}

TEST(RunSummary, JsonCarriesTheVerdictAndEveryDesign) {
  SynthSummary s = two_designs(0.5, 1.2);
  s.first_feasible = 7;
  s.groups.resize(2);
  s.groups[1].made = 30;
  s.groups[1].filtered["dofFilter"] = 4;
  const nlohmann::json j = nlohmann::json::parse(summary_json(s));
  EXPECT_TRUE(j["feasible"]);
  EXPECT_EQ(j["evaluations"], 1200);
  EXPECT_EQ(j["first_feasible_evaluation"], 7);
  EXPECT_EQ(j["requirement_group"], 1);
  ASSERT_EQ(j["designs"].size(), 2u);
  EXPECT_EQ(j["designs"][0]["file"], "optimal/design12.l");
  EXPECT_TRUE(j["designs"][0]["feasible"]);
  EXPECT_FALSE(j["designs"][1]["feasible"]);
  EXPECT_DOUBLE_EQ(j["designs"][1]["values"]["actuatorSaturationMetric.MAX"].get<double>(), 1.2);
  EXPECT_DOUBLE_EQ(j["designs"][0]["metrics"]["massMetric"]["value"].get<double>(), 24.125);
  EXPECT_EQ(j["designs"][0]["metrics"]["massMetric"]["unit"], "kg");
  EXPECT_EQ(j["requirements"][1]["op"], "<=");
  EXPECT_EQ(j["requirements"][2]["thresh"], nullptr);
  EXPECT_EQ(j["groups"][1]["filtered"]["dofFilter"], 4);
  s.first_feasible.reset();
  EXPECT_EQ(nlohmann::json::parse(summary_json(s))["first_feasible_evaluation"], nullptr);
}

TEST(RunSummary, JsonCarriesTheRunsMetadata) {
  SynthSummary s = two_designs(0.5, 1.2);
  s.threads = 3;
  s.seed = 18;
  s.pm_hash = 0xabc;
  s.date = utc_timestamp(std::chrono::system_clock::from_time_t(1798308131));
  const nlohmann::json j = nlohmann::json::parse(summary_json(s));
  EXPECT_EQ(j["threads"], 3);
  EXPECT_EQ(j["seed"], 18);
  EXPECT_EQ(j["d2k_version"], D2K_VERSION);
  EXPECT_EQ(j["pm_hash"], "0000000000000abc");
  EXPECT_EQ(j["date"], "2026-12-26T18:02:11Z");
}

// the verdict's design in summary.json: the lightest feasible one, or the closest with what it
// misses and by how much
TEST(RunSummary, JsonNamesTheVerdictsDesignAndItsShortfalls) {
  nlohmann::json j = nlohmann::json::parse(summary_json(two_designs(0.9, 0.8)));
  EXPECT_EQ(j["best"]["file"], "optimal/design12.l");
  EXPECT_TRUE(j["best"]["feasible"]);
  EXPECT_TRUE(j["best"]["misses"].empty());

  j = nlohmann::json::parse(summary_json(two_designs(1.34, 1.5)));
  EXPECT_EQ(j["best"]["birth"], 12);
  EXPECT_FALSE(j["best"]["feasible"]);
  ASSERT_EQ(j["best"]["misses"].size(), 1u);
  const nlohmann::json& miss = j["best"]["misses"][0];
  EXPECT_EQ(miss["column"], "actuatorSaturationMetric.MAX");
  EXPECT_DOUBLE_EQ(miss["value"].get<double>(), 1.34);
  EXPECT_EQ(miss["op"], "<=");
  EXPECT_EQ(miss["group"], 1);
  EXPECT_NEAR(miss["margin"].get<double>(), -0.34, 1e-12);
}

}  // namespace
}  // namespace d2k
