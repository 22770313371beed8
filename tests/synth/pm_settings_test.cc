#include "d2k/synth/pm_settings.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "support/test_support.h"

namespace d2k {
namespace {

std::string data(const std::string& name) { return std::string(D2K_SOURCE_DIR) + "/tests/data/synth_pm/" + name; }

using test::error_of;

// the required variables, for tests that add a few more to the global context
const std::string kRequired =
    "int readPopulation = 0; int numTaskParams = 0; char evalType[] = \"e\"; char evalParamFile[] = \"e.p\";\n"
    "char componentDBFilename[] = \"c.db\"; char moduleDBFilename[] = \"m.db\"; char kernelFilename[] = \"k.l\";\n"
    "int numMetrics = 1;\n";
const std::string kMetric0 = "#metric0\nchar name[] = \"massMetric\"; double min = 0; double max = 1; double afdi = 0.1;\n";

TEST(PmSettings, AMinimalFileGivesTheTutorialDefaults) {
  const PFile p = PFile::read(data("minimal.p"));
  const PmSettings s = read_pm_settings(p);
  EXPECT_TRUE(p.unused_warnings().empty());
  // general setup
  EXPECT_FALSE(s.read_population);
  EXPECT_EQ(s.pop_filename, "");
  EXPECT_TRUE(s.read_fitness);
  EXPECT_FALSE(s.reevaluate_population);
  EXPECT_FALSE(s.save_and_quit_after_creation);
  EXPECT_TRUE(s.save_after_decimation);
  EXPECT_EQ(s.creation_timeout, 10000);  // 10 * initPopSize
  EXPECT_EQ(s.debug_limit, -1);
  EXPECT_EQ(s.min_limit, 2000);  // max(2000, 20 * popSize)
  EXPECT_TRUE(s.fill_at_start_of_group);
  EXPECT_TRUE(s.prevent_duplicates);
  EXPECT_EQ(s.pop_size, 100);
  EXPECT_EQ(s.init_pop_size, 1000);
  EXPECT_EQ(s.max_individuals, 60000);
  EXPECT_EQ(s.stage_limit, 20000);
  EXPECT_FALSE(s.stop_at_max);
  EXPECT_EQ(s.num_task_params, 0);
  EXPECT_EQ(s.eval_type, "pathEvaluator");
  // relative names are resolved against the p-file's folder, absolute ones kept
  EXPECT_EQ(s.eval_param_file, data("eval.p"));
  EXPECT_EQ(s.component_db_filename, "/opt/d2k/components/d2k.db");
  EXPECT_EQ(s.module_db_filename, data("modules/moduleDB"));
  EXPECT_EQ(s.kernel_filename, data("kernel.l"));
  // logging
  EXPECT_TRUE(s.log_population);
  EXPECT_FALSE(s.log_all_optimal_sets);
  EXPECT_EQ(s.optimal_log_interval, 100);
  EXPECT_EQ(s.log_interval, -1);
  // parent selection: Darwin2K's roulette unless parentSelection says otherwise
  EXPECT_EQ(s.parent_selection, ParentSelection::Roulette);
  EXPECT_EQ(s.tournament_size, 2);
  EXPECT_FALSE(s.share_topologies);
  // genetic operators
  const OperatorSettings& o = s.operators;
  EXPECT_TRUE(o.subgraph_fixing);
  EXPECT_FALSE(o.adaptive_mutation);
  EXPECT_EQ(o.adaptive_mutation_time_constant, 5);
  EXPECT_FALSE(o.reuse_embryos);
  EXPECT_EQ(o.cp_xover_rate, 0.1);
  EXPECT_EQ(o.xover_rate, 0.7);
  EXPECT_EQ(o.param_xover_rate, 0.15);
  EXPECT_NEAR(o.duplication_rate(), 0.05, 1e-15);
  EXPECT_EQ(o.param_mutation_rate, 0.02);
  EXPECT_EQ(o.att_mutation_rate, 0.01);
  EXPECT_EQ(o.replacement_rate, 0.01);
  EXPECT_EQ(o.insertion_rate, 0.01);
  EXPECT_EQ(o.deletion_rate, 0.01);
  EXPECT_EQ(o.permutation_rate, 0.01);
  // metrics and selection
  EXPECT_EQ(s.selection_mode, SelectionMode::Req);
  EXPECT_EQ(s.req_start_group, 0);
  ASSERT_EQ(s.metrics.size(), 1u);
  const MetricSpec& m = s.metrics[0];
  EXPECT_EQ(m.name, "pathCompletionMetric");
  EXPECT_EQ(m.mode, MetricMode::None);
  EXPECT_EQ(m.min, 0);
  EXPECT_EQ(m.max, 1);
  EXPECT_DOUBLE_EQ(m.scale, std::log(2.0) / 0.1);
  EXPECT_EQ(m.priority, 0);
  EXPECT_EQ(m.op, Comparison::Nop);
  EXPECT_EQ(m.thresh, 0);
  EXPECT_TRUE(s.filters.empty());
}

TEST(PmSettings, DerivedDefaultsFollowTheSizes) {
  const PmSettings s =
      read_pm_settings(PFile::parse(kRequired + "int popSize = 500; int initPopSize = 600;\n" + kMetric0 +
                                        "int priority = 0;\n",
                                    "pm.p"));
  EXPECT_EQ(s.min_limit, 10000);        // 20 * popSize beats 2000
  EXPECT_EQ(s.creation_timeout, 6000);  // 10 * initPopSize
  // a p-file named without a folder leaves relative names as they are
  EXPECT_EQ(s.eval_param_file, "e.p");
  EXPECT_EQ(s.kernel_filename, "k.l");
}

TEST(PmSettings, AFullFileSetsEveryVariable) {
  const PFile p = PFile::read(data("full.p"));
  const PmSettings s = read_pm_settings(p);
  EXPECT_TRUE(s.read_population);
  EXPECT_EQ(s.pop_filename, data("runs/init.l"));
  EXPECT_FALSE(s.read_fitness);
  EXPECT_TRUE(s.reevaluate_population);
  EXPECT_TRUE(s.save_and_quit_after_creation);
  EXPECT_FALSE(s.save_after_decimation);
  EXPECT_EQ(s.creation_timeout, 5000);
  EXPECT_EQ(s.debug_limit, 300);
  EXPECT_EQ(s.min_limit, 1500);
  EXPECT_FALSE(s.fill_at_start_of_group);
  EXPECT_FALSE(s.prevent_duplicates);
  EXPECT_EQ(s.pop_size, 50);
  EXPECT_EQ(s.init_pop_size, 400);
  EXPECT_EQ(s.max_individuals, 9000);
  EXPECT_EQ(s.stage_limit, 700);
  EXPECT_TRUE(s.stop_at_max);
  EXPECT_EQ(s.num_task_params, 3);
  EXPECT_EQ(s.eval_type, "walkerEvaluator");
  EXPECT_EQ(s.eval_param_file, data("walker/eval.p"));
  EXPECT_EQ(s.component_db_filename, data("../components/walkerDB"));
  EXPECT_EQ(s.module_db_filename, "/data/walker/moduleDB");
  EXPECT_EQ(s.kernel_filename, data("walker/embryo.l"));
  EXPECT_FALSE(s.log_population);
  EXPECT_TRUE(s.log_all_optimal_sets);
  EXPECT_EQ(s.optimal_log_interval, 250);
  EXPECT_EQ(s.log_interval, 1000);
  const OperatorSettings& o = s.operators;
  EXPECT_FALSE(o.subgraph_fixing);
  EXPECT_TRUE(o.adaptive_mutation);
  EXPECT_EQ(o.adaptive_mutation_time_constant, 2.5);
  EXPECT_TRUE(o.reuse_embryos);
  EXPECT_EQ(o.cp_xover_rate, 0.2);
  EXPECT_EQ(o.xover_rate, 0.5);
  EXPECT_EQ(o.param_xover_rate, 0.3);
  EXPECT_NEAR(o.duplication_rate(), 0, 1e-15);  // the three sum to 1 within rounding
  EXPECT_EQ(o.param_mutation_rate, 0.05);
  EXPECT_EQ(o.att_mutation_rate, 0.03);
  EXPECT_EQ(o.replacement_rate, 0.04);
  EXPECT_EQ(o.insertion_rate, 0.06);
  EXPECT_EQ(o.deletion_rate, 0.07);
  EXPECT_EQ(o.permutation_rate, 0.08);
  EXPECT_EQ(s.selection_mode, SelectionMode::Req);
  EXPECT_EQ(s.req_start_group, 1);

  ASSERT_EQ(s.metrics.size(), 3u);
  EXPECT_EQ(s.metrics[0].op, Comparison::Ge);
  EXPECT_EQ(s.metrics[0].thresh, 1);
  EXPECT_EQ(s.metrics[0].priority, 5);
  EXPECT_EQ(s.metrics[1].name, "powerMetric");
  EXPECT_EQ(s.metrics[1].mode, MetricMode::Rms);
  EXPECT_DOUBLE_EQ(s.metrics[1].scale, -std::log(2.0) / 25);  // negative afdi: smaller is better
  EXPECT_EQ(s.metrics[1].op, Comparison::Lt);
  EXPECT_EQ(s.metrics[1].thresh, 200);
  EXPECT_EQ(s.metrics[1].priority, 7);
  EXPECT_EQ(s.metrics[2].mode, MetricMode::Integral);
  EXPECT_EQ(s.metrics[2].scale, -0.05);
  EXPECT_EQ(s.metrics[2].op, Comparison::Nop);
  // priorities 5, 7, 5 form groups 0, 1, 0
  EXPECT_EQ(requirement_groups(s.metrics, s.selection_mode), (std::vector<int>{0, 1, 0}));

  ASSERT_EQ(s.filters.size(), 2u);
  EXPECT_EQ(s.filters[0].context, "filter0");
  EXPECT_EQ(s.filters[0].class_name, "dofFilter");
  EXPECT_TRUE(s.filters[0].enabled);
  EXPECT_EQ(s.filters[0].verbose_level, 1);
  EXPECT_EQ(s.filters[1].class_name, "endPointFilter");
  EXPECT_FALSE(s.filters[1].enabled);
  EXPECT_EQ(s.filters[1].verbose_level, 3);
  // the filters' own variables are left to the filters
  const std::string f = data("full.p");
  EXPECT_EQ(p.unused_warnings(),
            (std::vector<std::string>{f + ":84:5: warning: variable `min` in #filter0 was never read (misspelt?)",
                                      f + ":85:5: warning: variable `max` in #filter0 was never read (misspelt?)",
                                      f + ":91:5: warning: variable `min` in #filter1 was never read (misspelt?)",
                                      f + ":92:5: warning: variable `max` in #filter1 was never read (misspelt?)"}));
}

TEST(PmSettings, AcceptsTheCorrectSpellingOfPermutationRate) {
  const PmSettings s = read_pm_settings(
      PFile::parse(kRequired + "double permutationRate = 0.3;\n" + kMetric0 + "int priority = 0;\n", "pm.p"));
  EXPECT_EQ(s.operators.permutation_rate, 0.3);
}

TEST(PmSettings, WeightedSumNeedsNoPriorities) {
  const PmSettings s = read_pm_settings(PFile::parse(
      kRequired + "enum selectionMode = weightedSum;\n" + kMetric0 + "char op[] = \"<=\"; double thresh = 0.5;\n",
      "pm.p"));
  EXPECT_EQ(s.selection_mode, SelectionMode::WeightedSum);
  EXPECT_EQ(s.metrics[0].priority, 0);
  EXPECT_EQ(s.metrics[0].op, Comparison::Le);
  EXPECT_EQ(s.metrics[0].thresh, 0.5);
}

TEST(PmSettings, ReadsEveryComparison) {
  const std::vector<std::pair<std::string, Comparison>> ops = {
      {"==", Comparison::Eq}, {"!=", Comparison::Ne}, {"<", Comparison::Lt},   {"<=", Comparison::Le},
      {">=", Comparison::Ge}, {">", Comparison::Gt},  {"NOP", Comparison::Nop}};
  for (const auto& [text, op] : ops) {
    const PmSettings s = read_pm_settings(PFile::parse(
        kRequired + kMetric0 + "int priority = 0; char op[] = \"" + text + "\"; double thresh = 0.5;\n", "pm.p"));
    EXPECT_EQ(s.metrics[0].op, op) << text;
  }
}

// every prefix of a full file, and every one-byte corruption of its start, is read or refused
// with an InputError: nothing else escapes
TEST(PmSettings, TruncatedAndCorruptedFilesOnlyGiveInputErrors) {
  const std::string text = read_text_file(data("full.p"));
  auto read = [](const std::string& t) {
    try {
      read_pm_settings(PFile::parse(t, "pm.p"));
    } catch (const InputError&) {
    }
  };
  for (std::size_t n = 0; n <= text.size(); ++n) EXPECT_NO_THROW(read(text.substr(0, n))) << n;
  for (std::size_t i = 0; i < 400; ++i) {
    for (const char c : {'\0', '9', '-', '"', ';', '#'}) {
      std::string t = text;
      t[i] = c;
      EXPECT_NO_THROW(read(t)) << i;
    }
  }
}

// every file in bad/ starts with `// expect: <message>`, <file> standing for its path
TEST(PmSettings, EveryBadSampleGivesItsMessage) {
  size_t checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator(data("bad"))) {
    const std::string path = entry.path().string();
    const std::string text = read_text_file(path);
    const std::string prefix = "// expect: ";
    ASSERT_EQ(text.compare(0, prefix.size(), prefix), 0) << path;
    std::string expected = text.substr(prefix.size(), text.find('\n') - prefix.size());
    expected.replace(expected.find("<file>"), 6, path);
    EXPECT_EQ(error_of([&] { read_pm_settings(PFile::read(path)); }), expected);
    ++checked;
  }
  EXPECT_EQ(checked, 53u);
}

}  // namespace
}  // namespace d2k
