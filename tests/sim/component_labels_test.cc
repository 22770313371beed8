// evComponent labels (tutorial 5.1): a task parameter names the component it is for by the
// component's `label`, the sriController's included; the collisionDetector's label is read.
#include <gtest/gtest.h>

#include "d2k/io/pfile.h"
#include "d2k/sim/task.h"
#include "support/test_support.h"

namespace d2k {
namespace {

const std::string kTask = std::string(D2K_SOURCE_DIR) + "/tasks/arm_path/";

// an arm_path-like task: an sriController labelled `ctrl`, a collisionDetector labelled
// `collider`, and the task parameters given
std::string task_text(const std::string& task_params) {
  return "char evalType[] = \"pathEvaluator\";\n"
         "#evaluator\nint numComponents = 4;\ndouble dt = 0.01;\ndouble simTimeout = 1;\n" + task_params +
         "#pathEvaluator\nint useDynamicSimulation = 0;\nint numEndPoints = 1;\nint numBasePoses = 1;\n"
         "#evComponent0\nchar class[] = \"DEsolver\";\nchar label[] = \"kinematicSolver\";\n"
         "#evComponent1\nchar class[] = \"sriController\";\nchar label[] = \"ctrl\";\n"
         "#evComponent2\nchar class[] = \"path\";\nchar label[] = \"route\";\ndouble vel = 0.3;\n"
         "double omega = 1;\ndouble maxAcc = 1;\ndouble maxOmegaDot = 3;\ndouble tol = 0.005;\n"
         "double vTol = 0.02;\ndouble angleTol = 0.05;\nchar pathFilename[] = \"" + kTask + "path.txt\";\n"
         "#evComponent3\nchar class[] = \"collisionDetector\";\nchar label[] = \"collider\";\n"
         "int checkSelfCollisions = 1;\n";
}

Parameter value(double v) { return Parameter{false, 0, 2 * v, 2, 0}; }

TEST(ComponentLabels, SriTaskParametersNameTheControllersLabel) {
  const PFile p = PFile::parse(task_text("int numTaskParams = 3;\n"
                                         "char taskParamVariableName0[] = \"mu\";\n"
                                         "char taskParamComponentLabel0[] = \"ctrl\";\n"
                                         "char taskParamVariableName1[] = \"gradientStepSize\";\n"
                                         "char taskParamComponentLabel1[] = \"ctrl\";\n"
                                         "char taskParamVariableName2[] = \"doGradientDescent\";\n"
                                         "char taskParamComponentLabel2[] = \"ctrl\";\n"),
                               "labels.p");
  const Task t = read_task(p);
  EXPECT_EQ(t.sri_label, "ctrl");
  EXPECT_EQ(t.collisions.label, "collider");
  // every label read: no warning
  EXPECT_TRUE(p.unused_warnings().empty()) << p.unused_warnings()[0];
  // two-bit parameters over [0, 2v]: ival 3 is 2v; an int variable takes the ival's last bit
  std::vector<Parameter> values = {value(0.2), value(0.005), value(0.5)};
  values[0].ival = 3;  // mu 0.4
  values[1].ival = 3;  // gradientStepSize 0.01
  values[2].ival = 2;  // doGradientDescent 0
  const Task applied = apply_task_params(t, values, {});
  EXPECT_DOUBLE_EQ(applied.sri.mu, 0.4);
  EXPECT_DOUBLE_EQ(applied.sri.gradient_step_size, 0.01);
  EXPECT_EQ(applied.sri.do_gradient_descent, 0);
  EXPECT_NE(t.sri.mu, 0.4);
}

TEST(ComponentLabels, AUnknownLabelOrTheDetectorsIsRefusedWithTheLabelsThereAre) {
  const std::string other = test::error_of([] {
    read_task(PFile::parse(task_text("int numTaskParams = 1;\nchar taskParamVariableName0[] = \"mu\";\n"
                                     "char taskParamComponentLabel0[] = \"ctlr\";\n"),
                           "labels.p"));
  });
  EXPECT_EQ(other, "labels.p:8:35: expected the label of a path, payload or sriController (`ctrl`), found `ctlr`");
  const std::string detector = test::error_of([] {
    read_task(PFile::parse(task_text("int numTaskParams = 1;\nchar taskParamVariableName0[] = \"mu\";\n"
                                     "char taskParamComponentLabel0[] = \"collider\";\n"),
                           "labels.p"));
  });
  EXPECT_EQ(detector,
            "labels.p:8:35: expected the label of a component that takes task parameters (the collisionDetector "
            "`collider` takes none)");
}

}  // namespace
}  // namespace d2k
