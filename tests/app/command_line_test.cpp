// The `cosim` command line as a user meets it: its name and help, unknown commands, a
// FILE that cannot be read, compare variants checked by validate, figures without gnuplot
// and gnuplot's messages, summary.json's provenance, and reruns into a folder.
#include <sys/stat.h>
#include <time.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "tests/app/scenario_text.hpp"
#include "tests/cosim_command.hpp"
#include "tests/temp_dir.hpp"

using cosim::test::read_text;
using cosim::test::run_cosim;
using cosim::test::TempDir;

namespace {

bool is_one_line(const std::string& text) {
  return !text.empty() && text.back() == '\n' && text.find('\n') == text.size() - 1;
}

std::string quoted(const std::filesystem::path& path) { return "'" + path.string() + "'"; }

// The tiny scenario with `extra` appended (a compare: section), as dir/name.
std::filesystem::path tiny(const TempDir& dir, const std::string& extra = "",
                           const std::string& name = "tiny.yaml") {
  return dir.write(name, cosim::test::kTinyScenario + extra);
}

// PATH set for the commands a test runs, restored when it ends.
class PathSetting {
 public:
  explicit PathSetting(const std::string& path) : saved_(std::getenv("PATH")) {
    setenv("PATH", path.c_str(), 1);
  }
  ~PathSetting() { setenv("PATH", saved_.c_str(), 1); }
  PathSetting(const PathSetting&) = delete;
  PathSetting& operator=(const PathSetting&) = delete;

 private:
  std::string saved_;
};

// A stand-in `gnuplot` in dir/bin that runs `body` (a shell script's lines).
std::string fake_gnuplot(const TempDir& dir, const std::string& body) {
  const auto bin = dir.path() / "bin";
  std::filesystem::create_directories(bin);
  const auto gnuplot = bin / "gnuplot";
  dir.write("bin/gnuplot", "#!/bin/sh\n" + body);
  ::chmod(gnuplot.c_str(), 0755);
  return bin.string() + ":" + std::getenv("PATH");
}

std::string command_output(const std::string& command) {
  std::string text;
  FILE* pipe = ::popen(command.c_str(), "r");
  REQUIRE(pipe != nullptr);
  char buffer[256];
  while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) text += buffer;
  ::pclose(pipe);
  return text;
}

}  // namespace

TEST_CASE("cosim's usage names it cosim, and cosim help COMMAND prints that command's help",
          "[cli]") {
  const TempDir dir;
  const auto help = run_cosim(dir, "--help");
  CHECK(help.exit_status == 0);
  CHECK_THAT(help.stdout_text, Catch::Contains("Usage: cosim [OPTIONS] SUBCOMMAND"));
  CHECK(help.stdout_text.find(COSIM_EXE) == std::string::npos);

  const auto help_run = run_cosim(dir, "help run");
  CHECK(help_run.exit_status == 0);
  CHECK(help_run.stderr_text.empty());
  CHECK_THAT(help_run.stdout_text, Catch::Contains("Usage: cosim run") && Catch::Contains("--set"));
  CHECK(help_run.stdout_text == run_cosim(dir, "run --help").stdout_text);
  CHECK(run_cosim(dir, "help").stdout_text == help.stdout_text);
}

TEST_CASE("an unknown command is named as unknown, with the one it likely misspells", "[cli]") {
  const TempDir dir;
  const auto unknown = run_cosim(dir, "frobnicate");
  CHECK(unknown.exit_status == 2);
  CHECK(is_one_line(unknown.stderr_text));
  CHECK_THAT(unknown.stderr_text,
             Catch::StartsWith("cosim: usage: unknown command 'frobnicate' (commands: run, "));
  const auto typo = run_cosim(dir, "rnu scenario.yaml");
  CHECK(typo.exit_status == 2);
  CHECK(typo.stderr_text ==
        "cosim: usage: unknown command 'rnu' (did you mean 'run'?; see cosim --help)\n");
  const auto help_typo = run_cosim(dir, "help comapre");
  CHECK(help_typo.exit_status == 2);
  CHECK_THAT(help_typo.stderr_text, Catch::Contains("unknown command 'comapre' (did you mean "
                                                    "'compare'?"));
  const auto none = run_cosim(dir, "");
  CHECK(none.exit_status == 2);
  CHECK(is_one_line(none.stderr_text));
}

