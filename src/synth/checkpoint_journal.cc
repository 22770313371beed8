#include "d2k/synth/checkpoint_journal.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <unordered_set>

#include "checkpoint_json.h"

namespace d2k {
namespace {

namespace fs = std::filesystem;
using checkpoint_json::json;
using checkpoint_json::Reader;

// journal bytes below which no snapshot is taken: a small population is snapshot every few
// batches, a large one once the journal has grown as large as it
constexpr std::uint64_t kMinJournalBytes = 64 * 1024;

std::string hex16(std::uint64_t h) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

// a journal line: the FNV-1a hash of the JSON text, a space, the text
std::string record_line(const json& j) {
  const std::string text = j.dump();
  return hex16(text_hash(text)) + " " + text + "\n";
}

// the record of a line whose hash matches its text; none for a line a crash damaged
std::optional<json> whole_record(const std::string& line) {
  if (line.size() < 18 || line[16] != ' ') return std::nullopt;
  const std::string text = line.substr(17);
  if (hex16(text_hash(text)) != line.substr(0, 16)) return std::nullopt;
  try {
    return json::parse(text);
  } catch (const json::exception&) {
    return std::nullopt;
  }
}

std::vector<std::uint64_t> births_of(const std::vector<Individual>& inds) {
  std::vector<std::uint64_t> b;
  b.reserve(inds.size());
  for (const auto& i : inds) b.push_back(i.birth);
  return b;
}

// the change from the population `before` (births) to `after` as designs that left and
// designs that joined at the end; false when after is not of that form (reordered)
bool population_change(const std::vector<std::uint64_t>& before, const std::vector<Individual>& after,
                       std::vector<std::uint64_t>* left, std::vector<const Individual*>* joined) {
  std::unordered_set<std::uint64_t> now;
  for (const auto& i : after) now.insert(i.birth);
  size_t kept = 0;
  for (std::uint64_t b : before) {
    if (!now.count(b)) {
      left->push_back(b);
    } else if (kept < after.size() && after[kept].birth == b) {
      ++kept;
    } else {
      return false;
    }
  }
  const std::unordered_set<std::uint64_t> was(before.begin(), before.end());
  for (size_t i = kept; i < after.size(); ++i) {
    if (was.count(after[i].birth)) return false;
    joined->push_back(&after[i]);
  }
  return true;
}

// pending designs are only ever taken from the front
bool is_suffix(const std::vector<std::uint64_t>& before, const std::vector<Individual>& after) {
  if (after.size() > before.size()) return false;
  const size_t taken = before.size() - after.size();
  for (size_t i = 0; i < after.size(); ++i)
    if (after[i].birth != before[taken + i]) return false;
  return true;
}

// one record on top of the state so far
void apply_record(Checkpoint& c, const json& j, const Reader& r) {
  const CheckpointState next = checkpoint_json::read_state(j, r);
  if (next.pm_file != c.pm_file || next.pm_hash != c.pm_hash || next.seed != c.seed || next.budget != c.budget ||
      next.random_search != c.random_search) {
    r.fail("", "a record of the run in checkpoint.json (its pm file, seed, budget and search)", "another run's");
  }
  if (next.commit != c.commit + 1) r.fail("/commit", "commit " + std::to_string(c.commit + 1), std::to_string(next.commit));
  const json& left = r.at(j, "", "left");
  if (!left.is_array()) r.fail_value("/left", "an array of births", left);
  std::unordered_set<std::uint64_t> leaving, present;
  for (const auto& i : c.population) present.insert(i.birth);
  for (size_t k = 0; k < left.size(); ++k) {
    const json& b = left[k];
    if (!b.is_number_unsigned() || !present.count(b.get<std::uint64_t>()) || !leaving.insert(b.get<std::uint64_t>()).second) {
      r.fail_value("/left/" + std::to_string(k), "the birth of a design in the population", b);
    }
  }
  c.population.erase(std::remove_if(c.population.begin(), c.population.end(),
                                    [&](const Individual& i) { return leaving.count(i.birth) > 0; }),
                     c.population.end());
  std::vector<Individual> joined = r.individuals(j, "joined");
  for (size_t k = 0; k < joined.size(); ++k) {
    if (present.count(joined[k].birth) || joined[k].birth >= next.next_birth) {
      r.fail("/joined/" + std::to_string(k) + "/birth", "a new birth below nextBirth", std::to_string(joined[k].birth));
    }
    present.insert(joined[k].birth);
  }
  c.population.insert(c.population.end(), std::make_move_iterator(joined.begin()), std::make_move_iterator(joined.end()));
  const auto pending = static_cast<size_t>(r.integer(j, "", "pending", 0, static_cast<std::int64_t>(c.pending.size())));
  c.pending.erase(c.pending.begin(), c.pending.end() - static_cast<long>(pending));
  static_cast<CheckpointState&>(c) = next;
}

}  // namespace

Checkpoint read_checkpoint(const std::string& dir) {
  Checkpoint c = read_checkpoint_file((fs::path(dir) / kCheckpointName).string());
  const std::string path = (fs::path(dir) / kJournalName).string();
  if (!fs::exists(path)) return c;
  const std::string text = read_text_file(path, kMaxCheckpointBytes);
  int line = 0;
  for (size_t begin = 0; begin < text.size();) {
    ++line;
    const size_t nl = text.find('\n', begin);
    if (nl == std::string::npos) break;  // cut short: the batch in flight
    const std::optional<json> j = whole_record(text.substr(begin, nl - begin));
    begin = nl + 1;
    if (!j && begin == text.size()) break;  // the last line damaged: the batch in flight
    if (!j) {
      throw InputError({path, line, 1}, "expected a whole journal record (its hash matching its text), found a "
                                        "damaged one before the last");
    }
    const Reader r(path + ":" + std::to_string(line));
    // records written before the snapshot was replaced are in it already
    if (r.integer(*j, "", "commit", 0, INT64_MAX) > c.commit) apply_record(c, *j, r);
  }
  return c;
}

void CheckpointWriter::commit(CheckpointState state, const std::vector<Individual>& population,
                              const std::vector<Individual>& pending, bool snapshot) {
  state.commit = commit_ + 1;
  std::vector<std::uint64_t> left;
  std::vector<const Individual*> joined;
  std::string line;
  if (started_ && !snapshot && pending_.size() >= pending.size() && is_suffix(pending_, pending) &&
      population_change(births_, population, &left, &joined)) {
    json j = checkpoint_json::state_json(state);
    j["left"] = left;
    j["joined"] = json::array();
    for (const Individual* i : joined) j["joined"].push_back(checkpoint_json::individual_json(*i));
    j["pending"] = pending.size();
    line = record_line(j);
  }
  if (line.empty() || journal_bytes_ + line.size() > std::max(kMinJournalBytes, snapshot_bytes_)) {
    write_snapshot(state, population, pending);
  } else {
    folder_.append(kJournalName, line, true);
    journal_bytes_ += line.size();
    bytes_written_ += line.size();
  }
  commit_ = state.commit;
  births_ = births_of(population);
  pending_ = births_of(pending);
}

void CheckpointWriter::resume_from(const Checkpoint& c) {
  commit_ = c.commit;
  births_ = births_of(c.population);
  pending_ = births_of(c.pending);
  write_snapshot(c, c.population, c.pending);
}

void CheckpointWriter::write_snapshot(const CheckpointState& state, const std::vector<Individual>& population,
                                      const std::vector<Individual>& pending) {
  const std::string text = checkpoint_text(state, population, pending);
  folder_.write(kCheckpointName, text);
  // records up to this commit are in the snapshot: a crash before this line leaves them to be skipped
  folder_.write(kJournalName, "");
  started_ = true;
  snapshot_bytes_ = text.size();
  journal_bytes_ = 0;
  bytes_written_ += text.size();
}

}  // namespace d2k
