// What the command says for the inputs of issue 16 that it got wrong: the exit status (2 for
// any input, the output folder and the results folder of `plot` included), and the one line
// naming the file, the line, the key and the reason.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <string>

#include "tests/app/scenario_text.hpp"
#include "tests/cosim_command.hpp"
#include "tests/temp_dir.hpp"

using cosim::test::CommandOutcome;
using cosim::test::kTinyScenario;
using cosim::test::line_of;
using cosim::test::read_text;
using cosim::test::replace_line;
using cosim::test::run_cosim;
using cosim::test::TempDir;

namespace {

std::string quoted(const std::filesystem::path& path) { return "'" + path.string() + "'"; }

// Exit 2 and the one line on stderr.
void check_refused(const CommandOutcome& o, const std::string& line) {
  CHECK(o.exit_status == 2);
  CHECK(o.stderr_text == "cosim: error: " + line + "\n");
}

}  // namespace

TEST_CASE("an output path that is a file or cannot be written into is bad input", "[messages]") {
  const TempDir dir;
  const auto file = dir.write("tiny.yaml", kTinyScenario);
  const auto taken = dir.write("taken", "a file, not a folder\n");
  const CommandOutcome o = run_cosim(dir, "run " + quoted(file) + " --out " + quoted(taken));
  CHECK(o.exit_status == 2);
  CHECK_THAT(o.stderr_text, Catch::StartsWith("cosim: error: " + taken.string() +
                                              ": cannot create the output "
                                              "folder: "));
  CHECK(read_text(taken) == "a file, not a folder\n");
  // A folder no file can be created in: /proc/self for any user, root included. It failed
  // after the run, with exit 3.
  if (std::filesystem::is_directory("/proc/self")) {
    check_refused(run_cosim(dir, "run " + quoted(file) + " --out /proc/self"),
                  "/proc/self: cannot write into the output folder: No such file or directory");
  }
  if (::geteuid() != 0) {  // permissions do not stop root
    const auto locked = dir.path() / "locked";
    std::filesystem::create_directories(locked);
    std::filesystem::permissions(
        locked, std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec);
    check_refused(run_cosim(dir, "compare " + quoted(file) + " --out " + quoted(locked)),
                  locked.string() + ": cannot write into the output folder: Permission denied");
    std::filesystem::permissions(locked, std::filesystem::perms::owner_all);
  }
}

TEST_CASE("an empty file and /dev/null are named as empty", "[messages]") {
  // Both said "FILE (--set): the document: ...", naming an override there was not.
  const TempDir dir;
  for (const auto& file : {dir.write("empty.yaml", ""), dir.write("comments.yaml", "# none\n"),
                           std::filesystem::path("/dev/null")}) {
    check_refused(run_cosim(dir, "validate " + quoted(file)),
                  file.string() +
                      ": the file is empty (a scenario is a YAML mapping: name, duration, plant, "
                      "...)");
  }
}

TEST_CASE("a second YAML document is refused, not ignored", "[messages]") {
  const TempDir dir;
  const auto file = dir.write("two.yaml", kTinyScenario + "---\nname: other\n");
  check_refused(run_cosim(dir, "validate " + quoted(file)),
                file.string() + ":" + std::to_string(line_of(kTinyScenario, "  - {metric") + 1) +
                    ": a second YAML document: a scenario is one document");
}

TEST_CASE("a value of 1e300 is written with %.9g, not with its 300 digits", "[messages]") {
  const TempDir dir;
  const auto pid = std::string(COSIM_SOURCE_DIR) + "/scenarios/antenna/pid_limited.yaml";
  const CommandOutcome o = run_cosim(dir, "validate '" + pid + "' --set controller.u_min=1e300");
  CHECK(o.exit_status == 2);
  CHECK_THAT(o.stderr_text, Catch::Contains("u_min < u_max (got 1e+300, 100)"));
  CHECK(o.stderr_text.size() < 300);
}

