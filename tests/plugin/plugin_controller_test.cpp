// A controller plugin runs in the loop like the built-in type it mirrors.
#include <catch2/catch.hpp>
#include <filesystem>
#include <future>
#include <vector>

#include "cosim/assembly/scenario.hpp"
#include "cosim/assembly/scenario_run.hpp"
#include "tests/plugin/plugin_scenario.hpp"
#include "tests/temp_dir.hpp"

using namespace cosim;
using namespace cosim::test;

namespace {

MemoryLog run_trace(const TempDir& dir, const std::string& name, const std::string& text) {
  ScenarioRun run(load_scenario(dir.write(name, text)));
  MemoryLog trace;
  run.run({&trace});
  return trace;
}

}  // namespace

TEST_CASE("a PI plugin gives the trace of the same PI as a transfer_function", "[plugin]") {
  const TempDir dir;
  const MemoryLog builtin =
      run_trace(dir, "builtin.yaml", speed_loop(builtin_converter(), builtin_pi()));
  SECTION("reading the measured output") {
    require_same_trace(
        run_trace(dir, "plugin.yaml", speed_loop(builtin_converter(), plugin_pi(test_plugin()))),
        builtin);
  }
  SECTION("sampling the plant state it lists in states (no sensor: the same values)") {
    const std::string controller =
        plugin_pi(test_plugin(), "pi_controller", "  states: [rotor.w]\n");
    require_same_trace(run_trace(dir, "plugin.yaml", speed_loop(builtin_converter(), controller)),
                       builtin);
  }
}

TEST_CASE("a plugin with two commands drives both heaters as the built-in state feedback does",
          "[plugin]") {
  const std::string file = COSIM_SOURCE_DIR "/scenarios/generic/two_zone_state_feedback.yaml";
  const auto trace_of = [](const Scenario& s) {
    ScenarioRun run(s);
    MemoryLog trace;
    run.run({&trace});
    return trace;
  };
  const std::string plugin = "controller={type: plugin, period: 0.5, library: " + test_plugin() +
                             ", symbol: state_feedback_rows, commands: [q1, q2], states: "
                             "[rooms.T1, rooms.T2], K: [[3.5, 0.5], [0.5, 8.5]], kr: [5.0, 10.0]}";
  const Scenario with_plugin = load_scenario(file, {plugin});
  require_same_trace(trace_of(with_plugin), trace_of(load_scenario(file)));
  // The plugin got its own keys only; the commands and states are cosim's.
  const ScenarioRun run(with_plugin);
  CHECK(run.controller_description()["parameters"] ==
        nlohmann::json{{"K", {{3.5, 0.5}, {0.5, 8.5}}}, {"kr", {5.0, 10.0}}});
  CHECK(run.controller_description()["commands"] == nlohmann::json{"q1", "q2"});
  // In a controllers: list the host's keys (name, reference, feedback, hold, command) stay
  // the host's: the plugin, which refuses keys it does not know, gets Kp and Ki alone.
  const ScenarioRun listed(load_scenario(
      COSIM_SOURCE_DIR "/scenarios/generic/two_zone_temperature.yaml",
      {"controllers.1={name: heater1, type: plugin, period: 0.5, library: " + test_plugin() +
       ", symbol: pi_controller, reference: setpoint, feedback: rooms.T1, hold: zoh, command: q1, "
       "Kp: 3.0, Ki: 0.45}"}));
  CHECK(listed.controller_description()["loops"][1]["parameters"] ==
        nlohmann::json{{"Kp", 3.0}, {"Ki", 0.45}});
  // A plugin of one command given two plant inputs is refused at its commands.
  CHECK_THROWS_WITH(
      ScenarioRun(
          load_scenario(file, {"controller={type: plugin, period: 0.5, library: " + test_plugin() +
                               ", symbol: pi_controller, commands: [q1, q2], "
                               "Kp: 1.0, Ki: 1.0}"})),
      Catch::Contains("controller.commands") &&
          Catch::Contains("a 'plugin' controller gives 1 command, for 2 plant inputs"));
}

TEST_CASE("a plugin's library path is read from the scenario's folder", "[plugin]") {
  const TempDir dir;
  const std::string relative = std::filesystem::relative(test_plugin(), dir.path()).string();
  REQUIRE(relative.front() != '/');
  const Scenario s = load_scenario(
      dir.write("relative.yaml", speed_loop(builtin_converter(), plugin_pi(relative))));
  const ScenarioRun run(s);
  const nlohmann::json& described = run.controller_description();
  CHECK(described["type"] == "plugin");
  CHECK(described["library"] == std::filesystem::canonical(test_plugin()).string());
  CHECK(described["symbol"] == "pi_controller");
  // The plugin got its own keys, not the ones cosim reads.
  CHECK(described["parameters"] == nlohmann::json{{"Kp", 2.0}, {"Ki", 1.0}});
  CHECK(described["period"] == 0.1);
}

TEST_CASE("plugin scenarios build and run on several threads at once", "[plugin]") {
  // As `cosim compare` runs its variants: each thread loads the library (once for all of
  // them) and creates its own instances.
  const TempDir dir;
  const Scenario s = load_scenario(dir.write(
      "plugin.yaml", speed_loop(plugin_converter(test_plugin()), plugin_pi(test_plugin()))));
  std::vector<std::future<MemoryLog>> runs;
  for (int i = 0; i < 4; ++i) {
    runs.push_back(std::async(std::launch::async, [&s] {
      ScenarioRun run(s);
      MemoryLog trace;
      run.run({&trace});
      return trace;
    }));
  }
  const MemoryLog first = runs[0].get();
  for (std::size_t i = 1; i < runs.size(); ++i) require_same_trace(runs[i].get(), first);
}
