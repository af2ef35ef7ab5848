// The real `cosim` executable's exit status and its one-line error on stderr.
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cosim/version.hpp"
#include "tests/app/scenario_text.hpp"
#include "tests/cosim_command.hpp"
#include "tests/temp_dir.hpp"

using cosim::test::TempDir;

namespace {

const std::string kStateFeedback = COSIM_SOURCE_DIR "/scenarios/antenna/state_feedback.yaml";

using Outcome = cosim::test::CommandOutcome;
using cosim::test::read_text;
using cosim::test::run_cosim;

// One line: text, then exactly one newline at the end.
bool is_one_line(const std::string& text) {
  return !text.empty() && text.back() == '\n' && text.find('\n') == text.size() - 1;
}

}  // namespace

TEST_CASE("cosim exits 0 for a passing run", "[exe]") {
  const TempDir dir;
  const Outcome o =
      run_cosim(dir, "run '" + kStateFeedback + "' --out '" + dir.path().string() + "/out'");
  CHECK(o.exit_status == 0);
  CHECK(o.stderr_text.empty());
}

TEST_CASE("cosim --version prints the version on stdout and exits 0", "[exe]") {
  const TempDir dir;
  const Outcome o = run_cosim(dir, "--version");
  CHECK(o.exit_status == 0);
  CHECK(o.stdout_text == std::string("cosim ") + cosim::kVersion + "\n");
  CHECK(o.stderr_text.empty());
  CHECK(std::string(cosim::kVersion) == std::to_string(cosim::kVersionMajor) + "." +
                                            std::to_string(cosim::kVersionMinor) + "." +
                                            std::to_string(cosim::kVersionPatch));
}

TEST_CASE("summary.json names the cosim version that wrote it", "[exe]") {
  const TempDir dir;
  const auto out = dir.path() / "out";
  const Outcome o = run_cosim(dir, "run '" + kStateFeedback + "' --out '" + out.string() + "'");
  REQUIRE(o.exit_status == 0);
  const auto summary = nlohmann::json::parse(read_text(out / "summary.json"));
  CHECK(summary.at("cosim_version") == cosim::kVersion);
}

TEST_CASE("cosim exits 1 when a spec fails", "[exe]") {
  const TempDir dir;
  const Outcome o = run_cosim(dir, "run '" + kStateFeedback + "' --out '" + dir.path().string() +
                                       "/out' --set specs.0.max=0.5");
  CHECK(o.exit_status == 1);
}

TEST_CASE("cosim exits 2 for a bad file, with the error in one line", "[exe]") {
  const TempDir dir;
  const auto file = dir.write("bad.yaml", "name: bad\nduration: -1\n");
  const Outcome o = run_cosim(dir, "validate '" + file.string() + "'");
  CHECK(o.exit_status == 2);
  CHECK(is_one_line(o.stderr_text));
  CHECK_THAT(o.stderr_text, Catch::Contains(file.string() + ":2: duration: must be > 0"));
}

TEST_CASE("cosim exits 2 for a usage error, with the error in one line", "[exe]") {
  const TempDir dir;
  const Outcome o = run_cosim(dir, "run '" + kStateFeedback + "' --frobnicate");
  CHECK(o.exit_status == 2);
  INFO("stderr: " << o.stderr_text);
  CHECK(is_one_line(o.stderr_text));
}

TEST_CASE("cosim compare shows its progress on stderr only when stderr is a terminal", "[exe]") {
  const TempDir dir;
  const auto file =
      dir.write("periods.yaml",
                cosim::test::kTinyScenario + "compare:\n  controller.period: [0.1, 0.05, 0.02]\n");
  const std::string args =
      "compare '" + file.string() + "' --out '" + dir.path().string() + "/out'";
  const Outcome to_file = run_cosim(dir, args);
  CHECK(to_file.exit_status == 0);
  CHECK(to_file.stderr_text.empty());

  // script(1) runs the command on a pseudo-terminal and copies what it shows to stdout.
  const auto shown = dir.path() / "terminal.txt";
  const std::string command = "script -qec \"'" + std::string(COSIM_EXE) + "' " + args +
                              " >/dev/null\" /dev/null > '" + shown.string() + "' 2>&1 < /dev/null";
  const int status = std::system(command.c_str());
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
  std::ifstream in(shown);
  std::ostringstream text;
  text << in.rdbuf();
  CHECK_THAT(text.str(), Catch::Contains("compare variants: 1/3 done") &&
                             Catch::Contains("compare variants: 3/3 done") &&
                             Catch::Contains("s elapsed, about"));
}
