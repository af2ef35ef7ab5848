// What goes wrong with a plugin is one clear error naming the scenario file, the line, the
// key and the plugin: a missing library or symbol, another ABI version, a plugin that fails
// while it is created or while it runs, counts the scenario's wiring does not give.
#include <catch2/catch.hpp>
#include <filesystem>

#include "cosim/assembly/scenario.hpp"
#include "cosim/assembly/scenario_run.hpp"
#include "cosim/core/error.hpp"
#include "tests/app/scenario_text.hpp"
#include "tests/plugin/plugin_scenario.hpp"
#include "tests/temp_dir.hpp"

using namespace cosim;
using namespace cosim::test;

namespace {

// The scenario file `text` as written to `dir`, and where its line containing `fragment` is.
struct Written {
  std::string text;
  std::string file;
  std::string at(const std::string& fragment) const {
    return file + ":" + std::to_string(line_of(text, fragment)) + ": ";
  }
};

Written write(const TempDir& dir, const std::string& text) {
  return {text, dir.write("scenario.yaml", text).string()};
}

std::string with_plugin_pi(const std::string& library, const std::string& symbol,
                           const std::string& extra = "") {
  return speed_loop(builtin_converter(), plugin_pi(library, symbol, extra));
}

const std::string kLibrary = std::filesystem::canonical(test_plugin()).string();

}  // namespace

TEST_CASE("a missing plugin library names the path tried", "[plugin]") {
  const TempDir dir;
  const Written w = write(dir, with_plugin_pi("plugins/libnope.so", "pi_controller"));
  CHECK_THROWS_WITH(ScenarioRun(load_scenario(w.file)),
                    w.at("library:") + "controller.library: no such file '" +
                        (dir.path() / "plugins/libnope.so").string() +
                        "' (a relative path is read from the scenario's folder)");
}

TEST_CASE("a missing plugin symbol names the symbol and the library", "[plugin]") {
  const TempDir dir;
  const Written w = write(dir, with_plugin_pi(test_plugin(), "no_such_entry"));
  CHECK_THROWS_WITH(ScenarioRun(load_scenario(w.file)),
                    Catch::StartsWith(w.at("symbol:") +
                                      "controller.symbol: no symbol "
                                      "'no_such_entry' in '" +
                                      kLibrary + "'"));
}

TEST_CASE("a plugin built for another ABI version is refused with both versions", "[plugin]") {
  const TempDir dir;
  const Written w = write(dir, with_plugin_pi(COSIM_TEST_FUTURE_ABI_PLUGIN, "future_controller"));
  CHECK_THROWS_WITH(
      ScenarioRun(load_scenario(w.file)),
      Catch::StartsWith(w.at("symbol:") + "controller.symbol: plugin 'future_controller' in '") &&
          Catch::EndsWith("' was built for plugin ABI version 3; this cosim speaks version 2 "
                          "(rebuild the plugin against its cosim/plugin.h)"));
}

TEST_CASE("an exception in a plugin's create is reported with its message", "[plugin]") {
  const TempDir dir;
  SECTION("a controller") {
    const Written w = write(dir, with_plugin_pi(test_plugin(), "throws_in_create"));
    CHECK_THROWS_WITH(ScenarioRun(load_scenario(w.file)),
                      w.at("type: plugin") + "controller: plugin 'throws_in_create' in '" +
                          kLibrary + "' failed to create: the gain table 'gains.csv' is missing");
  }
  SECTION("a key the plugin does not know, which only it can refuse") {
    const Written w = write(dir, with_plugin_pi(test_plugin(), "pi_controller", "  Kd: 0.5\n"));
    CHECK_THROWS_WITH(ScenarioRun(load_scenario(w.file)),
                      Catch::EndsWith("failed to create: unknown parameter 'Kd'"));
  }
  SECTION("a component") {
    const std::string converter =
        "{type: plugin, library: '" + test_plugin() + "', symbol: lag, tau: -1}";
    const Written w = write(dir, speed_loop(converter, builtin_pi()));
    CHECK_THROWS_WITH(ScenarioRun(load_scenario(w.file)),
                      w.at("symbol: lag") + "plant.components.converter: plugin 'lag' in '" +
                          kLibrary + "' failed to create: tau must be > 0");
  }
}

TEST_CASE("an exception in a plugin controller's update stops the run with its message",
          "[plugin]") {
  const TempDir dir;
  const Written w =
      write(dir, speed_loop(builtin_converter(),
                            "  type: plugin\n  period: 0.1\n  library: '" + test_plugin() +
                                "'\n  symbol: throws_in_update\n  fail_at_tick: 3\n"));
  ScenarioRun run(load_scenario(w.file));
  MemoryLog trace;
  CHECK_THROWS_MATCHES(run.run({&trace}), SimulationError,
                       Catch::Message("controller plugin 'throws_in_update' in '" + kLibrary +
                                      "': update failed: the integrator wound up past 1e6"));
  // Ticks 0, 1 and 2 ran; the run stopped at tick 3 (t = 0.3 s).
  CHECK(trace.t_s.back() == Approx(0.29));
}

TEST_CASE("plugin counts that the scenario's wiring does not match are refused", "[plugin]") {
  const TempDir dir;
  SECTION("a controller given more measurements than it reads") {
    const Written w = write(
        dir, with_plugin_pi(test_plugin(), "pi_controller", "  states: [rotor.w, converter.u]\n"));
    CHECK_THROWS_WITH(ScenarioRun(load_scenario(w.file)),
                      w.at("states:") + "controller.states: plugin 'pi_controller' in '" +
                          kLibrary + "' reads 1 measurements; the scenario gives it 2");
  }
  SECTION("a connection to a port the component plugin does not have") {
    const Written w =
        write(dir, replace_line(speed_loop(plugin_converter(test_plugin()), builtin_pi()),
                                "    - converter.u -> rotor.torque",
                                "    - converter.y -> rotor.torque"));
    CHECK_THROWS_WITH(ScenarioRun(load_scenario(w.file)),
                      Catch::Contains("'converter' has no output 'y' (outputs: u)"));
  }
}
