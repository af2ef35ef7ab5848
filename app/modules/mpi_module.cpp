// libcosim_mpi.so: the ranks of `mpirun -np N cosim sweep` over OpenMPI behind the C
// interface of mpi_module_api.h (app/mpi_ranks.hpp, loaded as app/optional_module.hpp says).
#include <mpi.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <thread>
#include <vector>

#include "app/modules/mpi_module_api.h"

struct CosimMpiJob {
  int rank = 0;
  int size = 1;
};

namespace {

// A worker's message to rank 0: its last item (8 bytes) and its text, or nothing when it
// starts ("ready"). Rank 0's answer: the next item, or stop.
constexpr int kTagResult = 1;
constexpr int kTagWork = 2;
constexpr int kTagStop = 3;

CosimMpiJob* open() {
  MPI_Init(nullptr, nullptr);
  auto* job = new CosimMpiJob;
  MPI_Comm_rank(MPI_COMM_WORLD, &job->rank);
  MPI_Comm_size(MPI_COMM_WORLD, &job->size);
  return job;
}

int rank(const CosimMpiJob* job) { return job->rank; }
int size(const CosimMpiJob* job) { return job->size; }

void abort_job(CosimMpiJob*, int exit_status) {
  MPI_Abort(MPI_COMM_WORLD, exit_status);
  std::abort();
}

void close(CosimMpiJob* job) {
  MPI_Finalize();
  delete job;
}

int deal(const CosimMpiJob& job, const size_t* items, size_t count,
         const CosimMpiCallbacks& callbacks) {
  size_t next = 0;
  int working = job.size - 1;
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
    int bytes = 0;
    MPI_Get_count(&status, MPI_CHAR, &bytes);
    message.resize(static_cast<size_t>(bytes));
    MPI_Recv(message.data(), bytes, MPI_CHAR, status.MPI_SOURCE, kTagResult, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
    if (message.size() >= sizeof(std::uint64_t)) {
      std::uint64_t item = 0;
      std::memcpy(&item, message.data(), sizeof item);
      if (const int stopped =
              callbacks.item_done(callbacks.context, static_cast<size_t>(item),
                                  message.data() + sizeof item, message.size() - sizeof item)) {
        return stopped;
      }
    }
    if (next < count) {
      const std::uint64_t item = items[next++];
      MPI_Send(&item, 1, MPI_UINT64_T, status.MPI_SOURCE, kTagWork, MPI_COMM_WORLD);
    } else {
      MPI_Send(nullptr, 0, MPI_UINT64_T, status.MPI_SOURCE, kTagStop, MPI_COMM_WORLD);
      --working;
    }
  }
  return 0;
}

void work(CosimMpiJob& job, const CosimMpiCallbacks& callbacks) {
  std::vector<char> message;  // empty: ready for the first item
  while (true) {
    MPI_Send(message.data(), static_cast<int>(message.size()), MPI_CHAR, 0, kTagResult,
             MPI_COMM_WORLD);
    std::uint64_t item = 0;
    MPI_Status status;
    MPI_Recv(&item, 1, MPI_UINT64_T, 0, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
    if (status.MPI_TAG == kTagStop) return;
    const char* text = nullptr;
    size_t bytes = 0;
    if (callbacks.run_item(callbacks.context, static_cast<size_t>(item), &text, &bytes) != 0) {
      // A run's own failures are rows; anything else leaves rank 0 waiting: end the job.
      std::fprintf(stderr, "cosim: error: rank %d: %.*s\n", job.rank, static_cast<int>(bytes),
                   text);
      abort_job(&job, 3);
    }
    message.resize(sizeof item + bytes);
    std::memcpy(message.data(), &item, sizeof item);
    std::memcpy(message.data() + sizeof item, text, bytes);
  }
}

int run(CosimMpiJob* job, const size_t* items, size_t count, const CosimMpiCallbacks* callbacks) {
  if (job->rank == 0) return deal(*job, items, count, *callbacks);
  work(*job, *callbacks);
  return 0;
}

constexpr CosimMpiApi kApi{open, rank, size, run, abort_job, close};

}  // namespace

extern "C" __attribute__((visibility("default"))) const CosimMpiApi* cosim_mpi_api(void) {
  return &kApi;
}
