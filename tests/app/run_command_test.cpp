// run_command: its return value by spec verdict and stability, its output files (complete,
// with the documented keys and columns) and what a failed simulation leaves behind.
#include "app/commands.hpp"

#include <matio.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "app/mat_results.hpp"
#include "cosim/assembly/scenario_run.hpp"
#include "cosim/core/error.hpp"
#include "cosim/engine/step_metrics.hpp"
#include "tests/app/scenario_text.hpp"
#include "tests/temp_dir.hpp"

using namespace cosim;
using namespace cosim::test;

namespace {

const std::string kStateFeedback = COSIM_SOURCE_DIR "/scenarios/antenna/state_feedback.yaml";

int run(const std::filesystem::path& file, const std::filesystem::path& out_dir,
        std::vector<std::string> overrides = {}) {
  std::ostringstream terminal;
  return run_command({file, out_dir, std::move(overrides)}, terminal);
}

bool is_empty_or_absent(const std::filesystem::path& dir) {
  return !std::filesystem::exists(dir) || std::filesystem::is_empty(dir);
}

nlohmann::json read_json(const std::filesystem::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

std::set<std::string> keys_of(const nlohmann::json& object) {
  std::set<std::string> keys;
  for (const auto& item : object.items()) keys.insert(item.key());
  return keys;
}

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> fields;
  std::istringstream in(line);
  for (std::string field; std::getline(in, field, ',');) fields.push_back(field);
  return fields;
}

}  // namespace

TEST_CASE("run_command returns 0 when every spec passes and writes both files", "[run]") {
  const TempDir dir;
  CHECK(run(kStateFeedback, dir.path()) == 0);
  CHECK(std::filesystem::exists(dir.path() / "trace.csv"));
  CHECK(read_json(dir.path() / "summary.json").at("specs").at(0).at("pass") == true);
}

TEST_CASE("the run prints the design it computed, in the seed's digits", "[run]") {
  // Seed case 1's pole placement: K, kr and the placed poles, as the seed gives them to 6
  // significant digits (tests/data/seed-references.json).
  const TempDir dir;
  std::ostringstream terminal;
  CHECK(run_command({COSIM_SOURCE_DIR "/scenarios/antenna/pole_placement.yaml", dir.path(), {}},
                    terminal) == 0);
  CHECK_THAT(terminal.str(),
             Catch::Contains("\ncontroller  state_feedback, period 0.1 s: K = [171.602, 15.1769, "
                             "0.163037], kr = 171.602\n") &&
                 Catch::Contains("\n            design: method = pole placement on the ZOH model, "
                                 "requested_poles = [0.35, 0.45, 0.65], states = [rotor.theta, "
                                 "rotor.w, converter.u]\n") &&
                 Catch::Contains("\n            closed-loop poles [0.65, 0.45, 0.35] (z-plane, "
                                 "over 0.1 s)\n"));
}

TEST_CASE("the run says outer loops come first only when one loop follows another's output",
          "[run]") {
  const auto controller_line = [](const std::string& scenario) {
    const TempDir dir;
    std::ostringstream terminal;
    run_command({COSIM_SOURCE_DIR "/scenarios/" + scenario, dir.path(), {}}, terminal);
    const std::string text = terminal.str();
    const std::size_t from = text.find("\ncontroller  ");
    return text.substr(from + 1, text.find('\n', from + 1) - from - 1);
  };
  CHECK(controller_line("dc_motor/cascade.yaml") == "controller  3 loops, outer first");
  CHECK(controller_line("generic/two_zone_temperature.yaml") == "controller  2 loops");
}

TEST_CASE("run_command returns 1 when a spec fails, and still reports the run", "[run]") {
  // The loop settles (5%) in 0.99 s, so a 0.5 s bound fails.
  const TempDir dir;
  CHECK(run(kStateFeedback, dir.path(), {"specs.0.max=0.5"}) == kExitSpecFailed);
  const nlohmann::json spec = read_json(dir.path() / "summary.json").at("specs").at(0);
  CHECK(spec.at("max") == 0.5);
  CHECK(spec.at("pass") == false);
  CHECK(std::filesystem::exists(dir.path() / "trace.csv"));
}

