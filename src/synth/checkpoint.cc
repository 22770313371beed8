#include "d2k/synth/checkpoint.h"

#include "checkpoint_json.h"

namespace d2k {
namespace {

using nlohmann::json;

constexpr int kVersion = 1;

const char* phase_name(RunPhase p) {
  switch (p) {
    case RunPhase::Initial: return "initial";
    case RunPhase::Steady: return "steady";
    case RunPhase::Finished: return "finished";
  }
  return "";
}

}  // namespace

std::uint64_t text_hash(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  return h;
}

namespace checkpoint_json {

json state_json(const CheckpointState& c) {
  json t = {{"group", c.tracker.group},
            {"nextIndex", c.tracker.next_index},
            {"groupStart", c.tracker.group_start},
            {"firstFeasible", c.tracker.first_feasible ? json(*c.tracker.first_feasible) : json(nullptr)},
            {"stopped", c.tracker.stopped}};
  return {{"d2kCheckpoint", kVersion},
          {"pmFile", c.pm_file},
          {"pmHash", c.pm_hash},
          {"seed", c.seed},
          {"budget", c.budget ? json(*c.budget) : json(nullptr)},
          {"randomSearch", c.random_search},
          {"phase", phase_name(c.phase)},
          {"commit", c.commit},
          {"nextBirth", c.next_birth},
          {"creationTries", c.creation_tries},
          {"evaluations", c.evaluations},
          {"tracker", t},
          {"lastPopLog", c.last_pop_log},
          {"lastOptimalLog", c.last_optimal_log},
          {"elapsedSeconds", c.elapsed_seconds},
          {"evaluationSeconds", c.evaluation_seconds},
          {"stop", c.stop},
          {"firstFeasibleAll", c.first_feasible_all ? json(*c.first_feasible_all) : json(nullptr)}};
}

CheckpointState read_state(const json& j, const Reader& r) {
  CheckpointState c;
  c.pm_file = r.text(j, "", "pmFile");
  c.pm_hash = r.unsigned64(j, "", "pmHash");
  c.seed = r.unsigned64(j, "", "seed");
  if (!r.at(j, "", "budget").is_null()) c.budget = static_cast<int>(r.integer(j, "", "budget", 1, INT_MAX));
  c.random_search = r.flag(j, "", "randomSearch");
  const std::string phase = r.text(j, "", "phase");
  if (phase == "initial") c.phase = RunPhase::Initial;
  else if (phase == "steady") c.phase = RunPhase::Steady;
  else if (phase == "finished") c.phase = RunPhase::Finished;
  else r.fail_value("/phase", "initial, steady or finished", j["phase"]);
  // absent in checkpoints written before the journal: no record follows them
  if (j.contains("commit")) c.commit = r.integer(j, "", "commit", 0, INT64_MAX);
  c.next_birth = static_cast<std::uint64_t>(r.integer(j, "", "nextBirth", 0, INT64_MAX));
  c.creation_tries = static_cast<int>(r.integer(j, "", "creationTries", 0, INT_MAX));
  c.evaluations = r.integer(j, "", "evaluations", 0, INT64_MAX);
  const json& t = r.at(j, "", "tracker");
  c.tracker.group = static_cast<int>(r.integer(t, "/tracker", "group", 0, INT_MAX));
  c.tracker.next_index = r.integer(t, "/tracker", "nextIndex", 0, INT64_MAX);
  c.tracker.group_start = r.integer(t, "/tracker", "groupStart", 0, INT64_MAX);
  if (!r.at(t, "/tracker", "firstFeasible").is_null()) {
    c.tracker.first_feasible = r.integer(t, "/tracker", "firstFeasible", 0, INT64_MAX);
  }
  c.tracker.stopped = r.flag(t, "/tracker", "stopped");
  c.last_pop_log = r.integer(j, "", "lastPopLog", -1, INT64_MAX);
  c.last_optimal_log = r.integer(j, "", "lastOptimalLog", -1, INT64_MAX);
  c.elapsed_seconds = r.seconds(j, "", "elapsedSeconds");
  c.evaluation_seconds = r.seconds(j, "", "evaluationSeconds");
  c.stop = r.text(j, "", "stop");
  // absent in checkpoints of runs begun before summary.json existed
  if (j.contains("firstFeasibleAll") && !j["firstFeasibleAll"].is_null()) {
    c.first_feasible_all = r.integer(j, "", "firstFeasibleAll", 0, INT64_MAX);
  }
  return c;
}

}  // namespace checkpoint_json

std::string checkpoint_text(const CheckpointState& c, const std::vector<Individual>& population,
                            const std::vector<Individual>& pending) {
  using namespace checkpoint_json;
  json j = state_json(c);
  j["population"] = individuals_json(population);
  j["pending"] = individuals_json(pending);
  return j.dump(1) + "\n";
}

Checkpoint parse_checkpoint(const std::string& text, const std::string& file) {
  using namespace checkpoint_json;
  const json j = parse_json(text, file);
  const Reader r(file);
  if (!j.is_object() || !j.contains("d2kCheckpoint") || j["d2kCheckpoint"] != kVersion) {
    throw InputError({file, 0, 0}, "expected a d2k checkpoint of version " + std::to_string(kVersion));
  }
  Checkpoint c;
  static_cast<CheckpointState&>(c) = read_state(j, r);
  c.population = r.individuals(j, "population");
  c.pending = r.individuals(j, "pending");
  return c;
}

Checkpoint read_checkpoint_file(const std::string& path) {
  return parse_checkpoint(read_text_file(path, kMaxCheckpointBytes), path);
}

}  // namespace d2k
