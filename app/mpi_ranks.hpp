// `mpirun -np N cosim sweep FILE` (docs/sweeps.md): the sweep's runs dealt by rank 0 to
// ranks 1..N-1 over MPI (OpenMPI, Debian's libopenmpi-dev), each rank running one run at
// a time and sending back its sweep.csv line. Built with COSIM_WITH_MPI only.
#pragma once

#include "app/sweep_ranks.hpp"

namespace cosim {

// Whether an MPI launcher started this process (mpirun, mpiexec, srun): the environment
// variables OpenMPI, PMI and PMIx give their processes.
bool launched_by_mpi();

// MPI_Init on construction, MPI_Finalize on destruction.
class MpiRanks : public SweepRanks {
 public:
  MpiRanks();
  ~MpiRanks() override;
  MpiRanks(const MpiRanks&) = delete;
  MpiRanks& operator=(const MpiRanks&) = delete;

  int size() const { return size_; }
  bool writes_results() const override { return rank_ == 0; }
  void run(const std::vector<std::size_t>& items,
           const std::function<std::string(std::size_t)>& run_item,
           const std::function<void(std::size_t, const std::string&)>& item_done) override;
  [[noreturn]] void abort(int exit_status) override;

 private:
  void deal(const std::vector<std::size_t>& items,
            const std::function<void(std::size_t, const std::string&)>& done);
  void work(const std::function<std::string(std::size_t)>& run_item);

  int rank_ = 0;
  int size_ = 1;
};

}  // namespace cosim
