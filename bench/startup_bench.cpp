// What starting the command costs (issue 13's start-up): `cosim --help`, `cosim validate`
// and a small `cosim run` (the first-order deadbeat exercise, 20 samples) against a
// trivial C++ program (bench/trivial_program.cpp: main returns 0) and against the C++
// runtime's own start-up (bench/cxx_runtime_program.cpp: one line through std::cout), each
// started as a child process. The figure is each child's CPU time (user + system, from wait4),
// steadier than wall time on a loaded machine; the routes are interleaved, medians of the
// repetitions (40, or 10 with --quick). Prints the milliseconds of each and
// `ratio startup_help VALUE`, `ratio startup_validate VALUE`, `ratio startup_small_run VALUE`
// (each over the trivial program; the target is 2 for --help and the small run), and
// `ratio startup_NAME_over_cxx_runtime VALUE` (each over the C++ runtime's start-up).
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <fcntl.h>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "bench/bench_support.hpp"

extern char** environ;

namespace {

// The child's CPU time [ms]; exits the benchmark when the child fails.
double child_cpu_ms(std::vector<std::string> args) {
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t quiet;
  posix_spawn_file_actions_init(&quiet);
  posix_spawn_file_actions_addopen(&quiet, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&quiet, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  if (posix_spawn(&pid, argv[0], &quiet, nullptr, argv.data(), environ) != 0) {
    std::fprintf(stderr, "cannot start %s\n", argv[0]);
    std::exit(1);
  }
  posix_spawn_file_actions_destroy(&quiet);
  int status = 0;
  rusage usage{};
  if (wait4(pid, &status, 0, &usage) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::fprintf(stderr, "%s failed\n", argv[0]);
    std::exit(1);
  }
  const auto ms = [](timeval t) {
    return 1e3 * static_cast<double>(t.tv_sec) + 1e-3 * static_cast<double>(t.tv_usec);
  };
  return ms(usage.ru_utime) + ms(usage.ru_stime);
}

}  // namespace

int main(int argc, char** argv) {
  const std::optional<bool> quick = cosim::bench::quick_option(argc, argv);
  if (!quick) return 2;
  const int repetitions = *quick ? 10 : 40;
  const std::string out = (std::filesystem::temp_directory_path() / "cosim_bench_startup").string();
  struct Route {
    const char* name;
    std::vector<std::string> args;
    std::vector<double> ms;
  };
  std::vector<Route> routes{
      {"trivial", {COSIM_TRIVIAL_PROGRAM}, {}},
      {"cxx_runtime", {COSIM_CXX_RUNTIME_PROGRAM}, {}},
      {"help", {COSIM_EXE, "--help"}, {}},
      {"validate",
       {COSIM_EXE, "validate", COSIM_SOURCE_DIR "/scenarios/antenna/state_feedback.yaml"},
       {}},
      {"small_run",
       {COSIM_EXE, "run", COSIM_SOURCE_DIR "/scenarios/discrete/deadbeat_first_order.yaml", "--out",
        out},
       {}}};
  for (int r = 0; r < repetitions; ++r) {
    for (Route& route : routes) route.ms.push_back(child_cpu_ms(route.args));
  }
  std::filesystem::remove_all(out);
  const double trivial = cosim::bench::median(routes[0].ms);
  const double cxx_runtime = cosim::bench::median(routes[1].ms);
  for (const Route& route : routes) {
    std::printf("%-10s %7.2f ms CPU (median of %d)\n", route.name, cosim::bench::median(route.ms),
                repetitions);
  }
  for (std::size_t i = 1; i < routes.size(); ++i) {
    std::printf("ratio startup_%s %.3f\n", routes[i].name,
                cosim::bench::median(routes[i].ms) / trivial);
  }
  for (std::size_t i = 2; i < routes.size(); ++i) {
    std::printf("ratio startup_%s_over_cxx_runtime %.3f\n", routes[i].name,
                cosim::bench::median(routes[i].ms) / cxx_runtime);
  }
  return 0;
}
