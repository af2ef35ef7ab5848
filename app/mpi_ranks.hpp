// `mpirun -np N cosim sweep FILE` (docs/sweeps.md): the sweep's runs dealt by rank 0 to
// ranks 1..N-1 over MPI (OpenMPI, Debian's libopenmpi-dev), each rank running one run at
// a time and sending back its sweep.csv line. The ranks live in the module libcosim_mpi.so
// (app/modules/mpi_module.cpp, a C interface), loaded only under an MPI launcher
// (app/optional_module.hpp).
// Built with COSIM_WITH_MPI only.
#pragma once

#include <memory>

#include "app/sweep_ranks.hpp"

namespace cosim {

// Whether an MPI launcher started this process (mpirun, mpiexec, srun): the environment
// variables OpenMPI, PMI and PMIx give their processes.
bool launched_by_mpi();

// This process's rank of the MPI job: MPI_Init'ed when made, MPI_Finalize'd when destroyed.
// Throws Error when the module cannot be loaded.
std::unique_ptr<SweepRanks> mpi_ranks();

}  // namespace cosim