TEST_CASE("a compare key or value that fails names the line of the compare entry", "[messages]") {
  const TempDir dir;
  const int line = line_of(kTinyScenario, "  - {metric") + 2;  // the entry after compare:
  const auto unknown =
      dir.write("unknown.yaml", kTinyScenario + "compare:\n  controller.perod: [0.1]\n");
  check_refused(run_cosim(dir, "validate " + quoted(unknown)),
                unknown.string() + ":" + std::to_string(line) +
                    ": compare.controller.perod: variant 'perod=0.1': " + unknown.string() +
                    " (--set): controller.perod: unknown key 'perod' (did you mean 'period'?)");
  // The rotor made a converter: the error is the rotor's (changed by --set), the entry the
  // compare one's.
  const auto variant =
      dir.write("variant.yaml",
                kTinyScenario + "compare:\n  plant.components.rotor.type: [rotor, converter]\n");
  const CommandOutcome o =
      run_cosim(dir, "compare " + quoted(variant) + " --out " + quoted(dir.path() / "out"));
  CHECK(o.exit_status == 2);
  CHECK_THAT(
      o.stderr_text,
      Catch::StartsWith("cosim: error: " + variant.string() + ":" + std::to_string(line) +
                        ": compare.plant.components.rotor.type: variant 'type=converter': "));
  CHECK_FALSE(std::filesystem::exists(dir.path() / "out"));
}

TEST_CASE("a component named as the analog baseline's own is refused at its line", "[messages]") {
  const TempDir dir;
  const std::string baseline =
      std::string(COSIM_SOURCE_DIR) + "/scenarios/dc_motor/analog_baseline.yaml";
  std::string text = read_text(baseline);
  const std::string motor = text.substr(text.find("    motor:"));
  const std::string motor_line = motor.substr(0, motor.find('\n'));
  text = replace_line(text, motor_line, motor_line + "\n    controller: {type: converter, tau: 1}");
  text = replace_line(text, "    v: motor.v                    # armature voltage [V]",
                      "    v: motor.v\n    extra: controller.v");
  const auto file = dir.write("named.yaml", text);
  const CommandOutcome o = run_cosim(dir, "validate " + quoted(file));
  CHECK(o.exit_status == 2);
  CHECK_THAT(o.stderr_text,
             Catch::StartsWith("cosim: error: " + file.string() + ":" +
                               std::to_string(line_of(text, "    controller: {type: converter")) +
                               ": plant.components.controller: the component name 'controller' "
                               "is used by the analog baseline's controller"));
}

TEST_CASE("cosim plot on a malformed summary.json or analysis.json names the file, exit 2",
          "[messages]") {
  // Both exited 3 with a raw JSON exception and no file name.
  const TempDir dir;
  const auto file = dir.write("tiny.yaml", kTinyScenario);
  const auto run = dir.path() / "run";
  REQUIRE(run_cosim(dir, "run " + quoted(file) + " --out " + quoted(run)).exit_status == 0);
  dir.write("run/summary.json", "{\"scenario\": \"tiny\"}\n");
  check_refused(run_cosim(dir, "plot " + quoted(run)),
                (run / "summary.json").string() +
                    ": not as cosim writes it: [json.exception.out_of_range.403] key 'specs' not "
                    "found");
  dir.write("run/summary.json", "{\"scenario\": \"tiny\", \"specs\": [}\n");
  const CommandOutcome cut = run_cosim(dir, "plot " + quoted(run));
  CHECK(cut.exit_status == 2);
  CHECK_THAT(cut.stderr_text,
             Catch::StartsWith("cosim: error: " + (run / "summary.json").string() + ": "));

  const auto analysis = dir.path() / "analysis";
  std::filesystem::create_directories(analysis);
  dir.write("analysis/analysis.json", "{\"scenario\": 3}\n");
  check_refused(run_cosim(dir, "plot " + quoted(analysis)),
                (analysis / "analysis.json").string() +
                    ": not as cosim writes it: [json.exception.out_of_range.403] key 'loop_gain' "
                    "not found");
}
