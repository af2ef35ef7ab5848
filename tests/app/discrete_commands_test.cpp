// The commands on a discrete plant (scenarios/discrete): what `cosim analyze` prints, what
// `cosim run` says, what is refused and how. Their numbers are checked against seed case 2
// in tests/scenarios/discrete_test.cpp.
#include <catch2/catch.hpp>
#include <filesystem>
#include <sstream>
#include <string>

#include "app/analyze_command.hpp"
#include "app/commands.hpp"
#include "tests/cosim_command.hpp"
#include "tests/temp_dir.hpp"

using namespace cosim;

namespace {

const std::string kScenarios = COSIM_SOURCE_DIR "/scenarios/discrete/";

}  // namespace

TEST_CASE("analyze prints the discrete report as text", "[discrete][analyze]") {
  AnalyzeRequest request;
  request.scenario_file = kScenarios + "ramp_response.yaml";
  std::ostringstream out;
  REQUIRE(analyze_command(request, out) == 0);
  // The seed's equation 4 y(k+2) - 3 y(k) = u(k), normalized; its residues and formula.
  CHECK_THAT(out.str(), Catch::Contains("  forward      y(k+2) - 0.75 y(k) = 0.25 u(k)\n"));
  CHECK_THAT(out.str(), Catch::Contains("  delay        y(k) - 0.75 y(k-2) = 0.25 u(k-2)\n"));
  CHECK_THAT(out.str(), Catch::Contains("  residues     pole 1 (multiplicity 2): [-8, 1]\n"));
  CHECK_THAT(out.str(),
             Catch::Contains("y(k) = 8.0415 * 0.8660^k - 0.0415 * (-0.8660)^k - 8 + 1 * k"));
  CHECK_THAT(out.str(), Catch::Contains("input        u(k) = 1 * k\n"));
}

TEST_CASE("cosim run of a discrete plant says that no integrator ran", "[discrete]") {
  const test::TempDir dir;
  std::ostringstream out;
  RunRequest request;
  request.scenario_file = kScenarios + "ramp_response.yaml";
  request.out_dir = dir.path();
  run_command(request, out);
  CHECK_THAT(out.str(),
             Catch::Contains("integrator  none: a discrete plant, run sample by sample"));
  CHECK(std::filesystem::exists(dir.path() / "trace.csv"));
}

TEST_CASE("analyze --plot and --bode of a discrete plant are refused, not silently skipped",
          "[discrete][analyze]") {
  for (const bool plot : {true, false}) {
    AnalyzeRequest request;
    request.scenario_file = kScenarios + "ramp_response.yaml";
    request.plot = plot;
    request.bode = !plot;
    std::ostringstream out;
    CHECK_THROWS_WITH(analyze_command(request, out),
                      Catch::Contains(plot ? "--plot: not available for a discrete plant"
                                           : "--bode: not available for a discrete plant"));
  }
}

TEST_CASE("deadbeat_second_order: y(k) = r(k-1) is refused, exit 2 and the reason",
          "[discrete][exe]") {
  const test::TempDir dir;
  const test::CommandOutcome o =
      test::run_cosim(dir, "run '" + kScenarios +
                               "deadbeat_second_order.yaml' --set controller.closed_loop.num.0=1 "
                               "--set controller.closed_loop.num.1=0 --out '" +
                               dir.path().string() + "/out'");
  CHECK(o.exit_status == 2);
  CHECK_THAT(o.stderr_text, Catch::Contains("deadbeat_second_order.yaml:"));
  CHECK_THAT(o.stderr_text, Catch::Contains("controller.closed_loop"));
  CHECK_THAT(o.stderr_text, Catch::Contains("future errors"));
  CHECK(!std::filesystem::exists(dir.path() / "out" / "trace.csv"));
}