TEST_CASE("run_command throws InputError for bad input and writes nothing", "[run]") {
  const TempDir dir;
  const auto file =
      dir.write("bad.yaml", replace_line(kTinyScenario, "  period: 0.1", "  period: 0"));
  const auto out = dir.path() / "out";
  CHECK_THROWS_AS(run(file, out), InputError);
  CHECK(is_empty_or_absent(out));
}

TEST_CASE("a run that fails half-way keeps its trace up to the failure and says so", "[run]") {
  // kr r = 1e308 * 10 overflows at the first tick, t = 0: the command is not finite.
  const TempDir dir;
  const auto file = dir.write(
      "overflow.yaml",
      replace_line(replace_line(kTinyScenario, "  kr: 1.0", "  kr: 1.0e308"),
                   "setpoint: {type: step, value: 1.0}", "setpoint: {type: step, value: 10.0}"));
  const auto out = dir.path() / "out";
  CHECK_THROWS_AS(run(file, out), SimulationError);
  const nlohmann::json summary = read_json(out / "summary.json");
  CHECK(summary.at("status") == "failed");
  CHECK(summary.at("failure").at("time_s") == 0.0);
  CHECK_THAT(summary.at("failure").at("reason").get<std::string>(),
             Catch::Contains("non-finite command at t = 0 s"));
  CHECK(summary.at("metrics").is_null());
  // The trace has its header: the failure came before the first row.
  std::ifstream trace(out / "trace.csv");
  std::string header;
  CHECK(std::getline(trace, header));
  CHECK(header.rfind("t,r,y,y_meas,u", 0) == 0);
  std::set<std::string> files;
  for (const auto& f : std::filesystem::directory_iterator(out)) {
    files.insert(f.path().filename().string());
  }
  CHECK(files == std::set<std::string>{"summary.json", "trace.csv"});  // no temporary
}

TEST_CASE("an unstable loop fails with every metric undefined, even without specs", "[run]") {
  // u = -K x + kr r with K = -1 on the angle: positive feedback on an integrating plant.
  // Both witnesses must say unstable: the loop's poles and the simulated trace.
  const TempDir dir;
  const auto file = dir.write(
      "unstable.yaml", replace_line(replace_line(replace_line(kTinyScenario, "  K: [1.0, 1.0, 0.1]",
                                                              "  K: [-1.0, 1.0, 0.1]"),
                                                 "specs:", ""),
                                    "  - {metric: overshoot_pct, max: 100.0}", ""));
  std::ostringstream terminal;
  CHECK(run_command({file, dir.path(), {"duration=10"}}, terminal) == kExitSpecFailed);
  CHECK_THAT(terminal.str(), Catch::Contains("stability   closed loop UNSTABLE (pole "));
  CHECK_THAT(terminal.str(), Catch::Contains("overshoot_pct=undefined"));
  const nlohmann::json summary = read_json(dir.path() / "summary.json");
  CHECK(summary.at("status") == "unstable");
  CHECK(summary.at("stability").at("unstable_poles") == true);
  CHECK(summary.at("stability").at("diverging_trace") == true);
  CHECK(summary.at("controller").at("closed_loop_poles").at("largest_magnitude").get<double>() >
        1.0);
  for (const auto& metric : summary.at("metrics").items()) {
    INFO(metric.key());
    CHECK(metric.value().is_null());
  }
}

TEST_CASE("the forward-Euler lead loop is unstable: its overshoot spec fails, not passes",
          "[run][seed]") {
  // The seed's forward-Euler lead controller has its pole at z = -7 (seed references:
  // lead_discretizations_T0.1 forward_euler, stable false); the loop blows up.
  const TempDir dir;
  std::ostringstream terminal;
  CHECK(run_command({COSIM_SOURCE_DIR "/scenarios/antenna/lead_discretization.yaml",
                     dir.path(),
                     {"controller.discretize.method=forward_euler"}},
                    terminal) == kExitSpecFailed);
  const nlohmann::json summary = read_json(dir.path() / "summary.json");
  CHECK(summary.at("status") == "unstable");
  CHECK(summary.at("metrics").at("overshoot_pct").is_null());
  for (const auto& spec : summary.at("specs")) {
    CHECK(spec.at("pass") == false);
    CHECK(spec.at("value").is_null());
  }
  CHECK_THAT(terminal.str(), Catch::Contains("overshoot_pct <= 25: undefined  FAIL"));
}