TEST_CASE("a folder as FILE: exit 2 and one line naming it", "[cli]") {
  const TempDir dir;
  for (const char* command : {"validate", "run", "compare", "analyze"}) {
    const auto o = run_cosim(dir, std::string(command) + " " + quoted(dir.path()));
    INFO(command << ": " << o.stderr_text);
    CHECK(o.exit_status == 2);
    CHECK(o.stderr_text == "cosim: error: " + dir.path().string() +
                               ": cannot read the scenario file: it is a folder\n");
  }
}

TEST_CASE("validate builds every compare variant, and compare writes nothing when one is bad",
          "[cli]") {
  const TempDir dir;
  const auto good = tiny(dir, "compare:\n  controller.period: [0.1, 0.05, 0.02]\n");
  const auto valid = run_cosim(dir, "validate " + quoted(good));
  CHECK(valid.exit_status == 0);
  CHECK_THAT(valid.stdout_text, Catch::EndsWith("1 specs, 3 compare variants\n"));

  const auto bad = tiny(dir, "compare:\n  controller.period: [0.1, -0.05]\n", "bad.yaml");
  const auto o = run_cosim(dir, "validate " + quoted(bad));
  CHECK(o.exit_status == 2);
  CHECK(is_one_line(o.stderr_text));
  // At the line of the value that fails (the tiny scenario's lines, then compare:).
  const int line = cosim::test::line_of(cosim::test::kTinyScenario, "  - {metric") + 2;
  CHECK_THAT(o.stderr_text,
             Catch::Contains(bad.string() + ":" + std::to_string(line) +
                             ": compare.controller.period: variant 'period=-0.05': ") &&
                 Catch::Contains("controller.period: must be > 0"));
  const auto out = dir.path() / "out";
  const auto compare = run_cosim(dir, "compare " + quoted(bad) + " --out " + quoted(out));
  CHECK(compare.exit_status == 2);
  CHECK(compare.stderr_text == o.stderr_text);
  CHECK_FALSE(std::filesystem::exists(out));
  // The same variant set from the command line is checked the same way.
  const auto set = run_cosim(
      dir, "validate " + quoted(good) + " --set 'compare.controller.period=[0.1, -0.05]'");
  CHECK(set.exit_status == 2);
  CHECK_THAT(set.stderr_text,
             Catch::Contains(good.string() + " (--set): compare.controller.period: variant "
                                             "'period=-0.05': "));
}

TEST_CASE("without gnuplot, --plot and --report skip the figures and keep the run's status",
          "[cli]") {
  const TempDir dir;
  const auto file = tiny(dir);
  const PathSetting no_gnuplot((dir.path() / "empty").string());
  const auto out = dir.path() / "out";
  // overshoot_pct <= -1 cannot pass: exit 1.
  const auto plot = run_cosim(
      dir, "run " + quoted(file) + " --out " + quoted(out) + " --set specs.0.max=-1 --plot");
  CHECK(plot.exit_status == 1);
  CHECK(plot.stderr_text ==
        "cosim: warning: figures skipped: gnuplot: not found on PATH; install it to plot "
        "(Debian: gnuplot-nox)\n");
  CHECK(std::filesystem::exists(out / "trace.csv"));
  CHECK_FALSE(std::filesystem::exists(out / "response.gp"));
  CHECK_FALSE(std::filesystem::exists(out / "response.png"));

  const auto report = run_cosim(dir, "run " + quoted(file) + " --out " + quoted(out) + " --report");
  CHECK(report.exit_status == 0);
  CHECK_THAT(report.stderr_text, Catch::StartsWith("cosim: warning: figures and report.html "
                                                   "skipped: gnuplot: not found on PATH"));
  CHECK_FALSE(std::filesystem::exists(out / "report.html"));
}

TEST_CASE("gnuplot's messages stay off the terminal, and name the failure when it fails", "[cli]") {
  const TempDir dir;
  const auto file = tiny(dir);
  const auto out = dir.path() / "out";
  {
    const PathSetting warns(fake_gnuplot(dir, "echo 'warning: a stand-in gnuplot warns' >&2\n"));
    const auto o = run_cosim(dir, "run " + quoted(file) + " --out " + quoted(out) + " --plot");
    CHECK(o.exit_status == 0);
    CHECK(o.stderr_text.empty());
    CHECK_THAT(o.stdout_text, Catch::Contains("plotted"));
  }
  const PathSetting fails(
      fake_gnuplot(dir, "echo '\"response.gp\" line 3: undefined variable: nope' >&2\nexit 1\n"));
  const auto o = run_cosim(dir, "run " + quoted(file) + " --out " + quoted(out) + " --plot");
  CHECK(o.exit_status == 3);
  CHECK(is_one_line(o.stderr_text));
  CHECK_THAT(o.stderr_text, Catch::Contains("gnuplot failed on " + (out / "response.gp").string() +
                                            " (exit status 1): \"response.gp\" line 3: "
                                            "undefined variable: nope"));
}

