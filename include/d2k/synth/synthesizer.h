// The population manager (tutorial 5.2, pm): a steady-state GA with Requirement
// Prioritization, evaluating batches of designs in parallel on an OpenMP thread pool.
// Deterministic: every random draw comes from Rng::derive(seed, birth index) and batches have
// a fixed size, so the same seed gives the same files whatever the thread count.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "d2k/model/configuration.h"
#include "d2k/synth/individual.h"

namespace d2k {

struct SynthOptions {
  int threads = 0;              // 0: OpenMP's default (one per core)
  std::uint64_t seed = 1;       // run seed
  std::string out_dir = "out";  // logs, populations and exported designs
  std::optional<int> budget;    // evaluations at most (overrides maxIndividuals/debugLimit when smaller)
  bool progress = true;         // live progress line on stderr
  bool random_search = false;   // baseline: every new design drawn from the kernels, no GA
};

// designs created per batch: fixed, so results do not depend on the thread count
constexpr int kBatchSize = 16;

struct SynthSummary {
  std::vector<Individual> population;
  std::vector<std::size_t> optimal;  // feasibly-optimal set, indices into population
  std::int64_t evaluations = 0;
  int group = 0;                     // requirement group at the end
  bool feasible = false;             // the optimal set is feasible for that group
  std::string stop;                  // why the run ended
  double seconds = 0;                // wall clock
  double evaluation_seconds = 0;     // summed over threads
  std::vector<std::string> exported;  // files written for the optimal designs
};

// runs the pm p-file (paths in it relative to its folder) and writes, in options.out_dir:
// pop.l (or popNNNN.l), optimal.l (or optimalNNNN.l), initPop.l / init.l when asked,
// evaluations.csv (one row per evaluation, with the design's module types), pm.p (a copy of
// pm_file, for d2k report) and optimal/ (each optimal design as .l and MJCF)
// checkpoint.json (the state after the last batch, see checkpoint.h) is written after every
// batch; so is evaluations.csv, appended.
// @throws InputError for bad input files; designs that fail are failed evaluations
SynthSummary synthesize(const std::string& pm_file, const SynthOptions& options);

// continues the run in out_dir from its checkpoint.json, with the run's own pm file, seed,
// budget and search mode (options gives the threads and progress only): the files come out as
// the uninterrupted run would have written them; a finished run is finished again
// @throws InputError when the checkpoint is missing or malformed, or the pm file changed
SynthSummary resume_synthesis(const std::string& out_dir, const SynthOptions& options);

}  // namespace d2k
