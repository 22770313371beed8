// d2k check on meaning: module DBs, evaluator and pm p-files with the files they name, designs
// against the catalog; every problem with its file:line:col, checking on after the first.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "d2k/io/input_error.h"
#include "support/test_support.h"

namespace {

namespace fs = std::filesystem;

using d2k::test::CommandResult;
using d2k::test::d2k_command;

const std::string src = D2K_SOURCE_DIR;

const d2k::test::ScratchDir& scratch() {
  static const d2k::test::ScratchDir dir("check_meaning");
  return dir;
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

size_t count(const std::string& text, const std::string& part) {
  size_t n = 0;
  for (size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

std::string write(const std::string& name, const std::string& text) {
  const fs::path file = scratch() / name;
  std::ofstream(file) << text;
  return file.string();
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

TEST(CheckMeaning, TheBundledTasksCheckWhole) {
  CommandResult r = d2k_command("check " + src + "/tasks/arm_path/moduleDB.l");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(has(r.out, "moduleDB.l: module DB with 4 modules, 4 of them build\n")) << r.out;
  r = d2k_command("check " + src + "/tasks/arm_path/pm.p " + src + "/tasks/payload_lift/pm.p");
  EXPECT_EQ(r.status, 0) << r.out;
  // each pm, its evaluator, module DB and kernel
  EXPECT_EQ(count(r.out, ": pm p-file with "), 2u) << r.out;
  EXPECT_TRUE(has(r.out, "arm_path/eval.p: evaluator p-file (pathEvaluator, kinematic): 1 paths in 1 groups")) << r.out;
  EXPECT_TRUE(has(r.out, "payload_lift/eval.p: evaluator p-file (pathEvaluator, dynamic)")) << r.out;
  EXPECT_EQ(count(r.out, ": module DB with "), 2u) << r.out;
  EXPECT_TRUE(has(r.out, "arm_path/kernel.l: configuration with ")) << r.out;
}

// a module DB whose second and third entries name contexts the catalog lacks; the first and
// fourth are fine
TEST(CheckMeaning, EveryModuleDBEntryIsBuiltWithTheCatalog) {
  const std::string db = write("moduleDB.l",
                               "(\n"
                               " (hollowTube materialList1 ((var 0 3 2 0) (var 0.1 0.6 4 5) (var 0.04 0.07 2 1) (const 0.003 0.003 1 0)) nil)\n"
                               " (hollowTube noSuchList ((var 0 3 2 0) (var 0.1 0.6 4 5) (var 0.04 0.07 2 1) (const 0.003 0.003 1 0)) nil)\n"
                               " (inlineRevolute noSuchJoint ((var 0 3 2 0) (var 0 3 2 0) (var 0 3 2 0) (var 0.02 0.08 2 1) (var 0.04 0.07 2 1) (const 0.003 0.003 1 0)) nil)\n"
                               " (simpleTool ((var 0.05 0.2 2 0)) nil)\n"
                               ")\n");
  CommandResult r = d2k_command("check " + db);
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_TRUE(has(r.out, db + ":3:2: expected a component context defined in ")) << r.out;
  EXPECT_TRUE(has(r.out, db + ":4:2: expected a component context defined in ")) << r.out;
  EXPECT_TRUE(has(r.out, db + ": module DB with 4 modules, 2 of them build\n")) << r.out;
}

// a pm p-file with a threshold its metric's range clips away, naming an evaluator with an
// unknown class and a module DB that does not parse: all three reported, exit 2
TEST(CheckMeaning, APmFileAndTheFilesItNamesReportEveryProblem) {
  const std::string eval = write(
      "eval.p", replaced(d2k::read_text_file(src + "/tests/data/synth_run/eval.p"), "\"sriController\"", "\"sriControler\""));
  fs::copy_file(src + "/tests/data/synth_run/path.txt", scratch() / "path.txt", fs::copy_options::overwrite_existing);
  const std::string mdb = write("broken_moduleDB.l", "((hollowTube materialList1 ((var 0 3 2 0)) nil)\n");
  std::string pm = d2k::read_text_file(src + "/tests/data/synth_run/pm.p");
  pm = replaced(pm, "\"../../../components/", "\"" + src + "/components/");
  pm = replaced(pm, "\"../../../tasks/arm_path/moduleDB.l\"", "\"" + mdb + "\"");
  pm = replaced(pm, "\"../../../tasks/arm_path/kernel.l\"", "\"" + src + "/tasks/arm_path/kernel.l\"");
  pm = replaced(pm, "double thresh = 1;", "double thresh = 2;");
  const std::string file = write("pm.p", pm);
  CommandResult r = d2k_command("check " + file);
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_TRUE(has(r.out, file + ":40:17: expected `thresh` within `min`..`max` (0..1) of pathCompletionMetric"))
      << r.out;
  EXPECT_TRUE(has(r.out, eval + ":")) << r.out;
  EXPECT_TRUE(has(r.out, "found `sriControler` (did you mean `sriController`?)")) << r.out;
  EXPECT_TRUE(has(r.out, mdb + ":1:")) << r.out;
  // and it went on to the kernel
  EXPECT_TRUE(has(r.out, "kernel.l: configuration with ")) << r.out;
  // the pm's problem names line and column; besides it there is only its summary line
  EXPECT_EQ(count(r.out, file + ":"), 2u) << r.out;
  EXPECT_TRUE(has(r.out, file + ": pm p-file with 3 metrics, 2 filters, popSize 16\n")) << r.out;
}

TEST(CheckMeaning, ItGoesOnToTheNextFileAndStrictRefusesUnknownVariables) {
  const std::string bad = write("bad.l", "((fixedBsae nil nil))\n");
  CommandResult r = d2k_command("check " + bad + " " + src + "/tasks/arm_path/robot.l");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_TRUE(has(r.out, bad + ":1:2: expected a module type")) << r.out;
  EXPECT_TRUE(has(r.out, "robot.l: configuration with 10 modules")) << r.out;
  fs::copy_file(src + "/tasks/arm_path/path.txt", scratch() / "path.txt", fs::copy_options::overwrite_existing);
  const std::string typo = write(
      "typo_eval.p", replaced(d2k::read_text_file(src + "/tasks/arm_path/eval.p"), "double maxRealtime", "double maxRealtme"));
  r = d2k_command("check " + typo);
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(has(r.out, typo + ":8:8: warning: variable `maxRealtme`")) << r.out;
  r = d2k_command("check --strict " + typo);
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_TRUE(has(r.out, typo + ":8:8: error: variable `maxRealtme`")) << r.out;
}

}  // namespace
