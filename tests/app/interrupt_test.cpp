// A run stopped by a signal (core/stop_request.hpp): the real `cosim` executable, killed
// while it simulates, exits by itself with 128 + the signal's number, removes its
// temporary files and keeps the trace up to the interruption with a summary that says so;
// a sweep keeps the runs that finished, and --resume completes it.
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>
#include <catch2/catch.hpp>

#include <algorithm>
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

// Starts `cosim ARGS...` with stdout in OUT.stdout and stderr in OUT.stderr.
pid_t start_cosim(std::vector<std::string> args, const std::filesystem::path& out) {
  args.insert(args.begin(), COSIM_EXE);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, 1, (out.string() + ".stdout").c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&files, 2, (out.string() + ".stderr").c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  REQUIRE(posix_spawn(&pid, COSIM_EXE, &files, nullptr, argv.data(), environ) == 0);
  posix_spawn_file_actions_destroy(&files);
  return pid;
}

// The antenna's state feedback at 0.1 s for 2e6 s: 2e7 controller ticks (over the default
// tick limit, hence --limit), far more than the second the test lets it run.
pid_t start_long_run(const std::filesystem::path& out) {
  return start_cosim(
      {"run", COSIM_SOURCE_DIR "/scenarios/antenna/state_feedback.yaml", "--set", "duration=2e6",
       "--set", "log_period=10", "--limit", "controller_ticks=1e8", "--out", out.string()},
      out);
}

// The exit status of a child that must exit by itself (killed by the signal, it would not).
int exit_status(pid_t pid) {
  int wait_status = 0;
  REQUIRE(waitpid(pid, &wait_status, 0) == pid);
  REQUIRE(WIFEXITED(wait_status));
  return WEXITSTATUS(wait_status);
}

// The lines of a text file.
std::size_t line_count(const std::filesystem::path& file) {
  const std::string text = read_text(file);
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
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
    // Signalled once its trace is being written: the handlers are in place by then, however
    // slowly a loaded machine or a sanitizer build starts the process (a fixed second was
    // too short for the ASan build under load, and the default action killed it).
    for (int i = 0; i < 1200 && !(std::filesystem::exists(out) && any_temporary(out)); ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    REQUIRE(kill(pid, signal_number) == 0);
    CHECK(exit_status(pid) == status);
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

TEST_CASE("a sweep stopped by SIGINT keeps its finished runs and --resume completes it",
          "[exe][signal][sweep]") {
  const std::string file = COSIM_SOURCE_DIR "/scenarios/dc_motor/monte_carlo.yaml";
  const std::vector<std::string> small{"--set", "sweep.samples=40", "--threads", "1"};
  const TempDir dir;
  const auto whole = dir.path() / "whole";
  const auto cut = dir.path() / "cut";
  const auto with = [&](std::vector<std::string> args, const std::filesystem::path& out) {
    args.insert(args.end(), small.begin(), small.end());
    args.insert(args.end(), {"--out", out.string()});
    return args;
  };
  REQUIRE(exit_status(start_cosim(with({"sweep", file}, whole), whole)) == 0);

  const pid_t pid = start_cosim(with({"sweep", file}, cut), cut);
  // Stopped once a few runs are in the partial file (its header line, then a line a run).
  const auto partial = cut / "sweep.partial.csv";
  for (int i = 0; i < 600 && !(std::filesystem::exists(partial) && line_count(partial) > 3); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  REQUIRE(kill(pid, SIGINT) == 0);
  CHECK(exit_status(pid) == 130);
  CHECK_THAT(read_text(cut.string() + ".stderr"),
             Catch::StartsWith("cosim: interrupted by SIGINT"));
  const std::size_t kept = line_count(partial) - 1;
  CHECK(kept >= 3);
  CHECK(kept < 40);
  CHECK_THAT(read_text(cut.string() + ".stdout"),
             Catch::Contains("kept        " + std::to_string(kept) + " of 40 runs in") &&
                 Catch::Contains("--resume` (with the same --set) runs the other " +
                                 std::to_string(40 - kept)));
  CHECK_FALSE(std::filesystem::exists(cut / "sweep.csv"));
  CHECK_FALSE(any_temporary(cut));

  REQUIRE(exit_status(start_cosim(with({"sweep", file, "--resume"}, cut), cut)) == 0);
  CHECK_THAT(read_text(cut.string() + ".stdout"),
             Catch::Contains("resumed     " + std::to_string(kept) + " runs from"));
  // The rows resumed and the rows run after them: the bytes of the sweep never stopped.
  CHECK(read_text(cut / "sweep.csv") == read_text(whole / "sweep.csv"));
  CHECK_FALSE(std::filesystem::exists(partial));
}
