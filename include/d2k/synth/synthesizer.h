// The population manager (tutorial 5.2, pm): a steady-state GA with Requirement
// Prioritization, evaluating batches of designs in parallel on an OpenMP thread pool (or on the
// ranks of an MPI job, batch_evaluation.h). Deterministic: every random draw comes from
// Rng::derive(seed, birth index) and batches have a fixed size, so the same seed gives the same
// files whatever the thread or rank count.
#pragma once

#include <atomic>
#include <cstdint>
#include <stdexcept>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "d2k/mjcf/model_cache.h"
#include "d2k/model/configuration.h"
#include "d2k/sim/evaluation.h"
#include "d2k/synth/batch_evaluation.h"
#include "d2k/synth/individual.h"
#include "d2k/synth/metric_spec.h"

namespace d2k {

struct SynthOptions {
  int threads = 0;              // 0: OpenMP's default (one per core)
  std::optional<std::uint64_t> seed;  // run seed; none: the pm file's randomSeed, else 1
  std::string out_dir = "out";  // logs, populations and exported designs
  std::optional<int> budget;    // evaluations at most, in place of debugLimit (and of maxIndividuals when smaller)
  bool progress = true;         // live progress line on stderr
  bool random_search = false;   // baseline: every new design drawn from the kernels, no GA
  bool force = false;           // --force: replace an earlier run's files in out_dir (else refused)
  // set (to a signal number) when the run is asked to stop: the batch in flight is dropped
  // and synthesize throws RunInterrupted; read from the evaluation threads too
  const std::atomic<int>* interrupt = nullptr;
  // none: evaluations on this process's threads; else where they go (mpi_run.h)
  DistributeEvaluations distribute;
};

// a run stopped by SynthOptions::interrupt, or by evaluations lost (EvaluationLost): its folder
// holds the state after the last whole batch (resume_synthesis goes on from there) and no
// temporaries
struct RunInterrupted : std::runtime_error {
  RunInterrupted(int signal, std::optional<std::int64_t> checkpointed, const std::string& lost = "")
      : std::runtime_error(lost.empty() ? "interrupted" : lost), signal(signal), checkpointed(checkpointed), lost(lost) {}
  int signal;                                // the value interrupt held; 0 for lost evaluations
  std::optional<std::int64_t> checkpointed;  // evaluations the checkpoint holds; none: no checkpoint yet
  std::string lost;                          // why evaluations were lost; empty for a signal
};

// designs created per batch: fixed, so results do not depend on the thread count
constexpr int kBatchSize = 16;

// a feasibly-optimal design as the end of a run wrote it to OUT/optimal/
struct ExportedDesign {
  std::size_t member = 0;  // index into SynthSummary::population
  std::string file;        // the .l, relative to the run folder
  std::string mjcf;        // the MJCF, relative to the run folder; empty when it cannot be built
  bool feasible = false;   // meets every requirement of every group
  Evaluation evaluation;   // the design evaluated again, every metric
};

// what became of the designs the pm made in one requirement group (creation and breeding)
// and of their evaluations
struct GroupCounts {
  std::int64_t made = 0;       // designs made, accepted or not
  std::int64_t invalid = 0;    // failed the design rules (design_rules.h)
  std::int64_t duplicate = 0;  // already in the population or the batch (preventDuplicates)
  std::map<std::string, std::int64_t> filtered;  // rejected, by filter class
  std::int64_t evaluated = 0;  // evaluations counted in the group
  std::int64_t completed = 0;  // ... that completed the task
  std::int64_t stuck = 0;      // ... whose tools stopped short of their paths
  std::int64_t timeout = 0;    // ... that ran into simTimeout
  std::int64_t failed = 0;     // ... that could not be simulated (compile errors, NaN, maxRealtime)
  std::int64_t feasible = 0;   // ... that met every requirement of every group
};

struct SynthSummary {
  std::vector<Individual> population;
  std::vector<std::size_t> optimal;  // feasibly-optimal set, indices into population
  std::int64_t evaluations = 0;
  int group = 0;                     // requirement group at the end
  int last_group = 0;                // the pm's last requirement group
  bool group_feasible = false;       // the optimal set is feasible for the group at the end
  bool feasible = false;             // a design of the optimal set meets every requirement of every group
  std::optional<std::int64_t> first_feasible;  // the first evaluation that met every requirement
  std::string stop;                  // why the run ended
  double seconds = 0;                // wall clock
  double evaluation_seconds = 0;     // summed over threads
  std::vector<std::string> exported;  // files written for the optimal designs
  std::vector<ExportedDesign> designs;  // the optimal set as exported, in optimal order
  std::vector<MetricSpec> metrics;   // the pm's metrics and requirements
  SelectionMode selection_mode = SelectionMode::Req;
  std::uint64_t seed = 1;
  bool random_search = false;
  std::string eval_file;             // the evaluator p-file (evalParamFile), for `d2k eval`
  int threads = 1;                   // evaluation threads used
  std::uint64_t pm_hash = 0;         // text_hash of the pm p-file's text
  std::string date;                  // when the run ended, UTC, ISO 8601 ("2026-12-21T18:02:11Z")
  std::vector<GroupCounts> groups;  // per requirement group, since the run (or its resume) began
  ModelCacheStats model_cache;      // the session's compiles, patches and lock time (not written to files)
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
