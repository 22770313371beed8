// d2k check: validate Darwin2K text files, their syntax and their meaning, and say what each
// one holds. The kind of file comes from its name (.p p-file, .l configuration, population or
// module DB, .db or componentDB* component database) or, failing that, from its first word; a
// p-file is a pm's when it names evalParamFile and an evaluator's when it has #evaluator. A
// problem is reported and checking goes on with the next step that does not depend on it.
#include <algorithm>
#include <cctype>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>

#include "commands.h"
#include "d2k/io/component_db_file.h"
#include "d2k/io/configuration_file.h"
#include "d2k/io/pfile.h"
#include "d2k/model/instantiate.h"
#include "d2k/model/module_type.h"
#include "d2k/sim/task.h"
#include "d2k/synth/filters.h"
#include "d2k/synth/module_db.h"
#include "d2k/synth/pm_settings.h"
#include "options.h"
#include "robot_input.h"

namespace d2k::cli {
namespace {

enum class Kind { PFile, Lisp, ComponentDB };

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

Kind kind_of(const std::string& path, const std::string& text) {
  const std::string base = path.substr(path.find_last_of('/') + 1);
  if (ends_with(base, ".p")) return Kind::PFile;
  if (ends_with(base, ".l")) return Kind::Lisp;
  if (ends_with(base, ".db") || base.rfind("componentDB", 0) == 0) return Kind::ComponentDB;
  // sniff: skip space and comments, look at the first word
  size_t i = 0;
  while (i < text.size()) {
    if (std::isspace(static_cast<unsigned char>(text[i]))) {
      ++i;
    } else if (text.compare(i, 2, "//") == 0 || text[i] == ';') {
      i = text.find('\n', i);
      if (i == std::string::npos) break;
    } else if (text.compare(i, 2, "/*") == 0) {
      i = text.find("*/", i);
      if (i == std::string::npos) break;
      i += 2;
    } else {
      break;
    }
  }
  if (i < text.size() && text[i] == '(') return Kind::Lisp;
  for (const char* word : {"context", "componentList", "rotaryActuator", "gearBox", "material", "leadScrew"}) {
    if (text.compare(i, std::char_traits<char>::length(word), word) == 0) return Kind::ComponentDB;
  }
  return Kind::PFile;
}

std::string summary(const Configuration& c) {
  int dofs = 0;
  std::map<std::string, int> types;
  for (const auto& m : c.modules) {
    const ModuleType& t = module_type_of(m);
    dofs += t.num_dofs;
    ++types[m.type];
  }
  std::string s = std::to_string(c.modules.size()) + " modules (";
  bool first = true;
  for (const auto& [name, n] : types) {
    s += (first ? "" : ", ") + (n > 1 ? std::to_string(n) + " x " : "") + name;
    first = false;
  }
  return s + "), " + std::to_string(dofs) + " DOF in the graph, " + std::to_string(c.task_params.size()) +
         " task parameters";
}

// how many top-level S-expressions text holds, counting no further than `limit`
int top_level_forms(const std::string& text, int limit) {
  int forms = 0, depth = 0;
  bool in_atom = false;
  for (size_t i = 0; i < text.size() && forms < limit; ++i) {
    const char c = text[i];
    if (c == ';') {
      while (i < text.size() && text[i] != '\n') ++i;
      in_atom = false;
    } else if (c == '(') {
      forms += depth == 0;
      ++depth;
      in_atom = false;
    } else if (c == ')') {
      depth = depth > 0 ? depth - 1 : 0;
      in_atom = false;
    } else if (std::isspace(static_cast<unsigned char>(c))) {
      in_atom = false;
    } else if (!in_atom) {
      forms += depth == 0;
      in_atom = true;
    }
  }
  return forms;
}

// a check of several files that goes on after a problem: each step that can fail on its own is
// run by step(), which reports an InputError as the problem it is and counts it
class Checker {
 public:
  Checker(std::string components, bool strict) : components_(std::move(components)), strict_(strict) {}

  int problems() const { return problems_; }

  void file(const std::string& path) {
    step([&] {
      const std::string text = read_text_file(path);
      switch (kind_of(path, text)) {
        case Kind::PFile: pfile(path); break;
        case Kind::ComponentDB: component_db(path); break;
        case Kind::Lisp: lisp(path, text); break;
      }
    });
  }

 private:
  // runs f; an InputError is reported and counted; returns whether f finished
  template <class F>
  bool step(F&& f) {
    try {
      f();
      return true;
    } catch (const InputError& e) {
      std::cerr << e.what() << "\n";
      ++problems_;
      return false;
    }
  }

  const ComponentDB& catalog() {
    if (!catalog_) catalog_ = read_component_db(components_);
    return *catalog_;
  }

  // p-files: a pm (it names its evaluator), an evaluator (it has #evaluator) or any other
  void pfile(const std::string& path) {
    const PFile p = PFile::read(path);
    const auto contexts = p.contexts();
    if (std::find(contexts.begin(), contexts.end(), "evaluator") != contexts.end()) {
      evaluator(path);
      return;
    }
    if (PFile(p).has("", "evalParamFile")) {
      pm(path);
      return;
    }
    std::cout << path << ": p-file with " << contexts.size() << " context" << (contexts.size() == 1 ? "" : "s");
    std::string names;
    for (const auto& c : contexts) names += " " + (c.empty() ? std::string("(global)") : "#" + c);
    std::cout << ":" << names << "\n";
  }

  // variables no reader asked for: warnings, and problems with --strict
  void unused(const PFile& p) {
    const int unknown = report_unused_variables(p, strict_);
    if (strict_) problems_ += unknown;
  }