TEST_CASE("summary.json has exactly the documented keys", "[run][summary]") {
  const TempDir dir;
  const auto file =
      dir.write("min.yaml", replace_line(kTinyScenario, "  - {metric: overshoot_pct, max: 100.0}",
                                         "  - {metric: overshoot_pct, max: 100.0}\n"
                                         "  - {metric: iae, min: 0.0}"));
  REQUIRE(run(file, dir.path()) == 0);
  const nlohmann::json summary = read_json(dir.path() / "summary.json");
  CHECK(keys_of(summary) == std::set<std::string>{"cosim_version", "scenario", "status",
                                                  "stability", "final_value", "metrics", "specs",
                                                  "controller", "integrator", "provenance",
                                                  "plant"});
  CHECK(summary.at("status") == "ok");
  CHECK(summary.at("stability").at("stable") == true);
  // u = -(theta + w + 0.1 u_conv) + r holds the rotor still only where theta = r = 1.
  CHECK(keys_of(summary.at("final_value")) == std::set<std::string>{"value", "source"});
  CHECK(summary.at("final_value").at("source") == "linear_loop");
  CHECK(summary.at("final_value").at("value").get<double>() == Approx(1.0).epsilon(1e-12));
  CHECK(keys_of(summary.at("provenance")) == std::set<std::string>{"scenario_file",
                                                                   "scenario_sha256", "overrides",
                                                                   "started_utc", "wall_time_s"});
  CHECK(summary.at("scenario") == "tiny");
  CHECK(keys_of(summary.at("metrics")) ==
        std::set<std::string>{"rise_time", "settling_time_5", "settling_time_2", "overshoot_pct",
                              "peak", "peak_time", "steady_state_error", "iae", "max_abs_u",
                              "phase_lag_deg", "amplitude_ratio"});
  REQUIRE(summary.at("specs").size() == 2);
  CHECK(keys_of(summary.at("specs").at(0)) ==
        std::set<std::string>{"metric", "max", "value", "pass"});
  CHECK(keys_of(summary.at("specs").at(1)) ==
        std::set<std::string>{"metric", "min", "value", "pass"});
  CHECK(summary.at("controller").at("type") == "state_feedback");
  CHECK(keys_of(summary.at("integrator")) ==
        std::set<std::string>{"steps", "rhs_evals", "reinits", "method", "reason"});
  // The tiny scenario asks for method bdf, which is CVODE whatever the plant.
  CHECK(summary.at("integrator").at("method") == "cvode");
  CHECK(summary.at("integrator").at("reason") == "solver.method asks for CVODE");
  CHECK(summary.at("integrator").at("steps").get<long>() > 0);
}

TEST_CASE("the run says which solver advanced the plant and why", "[run][summary]") {
  const TempDir dir;
  const auto file = dir.write("tiny.yaml", kTinyScenario);
  for (const auto& [method, line] :
       {std::pair{"auto", "solver      exact (linear plant, piecewise-constant inputs)"},
        std::pair{"cvode", "solver      cvode (solver.method asks for CVODE)"}}) {
    std::ostringstream terminal;
    REQUIRE(run_command({file, dir.path() / method, {std::string("solver.method=") + method}},
                        terminal) == 0);
    CHECK_THAT(terminal.str(), Catch::Contains(line));
  }
}

TEST_CASE("summary.json's controller has the offset and delay when the scenario sets them",
          "[run][summary]") {
  const TempDir dir;
  REQUIRE(run(dir.write("plain.yaml", kTinyScenario), dir.path() / "plain") == 0);
  const nlohmann::json plain = read_json(dir.path() / "plain" / "summary.json").at("controller");
  CHECK_FALSE(plain.contains("offset"));
  CHECK_FALSE(plain.contains("delay"));
  const auto file = dir.write(
      "shifted.yaml",
      replace_line(kTinyScenario, "  period: 0.1", "  period: 0.1\n  offset: 0.05\n  delay: 0.02"));
  REQUIRE(run(file, dir.path() / "shifted") == 0);
  const nlohmann::json c = read_json(dir.path() / "shifted" / "summary.json").at("controller");
  CHECK(c.at("offset") == 0.05);
  CHECK(c.at("delay") == 0.02);
}

