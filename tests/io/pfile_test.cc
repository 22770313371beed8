#include "d2k/io/pfile.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "support/test_support.h"

namespace d2k {
namespace {

std::string data(const std::string& name) { return std::string(D2K_SOURCE_DIR) + "/tests/data/pfile/" + name; }

using test::error_of;

using Strings = std::vector<std::string>;

TEST(PFile, ReadsFigure2_9DispP) {
  PFile p = PFile::read(data("disp.p"));
  EXPECT_EQ(p.file(), data("disp.p"));
  EXPECT_EQ(p.contexts(), (Strings{"", "synIvDisplay"}));
  // displayCfg has no required variables: everything is optional
  EXPECT_TRUE(p.get_flag("", "lowDetailDisplay", false));
  EXPECT_FALSE(p.get_flag("", "displayWorldAxes", true));
  EXPECT_FALSE(p.get_flag("", "displayFreeAxes", true));
  EXPECT_FALSE(p.get_flag("", "displayPartAxes", true));
  EXPECT_FALSE(p.get_flag("", "displayUsedAxes", true));
  EXPECT_EQ(p.get_int("", "lowDetailTubeNumSides", 16), 32);
  EXPECT_EQ(p.get_double("synIvDisplay", "backgroundR"), 1.0);
  EXPECT_EQ(p.get_double("synIvDisplay", "backgroundG"), 1.0);
  EXPECT_EQ(p.get_double("synIvDisplay", "backgroundB"), 1.0);
  // the viewpoint variables are absent, so their defaults apply
  EXPECT_EQ(p.get_int("synIvDisplay", "VPwidgetSizeX", 400), 400);
  // contexts do not see each other's variables
  EXPECT_FALSE(p.has("", "backgroundR"));
  EXPECT_FALSE(p.has("synIvDisplay", "lowDetailDisplay"));
  EXPECT_TRUE(p.unused_warnings().empty());
}

TEST(PFile, WarnsAboutEveryVariableNoLookupAskedFor) {
  PFile p = PFile::read(data("disp.p"));
  p.get_int("", "lowDetailDisplay");
  p.get_double("synIvDisplay", "backgroundR");
  EXPECT_TRUE(p.has("synIvDisplay", "backgroundG"));  // has() counts as reading
  const std::string f = data("disp.p");
  const std::string darwin2k = " in the global context is a Darwin2K setting d2k does not use (";
  EXPECT_EQ(p.unused_warnings(),
            (Strings{f + ":2:5: note: variable `displayWorldAxes`" + darwin2k + "displayCfg's coordinate axes)",
                     f + ":3:5: note: variable `displayFreeAxes`" + darwin2k + "displayCfg's coordinate axes)",
                     f + ":4:5: note: variable `displayPartAxes`" + darwin2k + "displayCfg's coordinate axes)",
                     f + ":5:5: note: variable `displayUsedAxes`" + darwin2k + "displayCfg's coordinate axes)",
                     f + ":6:5: note: variable `lowDetailTubeNumSides`" + darwin2k +
                         "facets of cylinders in Darwin2K's display)",
                     // the nearest of the names asked for in its context (a tie: the first asked)
                     f + ":11:7: warning: variable `backgroundB` in #synIvDisplay was never read (did you mean "
                         "`backgroundR`?)"}));
  EXPECT_FALSE(p.unused_variables()[4].unknown());
  EXPECT_TRUE(p.unused_variables().back().unknown());
}

// a slip names the variable the readers asked for in its context; a name near nothing asked
// for there is only "misspelt?", even when another context asked for it
TEST(PFile, UnusedVariablesNameWhatTheReadersAskedFor) {
  PFile p = PFile::parse("int popSze = 3;\nint numMetrics = 1;\nint zzz = 1;\n#metric0\nint popSize = 4;\n", "pm.p");
  EXPECT_EQ(p.get_int("", "popSize", 100), 100);
  p.get_int("", "numMetrics");
  p.get_string("metric0", "name", "");
  EXPECT_EQ(p.unused_warnings(),
            (Strings{"pm.p:1:5: warning: variable `popSze` in the global context was never read (did you mean "
                     "`popSize`?)",
                     "pm.p:3:5: warning: variable `zzz` in the global context was never read (misspelt?)",
                     "pm.p:5:5: warning: variable `popSize` in #metric0 was never read (misspelt?)"}));
}

TEST(PFile, ReadsTheSection5_1Example) {
  PFile p = PFile::read(data("walker.p"));
  EXPECT_EQ(p.contexts(), (Strings{"", "evaluator"}));
  EXPECT_EQ(p.get_string("", "evalType"), "walkerEvaluator");
  EXPECT_EQ(p.get_string("", "componentDBFilename"), "p/walker/walkerDB");
  EXPECT_EQ(p.get_int("evaluator", "numComponents"), 6);
  EXPECT_EQ(p.get_double("evaluator", "maxRealtime"), 1000.0);
  EXPECT_TRUE(p.unused_warnings().empty());
}

// what an evaluator, its pathEvaluator part and its evComponents read (tutorial 5.2)
struct PathTask {
  std::string eval_type;
  int num_components = 0;
  double dt = 0, sim_timeout = 0, max_realtime = 0;
  bool start_paused = false;
  int random_seed = -1;
  Strings task_param_names, task_param_labels;
  bool dynamic = false;
  bool base_fixed = false;
  double chain_cost = 0;
  double pos_thresh[3] = {}, orientation_thresh[3] = {};
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  Strings classes, labels;
  double vel[2] = {}, tol[2] = {}, ki_multiplier[2] = {};
  Strings path_files;
  double mu = 0;
  bool gradient_descent = false;
  int check_self_collisions = 0;
};

PathTask read_path_task(const PFile& p) {
  PathTask t;
  t.eval_type = p.get_string("", "evalType");
  const std::string ev = "evaluator";
  t.num_components = p.get_int(ev, "numComponents");
  p.get_int(ev, "verboseLevel", 1);
  t.dt = p.get_double(ev, "dt");
  t.sim_timeout = p.get_double(ev, "simTimeout");
  t.max_realtime = p.get_double(ev, "maxRealtime", 30);
  t.start_paused = p.get_flag(ev, "startPaused", false);
  if (p.has(ev, "randomSeed")) t.random_seed = p.get_int(ev, "randomSeed");
  const int n = p.get_int(ev, "numTaskParams", 0);
  for (int i = 0; i < n; ++i) {
    t.task_param_names.push_back(p.get_string(ev, "taskParamVariableName" + std::to_string(i)));
    t.task_param_labels.push_back(p.get_string(ev, "taskParamComponentLabel" + std::to_string(i), ""));
  }

  const std::string pe = "pathEvaluator";
  t.dynamic = p.get_int(pe, "useDynamicSimulation") == 1;
  p.get_int(pe, "numEndPoints");
  p.get_int(pe, "numBasePoses");
  p.get_int(pe, "doBaseMoves");
  t.base_fixed = p.get_flag(pe, "baseFixed", false);
  p.get_double(pe, "baseCost", 1.0);
  p.get_double(pe, "simChainCost", 1.0);
  t.chain_cost = p.get_double(pe, "chainCost", 1.0);
  const double pos_defaults[3] = {0.1, 0.001, 0.001};
  const double orientation_defaults[3] = {1, 0.1, 0.01 * M_PI / 180};
  for (int i = 0; i < 3; ++i) {
    t.pos_thresh[i] = p.get_double(pe, "posThresh" + std::to_string(i), pos_defaults[i]);
    t.orientation_thresh[i] = p.get_double(pe, "orientationThresh" + std::to_string(i), orientation_defaults[i]);
  }
  t.origin = p.get_vector(pe, "originPos", Eigen::Vector3d::Zero());
  t.orientation = p.get_quaternion(pe, "originOrientation", Eigen::Quaterniond::Identity());

  int path = 0;
  for (int i = 0; i < t.num_components; ++i) {
    const std::string c = "evComponent" + std::to_string(i);
    if (!p.get_flag(c, "enabled", true)) continue;
    t.classes.push_back(p.get_string(c, "class"));
    t.labels.push_back(p.get_string(c, "label", ""));
    const std::string& cls = t.classes.back();
    if (cls == "path") {
      t.vel[path] = p.get_double(c, "vel");
      p.get_double(c, "omega");
      p.get_double(c, "maxAcc");
      p.get_double(c, "maxOmegaDot");
      t.ki_multiplier[path] = p.get_double(c, "KImultiplier", -1);
      p.get_int(c, "np", 0);
      // conditional-required: the tolerances when useSameTol is 1, the file when readPath is 1
      if (p.get_flag(c, "useSameTol", true)) {
        t.tol[path] = p.get_double(c, "tol");
        p.get_double(c, "vTol");
        p.get_double(c, "angleTol");
      }
      t.path_files.push_back(p.get_flag(c, "readPath", true) ? p.get_string(c, "pathFilename") : "");
      ++path;
    } else if (cls == "sriController") {
      t.mu = p.get_double(c, "mu", 0.1);
      p.get_double(c, "lambda0", 0.0003);
      p.get_double(c, "minrate", 0.0001);
      p.get_double(c, "ignoreLimitThresh", 0.1);
      p.get_double(c, "gradientStepSize", 0.001);
      t.gradient_descent = p.get_flag(c, "doGradientDescent", true);
    } else if (cls == "collisionDetector") {
      t.check_self_collisions = p.get_int(c, "checkSelfCollisions", 0);
    }
  }
  return t;
}

TEST(PFile, ReadsARealisticPathEvaluatorFile) {
  PFile p = PFile::read(data("pathEval.p"));
  EXPECT_EQ(p.contexts(), (Strings{"", "evaluator", "pathEvaluator", "evComponent0", "evComponent1", "evComponent2",
                                   "evComponent3", "evComponent4"}));
  PathTask t = read_path_task(p);
  EXPECT_EQ(t.eval_type, "pathEvaluator");
  EXPECT_EQ(t.num_components, 5);
  EXPECT_EQ(t.dt, 0.01);
  EXPECT_EQ(t.sim_timeout, 20.0);
  EXPECT_EQ(t.max_realtime, 1000.0);
  EXPECT_FALSE(t.start_paused);
  EXPECT_EQ(t.random_seed, 12345);
  EXPECT_EQ(t.task_param_names, (Strings{"originPosX", "originPosY", "vel"}));
  EXPECT_EQ(t.task_param_labels, (Strings{"", "", "path0"}));
  EXPECT_FALSE(t.dynamic);
  EXPECT_TRUE(t.base_fixed);
  EXPECT_EQ(t.chain_cost, 10.0);  // an int literal in a double variable
  EXPECT_EQ(t.pos_thresh[1], 0.001);
  EXPECT_EQ(t.orientation_thresh[2], 0.01 * M_PI / 180);  // absent: the default
  EXPECT_EQ(t.origin, Eigen::Vector3d(0, -0.25, 0.5));
  // (2, 0, 0, 2) normalised: a quarter turn about z
  EXPECT_NEAR(t.orientation.w(), std::sqrt(0.5), 1e-15);
  EXPECT_EQ(t.orientation.x(), 0.0);
  EXPECT_EQ(t.orientation.y(), 0.0);
  EXPECT_NEAR(t.orientation.z(), std::sqrt(0.5), 1e-15);
  EXPECT_EQ(t.classes, (Strings{"rungeKutta4", "sriController", "path", "path", "collisionDetector"}));
  EXPECT_EQ(t.labels, (Strings{"kinematicSolver", "", "path0", "path1", ""}));
  EXPECT_EQ(t.vel[0], 0.25);
  EXPECT_EQ(t.tol[1], 0.005);
  EXPECT_EQ(t.ki_multiplier[0], -1.0);
  EXPECT_EQ(t.path_files, (Strings{"tasks/pathFollow/line.path", ""}));
  EXPECT_EQ(t.mu, 0.1);
  EXPECT_TRUE(t.gradient_descent);
  EXPECT_EQ(t.check_self_collisions, 1);
  EXPECT_EQ(p.unused_warnings(), Strings{});
}

TEST(PFile, ReadsAPopulationManagerFileWithEnums) {
  PFile p = PFile::read(data("pm.p"));
  const Strings modes = {"weightedSum", "cdf", "mdf", "req"};
  EXPECT_EQ(p.get_enum("", "selectionMode", modes), "req");
  EXPECT_EQ(p.get_enum("", "selectionMode", modes, "cdf"), "req");
  EXPECT_EQ(p.get_enum("", "absentMode", modes, "cdf"), "cdf");
  EXPECT_EQ(p.get_int("", "numMetrics"), 2);
  EXPECT_EQ(p.get_string("", "evalParamFile"), "tasks/pathFollow/eval.p");
  EXPECT_EQ(p.get_double("", "xoverRate", 0.7), 0.7);
  const Strings collapse = {"MIN", "MAX", "AVG", "RMS", "INTEGRAL"};
  EXPECT_EQ(p.get_enum("metric0", "mode", collapse, "MAX"), "MAX");  // absent
  EXPECT_EQ(p.get_enum("metric1", "mode", collapse), "MAX");
  EXPECT_EQ(p.get_string("metric0", "op"), ">=");
  EXPECT_EQ(p.get_double("metric1", "scale"), -0.05);
  // "either afdi or scale must be specified": has() decides which
  EXPECT_TRUE(p.has("metric0", "afdi"));
  EXPECT_FALSE(p.has("metric1", "afdi"));
}

TEST(PFile, EveryLookupKind) {
  PFile p = PFile::parse(
      "int i = -7;\n"
      "float f = 2.5;\n"
      "double d = -1.25e-3;\n"
      "char c = 'x';\n"
      "char s[] = \"a \\\"quoted\\\" word\";\n"
      "char e[1] = \"\";\n"
      "enum m = MIN;\n"
      "#v\n"
      "double posX = 1; double posY = 2; double posZ = 3;\n"
      "int qR = 0; int qI = 0; int qJ = 3; int qK = 4;\n",
      "all.p");
  EXPECT_EQ(p.get_int("", "i"), -7);
  EXPECT_EQ(p.get_int("", "i", 3), -7);
  EXPECT_EQ(p.get_int("", "absent", 3), 3);
  EXPECT_EQ(p.get_double("", "i"), -7.0);  // an int reads as a double
  EXPECT_EQ(p.get_double("", "f"), 2.5);
  EXPECT_EQ(p.get_double("", "d"), -1.25e-3);
  EXPECT_EQ(p.get_double("", "absent", 0.5), 0.5);
  EXPECT_EQ(p.get_string("", "c"), "x");  // a char reads as a one-character string
  EXPECT_EQ(p.get_string("", "s"), "a \"quoted\" word");
  EXPECT_EQ(p.get_string("", "e"), "");
  EXPECT_EQ(p.get_string("", "absent", "dflt"), "dflt");
  EXPECT_EQ(p.get_enum("", "m", {"MIN", "MAX"}), "MIN");
  EXPECT_FALSE(p.get_flag("", "absent", false));
  EXPECT_EQ(p.get_vector("v", "pos"), Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(p.get_vector("v", "pos", Eigen::Vector3d(9, 9, 9)), Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(p.get_vector("v", "absent", Eigen::Vector3d(9, 9, 9)), Eigen::Vector3d(9, 9, 9));
  Eigen::Quaterniond q = p.get_quaternion("v", "q");
  EXPECT_EQ(q.coeffs(), Eigen::Vector4d(0, 0.6, 0.8, 0));  // coeffs() is (x, y, z, w)
  Eigen::Quaterniond d = p.get_quaternion("v", "absent", Eigen::Quaterniond(2, 0, 0, 0));
  EXPECT_EQ(d.coeffs(), Eigen::Vector4d(0, 0, 0, 1));
  EXPECT_TRUE(p.unused_warnings().empty());
}

TEST(PFile, OverridesReplaceValuesForTaskParameters) {
  PFile p = PFile::read(data("pathEval.p"));
  // task parameters as the evaluator maps them: no label -> the evaluator's class context
  p.set_override("pathEvaluator", "originPosX", 0.3);
  p.set_override("pathEvaluator", "originPosY", -0.1);
  p.set_override("evComponent2", "vel", 0.4);
  // a variable the file never defined
  p.set_override("evComponent2", "KImultiplier", 3);
  PathTask t = read_path_task(p);
  EXPECT_EQ(t.origin, Eigen::Vector3d(0.3, -0.1, 0.5));
  EXPECT_EQ(t.vel[0], 0.4);
  EXPECT_EQ(t.vel[1], 0.25);  // the other path keeps its value
  EXPECT_EQ(t.ki_multiplier[0], 3.0);
  EXPECT_TRUE(p.has("evComponent2", "KImultiplier"));

  // int lookups round to the nearest integer, halves away from zero
  p.set_override("evComponent1", "doGradientDescent", 0.7);
  EXPECT_EQ(p.get_int("evComponent1", "doGradientDescent"), 1);
  EXPECT_TRUE(p.get_flag("evComponent1", "doGradientDescent", false));
  p.set_override("evComponent3", "np", 2.5);
  EXPECT_EQ(p.get_int("evComponent3", "np"), 3);
  p.set_override("evComponent3", "np", -2.5);
  EXPECT_EQ(p.get_int("evComponent3", "np"), -3);
  p.set_override("evComponent3", "absentInt", 41.6);
  EXPECT_EQ(p.get_int("evComponent3", "absentInt", 0), 42);
  // a double lookup of an int variable sees the override unrounded
  EXPECT_EQ(p.get_double("evComponent3", "np"), -2.5);
  // vectors and quaternions from overrides alone
  for (const char* s : {"R", "I", "J", "K"}) p.set_override("ghost", std::string("qq") + s, 1);
  EXPECT_EQ(p.get_quaternion("ghost", "qq").coeffs(), Eigen::Vector4d(0.5, 0.5, 0.5, 0.5));

  const std::string f = data("pathEval.p");
  p.set_override("evComponent1", "doGradientDescent", 2.4);
  EXPECT_EQ(error_of([&] { p.get_flag("evComponent1", "doGradientDescent", true); }),
            f + ": expected an override of 0 or 1 for int `doGradientDescent` in context #evComponent1, found 2");
  p.set_override("evComponent3", "np", 1e20);
  EXPECT_EQ(error_of([&] { p.get_int("evComponent3", "np"); }),
            f + ": expected an override within the range of an int for int `np` in context #evComponent3, found 1e+20");
  p.set_override("evComponent2", "pathFilename", 1);
  EXPECT_EQ(error_of([&] { p.get_string("evComponent2", "pathFilename"); }),
            f + ": expected no override of `char pathFilename[]` in context #evComponent2 (only numbers can be task "
                "parameters), found one");
  // an override does not change a variable's type
  p.set_override("evComponent2", "tol", 1);
  EXPECT_EQ(error_of([&] { p.get_int("evComponent2", "tol"); }),
            f + ":63:8: expected `tol` to be an int, found double `tol`");
}

TEST(PFile, AMisspeltVariableDoesNotPassSilently) {
  PFile p = PFile::parse(
      "#evComponent1\n"
      "char class[] = \"sriController\";\n"
      "double mu = 0.2;\n"
      "int doGradientDesent = 0;\n",
      "sri.p");
  EXPECT_EQ(p.get_double("evComponent1", "mu", 0.1), 0.2);
  // the lookup falls back to its default...
  EXPECT_TRUE(p.get_flag("evComponent1", "doGradientDescent", true));
  // ...but the misspelt variable is reported, with the name the lookup asked for
  EXPECT_EQ(p.unused_warnings(),
            (Strings{"sri.p:2:6: warning: variable `class` in #evComponent1 was never read (misspelt?)",
                     "sri.p:4:5: warning: variable `doGradientDesent` in #evComponent1 was never read (did you "
                     "mean `doGradientDescent`?)"}));
}

TEST(PFile, ConditionalRequiredVariables) {
  const std::string head = "#evComponent2\nchar class[] = \"path\";\ndouble vel = 1; double omega = 1;\n"
                           "double maxAcc = 1; double maxOmegaDot = 1; int useSameTol = 0;\n";
  auto read = [](const PFile& p) {
    const std::string c = "evComponent2";
    return p.get_flag(c, "readPath", true) ? p.get_string(c, "pathFilename") : std::string();
  };
  // readPath = 1 makes pathFilename required
  PFile with = PFile::parse(head + "int readPath = 1;\n", "path.p");
  EXPECT_EQ(error_of([&] { read(with); }),
            "path.p:1:1: missing required variable `char pathFilename[]` in context #evComponent2");
  // and so does the default of readPath
  EXPECT_EQ(error_of([&] { read(PFile::parse(head, "path.p")); }),
            "path.p:1:1: missing required variable `char pathFilename[]` in context #evComponent2");
  PFile without = PFile::parse(head + "int readPath = 0;\n", "path.p");
  EXPECT_EQ(read(without), "");
  PFile named = PFile::parse(head + "int readPath = 1; char pathFilename[] = \"a.path\";\n", "path.p");
  EXPECT_EQ(read(named), "a.path");
}

TEST(PFile, ValueLocationPointsAtTheValue) {
  PFile p = PFile::parse("int popSize = 0;\n#metric0\n  double min = 5;\n", "pm.p");
  p.set_override("", "over", 1);
  EXPECT_EQ(p.value_location("", "popSize").str(), "pm.p:1:15");
  EXPECT_EQ(p.value_location("metric0", "min").str(), "pm.p:3:16");
  EXPECT_EQ(p.value_location("metric0", "max").str(), "pm.p");
  EXPECT_EQ(p.value_location("metric9", "min").str(), "pm.p");
  EXPECT_EQ(p.value_location("", "over").str(), "pm.p");
  // asking for a location is not reading the variable
  EXPECT_EQ(p.unused_warnings().size(), 2u);
}

TEST(PFile, LookupErrorsNameTheVariable) {
  PFile p = PFile::parse(
      "enum selectionMode = reqq;\n"
      "#evaluator\n"
      "double dt = 0.01;\n"
      "char evalType[] = \"x\";\n"
      "int readPath = 2;\n"
      "#pathEvaluator\n"
      "double originPosX = 1;\n"
      "double originPosZ = 1;\n"
      "double originOrientationR = 0; double originOrientationI = 0;\n"
      "double originOrientationJ = 0; double originOrientationK = 0;\n"
      "double halfJ = 1;\n",
      "t.p");
  EXPECT_EQ(error_of([&] { p.get_enum("", "selectionMode", {"weightedSum", "cdf", "mdf", "req"}); }),
            "t.p:1:22: expected one of `weightedSum`, `cdf`, `mdf`, `req` for enum `selectionMode`, found "
            "identifier `reqq`");
  EXPECT_EQ(error_of([&] { p.get_int("", "numMetrics"); }),
            "t.p:1:1: missing required variable `int numMetrics` in the global context");
  EXPECT_EQ(error_of([&] { p.get_int("evaluator", "numComponents"); }),
            "t.p:2:1: missing required variable `int numComponents` in context #evaluator");
  EXPECT_EQ(error_of([&] { p.get_double("evaluator", "simTimeout"); }),
            "t.p:2:1: missing required variable `double simTimeout` in context #evaluator");
  EXPECT_EQ(error_of([&] { p.get_string("evaluator", "evalParamFile"); }),
            "t.p:2:1: missing required variable `char evalParamFile[]` in context #evaluator");
  EXPECT_EQ(error_of([&] { p.get_enum("", "mode", {"MIN"}); }),
            "t.p:1:1: missing required variable `enum mode` in the global context");
  // a context the file lacks: at the start of the file, saying that the context is not there
  EXPECT_EQ(error_of([&] { p.get_int("metric0", "priority"); }),
            "t.p:1:1: missing required variable `int priority` in context #metric0 (the file has no #metric0)");
  EXPECT_EQ(error_of([&] { p.get_int("evaluator", "dt"); }), "t.p:3:8: expected `dt` to be an int, found double `dt`");
  EXPECT_EQ(error_of([&] { p.get_int("evaluator", "dt", 1); }), "t.p:3:8: expected `dt` to be an int, found double `dt`");
  EXPECT_EQ(error_of([&] { p.get_double("evaluator", "evalType", 1); }),
            "t.p:4:6: expected `evalType` to be a number (int, float or double), found char[] `evalType`");
  EXPECT_EQ(error_of([&] { p.get_string("evaluator", "dt"); }),
            "t.p:3:8: expected `dt` to be a string (char[] or char), found double `dt`");
  EXPECT_EQ(error_of([&] { p.get_enum("evaluator", "evalType", {"x"}); }),
            "t.p:4:6: expected `evalType` to be an enum, found char[] `evalType`");
  EXPECT_EQ(error_of([&] { p.get_flag("evaluator", "readPath", true); }),
            "t.p:5:16: expected 0 or 1 for int `readPath`, found number `2`");
  EXPECT_EQ(error_of([&] { p.get_vector("pathEvaluator", "originPos"); }),
            "t.p:7:8: expected all of `originPosX`, `originPosY`, `originPosZ` in #pathEvaluator, found `originPosX` "
            "without `originPosY`");
  EXPECT_EQ(error_of([&] { p.get_vector("pathEvaluator", "originPos", Eigen::Vector3d::Zero()); }),
            "t.p:7:8: expected all of `originPosX`, `originPosY`, `originPosZ` in #pathEvaluator, found `originPosX` "
            "without `originPosY`");
  EXPECT_EQ(error_of([&] { p.get_vector("pathEvaluator", "goal"); }),
            "t.p:6:1: missing required variable `double goalX` in context #pathEvaluator");
  EXPECT_EQ(error_of([&] { p.get_quaternion("pathEvaluator", "originOrientation"); }),
            "t.p:9:8: expected a non-zero quaternion `originOrientationR`, `originOrientationI`, "
            "`originOrientationJ`, `originOrientationK`, found all four zero");
  EXPECT_EQ(error_of([&] { p.get_quaternion("pathEvaluator", "half", Eigen::Quaterniond::Identity()); }),
            "t.p:11:8: expected all of `halfR`, `halfI`, `halfJ`, `halfK` in #pathEvaluator, found `halfJ` without "
            "`halfR`");
  EXPECT_EQ(error_of([&] { p.get_quaternion("pathEvaluator", "goal"); }),
            "t.p:6:1: missing required variable `double goalR` in context #pathEvaluator");
}

TEST(PFile, GrammarCornerCases) {
  PFile p = PFile::parse(
      "/* a block comment\n   over two lines */ int a = +5; // trailing\n"
      "int b=007;double c=.5;double d=5.;double e=-0.5E-3;\n"
      "#first int x = 1;\n"
      "#second\n"
      "#first\n"
      "int y = 2;   /* the label repeated continues #first */\n"
      "char t[] = \"tab\\there\";\n"
      "enum k = with.dot;\n"
      "#empty\n",
      "g.p");
  EXPECT_EQ(p.contexts(), (Strings{"", "first", "second", "empty"}));
  EXPECT_EQ(p.get_int("", "a"), 5);
  EXPECT_EQ(p.get_int("", "b"), 7);  // leading zeros are decimal, not octal
  EXPECT_EQ(p.get_double("", "c"), 0.5);
  EXPECT_EQ(p.get_double("", "d"), 5.0);
  EXPECT_EQ(p.get_double("", "e"), -0.5e-3);
  EXPECT_EQ(p.get_int("first", "x"), 1);
  EXPECT_EQ(p.get_int("first", "y"), 2);
  EXPECT_EQ(p.get_string("first", "t"), "tab\there");
  EXPECT_EQ(p.get_enum("first", "k", {"with.dot"}), "with.dot");
  EXPECT_TRUE(p.unused_warnings().empty());
}

TEST(PFile, EmptyAndCommentOnlyFilesAreValid) {
  for (const char* text : {"", "\n\n", "// nothing\n/* at all */"}) {
    PFile p = PFile::parse(text, "e.p");
    EXPECT_EQ(p.contexts(), Strings{""});
    EXPECT_FALSE(p.has("", "x"));
    EXPECT_TRUE(p.unused_warnings().empty());
  }
}

// each malformed file and the exact message it must produce ({file} is its path)
struct BadCase {
  const char* file;
  const char* message;
};

const BadCase kBadCases[] = {
    {"int_float.p", "{file}:2:21: expected an integer for int `numComponents`, found number `1.5`"},
    {"int_string.p", "{file}:1:15: expected an integer for int `popSize`, found string \"100\""},
    {"int_overflow.p", "{file}:1:22: expected an integer from -2147483648 to 2147483647 for int `maxIndividuals`, "
                       "found number `99999999999` (number out of range)"},
    {"int_exponent.p", "{file}:2:10: expected an integer for int `np`, found number `1e3`"},
    {"double_huge.p", "{file}:2:22: expected a number within the range of a double for double `maxRealtime`, found "
                      "number `1e999` (number out of range)"},
    {"double_tiny.p", "{file}:2:13: expected a number within the range of a double for double `dt`, found number "
                      "`1e-400` (number out of range)"},
    {"malformed_number.p", "{file}:2:13: expected a number for double `dt`, found malformed number `1.2.3`"},
    {"double_identifier.p", "{file}:2:13: expected a number for double `mu`, found identifier `pi`"},
    {"number_glued.p", "{file}:2:13: expected a number, found `0.01s`"},
    {"char_string.p", "{file}:1:10: expected a character in single quotes for char `c` (write `char c[] = \"...\"` "
                      "for a string), found string \"abc\""},
    {"char_size.p", "{file}:1:13: expected at most 3 characters for char `s[4]` (one is kept for the terminating "
                    "NUL), found 7 characters"},
    {"empty_char.p", "{file}:2:13: expected one character between single quotes, found none"},
    {"char_array_char.p", "{file}:1:16: expected a string in double quotes for char[] `label`, found character 'p'"},
    {"array_size_zero.p", "{file}:1:8: expected a positive array size for char[] `s`, found number `0`"},
    {"array_size_negative.p", "{file}:1:8: expected a positive array size for char[] `s`, found number `-5`"},
    {"unclosed_bracket.p", "{file}:1:18: expected `]` to close the size of `evalType`, found `=`"},
    {"int_array.p", "{file}:2:14: expected `=` after int `posThresh` (only char variables can be arrays), found `[`"},
    {"enum_number.p", "{file}:1:22: expected an identifier for enum `selectionMode`, found number `3`"},
    {"enum_string.p", "{file}:1:22: expected an identifier for enum `selectionMode`, found string \"req\""},
    {"missing_semicolon.p", "{file}:2:1: expected `;` after the value of `popSize`, found identifier `int`"},
    {"missing_equals.p", "{file}:2:11: expected `=` after double `dt`, found number `0.01`"},
    {"missing_name.p", "{file}:1:5: expected a variable name after `int`, found `=`"},
    {"missing_value.p", "{file}:1:15: expected an integer for int `popSize`, found `;`"},
    {"stray_semicolon.p", "{file}:1:19: expected a type (`int`, `float`, `double`, `char` or `enum`) or a `#label`, "
                          "found `;`"},
    {"unknown_type.p", "{file}:1:1: expected a type (`int`, `float`, `double`, `char` or `enum`) or a `#label`, "
                       "found identifier `integer`"},
    {"duplicate.p", "{file}:9:5: expected one definition of `numComponents` in #evaluator, found a second one (the "
                    "first is at {file}:2:5)"},
    {"unterminated_string.p", "{file}:1:19: expected a closing \" for this string, found end of line"},
    {"backslash_newline.p", "{file}:1:19: expected a closing \" for this string, found end of line"},
    {"unterminated_comment.p", "{file}:1:20: expected `*/` to close this comment, found end of file"},
    {"truncated.p", "{file}:1:15: expected an integer for int `popSize`, found end of file"},
    {"empty_label.p", "{file}:1:1: expected a context name after `#`, found ` `"},
    {"binary.p", "{file}:1:1: expected a name, number, string or punctuation, found character `\x7f`"},
    {"long_name.p", "{file}:1:5: expected a variable name of at most 255 characters, found one of 256 characters"},
    {"long_label.p", "{file}:1:1: expected a context label of at most 255 characters, found one of 256 characters"},
    {"long_string.p", "{file}:1:12: expected a string of at most 4096 characters, found one of 4097 characters"},
};

std::string with_file(std::string message, const std::string& file) {
  for (size_t at; (at = message.find("{file}")) != std::string::npos;) message.replace(at, 6, file);
  return message;
}

TEST(PFile, EveryMalformedSampleGivesItsMessage) {
  size_t checked = 0;
  for (const BadCase& c : kBadCases) {
    const std::string path = data(std::string("bad/") + c.file);
    EXPECT_EQ(error_of([&] { PFile::read(path); }), with_file(c.message, path)) << c.file;
    ++checked;
  }
  // every sample in the folder is in the table
  size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(data("bad"))) files += entry.is_regular_file();
  EXPECT_EQ(files, checked);
}

TEST(PFile, ReadErrorsNameTheFile) {
  EXPECT_EQ(error_of([] { PFile::read("/nonexistent/eval.p"); }), "/nonexistent/eval.p: cannot open file for reading: No such file or directory");
  EXPECT_EQ(error_of([] { PFile::read(data("bad")); }), data("bad") + ": expected a p-file, found a directory");
}

TEST(PFile, RefusesFilesOver64MiB) {
  const std::string big(kMaxPFileBytes + 1, ' ');
  EXPECT_EQ(error_of([&] { PFile::parse(big, "big.p"); }),
            "big.p: expected a file of at most 67108864 bytes (64 MiB), found a larger one");
  // a sparse file of 65 MiB is refused by its size, before reading
  const std::string path = (std::filesystem::temp_directory_path() / "d2k_pfile_big.p").string();
  { std::ofstream(path) << "int a = 1;\n"; }
  std::filesystem::resize_file(path, kMaxPFileBytes + (1 << 20));
  EXPECT_EQ(error_of([&] { PFile::read(path); }),
            path + ": expected a file of at most 67108864 bytes (64 MiB), found a larger one");
  std::filesystem::remove(path);
}

TEST(PFile, LimitsTheNumberOfVariables) {
  std::string text;
  for (size_t i = 0; i < kMaxPFileEntries; ++i) text += "int v" + std::to_string(i) + " = 1;\n";
  PFile p = PFile::parse(text, "many.p");
  EXPECT_EQ(p.get_int("", "v99999"), 1);
  text += "int one_more = 1;\n";
  EXPECT_EQ(error_of([&] { PFile::parse(text, "many.p"); }),
            "many.p:100001:5: expected at most 100000 variables and contexts in one p-file, found more");
}

// every prefix and many random corruptions of a real file either parse or throw InputError
TEST(PFile, TruncatedAndCorruptedInputNeverCrashes) {
  const std::string text = read_text_file(data("pathEval.p"));
  size_t failed = 0;
  for (size_t n = 0; n <= text.size(); ++n) {
    try {
      PFile::parse(text.substr(0, n), "cut.p");
    } catch (const InputError&) {
      ++failed;
    }
  }
  EXPECT_GT(failed, text.size() / 2);
  std::mt19937 rng(7);
  for (int round = 0; round < 2000; ++round) {
    std::string bad = text;
    for (int k = 0; k < 4; ++k) bad[rng() % bad.size()] = static_cast<char>(rng() % 256);
    try {
      PFile p = PFile::parse(bad, "noise.p");
      p.unused_warnings();
    } catch (const InputError&) {
    }
  }
}

}  // namespace
}  // namespace d2k