  // an evaluator p-file read as d2k eval reads it: classes, required variables, the files it names
  std::optional<Task> evaluator(const std::string& path) {
    std::optional<Task> task;
    const PFile p = PFile::read(path);
    if (!step([&] { task = read_task(p); })) return task;
    unused(p);
    std::cout << path << ": evaluator p-file (" << task->eval_type << ", " << (task->dynamic ? "dynamic" : "kinematic")
              << "): " << task->paths.size() << " paths in " << task->num_groups() << " groups, "
              << task->payloads.size() << " payloads, " << task->task_params.size() << " task parameters\n";
    return task;
  }

  // a pm p-file: its settings, metrics and filters, and every file it names
  void pm(const std::string& path) {
    const PFile p = PFile::read(path);
    std::optional<PmSettings> s;
    if (!step([&] { s = read_pm_settings(p); })) return;
    step([&] { make_cfg_filters(s->filters, p); });
    for (size_t i = 0; i < s->metrics.size(); ++i) step([&] { threshold(p, s->metrics[i], "metric" + std::to_string(i)); });
    unused(p);
    std::optional<Task> task;
    step([&] { task = evaluator(s->eval_param_file); });
    if (task && static_cast<int>(task->task_params.size()) != s->num_task_params) {
      step([&] {
        throw InputError(p.value_location("", "numTaskParams"),
                         "expected numTaskParams to match the evaluator's " + std::to_string(task->task_params.size()) +
                             ", found " + std::to_string(s->num_task_params));
      });
    }
    std::optional<ComponentDB> db;
    step([&] { db = read_component_db(s->component_db_filename); });
    if (db) {
      step([&] { module_db(s->module_db_filename, &*db); });
      step([&] { designs(s->kernel_filename, read_text_file(s->kernel_filename), *db); });
    }
    std::cout << path << ": pm p-file with " << s->metrics.size() << " metrics, " << s->filters.size()
              << " filters, popSize " << s->pop_size << "\n";
  }

  // a requirement that min..max clips away can never be decided by the raw value
  static void threshold(const PFile& p, const MetricSpec& m, const std::string& ctx) {
    if (m.op == Comparison::Nop || (m.thresh >= m.min && m.thresh <= m.max)) return;
    std::ostringstream msg;
    msg << "expected `thresh` within `min`..`max` (" << m.min << ".." << m.max << ") of " << m.name
        << ", since values are clipped to that range, found " << m.thresh;
    throw InputError(p.value_location(ctx, "thresh"), msg.str());
  }

  void component_db(const std::string& path) {
    const ComponentDB db = read_component_db(path);
    std::cout << path << ": componentDB with " << db.motors.size() << " rotaryActuators, " << db.gearboxes.size()
              << " gearBoxes, " << db.materials.size() << " materials, " << db.lead_screws.size() << " leadScrews, "
              << db.lists.size() << " component lists, " << db.contexts.size() << " contexts\n";
  }

  // a module DB: every entry built with the catalog, as the pm would insert it
  void module_db(const std::string& path, const ComponentDB* db) {
    const ModuleDB mdb = read_module_db(path);
    if (!db) db = &catalog();
    int good = 0;
    for (const Module& m : mdb.modules) good += step([&] { instantiate(alone(m), *db); });
    std::cout << path << ": module DB with " << mdb.modules.size() << " modules, " << good << " of them build\n";
  }

  // a module DB entry as a configuration: a base alone, anything else on a fixedBase
  static Configuration alone(const Module& m) {
    Configuration c;
    if (module_type_of(m).family != ModuleFamily::Base) {
      Module base;
      base.type = "fixedBase";
      base.where = m.where;
      Attachment a;
      a.child_module = 1;
      base.attachments.push_back(a);
      c.modules.push_back(base);
    }
    c.modules.push_back(m);
    return c;
  }

  static bool is_module_db_name(const std::string& path) {
    std::string base = path.substr(path.find_last_of('/') + 1);
    std::transform(base.begin(), base.end(), base.begin(), [](unsigned char c) { return std::tolower(c); });
    return base.find("moduledb") != std::string::npos;
  }

  void lisp(const std::string& path, const std::string& text) {
    if (is_module_db_name(path)) {
      module_db(path, nullptr);
      return;
    }
    designs(path, text, catalog());
  }

  // a configuration or a population; every design instantiated with the catalog
  void designs(const std::string& path, const std::string& text, const ComponentDB& db) {
    // a configuration is a module list and perhaps task parameters: at most two forms
    if (top_level_forms(text, 3) <= 2) {
      const Configuration c = read_configuration(path);
      const Mechanism mech = instantiate(c, db);
      std::cout << path << ": configuration with " << summary(c) << "; instantiates to " << mech.bodies.size()
                << " bodies, " << mech.num_dofs << " DOF, " << mech.end_effectors.size() << " end effectors, "
                << mech.total_mass() << " kg\n";
      return;
    }
    const std::vector<PopulationEntry> pop = read_population(path);
    size_t with_metrics = 0, good = 0;
    for (const auto& e : pop) {
      good += step([&] { instantiate(e.config, db); });
      with_metrics += !e.metrics.empty();
    }
    std::cout << path << ": population of " << pop.size() << " configurations (" << with_metrics
              << " with metric values), " << (good == pop.size() ? std::string("all") : std::to_string(good))
              << " instantiate\n";
  }

  std::string components_;
  bool strict_;
  std::optional<ComponentDB> catalog_;
  int problems_ = 0;
};

}  // namespace

int run_check(const Args& args) {
  const Options o = parse_options(args, {"--components"}, {"--strict"});
  if (o.positional.empty()) throw UsageError("expected at least one FILE");
  Checker c(o.get("--components", default_components_path()), o.has("--strict"));
  for (const auto& path : o.positional) c.file(path);
  return c.problems() > 0 ? kBadInput : kOk;
}

}  // namespace d2k::cli
