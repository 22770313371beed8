// The messages the ranks of an MPI run exchange (mpi_run.h), as bytes: the designs of a batch
// out, their results back, and the set-up handshake. Plain bytes in the ranks' own layout (the
// ranks of one job share an architecture), independent of MPI, so every build tests them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "d2k/synth/batch_evaluation.h"
#include "d2k/synth/individual.h"

namespace d2k {

// a message that does not read back as what its tag says: a bug or a foreign sender
struct BadMessage : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// designs batch[first, first + count): their configurations, exactly (source locations too,
// since a failed design's reason may quote one)
std::string pack_designs(const std::vector<Individual>& batch, std::size_t first, std::size_t count);
// ... read back: the designs (configurations only) and sets first
// @throws BadMessage
std::vector<Individual> unpack_designs(const std::string& bytes, std::size_t& first);

// the results (raw, failed, reason, seconds) of part, which is batch[first, first + part.size())
std::string pack_results(const std::vector<Individual>& part, std::size_t first);
// ... read back into batch, which they must be the results of batch[first, first + count) of
// @throws BadMessage, also for results of other designs
void unpack_results(const std::string& bytes, std::vector<Individual>& batch, std::size_t first, std::size_t count);

// rank 0 to the others: what to read
std::string pack_source(const EvaluationSource& source);
// @throws BadMessage
EvaluationSource unpack_source(const std::string& bytes);

// a rank's answer to the set-up: ready with its threads and its inputs' hashes, or why not
struct RankReady {
  std::string host;                 // where the rank runs
  std::string error;                // empty: ready
  int threads = 0;                  // evaluation threads
  std::vector<std::uint64_t> hashes;  // of the files it read (mpi_run.cc says which)
};
std::string pack_ready(const RankReady& r);
// @throws BadMessage
RankReady unpack_ready(const std::string& bytes);

}  // namespace d2k
