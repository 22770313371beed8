#include "d2k/synth/filters.h"

#include <limits>

#include "d2k/model/mobility.h"
#include "d2k/model/module_type.h"
#include "settings_text.h"

namespace d2k {
namespace {

using settings_text::bad_value;

// required min and max with min <= max
void read_range(const PFile& p, const std::string& ctx, int& min, int& max) {
  min = p.get_int(ctx, "min");
  max = p.get_int(ctx, "max");
  if (min > max) {
    bad_value(p, ctx, "max", "expected `max` of at least " + std::to_string(min) + " (`min`), found " +
                                 std::to_string(max));
  }
}

std::uint64_t saturating_add(std::uint64_t x, std::uint64_t y) {
  return x > std::numeric_limits<std::uint64_t>::max() - y ? std::numeric_limits<std::uint64_t>::max() : x + y;
}

std::uint64_t saturating_mul(std::uint64_t x, std::uint64_t y) {
  if (x != 0 && y > std::numeric_limits<std::uint64_t>::max() / x) return std::numeric_limits<std::uint64_t>::max();
  return x * y;
}

// per module, how many times instantiation builds it: the number of paths from the base
std::vector<std::uint64_t> instance_counts(const Configuration& c) {
  std::vector<std::uint64_t> count(c.modules.size(), 0);
  if (!c.modules.empty()) count[0] = 1;
  for (std::size_t i = 0; i < c.modules.size(); ++i)
    for (const Attachment& a : c.modules[i].attachments) count[a.child_module] = saturating_add(count[a.child_module], count[i]);
  return count;
}

bool within(std::uint64_t n, int min, int max) {
  return n >= static_cast<std::uint64_t>(std::max(min, 0)) && max >= 0 && n <= static_cast<std::uint64_t>(max);
}

// a module type name, checked against the registry
std::string module_type_name(const PFile& p, const std::string& ctx, const std::string& var) {
  const std::string name = p.get_string(ctx, var);
  if (!find_module_type(name)) {
    std::string names;
    for (const auto& t : module_types()) names += (names.empty() ? "" : ", ") + t.name;
    bad_value(p, ctx, var, "expected " + quoted(var) + " to name a module type (" + names + "), found " + quoted(name));
  }
  return name;
}

// -1 or a connector id of the type
int connector_id(const PFile& p, const std::string& ctx, const std::string& var, const std::string& type) {
  const int id = p.get_int(ctx, var, -1);
  const int n = find_module_type(type)->num_connectors;
  if (id < -1 || id >= n) {
    bad_value(p, ctx, var, "expected " + quoted(var) + " of -1 (any) or a connector id of " + type + " in 0.." +
                               std::to_string(n - 1) + ", found " + std::to_string(id));
  }
  return id;
}

}  // namespace

std::uint64_t count_dofs(const Configuration& c) {
  const std::vector<std::uint64_t> count = instance_counts(c);
  std::uint64_t dofs = 0;
  for (std::size_t i = 0; i < c.modules.size(); ++i) {
    const std::uint64_t per = static_cast<std::uint64_t>(module_type_of(c.modules[i]).num_dofs);
    dofs = saturating_add(dofs, saturating_mul(per, count[i]));
  }
  return dofs;
}

std::uint64_t count_end_points(const Configuration& c) {
  const std::vector<std::uint64_t> count = instance_counts(c);
  std::uint64_t tools = 0;
  for (std::size_t i = 0; i < c.modules.size(); ++i)
    if (module_type_of(c.modules[i]).family == ModuleFamily::Tool) tools = saturating_add(tools, count[i]);
  return tools;
}

void DofFilter::read(const PFile& p, const std::string& ctx) { read_range(p, ctx, min, max); }

bool DofFilter::acceptable(const Configuration& c) const { return within(count_dofs(c), min, max); }

void EndPointFilter::read(const PFile& p, const std::string& ctx) { read_range(p, ctx, min, max); }

bool EndPointFilter::acceptable(const Configuration& c) const { return within(count_end_points(c), min, max); }

void MobilityFilter::read(const PFile& p, const std::string& ctx) {
  min = p.get_int(ctx, "min");
  if (min < 0 || min > 6) bad_value(p, ctx, "min", "expected `min` between 0 and 6, found " + std::to_string(min));
  include_base = p.get_flag(ctx, "includeBase", false);
}

bool MobilityFilter::acceptable(const Mechanism& mech) const {
  for (const EndEffector& e : mech.end_effectors)
    if (tool_mobility(mech, e, include_base) < min) return false;
  return true;
}

void ModuleRedundancyFilter::read(const PFile& p, const std::string& ctx) {
  const int n = p.get_int(ctx, "numIllegalPairs");
  if (n < 0 || n > kMaxIllegalPairs) {
    bad_value(p, ctx, "numIllegalPairs", "expected `numIllegalPairs` between 0 and " +
                                             std::to_string(kMaxIllegalPairs) + ", found " + std::to_string(n));
  }
  pairs.clear();
  for (int i = 0; i < n; ++i) {
    const std::string k = std::to_string(i);
    IllegalPair pair;
    pair.parent_type = module_type_name(p, ctx, "moduleName1_" + k);
    pair.child_type = module_type_name(p, ctx, "moduleName2_" + k);
    pair.parent_connector = connector_id(p, ctx, "connectorID1_" + k, pair.parent_type);
    pair.child_connector = connector_id(p, ctx, "connectorID2_" + k, pair.child_type);
    pairs.push_back(std::move(pair));
  }
}

bool ModuleRedundancyFilter::acceptable(const Configuration& c) const {
  for (const Module& m : c.modules) {
    for (const Attachment& a : m.attachments) {
      const Module& child = c.modules[a.child_module];
      for (const IllegalPair& pair : pairs) {
        if (m.type == pair.parent_type && child.type == pair.child_type &&
            (pair.parent_connector < 0 || pair.parent_connector == a.parent_connector) &&
            (pair.child_connector < 0 || pair.child_connector == a.child_connector))
          return false;
      }
    }
  }
  return true;
}

const std::vector<std::string>& cfg_filter_names() {
  static const std::vector<std::string> names = {"dofFilter", "endPointFilter", "endPointFiter",
                                                 "mobilityFilter", "moduleRedundancyFilter"};
  return names;
}

std::unique_ptr<CfgFilter> make_cfg_filter(const std::string& class_name) {
  if (class_name == "dofFilter") return std::make_unique<DofFilter>();
  // the tutorial spells it both ways
  if (class_name == "endPointFilter" || class_name == "endPointFiter") return std::make_unique<EndPointFilter>();
  if (class_name == "mobilityFilter") return std::make_unique<MobilityFilter>();
  if (class_name == "moduleRedundancyFilter") return std::make_unique<ModuleRedundancyFilter>();
  return nullptr;
}

std::vector<std::unique_ptr<CfgFilter>> make_cfg_filters(const std::vector<FilterSpec>& specs, const PFile& p) {
  std::vector<std::unique_ptr<CfgFilter>> filters;
  for (const FilterSpec& spec : specs) {
    if (!spec.enabled) continue;
    std::unique_ptr<CfgFilter> f = make_cfg_filter(spec.class_name);
    if (!f) {
      std::string names;
      for (const auto& k : cfg_filter_names()) names += (names.empty() ? "" : ", ") + k;
      bad_value(p, spec.context, "class",
                "expected a cfgFilter class (" + names + ") for `class`, found " + quoted(spec.class_name));
    }
    f->read(p, spec.context);
    filters.push_back(std::move(f));
  }
  return filters;
}

}  // namespace d2k
