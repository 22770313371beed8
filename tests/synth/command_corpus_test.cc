// Every reader's corpus through the whole `d2k synth` command, not only through the parser:
// each file of a corpus (the readers' bad inputs, the fuzz regressions, the limits) is put in
// the place of one input of a small run (the kernel, the population, the module DB, the
// componentDB, the path, the evaluator p-file, the pm itself, the checkpoint of --resume).
// Every run must end with status 0, or 2 and a first line naming a file and what was expected:
// never a signal, never 1 or 3, never a message without a place.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <regex>

#include "run_inputs.h"

namespace d2k {
namespace {

namespace fs = std::filesystem;
using testing::source_file;
using testing::synth;
using testing::write_pm;
using testing::write_text;

// the regular files under the folders (relative to the source tree), .expect files left out
std::vector<std::string> corpus(const std::vector<std::string>& folders) {
  std::vector<std::string> files;
  for (const auto& rel : folders) {
    const fs::path dir = source_file(rel);
    if (fs::is_regular_file(dir)) files.push_back(dir.string());
    if (!fs::is_directory(dir)) continue;
    for (const auto& e : fs::recursive_directory_iterator(dir))
      if (e.is_regular_file() && e.path().extension() != ".expect") files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

// the verdict on one run: empty when it ended as a run may
std::string misbehaviour(const test::CommandResult& r) {
  if (r.status == 0) return "";
  if (r.status != 2) return "exit status " + std::to_string(r.status);
  // file:line:col: expected ..., or file#/pointer: ..., or d2k synth: ... (a usage error)
  static const std::regex placed(R"(^(d2k synth: |[^\n:]+(:[0-9]+(:[0-9]+)?)?: )[^\n]*(expected|missing|cannot|unknown)[^\n]*)");
  if (!std::regex_search(r.out, placed)) return "a message without a place or an expectation";
  return "";
}

// runs each file of the corpus in the place make_pm puts it
template <class F>
void through_synth(const std::string& name, const std::vector<std::string>& files, F&& make_pm) {
  const test::ScratchDir tmp("corpus_" + name);
  ASSERT_FALSE(files.empty());
  int accepted = 0;
  for (const auto& file : files) {
    SCOPED_TRACE(file);
    const fs::path out = tmp / "out";
    fs::remove_all(out);
    const test::CommandResult r = synth(make_pm(tmp, file), out, "--budget 16");
    EXPECT_EQ(misbehaviour(r), "") << r.out;
    accepted += r.status == 0;
  }
  std::printf("%s: %zu files, %d accepted\n", name.c_str(), files.size(), accepted);
}

std::string line(const std::string& type, const std::string& name, const std::string& file) {
  return type + " " + name + " = \"" + file + "\";";
}

TEST(CommandCorpus, Kernels) {
  through_synth("kernel",
                corpus({"tests/data/config", "tests/data/synth", "tasks/arm_path/kernel.l", "tests/data/limits",
                        "tests/data/fuzz_regressions/configuration", "tests/data/fuzz_regressions/robot"}),
                [](const test::ScratchDir& tmp, const std::string& f) {
                  return write_pm(tmp.path(), {{"kernelFilename", line("char", "kernelFilename[]", f)}});
                });
}

TEST(CommandCorpus, Populations) {
  through_synth("population", corpus({"tests/data/config/bad_population", "tests/data/config/population.l",
                                      "tests/data/config/bad/empty.l", "tests/data/synth/bad/empty.l"}),
                [](const test::ScratchDir& tmp, const std::string& f) {
                  return write_pm(tmp.path(), {{"readPopulation", "int readPopulation = 1;"},
                                               {"popFilename", line("char", "popFilename[]", f)}});
                });
}

TEST(CommandCorpus, ModuleDBs) {
  through_synth("module_db", corpus({"tests/data/synth/bad", "tests/data/synth/module_db.l"}),
                [](const test::ScratchDir& tmp, const std::string& f) {
                  return write_pm(tmp.path(), {{"moduleDBFilename", line("char", "moduleDBFilename[]", f)}});
                });
}

TEST(CommandCorpus, ComponentDBs) {
  through_synth("component_db", corpus({"tests/data/componentdb", "tests/data/fuzz_regressions/component_db"}),
                [](const test::ScratchDir& tmp, const std::string& f) {
                  return write_pm(tmp.path(), {{"componentDBFilename", line("char", "componentDBFilename[]", f)}});
                });
}

// the evaluator p-file of the run with pathFilename replaced
TEST(CommandCorpus, Paths) {
  through_synth("path", corpus({"tests/data/path", "tests/data/fuzz_regressions/path_file"}),
                [](const test::ScratchDir& tmp, const std::string& f) {
                  std::string eval = read_text_file(source_file("tests/data/synth_memory/eval.p"));
                  eval = std::regex_replace(eval, std::regex("char pathFilename\\[\\] = \"path.txt\";"),
                                            line("char", "pathFilename[]", f));
                  write_text(tmp / "eval.p", eval);
                  return write_pm(tmp.path(), {{"evalParamFile", line("char", "evalParamFile[]", (tmp / "eval.p").string())}});
                });
}

TEST(CommandCorpus, EvaluatorPFiles) {
  through_synth("task", corpus({"tests/data/fuzz_task", "tests/data/pfile", "tests/data/fuzz_regressions/task"}),
                [](const test::ScratchDir& tmp, const std::string& f) {
                  return write_pm(tmp.path(), {{"evalParamFile", line("char", "evalParamFile[]", f)}});
                });
}

// the pm p-files are run where they lie, their relative names resolved from there
TEST(CommandCorpus, PmFiles) {
  through_synth("pm", corpus({"tests/data/synth_pm", "tests/data/fuzz_regressions/pfile", "tests/data/fuzz_regressions/pm_settings"}),
                [](const test::ScratchDir&, const std::string& f) { return f; });
}

// a finished run resumed from each checkpoint of the corpus
TEST(CommandCorpus, Checkpoints) {
  const test::ScratchDir tmp("corpus_checkpoint");
  const fs::path run = tmp / "run";
  ASSERT_EQ(synth(write_pm(tmp.path()), run, "--budget 16").status, 0);
  const std::vector<std::string> files = corpus({"tests/data/checkpoint", "tests/data/fuzz_regressions/checkpoint"});
  ASSERT_FALSE(files.empty());
  const nlohmann::json own = nlohmann::json::parse(read_text_file((run / "checkpoint.json").string()));
  for (const auto& file : files) {
    SCOPED_TRACE(file);
    // a checkpoint that names a pm file names this run's, so that the resume gets past the hash
    std::string text = read_text_file(file);
    nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
    if (j.is_object() && j.contains("pmFile") && j.contains("pmHash")) {
      j["pmFile"] = own["pmFile"];
      j["pmHash"] = own["pmHash"];
      text = j.dump(1);
    }
    write_text(run / "checkpoint.json", text);
    const test::CommandResult r = testing::resume(run);
    EXPECT_EQ(misbehaviour(r), "") << r.out;
  }
}

}  // namespace
}  // namespace d2k
