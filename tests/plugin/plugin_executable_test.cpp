// The real `cosim run` loads plugins: a scenario with a plugin controller and a plugin
// component writes the trace of its built-in twin, byte for byte.
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "tests/app/temp_dir.hpp"
#include "tests/plugin/plugin_scenario.hpp"

using namespace cosim::test;

namespace {

// `cosim run FILE --out OUT`: its exit status; stdout and stderr go to OUT.log.
int run_cosim(const std::filesystem::path& file, const std::filesystem::path& out) {
  const std::string command = std::string("'") + COSIM_EXE + "' run '" + file.string() +
                              "' --out '" + out.string() + "' > '" + out.string() + ".log' 2>&1";
  const int status = std::system(command.c_str());
  REQUIRE(WIFEXITED(status));
  return WEXITSTATUS(status);
}

std::string read(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

TEST_CASE("cosim run runs a plugin scenario and writes the built-in twin's trace",
          "[plugin][exe]") {
  const TempDir dir;
  const auto plugin = dir.write(
      "plugin.yaml", speed_loop(plugin_converter(test_plugin()), plugin_pi(test_plugin())));
  const auto builtin = dir.write("builtin.yaml", speed_loop(builtin_converter(), builtin_pi()));
  const int status = run_cosim(plugin, dir.path() / "plugin");
  INFO("cosim run said: " << read(dir.path() / "plugin.log"));
  REQUIRE(status == 0);
  REQUIRE(run_cosim(builtin, dir.path() / "builtin") == 0);
  const std::string trace = read(dir.path() / "plugin" / "trace.csv");
  CHECK(trace.rfind("t,r,y,y_meas,u,", 0) == 0);
  CHECK(trace == read(dir.path() / "builtin" / "trace.csv"));
}
