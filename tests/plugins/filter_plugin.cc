// A test plugin: one cfgFilter, maxModulesFilter, refusing configurations of more than `max`
// modules. tests/plugins/CMakeLists.txt also builds it as the plugins the loader refuses.
#include "d2k/plugin.h"

#include "d2k/io/param_reader.h"

namespace {

class MaxModulesFilter : public d2k::CfgFilter {
 public:
  const char* name() const override { return "maxModulesFilter"; }
  void read(const d2k::PFile& p, const std::string& ctx) override {
    max = d2k::ParamReader(p, ctx, d2k::cfg_filter_registry().info(name())->params).integer("max");
  }
  bool acceptable(const d2k::Configuration& c) const override { return static_cast<int>(c.modules.size()) <= max; }

  int max = 0;
};

[[maybe_unused]] void register_types() {
#ifdef D2K_TEST_PLUGIN_NAME
  const char* name = D2K_TEST_PLUGIN_NAME;  // the duplicate: a built-in's name
#else
  const char* name = "maxModulesFilter";
#endif
  d2k::cfg_filter_registry().add(
      {name, "at most `max` modules", {d2k::int_param("max", "most modules").require().at_least(1)}, {}, {}},
      [] { return std::unique_ptr<d2k::CfgFilter>(new MaxModulesFilter); });
}

}  // namespace

#ifndef D2K_TEST_PLUGIN_NO_ENTRY
D2K_PLUGIN(register_types)
#endif
