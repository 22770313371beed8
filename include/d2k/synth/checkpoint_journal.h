// A run's state kept current after every batch at a cost that does not grow with the
// population: a snapshot (checkpoint.json, checkpoint.h) and a journal (checkpoint.jsonl), one
// line per batch since the snapshot with what the batch changed (the state's counters, the
// designs that left the population by birth, the ones that joined whole). Each line carries a
// hash of its text, so a line a crash cut short is known and dropped (the batch it held was in
// flight). A new snapshot replaces the journal once the journal outgrows the last snapshot, so
// the bytes written per batch stay proportional to the batch, and a resume reads at most
// about two snapshots' worth. Format in docs/synthesis-runs.md.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "d2k/synth/checkpoint.h"
#include "d2k/synth/run_folder.h"

namespace d2k {

inline constexpr char kCheckpointName[] = "checkpoint.json";
inline constexpr char kJournalName[] = "checkpoint.jsonl";

// the state of the run in dir: its snapshot with the journal's whole records applied in order
// (a torn last record is dropped; one that does not follow on from the state is an error)
// @throws InputError naming the file, line and value (JSON pointer)
Checkpoint read_checkpoint(const std::string& dir);

class CheckpointWriter {
 public:
  // folder outlives the writer
  explicit CheckpointWriter(const RunFolder& folder) : folder_(folder) {}

  // commits the state after a batch (its commit number is the next): a journal record when
  // the population changed by designs leaving and joining at its end, else (or with snapshot,
  // or when the journal has outgrown the last snapshot) a new snapshot and an empty journal
  void commit(CheckpointState state, const std::vector<Individual>& population, const std::vector<Individual>& pending,
              bool snapshot = false);
  // the state read by a resume is where the next commit goes on from; it is written as a
  // snapshot at once (dropping a torn record and replayed ones)
  void resume_from(const Checkpoint& c);

  std::int64_t commits() const { return commit_; }
  std::uint64_t bytes_written() const { return bytes_written_; }  // both files, since construction

 private:
  void write_snapshot(const CheckpointState& state, const std::vector<Individual>& population,
                      const std::vector<Individual>& pending);

  const RunFolder& folder_;
  bool started_ = false;                // a snapshot of this run is on disk
  std::int64_t commit_ = 0;             // the last commit's number
  std::vector<std::uint64_t> births_;   // the population at the last commit, in order
  std::vector<std::uint64_t> pending_;  // pending designs at the last commit
  std::uint64_t snapshot_bytes_ = 0;    // of the last snapshot
  std::uint64_t journal_bytes_ = 0;     // of the journal since it
  std::uint64_t bytes_written_ = 0;
};

}  // namespace d2k