namespace {

// trace.csv's times, after checking its header.
std::vector<double> trace_times(const std::filesystem::path& trace_csv) {
  std::ifstream in(trace_csv);
  std::string header;
  std::getline(in, header);
  const auto columns = split_csv(header);
  REQUIRE(columns.size() == 8);
  CHECK(std::vector<std::string>(columns.begin(), columns.begin() + 5) ==
        std::vector<std::string>{"t", "r", "y", "y_meas", "u"});
  CHECK(std::set<std::string>(columns.begin() + 5, columns.end()) ==
        std::set<std::string>{"converter.u", "rotor.theta", "rotor.w"});
  std::vector<double> times;
  for (std::string line; std::getline(in, line);) {
    const auto fields = split_csv(line);
    REQUIRE(fields.size() == columns.size());
    times.push_back(std::stod(fields[0]));
  }
  return times;
}

void check_times(const std::vector<double>& times, const std::set<std::int64_t>& expected_ns) {
  REQUIRE(times.size() == expected_ns.size());
  std::size_t i = 0;
  for (const std::int64_t t_ns : expected_ns) {
    // Times are written shortest-round-trip from whole nanoseconds: 1e-12 s is rounding.
    CHECK(times[i++] == Approx(static_cast<double>(t_ns) * 1e-9).margin(1e-12));
  }
}

}  // namespace

