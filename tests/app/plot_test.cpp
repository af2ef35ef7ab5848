// Figures: each is rendered by gnuplot for a seed scenario, has the documented size, is
// not blank, and draws the rows the run produced. gnuplot must be installed (setup.sh
// installs gnuplot-nox): without it these tests fail, they do not skip.
#include "app/plot_command.hpp"

#include <catch2/catch.hpp>
#include <cstdlib>
#include <sstream>

#include "app/commands.hpp"
#include "app/compare_command.hpp"
#include "app/plot_scripts.hpp"
#include "cosim/core/error.hpp"
#include "tests/app/figure_checks.hpp"
#include "tests/temp_dir.hpp"

using namespace cosim;
using namespace cosim::test;

namespace {

const std::string kStateFeedback = COSIM_SOURCE_DIR "/scenarios/antenna/state_feedback.yaml";
const std::string kLead = COSIM_SOURCE_DIR "/scenarios/antenna/lead_discretization.yaml";
// 5 s logged every 1 ms, both ends included; the 0.1 s ticks fall on log points.
constexpr std::size_t kTraceRows = 5001;

}  // namespace

TEST_CASE("run --plot draws the response of the state-feedback scenario", "[plot]") {
  const TempDir dir;
  RunRequest request{kStateFeedback, dir.path(), {}};
  request.plot = true;
  std::ostringstream terminal;
  REQUIRE(run_command(request, terminal) == 0);
  CHECK(data_rows(dir.path() / "trace.csv") == kTraceRows);
  CHECK(std::filesystem::exists(dir.path() / "response.gp"));
  check_png(dir.path() / "response.png", kResponseFigure);
  // r, y, y_meas, u, the 5% band, the settling time and a verdict per spec (3).
  CHECK(svg_plot_elements(dir.path() / "response.svg") == 9);
  CHECK(read_text(dir.path() / "response.svg").find("PASS  settling_time_5 &lt;= 1.1") !=
        std::string::npos);
}

TEST_CASE("compare --plot overlays the lead discretizations and bars their metrics", "[plot]") {
  const TempDir dir;
  RunRequest request{kLead, dir.path(), {}};
  request.plot = true;
  std::ostringstream terminal;
  REQUIRE(compare_command(request, terminal) == 0);
  CHECK(data_rows(dir.path() / "compare.csv") == 4);
  for (const char* variant : {"01_method_forward_euler", "02_method_backward_euler",
                              "03_method_tustin", "04_analog_baseline"}) {
    INFO(variant);
    CHECK(data_rows(dir.path() / "variants" / variant / "trace.csv") == kTraceRows);
  }
  check_png(dir.path() / "compare.png", kCompareFigure);
  check_png(dir.path() / "compare_metrics.png", kCompareMetricsFigure);
  // The set-point and the four variants; forward Euler is the unstable one.
  const std::string svg = read_text(dir.path() / "compare.svg");
  CHECK(svg_plot_elements(dir.path() / "compare.svg") == 5);
  CHECK(svg.find("method=forward_euler (unstable)") != std::string::npos);
  CHECK(svg.find("method=tustin (unstable)") == std::string::npos);
  // Two panels of bars, value labels and "unstable" marks.
  CHECK(svg_plot_elements(dir.path() / "compare_metrics.svg") == 6);
}

TEST_CASE("cosim plot DIR re-renders a folder already written", "[plot]") {
  const TempDir dir;
  std::ostringstream terminal;
  REQUIRE(run_command({kStateFeedback, dir.path(), {}}, terminal) == 0);
  CHECK_FALSE(std::filesystem::exists(dir.path() / "response.png"));
  CHECK(plot_command(dir.path(), terminal) == 0);
  check_png(dir.path() / "response.png", kResponseFigure);
  CHECK_FALSE(std::filesystem::exists(dir.path() / "compare.png"));
}

TEST_CASE("cosim plot DIR: a folder without results, gnuplot missing", "[plot]") {
  const TempDir dir;
  std::ostringstream terminal;
  CHECK_THROWS_AS(plot_command(dir.path(), terminal), InputError);

  REQUIRE(run_command({kStateFeedback, dir.path(), {}}, terminal) == 0);
  const std::string path = std::getenv("PATH");
  setenv("PATH", dir.path().c_str(), 1);  // a folder without gnuplot
  std::string message;
  try {
    plot_command(dir.path(), terminal);
  } catch (const InputError& e) {
    message = e.what();
  }
  setenv("PATH", path.c_str(), 1);
  CHECK(message.find("gnuplot: not found on PATH") != std::string::npos);
}
