// Whether a launcher started this process as one rank of many: read from the environment the
// launchers set before MPI starts, so that a plain `d2k synth` never initializes MPI.
#include <cstdlib>
#include <string>

#include "d2k/synth/mpi_run.h"

namespace d2k {
namespace {

int env_count(const char* name) {
  const char* v = std::getenv(name);
  if (!v || !*v) return 0;
  char* end = nullptr;
  const long n = std::strtol(v, &end, 10);
  return *end == '\0' && n > 0 && n < (1 << 24) ? static_cast<int>(n) : 0;
}

}  // namespace

int launched_ranks() {
  // Open MPI's mpirun; MPICH's and Intel's mpiexec (PMI); SLURM's srun with PMIx or PMI-2
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
    if (const int n = env_count(name)) return n;
  if (std::getenv("PMIX_RANK") || std::getenv("PMI_RANK"))
    if (const int n = env_count("SLURM_STEP_NUM_TASKS")) return n;
  return 1;
}

}  // namespace d2k
