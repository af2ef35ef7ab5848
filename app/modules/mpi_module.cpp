// libcosim_mpi.so: the ranks of `mpirun -np N cosim sweep` over OpenMPI (app/mpi_ranks.hpp,
// loaded as app/optional_module.hpp says).
#include <mpi.h>

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <iostream>
#include <thread>
#include <vector>

#include "app/sweep_ranks.hpp"

namespace cosim {

namespace {

// A worker's message to rank 0: its last item (8 bytes) and its text, or nothing when it
// starts ("ready"). Rank 0's answer: the next item, or stop.
constexpr int kTagResult = 1;
constexpr int kTagWork = 2;
constexpr int kTagStop = 3;

// MPI_Init on construction, MPI_Finalize on destruction.
class MpiRanks : public SweepRanks {
 public:
  MpiRanks();
  ~MpiRanks() override;
  MpiRanks(const MpiRanks&) = delete;
  MpiRanks& operator=(const MpiRanks&) = delete;

  int size() const override { return size_; }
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

}  // namespace

MpiRanks::MpiRanks() {
  MPI_Init(nullptr, nullptr);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiRanks::~MpiRanks() { MPI_Finalize(); }

void MpiRanks::abort(int exit_status) {
  MPI_Abort(MPI_COMM_WORLD, exit_status);
  std::abort();
}

void MpiRanks::run(const std::vector<std::size_t>& items,
                   const std::function<std::string(std::size_t)>& run_item,
                   const std::function<void(std::size_t, const std::string&)>& item_done) {
  if (rank_ == 0) {
    deal(items, item_done);
  } else {
    work(run_item);
  }
}

void MpiRanks::deal(const std::vector<std::size_t>& items,
                    const std::function<void(std::size_t, const std::string&)>& done) {
  std::size_t next = 0;
  int working = size_ - 1;
  std::vector<char> message;
  while (working > 0) {
    MPI_Status status;
    int arrived = 0;
    // Polled, not a blocking receive: OpenMPI's blocking calls spin a core at 100 %,
    // which the workers on the same machine need.
    while (true) {
      MPI_Iprobe(MPI_ANY_SOURCE, kTagResult, MPI_COMM_WORLD, &arrived, &status);
      if (arrived) break;
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    int size = 0;
    MPI_Get_count(&status, MPI_CHAR, &size);
    message.resize(static_cast<std::size_t>(size));
    MPI_Recv(message.data(), size, MPI_CHAR, status.MPI_SOURCE, kTagResult, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
    if (message.size() >= sizeof(std::uint64_t)) {
      std::uint64_t item = 0;
      std::memcpy(&item, message.data(), sizeof item);
      done(static_cast<std::size_t>(item),
           std::string(message.begin() + sizeof item, message.end()));
    }
    if (next < items.size()) {
      const std::uint64_t item = items[next++];
      MPI_Send(&item, 1, MPI_UINT64_T, status.MPI_SOURCE, kTagWork, MPI_COMM_WORLD);
    } else {
      MPI_Send(nullptr, 0, MPI_UINT64_T, status.MPI_SOURCE, kTagStop, MPI_COMM_WORLD);
      --working;
    }
  }
}

void MpiRanks::work(const std::function<std::string(std::size_t)>& run_item) {
  std::vector<char> message;  // empty: ready for the first item
  while (true) {
    MPI_Send(message.data(), static_cast<int>(message.size()), MPI_CHAR, 0, kTagResult,
             MPI_COMM_WORLD);
    std::uint64_t item = 0;
    MPI_Status status;
    MPI_Recv(&item, 1, MPI_UINT64_T, 0, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
    if (status.MPI_TAG == kTagStop) return;
    std::string text;
    try {
      text = run_item(static_cast<std::size_t>(item));
    } catch (const std::exception& e) {
      // A run's own failures are rows; anything else leaves rank 0 waiting: end the job.
      std::cerr << "cosim: error: rank " << rank_ << ": " << e.what() << "\n";
      abort(3);
    }
    message.resize(sizeof item + text.size());
    std::memcpy(message.data(), &item, sizeof item);
    std::memcpy(message.data() + sizeof item, text.data(), text.size());
  }
}

}  // namespace cosim

extern "C" __attribute__((visibility("default"))) cosim::SweepRanks* cosim_mpi_ranks() {
  return new cosim::MpiRanks();
}
