#include <gtest/gtest.h>

#include "d2k/io/param_reader.h"
#include "support/test_support.h"

namespace d2k {
namespace {

const std::vector<ParamSpec>& specs() {
  static const std::vector<ParamSpec> s = {
      real_param("vel", "m/s", "speed").require().positive(),
      real_param("mu", "-", "ratio").fallback_to(0.1).positive(),
      int_param("min", "fewest").fallback_to(0).at_least(0),
      real_param("colorR", "-", "red").fallback_to(1).within(0, 1),
      flag_param("on", "switch").fallback_to(1),
      text_param("label", "name").fallback_text("none"),
      int_param("dt", "in another context").require().in("evaluator"),
      vector_param("originPos", "m", "where").fallback_to(0),
  };
  return s;
}

std::string read_error(const std::string& text, const std::string& name) {
  const PFile p = PFile::parse(text, "t.p");
  const ParamReader r(p, "c", specs());
  return test::error_of([&] { r.real(name); });
}

TEST(ParamReader, DefaultsComeFromTheDeclaration) {
  const PFile p = PFile::parse("#c\ndouble vel = 2;\n#evaluator\nint dt = 3;\n", "t.p");
  const ParamReader r(p, "c", specs());
  EXPECT_EQ(r.real("vel"), 2);
  EXPECT_EQ(r.real("mu"), 0.1);
  EXPECT_EQ(r.integer("min"), 0);
  EXPECT_TRUE(r.flag("on"));
  EXPECT_EQ(r.text("label"), "none");
  EXPECT_EQ(r.integer("dt"), 3);  // read from #evaluator, the declaration's context
  EXPECT_EQ(r.vector("originPos"), Eigen::Vector3d::Zero());
  EXPECT_FALSE(r.given("mu"));
  EXPECT_THROW(r.real("undeclared"), std::logic_error);
}

TEST(ParamReader, RequiredAndRangeErrorsSayWhatWasExpected) {
  EXPECT_EQ(read_error("#c\n", "vel"), "t.p:1:1: missing required variable `double vel` in context #c");
  EXPECT_EQ(read_error("#c\ndouble vel = 0;\n", "vel"), "t.p:2:14: expected a positive `vel`, found 0.000000");
  EXPECT_EQ(read_error("#c\ndouble colorR = 2;\n", "colorR"), "t.p:2:17: expected `colorR` in 0..1, found 2.000000");
  const PFile p = PFile::parse("#c\nint min = -1;\n", "t.p");
  EXPECT_EQ(test::error_of([&] { ParamReader(p, "c", specs()).integer("min"); }),
            "t.p:2:11: expected `min` of at least 0, found -1");
  // the unchecked read leaves the range to the caller
  EXPECT_EQ(ParamReader(p, "c", specs()).integer_unchecked("min"), -1);
}

}  // namespace
}  // namespace d2k
