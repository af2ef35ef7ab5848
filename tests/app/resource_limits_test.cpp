// Files that ask for more than the machine should give (issue 16): aliases without end or
// without bound, nesting too deep, work computed from the times (ticks, log rows,
// breakpoints, samples), tables, polynomial orders and file sizes. Each is refused before
// the memory or the time is spent, as bad input: exit 2, one line naming the file, the line,
// the key, the number and the limit, nothing left in the output folder or the working folder.
// The counts the messages must name are computed here from the file (ticks at k T for
// k = 0 .. duration / T, the values of a YAML tree counted by hand).
#include <catch2/catch.hpp>
#include <filesystem>
#include <string>
#include <vector>

#include "cosim/assembly/scenario.hpp"
#include "cosim/assembly/scenario_run.hpp"
#include "cosim/core/error.hpp"
#include "tests/app/scenario_text.hpp"
#include "tests/cosim_command.hpp"
#include "tests/temp_dir.hpp"

using namespace cosim;
using namespace cosim::test;

namespace {

// The tiny scenario with its lines replaced (line -> replacement).
std::string edited(const std::vector<std::pair<std::string, std::string>>& edits) {
  std::string text = kTinyScenario;
  for (const auto& [line, replacement] : edits) text = replace_line(text, line, replacement);
  return text;
}

// What `cosim validate` refuses the text with, as `load_scenario` + `ScenarioRun` (the
// library calls it makes); "" when it is accepted.
std::string refusal(const std::string& text, const ResourceLimits& limits = ResourceLimits()) {
  const TempDir dir;
  const auto file = dir.write("bad.yaml", text);
  try {
    const ScenarioRun run(load_scenario(file, {}, limits));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::vector<std::string> entries(const std::filesystem::path& folder) {
  std::vector<std::string> names;
  if (!std::filesystem::exists(folder)) return names;
  for (const auto& e : std::filesystem::directory_iterator(folder)) {
    names.push_back(e.path().filename().string());
  }
  return names;
}

// Runs `cosim COMMAND bad.yaml --out out ARGS` on the text in a fresh working folder and
// checks the refusal: exit 2, one line on stderr holding every fragment, no output folder
// and nothing but the scenario in the working folder. Returns the line.
std::string refused_by_command(const std::string& command, const std::string& text,
                               const std::vector<std::string>& fragments,
                               const std::string& args = "") {
  const TempDir dir;
  const auto work = dir.path() / "work";
  std::filesystem::create_directories(work);
  dir.write("work/bad.yaml", text);
  const std::string out = command == "validate" ? "" : " --out out";
  const CommandOutcome o = run_cosim_in(dir, work, command + " bad.yaml" + out + " " + args);
  INFO(command << ": " << o.stderr_text);
  CHECK(o.exit_status == 2);
  CHECK(o.stdout_text.empty());
  CHECK(o.stderr_text.find('\n') == o.stderr_text.size() - 1);
  CHECK_THAT(o.stderr_text, Catch::StartsWith("cosim: error: bad.yaml"));
  for (const std::string& f : fragments) CHECK_THAT(o.stderr_text, Catch::Contains(f));
  CHECK(entries(work) == std::vector<std::string>{"bad.yaml"});
  return o.stderr_text;
}

const std::string kSetpoint = "setpoint: {type: step, value: 1.0}";

}  // namespace

TEST_CASE("a self-referencing alias is refused at its line by every command", "[limits]") {
  // It crashed every command with a stack overflow (SIGSEGV after 1.3 GB).
  const std::string text = edited({{kSetpoint, "setpoint: &s {type: sum, terms: [*s]}"}});
  const int line = line_of(text, "setpoint:");
  for (const char* command : {"validate", "run", "compare", "analyze"}) {
    refused_by_command(command, text,
                       {"bad.yaml:" + std::to_string(line) +
                        ": an alias refers to the value it is part of (anchored at line " +
                        std::to_string(line) + "): the value would be endless"});
  }
}

TEST_CASE("an alias fan-out is refused when its expansion passes yaml_values", "[limits]") {
  // Sums of sums, 9 aliases a level: an 800-byte file that grew past 2 GB in validate.
  // Level k has 5 + 9 s(k-1) values (the mapping, type, sum, terms, the list, the terms),
  // s(0) = 5 (the mapping, type, step, value, 1): s(6) = 2989355 is past the limit.
  std::string anchors = "  - &a0 {type: step, value: 1.0}\n";
  for (int k = 1; k <= 6; ++k) {
    std::string terms;
    for (int i = 0; i < 9; ++i) terms += (i ? ", *a" : "*a") + std::to_string(k - 1);
    anchors += "  - &a" + std::to_string(k) + " {type: sum, terms: [" + terms + "]}\n";
  }
  const std::string text = edited({{kSetpoint, "setpoint:\n  type: sum\n  terms:\n" + anchors}});
  refused_by_command("validate", text,
                     {"above the limit of 1000000 (raise it with --limit yaml_values=N)"});
  // The same shape two levels deep is a valid sum of 9 sums of 9 steps: 9 * 9 + 1 = 82 at t = 0.
  std::string small = "  - &a0 {type: step, value: 1.0}\n";
  small += "  - &a1 {type: sum, terms: [*a0, *a0, *a0, *a0, *a0, *a0, *a0, *a0, *a0]}\n";
  small += "  - {type: sum, terms: [*a1, *a1, *a1, *a1, *a1, *a1, *a1, *a1, *a1]}\n";
  const TempDir dir;
  const auto file =
      dir.write("ok.yaml", edited({{kSetpoint, "setpoint:\n  type: sum\n  terms:\n" + small}}));
  CHECK(load_scenario(file).setpoint->value(0.0) == 1.0 + 9.0 + 81.0);
}

TEST_CASE("nesting 3000 deep is refused as too deep, not as a bad file", "[limits]") {
  // yaml-cpp stops at 2000 levels with "bad file"; cosim's own bound is 100.
  for (const int depth : {150, 3000}) {
    const std::string text =
        edited({{kSetpoint, "setpoint: " + std::string(depth, '[') + std::string(depth, ']')}});
    refused_by_command("validate", text,
                       {"bad.yaml:" + std::to_string(line_of(text, "setpoint:")) +
                        ": lists and mappings nested deeper than 100 levels"});
  }
}

TEST_CASE("a 1 ns controller period or log period is refused with its count before a run",
          "[limits]") {
  // It ran until killed while trace.csv.tmp grew by 30 MB/s. Ticks at k ns, k = 0 .. 10^9.
  refused_by_command("run", edited({{"  period: 0.1", "  period: 1.0e-9"}}),
                     {"controller.period: controller ticks (duration 1 s / period 1e-09 s + 1): "
                      "1000000001, above the limit of 10000000 (raise it with --limit "
                      "controller_ticks=N)"});
  refused_by_command("run", edited({{"log_period: 0.01", "log_period: 1.0e-9"}}),
                     {"bad.yaml:3: log_period: log rows (duration 1 s / log_period 1e-09 s + 1): "
                      "1000000001, above the limit of 1000000 (raise it with --limit "
                      "log_rows=N)"});
}

TEST_CASE("a limit raised on the command line lets a run that needs more through", "[limits]") {
  // 1 s at 0.1 ms: 10001 ticks, one past a limit of 10000, within one of 10001.
  const std::string text = edited({{"  period: 0.1", "  period: 1.0e-4"}});
  refused_by_command("validate", text, {"10001, above the limit of 10000"},
                     "--limit controller_ticks=10000");
  const TempDir dir;
  const auto file = dir.write("fast.yaml", text);
  const auto o = run_cosim(dir, "validate '" + file.string() +
                                    "' --limit controller_ticks=1e4 "
                                    "--limit controller_ticks=10001");
  CHECK(o.exit_status == 0);
  CHECK(o.stderr_text.empty());
}

TEST_CASE("an unknown limit or a bad number for --limit is refused", "[limits]") {
  const TempDir dir;
  const auto file = dir.write("tiny.yaml", kTinyScenario);
  const auto unknown = run_cosim(dir, "validate '" + file.string() + "' --limit ticks=5");
  CHECK(unknown.exit_status == 2);
  CHECK(unknown.stderr_text ==
        "cosim: error: --limit ticks=5: unknown limit 'ticks' (limits: file_bytes, yaml_values, "
        "table_points, model_order, controller_ticks, log_rows, breakpoints, "
        "compare_variants)\n");
  for (const char* bad :
       {"log_rows=0", "log_rows=1.5", "log_rows=many", "log_rows=2e15", "log_rows"}) {
    const auto o = run_cosim(dir, "validate '" + file.string() + "' --limit " + bad);
    INFO(bad << ": " << o.stderr_text);
    CHECK(o.exit_status == 2);
    CHECK_THAT(o.stderr_text, Catch::StartsWith(std::string("cosim: error: --limit ") + bad));
  }
}

TEST_CASE("an alternating disturbance of period 1 ns is refused by its breakpoints", "[limits]") {
  // It took 4 GB in 40 s. Its samples k ns, k = 0 .. 10^9, and the set-point's step.
  refused_by_command(
      "validate",
      edited({{"    tau_load: {type: constant, value: 0.0}",
               "    tau_load: {type: alternating, period: 1.0e-9}"}}),
      {"disturbances.inputs.tau_load.period: breakpoints where the scenario's signals stop the "
       "integrator (steps, impulses, table points, sequence samples; this signal's included): "
       "1000000002, above the limit of 1000000 (raise it with --limit breakpoints=N)"});
}

TEST_CASE("a discrete run of 1e12 or 1e9 samples is refused before anything is allocated",
          "[limits]") {
  // 1e12 samples failed with std::bad_alloc (exit 3), 1e9 took 4 GB in validate.
  for (const auto& [duration, count] :
       {std::pair{"1000", "1000000000001"}, std::pair{"1", "1000000001"}}) {
    const std::string text = std::string("name: many\nduration: ") + duration +
                             "\nplant:\n  discrete:\n    period: 1.0e-9\n"
                             "    transfer_function: {num: [1], den: [1, -0.5]}\n"
                             "setpoint: {type: step, value: 1.0}\n";
    refused_by_command("validate", text,
                       {std::string("bad.yaml:2: duration: samples of the discrete plant, each a "
                                    "trace row (duration ") +
                        duration + " / period 1e-09 + 1): " + count +
                        ", above the limit of 1000000 (raise it with --limit log_rows=N)"});
  }
}

TEST_CASE("a table of more points than table_points is refused at its points", "[limits]") {
  // A 2.3M-point table took 3 GB in validate; the limit is 100000 points.
  std::string points;
  for (int i = 0; i <= 100000; ++i) points += (i ? ", [" : "[") + std::to_string(i) + ", 1]";
  const std::string text = edited({{kSetpoint, "setpoint: {type: table, points: [" + points + "]}"},
                                   {"duration: 1.0", "duration: 100000.0"},
                                   {"log_period: 0.01", "log_period: 1000.0"}});
  refused_by_command("validate", text,
                     {"bad.yaml:" + std::to_string(line_of(text, "setpoint:")) +
                      ": setpoint.points: points in the table: 100001, above the limit of 100000 "
                      "(raise it with --limit table_points=N)"});
  CHECK(refusal(text, [] {
          ResourceLimits raised;
          raised.set(Limit::table_points, 100001);
          return raised;
        }()) == "");
}

TEST_CASE("a model of order 2001 is refused at its key by model_order", "[limits]") {
  // A transfer function of degree 2001 took 18 s (80 s on a busy machine) to validate.
  std::string den = "[1";
  for (int i = 0; i < 2001; ++i) den += ", 0.001";
  den += "]";
  const std::string component =
      "    converter: {type: converter, tau: 0.1}\n    g: {type: transfer_function, num: [1], "
      "den: " +
      den + "}";
  const std::string text = edited({{"    converter: {type: converter, tau: 0.1}", component},
                                   {"    tau_load: rotor.tau_load",
                                    "    tau_load: rotor.tau_load\n"
                                    "    w: g.u"}});
  refused_by_command("validate", text,
                     {"bad.yaml:9: plant.components.g.den: degree of the polynomial: 2001, above "
                      "the limit of 100 (raise it with --limit model_order=N)"});
  // A zpk's poles, a state-space matrix and a controller's C(s) likewise.
  std::string poles = "[-1";
  for (int i = 1; i <= 100; ++i) poles += ", -1";
  poles += "]";
  const std::string g_line = component.substr(component.find("    g:"));
  CHECK_THAT(
      refusal(replace_line(text, g_line, "    g: {type: zpk, poles: " + poles + ", gain: 1}")),
      Catch::Contains("plant.components.g.poles: roots: 101, above the limit of 100"));
  CHECK_THAT(refusal(edited({{"  type: state_feedback", "  type: continuous\n  discretize: tustin"},
                             {"  states: [rotor.theta, rotor.w, converter.u]", "  num: [1]"},
                             {"  K: [1.0, 1.0, 0.1]", "  den: " + den},
                             {"  kr: 1.0", ""}})),
             Catch::Contains("controller.den: degree of the polynomial: 2001"));
}

TEST_CASE("a plant of more states than model_order is refused at the component that passes it",
          "[limits]") {
  // 34 third-order transfer functions: 102 states, past the limit at the 34th.
  std::string components, inputs;
  for (int i = 1; i <= 34; ++i) {
    const std::string g = "g" + std::to_string(i);
    components += "    " + g + ": {type: transfer_function, num: [1], den: [1, 3, 3, 1]}\n";
    inputs += "    u" + std::to_string(i) + ": " + g + ".u\n";
  }
  const std::string text = "name: wide\nduration: 1.0\nplant:\n  components:\n" + components +
                           "  inputs:\n" + inputs + "  output: g1.y\nsetpoint: 1.0\n";
  CHECK_THAT(refusal(text), Catch::Contains("bad.yaml:" + std::to_string(line_of(text, "g34:")) +
                                            ": plant.components.g34.type: states in the plant up "
                                            "to this component: 102, above the limit of 100"));
}

TEST_CASE("a file larger than file_bytes is refused before it is parsed", "[limits]") {
  refused_by_command("validate", kTinyScenario,
                     {"bad.yaml: the scenario file is too large: its size in bytes: " +
                      std::to_string(kTinyScenario.size()) +
                      ", above the limit of 100 (raise it with --limit file_bytes=N)"},
                     "--limit file_bytes=100");
  // A file that never ends is read only up to the limit.
  const TempDir dir;
  const auto o = run_cosim(dir, "validate /dev/zero");
  CHECK(o.exit_status == 2);
  CHECK_THAT(o.stderr_text, Catch::StartsWith("cosim: error: /dev/zero: the scenario file is too "
                                              "large: bytes read so far: "));
}

TEST_CASE("a compare section of more variants than compare_variants is refused", "[limits]") {
  // 4 keys of 6 values: 6^4 = 1296 combinations, each built by validate.
  std::string compare = "compare:\n";
  for (const char* key :
       {"controller.period", "controller.K.0", "controller.K.1", "controller.kr"}) {
    compare += std::string("  ") + key + ": [0.1, 0.2, 0.3, 0.4, 0.5, 0.6]\n";
  }
  const std::string text = kTinyScenario + compare;
  refused_by_command("validate", text,
                     {"bad.yaml:" + std::to_string(line_of(text, "controller.kr:")) +
                      ": compare.controller.kr: variants (every combination of the values so "
                      "far): 1296, above the limit of 1000 (raise it with --limit "
                      "compare_variants=N)"});
}

#if !defined(__SANITIZE_ADDRESS__)  // AddressSanitizer cannot run under a memory limit
TEST_CASE("running out of memory is a resource error, exit 2, and leaves no temporary file",
          "[limits]") {
  // The limits raised past what a 300 MB address space holds: the trace of 5e7 rows needs
  // 2 GB. The limits make this unreachable at their defaults; raised, it must still be
  // a clear error, not std::bad_alloc.
  const TempDir dir;
  const auto work = dir.path() / "work";
  std::filesystem::create_directories(work);
  dir.write("work/long.yaml", edited({{"log_period: 0.01", "log_period: 2.0e-8"}}));
  const auto o =
      run_cosim_in(dir, work, "run long.yaml --out out --limit log_rows=1e8", "ulimit -v 300000");
  CHECK(o.exit_status == 2);
  CHECK(o.stderr_text ==
        "cosim: error: out of memory: the scenario asks for more than this machine has (see the "
        "limits in docs/scenario-format.md)\n");
  CHECK(entries(work / "out").empty());
  CHECK(entries(work) == std::vector<std::string>{"long.yaml", "out"});
}
#endif
