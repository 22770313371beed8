#include "d2k/synth/checkpoint.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "d2k/io/configuration_file.h"
#include "d2k/io/input_error.h"

namespace d2k {
namespace {

using nlohmann::json;

constexpr int kVersion = 1;
// a checkpoint holds at most the initial population as text: far below this
constexpr std::uintmax_t kMaxCheckpointBytes = std::uintmax_t{1} << 30;

const char* phase_name(RunPhase p) {
  switch (p) {
    case RunPhase::Initial: return "initial";
    case RunPhase::Steady: return "steady";
    case RunPhase::Finished: return "finished";
  }
  return "";
}

// JSON has no NaN or infinity: a failed metric is null, an infinite one "inf" or "-inf"
json metrics_json(const std::vector<double>& raw) {
  json a = json::array();
  for (double v : raw) {
    if (std::isnan(v)) a.push_back(nullptr);
    else if (std::isinf(v)) a.push_back(v > 0 ? "inf" : "-inf");
    else a.push_back(v);
  }
  return a;
}

json individuals_json(const std::vector<Individual>& inds) {
  json a = json::array();
  for (const auto& i : inds) {
    a.push_back({{"birth", i.birth},
                 {"failed", i.failed},
                 {"reason", i.reason},
                 {"metrics", metrics_json(i.raw)},
                 {"configuration", write_configuration(i.config)}});
  }
  return a;
}

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw InputError({file_, 0, 0}, "expected " + what + " for checkpoint key " + d2k::quoted(key));
  }

  const json& at(const json& obj, const std::string& key) const {
    if (!obj.is_object() || !obj.contains(key)) fail(key, "a value");
    return obj.at(key);
  }
  template <class T>
  T get(const json& obj, const std::string& key, const char* what) const {
    const json& v = at(obj, key);
    try {
      return v.get<T>();
    } catch (const json::exception&) {
      fail(key, what);
    }
  }
  std::int64_t count(const json& obj, const std::string& key, std::int64_t lo) const {
    const json& v = at(obj, key);
    if (!v.is_number_integer() || v.get<std::int64_t>() < lo) fail(key, "an integer of at least " + std::to_string(lo));
    return v.get<std::int64_t>();
  }

  std::vector<Individual> individuals(const json& obj, const std::string& key) const {
    const json& a = at(obj, key);
    if (!a.is_array()) fail(key, "an array of designs");
    std::vector<Individual> out;
    for (size_t k = 0; k < a.size(); ++k) {
      const std::string name = key + "[" + std::to_string(k) + "]";
      Individual ind;
      ind.birth = static_cast<std::uint64_t>(count(a[k], "birth", 0));
      ind.failed = get<bool>(a[k], "failed", "true or false");
      ind.reason = get<std::string>(a[k], "reason", "a string");
      const json& m = at(a[k], "metrics");
      if (!m.is_array()) fail(name + ".metrics", "an array of numbers, \"inf\", \"-inf\" or null");
      for (const auto& v : m) {
        if (v.is_null()) ind.raw.push_back(std::nan(""));
        else if (v.is_number()) ind.raw.push_back(v.get<double>());
        else if (v == "inf" || v == "-inf") ind.raw.push_back(v == "inf" ? INFINITY : -INFINITY);
        else fail(name + ".metrics", "an array of numbers, \"inf\", \"-inf\" or null");
      }
      ind.config = parse_configuration(get<std::string>(a[k], "configuration", "a string"), file_ + ": " + name);
      out.push_back(std::move(ind));
    }
    return out;
  }

 private:
  std::string file_;
};

}  // namespace

std::uint64_t text_hash(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  return h;
}