TEST_CASE("summary.json's provenance: the file and its SHA-256, the overrides, the times",
          "[cli]") {
  const TempDir dir;
  const auto file = tiny(dir, "compare:\n  controller.period: [0.1, 0.05]\n");
  const auto out = dir.path() / "out";
  const auto before = std::chrono::system_clock::now();
  const auto started = std::chrono::steady_clock::now();
  const auto o = run_cosim(dir, "run " + quoted(file) + " --out " + quoted(out) +
                                    " --set controller.kr=1 --set specs.0.max=100");
  const std::chrono::duration<double> command_s = std::chrono::steady_clock::now() - started;
  const auto after = std::chrono::system_clock::now();
  REQUIRE(o.exit_status == 0);
  const auto provenance = nlohmann::json::parse(read_text(out / "summary.json")).at("provenance");
  CHECK(provenance.at("scenario_file") == file.string());
  // sha256sum (coreutils) is the reference.
  CHECK(provenance.at("scenario_sha256") ==
        command_output("sha256sum " + quoted(file)).substr(0, 64));
  CHECK(provenance.at("overrides") ==
        nlohmann::json::array({"controller.kr=1", "specs.0.max=100"}));
  std::tm utc{};
  const std::string text = provenance.at("started_utc");
  REQUIRE(strptime(text.c_str(), "%Y-%m-%dT%H:%M:%SZ", &utc) == text.c_str() + text.size());
  const auto at = std::chrono::system_clock::from_time_t(timegm(&utc));
  CHECK(at >= std::chrono::floor<std::chrono::seconds>(before));
  CHECK(at <= after);
  const double wall_s = provenance.at("wall_time_s");
  CHECK(wall_s > 0.0);
  CHECK(wall_s < command_s.count());

  // A compare variant names the command line's overrides, then its own.
  const auto compare = run_cosim(
      dir, "compare " + quoted(file) + " --out " + quoted(out) + " --set controller.kr=1");
  REQUIRE(compare.exit_status == 0);
  const auto variants = nlohmann::json::parse(read_text(out / "compare.json")).at("variants");
  REQUIRE(variants.size() == 2);
  const std::string folder = variants.at(1).at("folder");
  CHECK(nlohmann::json::parse(read_text(out / folder / "summary.json"))
            .at("provenance")
            .at("overrides") ==
        nlohmann::json::array({"controller.kr=1", "controller.period=0.05"}));
}

TEST_CASE("a rerun removes the earlier run's figures and variants, not other files", "[cli]") {
  const TempDir dir;
  const auto out = dir.path() / "out";
  const auto file = tiny(dir, "compare:\n  controller.period: [0.1, 0.05, 0.02]\n");
  REQUIRE(run_cosim(dir, "run " + quoted(file) + " --out " + quoted(out) + " --report --format mat")
              .exit_status == 0);
  for (const char* name : {"response.png", "response.svg", "response.gp", "report.html",
                           "results.mat", "bode.csv", "bode.svg", "analysis.json"}) {
    REQUIRE(std::filesystem::exists(out / name));
  }
  dir.write("out/notes.txt", "mine\n");
  REQUIRE(run_cosim(dir, "compare " + quoted(file) + " --out " + quoted(out)).exit_status == 0);
  REQUIRE(run_cosim(dir, "run " + quoted(file) + " --out " + quoted(out)).exit_status == 0);
  // What the plain run writes, what compare wrote, and the user's file: nothing else.
  std::set<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(out)) {
    names.insert(entry.path().filename().string());
  }
  CHECK(names == std::set<std::string>{"trace.csv", "summary.json", "compare.csv", "compare.json",
                                       "variants", "notes.txt"});

  // A compare with fewer values leaves only its own variants.
  REQUIRE(run_cosim(dir, "compare " + quoted(file) + " --out " + quoted(out) +
                             " --set 'compare.controller.period=[0.1, 0.05]'")
              .exit_status == 0);
  std::size_t variant_folders = 0;
  for (const auto& entry : std::filesystem::directory_iterator(out / "variants")) {
    CHECK(entry.is_directory());
    ++variant_folders;
  }
  CHECK(variant_folders == 2);
  CHECK(std::filesystem::exists(out / "trace.csv"));  // the run's files stay
}
