// `mpirun -np N cosim sweep` (app/mpi_ranks): rank 0 deals the runs to the other ranks and
// writes the same sweep.csv and sweep.json, byte for byte, as the threaded sweep; with one
// rank it runs on its threads. Built with COSIM_WITH_MPI only.
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <sstream>
#include <string>

#include "app/sweep_command.hpp"
#include "tests/temp_dir.hpp"

using namespace cosim;
using namespace cosim::test;

namespace {

const std::string kSweep = COSIM_SOURCE_DIR "/scenarios/dc_motor/sweep_tolerances.yaml";

// Exit status of `mpirun -np ranks cosim sweep kSweep` (3 samples) into out. OpenMPI does
// not free what MPI_Init allocates (its plugins' tables, copies of argv), which the leak
// checker of a sanitizer build would report as the ranks' leaks and fail them: under
// mpirun leak checking is off (-x ASAN_OPTIONS, ignored by a build without ASan); the
// threaded sweep tests check cosim's own code for leaks.
int mpi_sweep(int ranks, const std::filesystem::path& out) {
  const std::string command =
      std::string(COSIM_MPIEXEC) + " -x ASAN_OPTIONS=detect_leaks=0" + " -np " +
      std::to_string(ranks) + " --oversubscribe --allow-run-as-root '" + COSIM_EXE + "' sweep '" +
      kSweep + "' --set sweep.samples=3 --set sweep.keep_traces=none --out '" + out.string() +
      "' > '" + out.string() + ".log' 2>&1";
  const int status = std::system(command.c_str());
  REQUIRE(WIFEXITED(status));
  return WEXITSTATUS(status);
}

}  // namespace

TEST_CASE("a sweep over 1 and 2 MPI ranks writes the threaded sweep's bytes", "[sweep][mpi]") {
  const TempDir dir;
  std::ostringstream terminal;
  SweepRequest threaded;
  threaded.run = {kSweep, dir.path() / "threads", {"sweep.samples=3", "sweep.keep_traces=none"}};
  threaded.threads = 2;
  REQUIRE(sweep_command(threaded, terminal) == 0);
  for (const int ranks : {1, 2}) {
    INFO(ranks << " ranks: " << read_text(dir.path() / ("np" + std::to_string(ranks) + ".log")));
    const std::filesystem::path out = dir.path() / ("np" + std::to_string(ranks));
    REQUIRE(mpi_sweep(ranks, out) == 0);
    CHECK(read_text(out / "sweep.csv") == read_text(dir.path() / "threads" / "sweep.csv"));
    CHECK(read_text(out / "sweep.json") == read_text(dir.path() / "threads" / "sweep.json"));
  }
}
