// A run stopped by a signal (core/stop_request.hpp): the real `cosim` executable, killed
// while it simulates, exits by itself with 128 + the signal's number, removes its
// temporary files and keeps the trace up to the interruption with a summary that says so.
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>
#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "tests/temp_dir.hpp"

extern char** environ;

using cosim::test::read_text;
using cosim::test::TempDir;

namespace {

// The antenna's state feedback at 0.1 s for 2e6 s: 2e7 controller ticks, far more than
// the second the test lets it run.
pid_t start_long_run(const std::filesystem::path& out) {
  std::vector<std::string> args{
      COSIM_EXE,       "run",          COSIM_SOURCE_DIR "/scenarios/antenna/state_feedback.yaml",
      "--set",         "duration=2e6", "--set",
      "log_period=10", "--limit",      "controller_ticks=1e8",
      "--out",         out.string()};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t quiet;
  posix_spawn_file_actions_init(&quiet);
  posix_spawn_file_actions_addopen(&quiet, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&quiet, 2, (out.string() + ".stderr").c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  REQUIRE(posix_spawn(&pid, COSIM_EXE, &quiet, nullptr, argv.data(), environ) == 0);
  posix_spawn_file_actions_destroy(&quiet);
  return pid;
}

bool any_temporary(const std::filesystem::path& dir) {
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().filename().string().find(".tmp-") != std::string::npos) return true;
  }
  return false;
}

}  // namespace

TEST_CASE("a run stopped by SIGTERM or SIGINT exits 143 or 130 and keeps its trace, no temporary",
          "[exe][signal]") {
  for (const auto& [signal_number, name, status] :
       {std::tuple{SIGTERM, "SIGTERM", 143}, std::tuple{SIGINT, "SIGINT", 130}}) {
    CAPTURE(name);
    const TempDir dir;
    const auto out = dir.path() / "out";
    const pid_t pid = start_long_run(out);
    std::this_thread::sleep_for(std::chrono::seconds(1));
    REQUIRE(kill(pid, signal_number) == 0);
    int wait_status = 0;
    REQUIRE(waitpid(pid, &wait_status, 0) == pid);
    // It exited by itself: killed by the signal, it would not have.
    REQUIRE(WIFEXITED(wait_status));
    CHECK(WEXITSTATUS(wait_status) == status);
    CHECK_THAT(read_text(out.string() + ".stderr"),
               Catch::StartsWith(std::string("cosim: interrupted by ") + name + " at t = "));
    CHECK_FALSE(any_temporary(out));
    const auto summary = nlohmann::json::parse(read_text(out / "summary.json"));
    CHECK(summary.at("status") == "interrupted");
    CHECK(summary.at("interrupted").at("signal") == name);
    const double stopped_at = summary.at("interrupted").at("time_s").get<double>();
    CHECK(stopped_at > 0.0);
    CHECK(stopped_at < 2e6);
    CHECK(summary.at("metrics").is_null());
    // The trace's last row is where the run stopped.
    const std::string trace = read_text(out / "trace.csv");
    REQUIRE(trace.size() > 100);
    const std::string last_row = trace.substr(trace.rfind('\n', trace.size() - 2) + 1);
    CHECK(std::stod(last_row.substr(0, last_row.find(','))) <= stopped_at);
  }
}
