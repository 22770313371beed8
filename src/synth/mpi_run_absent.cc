// A d2k built without MPI: it says so, and refuses to be one rank of many (each would run a
// whole synthesis of its own into the same folder).
#include <cstdlib>
#include <stdexcept>

#include "d2k/synth/mpi_run.h"

namespace d2k {

struct MpiRanks {};

std::string mpi_library() { return ""; }

MpiRun::MpiRun(const MpiRunOptions& options) : options_(options) {
  throw std::runtime_error("this d2k was built without MPI (d2k --version says so): install libopenmpi-dev and build "
                           "it again to run one synthesis over the ranks of an MPI job (docs/scale-out.md)");
}

MpiRun::~MpiRun() = default;
DistributeEvaluations MpiRun::distribute() { return {}; }
int MpiRun::serve() { return 0; }
void MpiRun::abort(int status) { std::exit(status); }

}  // namespace d2k
