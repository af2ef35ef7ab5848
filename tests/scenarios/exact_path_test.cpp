// The exact path on the shipped scenarios: every file for which solver.method auto takes
// it gives the trace CVODE gives with solver.method cvode, to CVODE's tolerance; a
// scenario with a sine on a plant input falls back to CVODE under auto and is refused
// under exact.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "cosim/core/error.hpp"
#include "tests/scenarios/finished_run.hpp"
#include "tests/temp_dir.hpp"

using namespace cosim;

namespace {

std::vector<std::filesystem::path> continuous_scenario_files() {
  std::vector<std::filesystem::path> files;
  for (const auto& entry :
       std::filesystem::recursive_directory_iterator(COSIM_SOURCE_DIR "/scenarios")) {
    if (!entry.is_regular_file() || entry.path().extension() != ".yaml") continue;
    if (load_scenario(entry.path()).discrete_plant) continue;  // nothing to integrate
    files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

double max_abs(const std::vector<double>& v) {
  double m = 0.0;
  for (const double x : v) m = std::max(m, std::abs(x));
  return m;
}

// The largest difference of two columns relative to the column's tolerance at its scale.
double worst_ratio(const std::vector<double>& exact, const std::vector<double>& cvode,
                   double tolerance) {
  double worst = 0.0;
  for (std::size_t i = 0; i < exact.size(); ++i) {
    worst = std::max(worst, std::abs(exact[i] - cvode[i]) / tolerance);
  }
  return worst;
}

// A lag in open loop: the set-point drives its input.
std::string lag_scenario(const std::string& method, const std::string& setpoint) {
  return "name: lag\nduration: 1.0\nlog_period: 0.01\nsolver: {method: " + method +
         "}\nplant:\n  components:\n    converter: {type: converter, tau: 0.1}\n"
         "  inputs:\n    v: converter.v\n  output: converter.u\nsetpoint: " +
         setpoint + "\n";
}

}  // namespace

TEST_CASE("every shipped scenario on the exact path gives CVODE's trace to its tolerance",
          "[scenarios][exact]") {
  for (const auto& file : continuous_scenario_files()) {
    DYNAMIC_SECTION(file.lexically_relative(COSIM_SOURCE_DIR).string()) {
      const test::FinishedRun exact = test::run_to_end(file);
      REQUIRE(exact.stats.solver.has_value());
      if (!exact.stats.solver->exact) continue;
      const test::FinishedRun cvode = test::run_to_end(file, {"solver.method=cvode"});
      CHECK_FALSE(cvode.stats.solver->exact);
      REQUIRE(exact.trace.t_s == cvode.trace.t_s);
      // CVODE keeps each step's local error within rtol |y| + atol; over a run of a
      // stable loop the global error is a multiple of it (the shipped files: up to 64,
      // in sweep_tolerances.yaml). 1000 of them at the signal's scale: far below any
      // difference a wrong input or interval would make (the signal's size).
      const IntegratorOptions& solver = exact.run->scenario().solver;
      const auto tolerance = [&](const std::vector<double>& column) {
        return 1e3 * (solver.rtol * max_abs(column) + solver.atol);
      };
      const double y_ratio = worst_ratio(exact.trace.y, cvode.trace.y, tolerance(exact.trace.y));
      const double u_ratio = worst_ratio(exact.trace.u, cvode.trace.u, tolerance(exact.trace.u));
      INFO("worst |y difference| / tolerance " << y_ratio << ", u " << u_ratio);
      CHECK(y_ratio <= 1.0);
      CHECK(u_ratio <= 1.0);
    }
  }
}

TEST_CASE("a sine set-point in open loop runs on CVODE under auto and is refused under exact",
          "[scenarios][exact]") {
  const test::TempDir dir;
  const std::string sine = "{type: sine, amplitude: 1.0, frequency_hz: 1.0}";
  // A shipped loop whose sine set-point goes only into the controller: exact.
  const test::FinishedRun tracking =
      test::run_to_end(COSIM_SOURCE_DIR "/scenarios/antenna/sine_tracking.yaml");
  CHECK(tracking.stats.solver->exact);
  const test::FinishedRun r = test::run_to_end(dir.write("auto.yaml", lag_scenario("auto", sine)));
  CHECK_FALSE(r.stats.solver->exact);
  CHECK(r.stats.solver->reason == "plant input 'v' has a signal that is not piecewise constant");
  const std::filesystem::path exact = dir.write("exact.yaml", lag_scenario("exact", sine));
  // At the line of solver.method (line 4 of lag_scenario).
  CHECK_THROWS_WITH(ScenarioRun(load_scenario(exact)),
                    exact.string() +
                        ":4: solver.method: exact does not apply: plant input 'v' has a signal "
                        "that is not piecewise constant");
  const std::string step = "{type: step, value: 0.5, time: 0.3}";
  CHECK(test::run_to_end(dir.write("step.yaml", lag_scenario("exact", step))).stats.solver->exact);
}
