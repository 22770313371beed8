// Where the README and the docs state the same measurement, they state the same numbers: the
// main job's time on two idle cores and its number of evaluations (README, tasks/README.md,
// docs/synthesis-quality.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <regex>

#include "d2k/io/input_error.h"

namespace d2k {
namespace {

// the numbers of the first match of re in the file, as doubles (commas in 4,220 dropped)
std::vector<double> numbers(const std::string& file, const std::string& re) {
  std::string text = read_text_file(std::string(D2K_SOURCE_DIR "/") + file);
  for (char& c : text) c = c == '\n' ? ' ' : c;
  std::smatch m;
  EXPECT_TRUE(std::regex_search(text, m, std::regex(re))) << file << " does not say " << re;
  std::vector<double> out;
  for (size_t i = 1; i < m.size(); ++i) {
    std::string s = m[i];
    s.erase(std::remove(s.begin(), s.end(), ','), s.end());
    out.push_back(std::stod(s));
  }
  return out;
}

TEST(DocsAgree, TheMainJobTakesTheSameTimeEverywhere) {
  const auto readme = numbers("README.md", R"(in ([0-9.]+) to ([0-9.]+) s on two idle cores)");
  const auto tasks = numbers("tasks/README.md", R"(: ([0-9.]+) s for seed [0-9]+ \([0-9,]+ evaluations\) to ([0-9.]+) s for seed [0-9]+ \([0-9,]+\) on two idle cores)");
  const auto quality = numbers("docs/synthesis-quality.md", R"(([0-9.]+) s \(seed [0-9]+\) to ([0-9.]+) s \(seed [0-9]+\) on two idle cores)");
  ASSERT_EQ(readme.size(), 2u);
  ASSERT_EQ(tasks.size(), 2u);
  ASSERT_EQ(quality.size(), 2u);
  EXPECT_EQ(tasks, quality);
  // the README rounds to whole seconds
  EXPECT_EQ(readme[0], std::round(tasks[0]));
  EXPECT_EQ(readme[1], std::round(tasks[1]));

  const auto task_evals = numbers("tasks/README.md", R"(after ([0-9,]+) to ([0-9,]+) evaluations)");
  const auto quality_evals = numbers("docs/synthesis-quality.md", R"(runs of ([0-9,]+) to ([0-9,]+) evaluations)");
  EXPECT_EQ(task_evals, quality_evals);
  const auto budget = numbers("README.md", R"(at most ([0-9,]+)\s+evaluations)");
  ASSERT_EQ(budget.size(), 1u);
  ASSERT_EQ(task_evals.size(), 2u);
  EXPECT_LE(task_evals[1], budget[0]);
}

}  // namespace
}  // namespace d2k
