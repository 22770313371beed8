// d2k eval's results: exit status 1 with the reason for a task left unfinished, and each
// metric mode in its own unit.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support/test_support.h"

namespace {

using d2k::test::CommandResult;
using d2k::test::d2k_command;

const std::string src = D2K_SOURCE_DIR;

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(EvalResults, EvalOfATaskNeverCompletedExitsOneWithTheReason) {
  CommandResult r = d2k_command("eval " + src + "/tasks/payload_lift/eval.p " + src + "/tasks/payload_lift/robot_weak.l");
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_TRUE(has(r.out, "completed: no")) << r.out;
  EXPECT_TRUE(has(r.out, "d2k eval: the task was not completed: simTimeout reached\n")) << r.out;
  r = d2k_command("eval " + src + "/tasks/payload_lift/eval.p " + src + "/tasks/payload_lift/robot.l");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_FALSE(has(r.out, "not completed")) << r.out;
}

TEST(EvalResults, EachMetricModeHasItsOwnUnit) {
  CommandResult r = d2k_command("eval " + src + "/tasks/arm_path/eval.p " + src + "/tasks/arm_path/robot.l --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  const nlohmann::json& energy = j["metrics"]["energyMetric"];
  EXPECT_EQ(energy["unit"], "W");
  for (const char* mode : {"MIN", "MAX", "AVG", "RMS"}) EXPECT_EQ(energy["units"][mode], "W") << mode;
  EXPECT_EQ(energy["units"]["INTEGRAL"], "J");
  EXPECT_EQ(j["metrics"]["powerMetric"]["units"]["INTEGRAL"], "J");
  EXPECT_EQ(j["metrics"]["pathErrorMetric"]["units"]["INTEGRAL"], "m s");
  EXPECT_EQ(j["metrics"]["actuatorSaturationMetric"]["units"]["INTEGRAL"], "s");
  EXPECT_FALSE(j["metrics"]["massMetric"].contains("units"));
  // the units agree with the numbers: the energy (J) is the mean power (W) times the time (s)
  const double joules = energy["INTEGRAL"], watts = energy["AVG"], seconds = j["sim_time"];
  EXPECT_GT(joules, 0);
  EXPECT_NEAR(joules, watts * seconds, 0.02 * joules);
  // the text table puts INTEGRAL's unit after its value
  r = d2k_command("eval " + src + "/tasks/arm_path/eval.p " + src + "/tasks/arm_path/robot.l");
  ASSERT_EQ(r.status, 0) << r.out;
  const size_t row = r.out.find("energyMetric");
  ASSERT_NE(row, std::string::npos);
  const std::string line = r.out.substr(row, r.out.find('\n', row) - row);
  EXPECT_EQ(line.substr(0, 33), "energyMetric                 W   ") << line;
  EXPECT_EQ(line.substr(line.size() - 2), " J") << line;
}

}  // namespace
