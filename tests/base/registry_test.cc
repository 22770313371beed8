#include <gtest/gtest.h>

#include "d2k/base/registry.h"

namespace d2k {
namespace {

TEST(Registry, FindsByNameInRegistrationOrder) {
  Registry<int> r("widget");
  const int& a = r.add({"alpha", "the first", {}, {}, {}}, 1);
  r.add({"beta", "the second", {}, {}, {}}, 2);
  EXPECT_EQ(r.size(), 2u);
  EXPECT_EQ(r.find("alpha"), &a);
  EXPECT_EQ(*r.find("beta"), 2);
  EXPECT_EQ(r.find("gamma"), nullptr);
  EXPECT_EQ(r.info("beta")->doc, "the second");
  EXPECT_EQ(r.names(), (std::vector<std::string>{"alpha", "beta"}));
  EXPECT_EQ(r.names_text(), "alpha, beta");
  // pointers survive later registrations
  for (int i = 0; i < 1000; ++i) r.add({"w" + std::to_string(i), "", {}, {}, {}}, i);
  EXPECT_EQ(r.find("alpha"), &a);
  EXPECT_EQ(a, 1);
}

TEST(Registry, DuplicateNamesBothOrigins) {
  Registry<int> r("metric");
  r.add({"massMetric", "", {}, {}, {}}, 1);
  EXPECT_EQ(r.info("massMetric")->origin, "built in");
  OriginScope scope("plugin /tmp/libmine.so");
  try {
    r.add({"massMetric", "", {}, {}, {}}, 2);
    FAIL() << "a duplicate name was accepted";
  } catch (const RegistryError& e) {
    EXPECT_STREQ(e.what(), "metric `massMetric` from plugin /tmp/libmine.so is already registered by built in");
  }
  EXPECT_EQ(*r.find("massMetric"), 1);
  r.add({"myMetric", "", {}, {}, {}}, 3);
  EXPECT_EQ(r.info("myMetric")->origin, "plugin /tmp/libmine.so");
}

TEST(Registry, OriginScopeRestoresTheOriginBefore) {
  {
    OriginScope outer("plugin a.so");
    {
      OriginScope inner("plugin b.so");
      EXPECT_EQ(registration_origin(), "plugin b.so");
    }
    EXPECT_EQ(registration_origin(), "plugin a.so");
  }
  EXPECT_EQ(registration_origin(), "built in");
}

TEST(ParamSpec, DeclarationsSayDefaultRangeAndVariables) {
  const ParamSpec vel = real_param("vel", "m/s", "speed").require().positive().settable();
  EXPECT_TRUE(vel.required);
  EXPECT_TRUE(vel.task_param);
  EXPECT_EQ(default_text(vel), "required");
  EXPECT_EQ(vel.range.text(), "> 0");
  EXPECT_FALSE(vel.range.contains(0));
  EXPECT_FALSE(vel.range.contains(std::numeric_limits<double>::infinity()));
  EXPECT_TRUE(vel.range.contains(1e-9));

  const ParamSpec colour = real_param("colorR", "-", "red").fallback_to(1).within(0, 1);
  EXPECT_EQ(default_text(colour), "default 1");
  EXPECT_EQ(colour.range.text(), "0..1");
  EXPECT_TRUE(colour.range.contains(0));
  EXPECT_FALSE(colour.range.contains(1.5));

  EXPECT_EQ(int_param("n", "").at_least(0).range.text(), ">= 0");
  EXPECT_FALSE(int_param("n", "").range.bounded());
  EXPECT_EQ(default_text(int_param("np", "")), "optional");
  EXPECT_EQ(default_text(text_param("label", "").fallback_text("")), "default \"\"");
  EXPECT_EQ(default_text(flag_param("on", "").fallback_to(1)), "default 1");
  EXPECT_EQ(variable_names(vector_param("originPos", "m", "")),
            (std::vector<std::string>{"originPosX", "originPosY", "originPosZ"}));
  EXPECT_EQ(variable_names(quaternion_param("initialQ", "")).back(), "initialQK");
  const std::vector<ParamSpec> specs = {vel, colour};
  EXPECT_EQ(find_param(specs, "colorR"), &specs[1]);
  EXPECT_EQ(find_param(specs, "colorG"), nullptr);
}

}  // namespace
}  // namespace d2k
