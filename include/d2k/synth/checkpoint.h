// The pm's state between two batches, so that `d2k synth --resume` continues a killed run
// exactly: every random draw derives from the seed and a birth index, so the population, the
// counters and the requirement clock are the whole state. This is its snapshot, OUT/checkpoint.json;
// checkpoint_journal.h keeps it current after every batch. The format is in docs/synthesis-runs.md.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "d2k/synth/individual.h"
#include "d2k/synth/requirement_tracker.h"

namespace d2k {

// a checkpoint holds at most the initial population as text: far below this
constexpr std::uintmax_t kMaxCheckpointBytes = std::uintmax_t{1} << 30;

enum class RunPhase {
  Initial,   // creating and evaluating the initial population
  Steady,    // the steady-state loop
  Finished,  // stopped; stop says why
};

// everything but the designs: small, whatever the population's size
struct CheckpointState {
  std::string pm_file;             // the pm p-file, absolute
  std::uint64_t pm_hash = 0;       // of its text: a resume refuses a changed file
  std::uint64_t seed = 0;
  std::optional<int> budget;       // --budget of the run
  bool random_search = false;
  RunPhase phase = RunPhase::Initial;
  std::int64_t commit = 0;          // batches committed since the run began (checkpoint_journal.h)
  std::uint64_t next_birth = 0;
  int creation_tries = 0;           // Initial: designs created from the kernels so far
  std::int64_t evaluations = 0;     // rows of evaluations.csv that belong to the run
  TrackerState tracker;
  std::int64_t last_pop_log = -1, last_optimal_log = -1;  // popNNNN/optimalNNNN files written
  double elapsed_seconds = 0;       // wall clock before this session
  double evaluation_seconds = 0;    // evaluation time summed over threads
  std::string stop;                 // Finished: why
  std::optional<std::int64_t> first_feasible_all;  // first evaluation meeting every requirement
};

struct Checkpoint : CheckpointState {
  std::vector<Individual> population;
  std::vector<Individual> pending;  // Initial, readPopulation: read, not yet evaluated
};

// FNV-1a of a text
std::uint64_t text_hash(const std::string& text);

// the snapshot (checkpoint.json): the state and every design
std::string checkpoint_text(const CheckpointState& c, const std::vector<Individual>& population,
                            const std::vector<Individual>& pending);
inline std::string checkpoint_text(const Checkpoint& c) { return checkpoint_text(c, c.population, c.pending); }
// @throws InputError naming the file (and line and column for malformed JSON)
Checkpoint parse_checkpoint(const std::string& text, const std::string& file);
// a checkpoint.json alone (read_checkpoint in checkpoint_journal.h gives a run's state)
// @throws InputError as parse_checkpoint, or when the file cannot be read
Checkpoint read_checkpoint_file(const std::string& path);

}  // namespace d2k
