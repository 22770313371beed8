// Evaluating a batch of the pm's designs: each design's metric values as the pm scores them.
// Two places do it: this process's OpenMP threads (LocalEvaluator), or the ranks of an MPI job
// (mpi_run.h). A design's result depends on the design alone, never on where or beside what it
// was evaluated, so the run's files are the same either way.
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "d2k/io/pfile.h"
#include "d2k/mjcf/model_cache.h"
#include "d2k/model/components.h"
#include "d2k/sim/evaluate.h"
#include "d2k/sim/metrics.h"
#include "d2k/sim/task.h"
#include "d2k/synth/individual.h"
#include "d2k/synth/pm_settings.h"

namespace d2k {

// what evaluating a run's designs reads: the pm's task, component catalog and metrics
struct EvaluationInputs {
  Task task;                          // evalParamFile's, its plugins loaded
  ComponentDB db;                     // componentDBFilename's
  std::vector<MetricId> metric_ids;   // the pm's metrics, in order
  std::vector<MetricMode> modes;      // ... and the mode each is scored in
};

// reads them as the pm p-file pm (read as s) names them; warn: print the evaluator p-file's
// unused-variable warnings
// @throws InputError for a missing or bad file, an evalType no registered evaluator has, or a
//         numTaskParams that does not match the evaluator's task parameters
EvaluationInputs read_evaluation_inputs(const PFile& pm, const PmSettings& s, bool warn);

// the evaluations of a batch cannot all come back (an MPI rank died or stopped answering):
// what() names the rank and why
struct EvaluationLost : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class BatchEvaluator {
 public:
  virtual ~BatchEvaluator() = default;
  // fills raw, failed, reason and seconds of every design of batch (a design that fails is a
  // failed result); once interrupted, designs not yet begun are left as they are
  // @throws EvaluationLost
  virtual void evaluate(std::vector<Individual>& batch) = 0;
  // evaluation threads, summed over every process that evaluates
  virtual int threads() const = 0;
};

// on this process's OpenMP threads, one Workspace each
class LocalEvaluator final : public BatchEvaluator {
 public:
  // threads 0: OpenMP's default; interrupt may be null
  LocalEvaluator(const EvaluationInputs& inputs, int threads, const std::atomic<int>* interrupt);
  void evaluate(std::vector<Individual>& batch) override;
  int threads() const override { return threads_; }
  // this process's compiles and patches so far
  ModelCacheStats cache_stats() const { return cache_.stats(); }

 private:
  const EvaluationInputs& in_;
  int threads_;
  const std::atomic<int>* interrupt_;
  std::vector<Workspace> workspaces_;
  // few designs share an MJCF text (about 2 % of compiles hit), and a compiled model with its
  // meshes is about half a megabyte: a small cache keeps the run's memory flat
  ModelCache cache_{64};
};

// what another process reads to evaluate a run's designs as this one does
struct EvaluationSource {
  std::string pm_file;               // absolute
  std::vector<std::string> plugins;  // absolute, in load order
};

// the evaluator a run uses, made from its local one once the inputs are read (SynthOptions::distribute)
// @throws InputError when another process cannot evaluate (its message names it)
using DistributeEvaluations =
    std::function<std::unique_ptr<BatchEvaluator>(BatchEvaluator& local, const EvaluationSource& source)>;

}  // namespace d2k