TEST_CASE(
    "trace.csv: header, then a row at every log point and the end, and at the ticks when asked",
    "[run][trace]") {
  // Log period 0.03 s and ticks at 0.05 + 0.1 k s do not nest, so both sets show.
  const TempDir dir;
  const std::string text =
      replace_line(replace_line(kTinyScenario, "log_period: 0.01", "log_period: 0.03"),
                   "  period: 0.1", "  period: 0.1\n  offset: 0.05");
  REQUIRE(run(dir.write("trace.yaml", text), dir.path() / "plain") == 0);
  REQUIRE(run(dir.write("ticks.yaml", text + "log: {ticks: true}\n"), dir.path() / "ticks") == 0);

  // Expected times in integer nanoseconds, over [0, 1 s].
  std::set<std::int64_t> log_points_ns;
  for (std::int64_t t = 0; t <= 1'000'000'000; t += 30'000'000) log_points_ns.insert(t);
  log_points_ns.insert(1'000'000'000);  // the end time is always a row (docs/timing.md)
  check_times(trace_times(dir.path() / "plain" / "trace.csv"), log_points_ns);
  std::set<std::int64_t> with_ticks_ns = log_points_ns;
  for (std::int64_t t = 50'000'000; t <= 1'000'000'000; t += 100'000'000) with_ticks_ns.insert(t);
  check_times(trace_times(dir.path() / "ticks" / "trace.csv"), with_ticks_ns);
  // The metrics are computed on the same points either way.
  CHECK(read_json(dir.path() / "plain" / "summary.json").at("metrics") ==
        read_json(dir.path() / "ticks" / "summary.json").at("metrics"));
}

TEST_CASE("log.trace: false writes no trace.csv and the same summary", "[run][trace]") {
  const TempDir dir;
  REQUIRE(run(dir.write("with.yaml", kTinyScenario), dir.path() / "with") == 0);
  REQUIRE(run(dir.write("without.yaml", kTinyScenario + "log: {trace: false}\n"),
              dir.path() / "without") == 0);
  CHECK_FALSE(std::filesystem::exists(dir.path() / "without" / "trace.csv"));
  CHECK(std::filesystem::exists(dir.path() / "without" / "summary.json"));
  CHECK(read_json(dir.path() / "with" / "summary.json").at("metrics") ==
        read_json(dir.path() / "without" / "summary.json").at("metrics"));
}

TEST_CASE("log: a bad flag, both log_period and log.period, or --plot without a trace is refused",
          "[run][trace]") {
  const TempDir dir;
  CHECK_THROWS_WITH(load_scenario(dir.write("flag.yaml", kTinyScenario + "log: {ticks: yes}\n")),
                    Catch::Contains("log.ticks: must be true or false, not 'yes'"));
  CHECK_THROWS_WITH(load_scenario(dir.write("both.yaml", kTinyScenario + "log: {period: 0.02}\n")),
                    Catch::Contains("log_period: give log_period or log.period, not both"));
  RunRequest request;
  request.scenario_file = dir.write("plot.yaml", kTinyScenario + "log: {trace: false}\n");
  request.out_dir = dir.path() / "plot";
  request.plot = true;
  std::ostringstream terminal;
  CHECK_THROWS_WITH(run_command(request, terminal),
                    Catch::Contains("log.trace: false writes no trace.csv"));
  CHECK_FALSE(std::filesystem::exists(dir.path() / "plot"));
}

namespace {

struct MatFileCloser {
  void operator()(mat_t* mat) const { Mat_Close(mat); }
};
struct MatVarFreer {
  void operator()(matvar_t* var) const { Mat_VarFree(var); }
};
using MatVar = std::unique_ptr<matvar_t, MatVarFreer>;

std::vector<double> doubles_of(const matvar_t& var) {
  REQUIRE(var.class_type == MAT_C_DOUBLE);
  REQUIRE(var.rank == 2);
  REQUIRE(var.dims[1] == 1);  // a column vector
  const auto* data = static_cast<const double*>(var.data);
  return {data, data + var.dims[0]};
}

}  // namespace

TEST_CASE("results.mat (--format mat) holds every trace column and the metrics, read back by matio",
          "[run][mat]") {
  const TempDir dir;
  RunRequest request;
  request.scenario_file = kStateFeedback;
  request.out_dir = dir.path();
  request.mat = true;
  std::ostringstream terminal;
  REQUIRE(run_command(request, terminal) == 0);
  CHECK(terminal.str().find("results.mat") != std::string::npos);

  // The reference is trace.csv, written by the CSV writer: numbers in their shortest
  // round-trip form, so each must equal the MAT file's double exactly.
  std::ifstream csv(dir.path() / "trace.csv");
  std::string line;
  std::getline(csv, line);
  const std::vector<std::string> header = split_csv(line);
  std::vector<std::vector<double>> columns(header.size());
  while (std::getline(csv, line)) {
    const auto fields = split_csv(line);
    REQUIRE(fields.size() == header.size());
    for (std::size_t i = 0; i < fields.size(); ++i) columns[i].push_back(std::stod(fields[i]));
  }
  REQUIRE(columns[0].size() > 100);

  const std::unique_ptr<mat_t, MatFileCloser> mat(
      Mat_Open((dir.path() / "results.mat").c_str(), MAT_ACC_RDONLY));
  REQUIRE(mat);
  CHECK(Mat_GetVersion(mat.get()) == MAT_FT_MAT5);
  // Names as MATLAB can hold them: "converter.u" is converter_u.
  const std::vector<std::string> expected_names = {"t", "r", "y", "y_meas", "u"};
  for (std::size_t i = 0; i < header.size(); ++i) {
    std::string name = i < expected_names.size() ? expected_names[i] : header[i];
    CHECK((i < expected_names.size() || name.find('.') != std::string::npos));
    std::replace(name.begin(), name.end(), '.', '_');
    const MatVar var(Mat_VarRead(mat.get(), name.c_str()));
    INFO("variable " << name);
    REQUIRE(var);
    CHECK(doubles_of(*var) == columns[i]);
  }

  const nlohmann::json metrics = read_json(dir.path() / "summary.json").at("metrics");
  const MatVar m(Mat_VarRead(mat.get(), "metrics"));
  REQUIRE(m);
  REQUIRE(m->class_type == MAT_C_STRUCT);
  CHECK(Mat_VarGetNumberOfFields(m.get()) == metrics.size());
  for (const auto& [label, value] : metrics.items()) {
    INFO("metric " << label);
    const matvar_t* field = Mat_VarGetStructFieldByName(m.get(), label.c_str(), 0);
    REQUIRE(field);
    const double stored = *static_cast<const double*>(field->data);
    if (value.is_null()) {
      CHECK(std::isnan(stored));  // phase_lag_deg: no sinusoid in a step run
    } else {
      CHECK(stored == value.get<double>());
    }
  }
  const MatVar scenario(Mat_VarRead(mat.get(), "scenario"));
  REQUIRE(scenario);
  REQUIRE(scenario->class_type == MAT_C_CHAR);
  CHECK(std::string(static_cast<const char*>(scenario->data), scenario->dims[1]) ==
        read_json(dir.path() / "summary.json").at("scenario").get<std::string>());
}

TEST_CASE("MATLAB names: invalid characters become one '_', a leading non-letter gets x_",
          "[run][mat]") {
  CHECK(matlab_name("time_in_band(band=0.5)") == "time_in_band_band_0_5");
  CHECK(matlab_name("rotor.w") == "rotor_w");
  CHECK(matlab_name("2nd") == "x_2nd");
  CHECK(matlab_name(std::string(80, 'a')).size() == 63);
}

TEST_CASE("a spec's time window judges the run before a load step as the run without it",
          "[run][window]") {
  // The independent route: the same loop run only to 0.5 s, without the load step that
  // comes at 0.5 s. Up to 0.5 s the two runs are the same, so the windowed metrics of the
  // long run must equal the short run's whole-run metrics.
  const std::string settling = "  - {metric: settling_time_5, to: 0.5, max: 10}\n";
  const std::string peak = "  - {metric: disturbance_peak, after: 0.1, to: 0.5, max: 10}";
  const TempDir dir;
  const auto loaded = dir.write(
      "loaded.yaml",
      replace_line(
          replace_line(kTinyScenario, "  - {metric: overshoot_pct, max: 100.0}", settling + peak),
          "    tau_load: {type: constant, value: 0.0}",
          "    tau_load: {type: step, value: 5.0, time: 0.5}"));
  const auto alone = dir.write(
      "alone.yaml", replace_line(replace_line(kTinyScenario, "duration: 1.0", "duration: 0.5"),
                                 "  - {metric: overshoot_pct, max: 100.0}",
                                 "  - {metric: disturbance_peak, after: 0.1, max: 10}"));
  std::ostringstream terminal;
  run_command({loaded, dir.path() / "loaded", {}}, terminal);
  run_command({alone, dir.path() / "alone", {}}, terminal);
  const nlohmann::json windowed = read_json(dir.path() / "loaded" / "summary.json").at("metrics");
  const nlohmann::json whole = read_json(dir.path() / "alone" / "summary.json").at("metrics");
  // A window that ends before the run measures the step against its last logged y; the
  // short run's own summary measures it against the loop's steady state (where it has not
  // settled yet at 0.5 s), so its trace is judged the window's way here.
  ScenarioRun short_run(load_scenario(alone));
  MemoryLog log;
  short_run.run({&log});
  CHECK(whole.at("settling_time_5").is_null());
  CHECK(windowed.at("settling_time_5(to=0.5)").get<double>() ==
        Approx(compute_step_metrics(log.t_s, log.r, log.y, log.u).settling_time_5).epsilon(1e-9));
  CHECK(windowed.at("disturbance_peak(after=0.1,to=0.5)").get<double>() ==
        Approx(whole.at("disturbance_peak(after=0.1)").get<double>()).epsilon(1e-9));
  // Over the whole loaded run the loop has not settled after the load step.
  CHECK(windowed.at("settling_time_5").is_null());
}

TEST_CASE("a window may not extend past the run or be empty", "[run][window]") {
  const TempDir dir;
  for (const auto& [spec, message] :
       {std::pair{"  - {metric: overshoot_pct, to: 2.0, max: 100.0}", "must not exceed"},
        std::pair{"  - {metric: overshoot_pct, from: 0.5, to: 0.5, max: 100.0}", "above from"},
        std::pair{"  - {metric: phase_margin_min, from: 0.5, min: 30}", "a time window"}}) {
    const auto file =
        dir.write("window.yaml",
                  replace_line(kTinyScenario, "  - {metric: overshoot_pct, max: 100.0}", spec));
    INFO(spec);
    CHECK_THROWS_WITH(run(file, dir.path() / "out"), Catch::Contains(message));
  }
}

TEST_CASE("step metrics are undefined for a set-point that is not a step", "[run]") {
  // A sinusoid has no step to rise to; the tracking metrics judge it instead.
  const TempDir dir;
  std::ostringstream terminal;
  run_command({COSIM_SOURCE_DIR "/scenarios/antenna/sine_tracking.yaml", dir.path(), {}}, terminal);
  const nlohmann::json metrics = read_json(dir.path() / "summary.json").at("metrics");
  for (const char* name :
       {"rise_time", "settling_time_5", "settling_time_2", "overshoot_pct", "peak", "peak_time"}) {
    INFO(name);
    CHECK(metrics.at(name).is_null());
  }
  CHECK(metrics.at("phase_lag_deg").is_number());
  CHECK(metrics.at("iae").is_number());
}
