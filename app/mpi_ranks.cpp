#include "app/mpi_ranks.hpp"

#include <cstdlib>

#include "app/optional_module.hpp"

namespace cosim {

bool launched_by_mpi() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"}) {
    if (std::getenv(name) != nullptr) return true;
  }
  return false;
}

std::unique_ptr<SweepRanks> mpi_ranks() {
  using Entry = SweepRanks* (*)();
  const auto entry = reinterpret_cast<Entry>(optional_module_symbol(
      "libcosim_mpi.so", COSIM_MPI_MODULE, "cosim_mpi_ranks", "a sweep under an MPI launcher"));
  return std::unique_ptr<SweepRanks>(entry());
}

}  // namespace cosim
