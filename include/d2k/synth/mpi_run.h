// One synthesis run over the ranks of an MPI job (docs/scale-out.md): rank 0 runs the pm and
// hands each batch's designs out a few at a time, evaluating a share itself unless told not
// to; the other ranks read the run's inputs and evaluate what they are sent. Built when CMake
// finds MPI (D2K_MPI); without it MpiRun refuses to start. No MPI type crosses this header.
#pragma once

#include <atomic>
#include <memory>
#include <string>

#include "d2k/synth/batch_evaluation.h"

namespace d2k {

// "Open MPI v4.1.4" when d2k was built with MPI, else empty
std::string mpi_library();

// how many processes a launcher (mpirun, mpiexec, srun) started this one among; 1 when none did
int launched_ranks();

struct MpiRunOptions {
  int threads = 0;             // evaluation threads per rank; 0: OpenMP's default on each machine
  bool pm_evaluates = true;    // rank 0 evaluates a share of each batch too (--pm-only: no)
  double rank_timeout = 600;   // s: a rank that answers a share or the set-up no sooner is lost
  const std::atomic<int>* interrupt = nullptr;  // rank 0 stops waiting for results once set
};

struct MpiRanks;  // what rank 0 knows of the other ranks (mpi_run.cc)

// MPI initialized (MPI_THREAD_FUNNELED: only the main thread calls MPI) for the object's life
class MpiRun {
 public:
  // @throws std::runtime_error when d2k was built without MPI, or MPI cannot give FUNNELED
  explicit MpiRun(const MpiRunOptions& options);
  // rank 0 tells the other ranks the run is over (they stop serving), then MPI_Finalize
  ~MpiRun();
  MpiRun(const MpiRun&) = delete;
  MpiRun& operator=(const MpiRun&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }

  // rank 0: SynthOptions::distribute. The set-up sends every rank the run's pm p-file and
  // plugins; each reads them and answers.
  // @throws InputError naming the rank (and its host) that could not read the inputs, or that
  //         read files whose contents differ from rank 0's; EvaluationLost when one does not answer
  DistributeEvaluations distribute();

  // ranks other than 0: evaluates what rank 0 sends until it ends the run; the exit status,
  // 0, or 2 when this rank could not read the run's inputs (rank 0 reports why)
  int serve();

  // ends every rank of the job at once with status: a rank that stopped answering cannot be
  // waited for
  [[noreturn]] void abort(int status);

 private:
  MpiRunOptions options_;
  int rank_ = 0;
  int size_ = 1;
  std::unique_ptr<MpiRanks> ranks_;
  bool aborted_ = false;
};

}  // namespace d2k
