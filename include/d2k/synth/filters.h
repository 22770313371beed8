// cfgFilters (tutorial 5.2): checks on a configuration's own structure that the pm applies
// before spending a simulation on it, registered by their Darwin2K class names.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "d2k/io/pfile.h"
#include "d2k/model/configuration.h"
#include "d2k/model/mechanism.h"
#include "d2k/synth/pm_settings.h"

namespace d2k {

class CfgFilter {
 public:
  virtual ~CfgFilter() = default;
  // the Darwin2K class name
  virtual const char* name() const = 0;
  // reads the filter's variables from context ctx of the pm's p-file
  // @throws InputError when a variable is missing, mistyped or out of range
  virtual void read(const PFile& p, const std::string& ctx) = 0;
  // true when c passes; c must pass check_design
  virtual bool acceptable(const Configuration& c) const = 0;
  // a filter that judges the built mechanism says so: the pm then instantiates a design that
  // passed every acceptable(c) and asks acceptable(mech)
  virtual bool judges_mechanism() const { return false; }
  virtual bool acceptable(const Mechanism&) const { return true; }
};

// dofFilter: min <= effective DOFs <= max
class DofFilter : public CfgFilter {
 public:
  const char* name() const override { return "dofFilter"; }
  // int min, int max (both required, min <= max)
  void read(const PFile& p, const std::string& ctx) override;
  bool acceptable(const Configuration& c) const override;

  int min = 0;  // fewest effective DOFs
  int max = 0;  // most effective DOFs
};

// endPointFilter (the tutorial also spells it endPointFiter): min <= end effectors <= max
class EndPointFilter : public CfgFilter {
 public:
  const char* name() const override { return "endPointFilter"; }
  // int min, int max (both required, min <= max)
  void read(const PFile& p, const std::string& ctx) override;
  bool acceptable(const Configuration& c) const override;

  int min = 0;  // fewest end effectors
  int max = 0;  // most end effectors
};

// mobilityFilter (d2k's; not in Darwin2K): every tool can move in at least `min` independent
// directions (tool_mobility: the generic rank of its Jacobian, 6 for a full pose). A chain
// whose joints line up, e.g. roll joints in a row, counts its joints in dofFilter but cannot
// follow a path that fixes the tool's orientation; this rejects it before a simulation.
class MobilityFilter : public CfgFilter {
 public:
  const char* name() const override { return "mobilityFilter"; }
  // int min (required, 0..6), int includeBase (default 0: a base's own joints, e.g. a rover's
  // or a free flyer's, do not count)
  void read(const PFile& p, const std::string& ctx) override;
  bool acceptable(const Configuration&) const override { return true; }
  bool judges_mechanism() const override { return true; }
  bool acceptable(const Mechanism& mech) const override;
  int min = 0;               // fewest independent tool directions, 0..6
  bool include_base = false;
};

// moduleRedundancyFilter: no attachment may join an illegal pair
class ModuleRedundancyFilter : public CfgFilter {
 public:
  // a parent of type parent_type holding, at parent_connector, a child of type child_type at
  // child_connector; -1 matches any connector
  struct IllegalPair {
    std::string parent_type;   // moduleName1_<i>
    std::string child_type;    // moduleName2_<i>
    int parent_connector = -1;  // connectorID1_<i>
    int child_connector = -1;   // connectorID2_<i>
  };

  const char* name() const override { return "moduleRedundancyFilter"; }
  // int numIllegalPairs (required, 0..kMaxIllegalPairs); per pair i, char moduleName1_<i>[] and
  // moduleName2_<i>[] (required, registered module types) and int connectorID1_<i>,
  // connectorID2_<i> (default -1, else a connector id of that type)
  void read(const PFile& p, const std::string& ctx) override;
  bool acceptable(const Configuration& c) const override;

  static constexpr int kMaxIllegalPairs = 10000;
  std::vector<IllegalPair> pairs;  // in p-file order
};

// effective DOFs: each module's declared num_dofs (6 for virtualBase) times the number of times
// it is instantiated (paths from the base: shared subgraphs count once per path); saturates at
// UINT64_MAX. Equals Mechanism::num_dofs without instantiating.
std::uint64_t count_dofs(const Configuration& c);
// end effectors: tool modules, each times the number of paths from the base to it
std::uint64_t count_end_points(const Configuration& c);

// the registered class names: dofFilter, endPointFilter, endPointFiter, mobilityFilter,
// moduleRedundancyFilter
const std::vector<std::string>& cfg_filter_names();
// a new filter of that class (not yet read), or nullptr when no filter has that name
std::unique_ptr<CfgFilter> make_cfg_filter(const std::string& class_name);

// the enabled filters of specs (read_pm_settings' #filter<N> contexts), each read from its
// context of p
// @throws InputError at the `class` value naming no cfgFilter, or a filter's read() error
std::vector<std::unique_ptr<CfgFilter>> make_cfg_filters(const std::vector<FilterSpec>& specs, const PFile& p);

}  // namespace d2k
