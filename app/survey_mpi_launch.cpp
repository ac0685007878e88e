// Whether the command runs under an MPI launcher: read from the environment the launchers set, so
// that a plain `sightline survey` never initialises MPI (nor needs a network) and runs on its threads.
#include <cstdlib>
#include <string>

#include "app/survey_mpi.hpp"

namespace sightline::app {

bool launched_by_mpi(int* processes) {
  // OpenMPI's mpirun, MPICH/Hydra's mpiexec (PMI), and PMIx launchers (srun, prterun).
  for (const char* size_variable : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE"}) {
    if (const char* value = std::getenv(size_variable); value && *value) {
      if (processes) *processes = std::atoi(value);
      return true;
    }
  }
  if (std::getenv("PMIX_RANK")) {
    if (processes) *processes = 0;  // unknown until MPI is initialised
    return true;
  }
  return false;
}

}  // namespace sightline::app
