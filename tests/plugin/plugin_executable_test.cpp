// The real `cosim run` loads plugins: a scenario with a plugin controller and a plugin
// component writes the trace of its built-in twin, byte for byte.
#include <catch2/catch.hpp>

#include "tests/cosim_command.hpp"
#include "tests/plugin/plugin_scenario.hpp"
#include "tests/temp_dir.hpp"

using namespace cosim::test;

namespace {

// `cosim run FILE --out DIR/NAME`.
CommandOutcome run_into(const TempDir& dir, const std::filesystem::path& file,
                        const std::string& name) {
  return run_cosim(dir, "run '" + file.string() + "' --out '" + (dir.path() / name).string() + "'");
}

}  // namespace

TEST_CASE("cosim run runs a plugin scenario and writes the built-in twin's trace",
          "[plugin][exe]") {
  const TempDir dir;
  const auto plugin = dir.write(
      "plugin.yaml", speed_loop(plugin_converter(test_plugin()), plugin_pi(test_plugin())));
  const auto builtin = dir.write("builtin.yaml", speed_loop(builtin_converter(), builtin_pi()));
  const CommandOutcome o = run_into(dir, plugin, "plugin");
  INFO("cosim run said: " << o.stdout_text << o.stderr_text);
  REQUIRE(o.exit_status == 0);
  REQUIRE(run_into(dir, builtin, "builtin").exit_status == 0);
  const std::string trace = read_text(dir.path() / "plugin" / "trace.csv");
  CHECK(trace.rfind("t,r,y,y_meas,u,", 0) == 0);
  CHECK(trace == read_text(dir.path() / "builtin" / "trace.csv"));
}
