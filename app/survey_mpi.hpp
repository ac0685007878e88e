// The survey across processes with MPI (built when SIGHTLINE_MPI is on): rank 0 reads the scene
// and the BSP tree once and broadcasts their bytes with the plan; views are handed out by rank 0
// in chunks on demand; records stream to rank 0, which alone writes the files.
#pragma once

#include "app/survey_setup.hpp"

namespace sightline::app {

// True when this process was started by an MPI launcher (mpirun / mpiexec: OpenMPI's, MPICH's or
// a PMI/PMIx environment), false for a plain command line. The number of processes it says.
bool launched_by_mpi(int* processes = nullptr);

// The survey on every rank of MPI_COMM_WORLD; returns the exit status (the same on every rank:
// rank 0's). Errors before the views start (an unreadable scene, a changed command) are thrown on
// rank 0 and end the others quietly with status 1. Only when built with SIGHTLINE_MPI.
int run_survey_mpi(const SurveyArgs& args);

}  // namespace sightline::app
