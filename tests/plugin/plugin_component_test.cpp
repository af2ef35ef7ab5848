// A component plugin runs in the plant like the built-in type it mirrors.
#include <catch2/catch.hpp>
#include <filesystem>

#include "cosim/assembly/plugin_component.hpp"
#include "cosim/assembly/scenario.hpp"
#include "cosim/assembly/scenario_run.hpp"
#include "cosim/core/error.hpp"
#include "tests/plugin/plugin_scenario.hpp"
#include "tests/temp_dir.hpp"

using namespace cosim;
using namespace cosim::test;

TEST_CASE("a lag plugin gives the trace of the built-in converter", "[plugin]") {
  const TempDir dir;
  ScenarioRun builtin(
      load_scenario(dir.write("builtin.yaml", speed_loop(builtin_converter(), builtin_pi()))));
  MemoryLog builtin_trace, plugin_trace;
  builtin.run({&builtin_trace});
  ScenarioRun plugin(load_scenario(
      dir.write("plugin.yaml", speed_loop(plugin_converter(test_plugin()), builtin_pi()))));
  plugin.run({&plugin_trace});
  require_same_trace(plugin_trace, builtin_trace);
  // Its linear model is the plugin's, exact: the loop analysis sees the same plant.
  CHECK(plugin.linear_loop().plant.A == builtin.linear_loop().plant.A);
  CHECK(plugin.plant().linearization_notes().empty());
  CHECK(plugin.plant().components()[0]->parameters() ==
        nlohmann::json{{"tau", 0.2},
                       {"library", std::filesystem::canonical(test_plugin()).string()},
                       {"symbol", "lag"}});
}

TEST_CASE("a component plugin without a linear model is differentiated numerically", "[plugin]") {
  const TempDir dir;
  const ScenarioRun builtin(
      load_scenario(dir.write("builtin.yaml", speed_loop(builtin_converter(), builtin_pi()))));
  const ScenarioRun plugin(load_scenario(
      dir.write("plugin.yaml",
                speed_loop(plugin_converter(test_plugin(), "lag_without_model"), builtin_pi()))));
  const LinearBlock expected = builtin.plant().linear_model();
  const LinearBlock numeric = plugin.plant().linear_model();
  // The lag is linear: central differences are exact up to rounding (eps / h).
  CHECK(numeric.A.isApprox(expected.A, 1e-8));
  CHECK(numeric.B.isApprox(expected.B, 1e-8));
  CHECK(numeric.C.isApprox(expected.C, 1e-8));
  CHECK(numeric.D.isZero(1e-8));
  REQUIRE(plugin.plant().linearization_notes().size() == 1);
  CHECK_THAT(plugin.plant().linearization_notes()[0],
             Catch::Contains("component 'converter': its plugin gives no linear model"));
}

TEST_CASE("a component plugin that fails in its derivatives stops the run", "[plugin]") {
  const TempDir dir;
  // On CVODE, which evaluates the derivatives throughout. The plugin inherits the lag's
  // linear model although its derivatives depend on t (a table in time), which plugin.h
  // forbids: auto would take the exact path, which evaluates them only at restarts and
  // would see the failure only at the first one after it.
  ScenarioRun run(load_scenario(
      dir.write("failing.yaml",
                speed_loop(plugin_converter(test_plugin(), "failing_lag"), builtin_pi())),
      {"solver.method=cvode"}));
  // The run's error says which component failed and why.
  MemoryLog trace;
  CHECK_THROWS_WITH(run.run({&trace}),
                    Catch::Contains("(component 'converter': the lag's lookup table "
                                    "ends at 0.5 s)"));
  // The trace stops before the failure: NaN never reaches it.
  REQUIRE(!trace.t_s.empty());
  CHECK(trace.t_s.back() <= 0.5);
}