std::string checkpoint_text(const Checkpoint& c) {
  json t = {{"group", c.tracker.group},
            {"nextIndex", c.tracker.next_index},
            {"groupStart", c.tracker.group_start},
            {"firstFeasible", c.tracker.first_feasible ? json(*c.tracker.first_feasible) : json(nullptr)},
            {"stopped", c.tracker.stopped}};
  json j = {{"d2kCheckpoint", kVersion},
            {"pmFile", c.pm_file},
            {"pmHash", c.pm_hash},
            {"seed", c.seed},
            {"budget", c.budget ? json(*c.budget) : json(nullptr)},
            {"randomSearch", c.random_search},
            {"phase", phase_name(c.phase)},
            {"nextBirth", c.next_birth},
            {"creationTries", c.creation_tries},
            {"evaluations", c.evaluations},
            {"tracker", t},
            {"lastPopLog", c.last_pop_log},
            {"lastOptimalLog", c.last_optimal_log},
            {"elapsedSeconds", c.elapsed_seconds},
            {"evaluationSeconds", c.evaluation_seconds},
            {"stop", c.stop},
            {"firstFeasibleAll", c.first_feasible_all ? json(*c.first_feasible_all) : json(nullptr)},
            {"population", individuals_json(c.population)},
            {"pending", individuals_json(c.pending)}};
  return j.dump(1) + "\n";
}

Checkpoint parse_checkpoint(const std::string& text, const std::string& file) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    // byte offset -> line and column
    int line = 1, col = 1;
    for (size_t i = 0; i + 1 < e.byte && i < text.size(); ++i) {
      if (text[i] == '\n') ++line, col = 1;
      else ++col;
    }
    throw InputError({file, line, col}, "expected a d2k checkpoint (JSON), found malformed JSON");
  }
  const Reader r(file);
  if (!j.is_object() || !j.contains("d2kCheckpoint") || j["d2kCheckpoint"] != kVersion) {
    throw InputError({file, 0, 0}, "expected a d2k checkpoint of version " + std::to_string(kVersion));
  }
  Checkpoint c;
  c.pm_file = r.get<std::string>(j, "pmFile", "a string");
  c.pm_hash = r.get<std::uint64_t>(j, "pmHash", "an unsigned integer");
  c.seed = r.get<std::uint64_t>(j, "seed", "an unsigned integer");
  if (!r.at(j, "budget").is_null()) c.budget = static_cast<int>(r.count(j, "budget", 1));
  c.random_search = r.get<bool>(j, "randomSearch", "true or false");
  const std::string phase = r.get<std::string>(j, "phase", "a string");
  if (phase == "initial") c.phase = RunPhase::Initial;
  else if (phase == "steady") c.phase = RunPhase::Steady;
  else if (phase == "finished") c.phase = RunPhase::Finished;
  else r.fail("phase", "initial, steady or finished");
  c.next_birth = static_cast<std::uint64_t>(r.count(j, "nextBirth", 0));
  c.creation_tries = static_cast<int>(r.count(j, "creationTries", 0));
  c.evaluations = r.count(j, "evaluations", 0);
  const json& t = r.at(j, "tracker");
  c.tracker.group = static_cast<int>(r.count(t, "group", 0));
  c.tracker.next_index = r.count(t, "nextIndex", 0);
  c.tracker.group_start = r.count(t, "groupStart", 0);
  if (!r.at(t, "firstFeasible").is_null()) c.tracker.first_feasible = r.count(t, "firstFeasible", 0);
  c.tracker.stopped = r.get<bool>(t, "stopped", "true or false");
  c.last_pop_log = r.count(j, "lastPopLog", -1);
  c.last_optimal_log = r.count(j, "lastOptimalLog", -1);
  c.elapsed_seconds = r.get<double>(j, "elapsedSeconds", "a number");
  c.evaluation_seconds = r.get<double>(j, "evaluationSeconds", "a number");
  c.stop = r.get<std::string>(j, "stop", "a string");
  if (!r.at(j, "firstFeasibleAll").is_null()) c.first_feasible_all = r.count(j, "firstFeasibleAll", 0);
  c.population = r.individuals(j, "population");
  c.pending = r.individuals(j, "pending");
  return c;
}

Checkpoint read_checkpoint(const std::string& path) {
  return parse_checkpoint(read_text_file(path, kMaxCheckpointBytes), path);
}

}  // namespace d2k
