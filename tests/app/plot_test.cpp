// Figures: each is rendered by gnuplot for a seed scenario, has the documented size, is
// not blank, and draws the rows the run produced. gnuplot must be installed (setup.sh
// installs gnuplot-nox): without it these tests fail, they do not skip.
#include "app/plot_command.hpp"

#include <catch2/catch.hpp>
#include <cstdlib>
#include <set>
#include <sstream>

#include "app/commands.hpp"
#include "app/compare_command.hpp"
#include "app/plot_scripts.hpp"
#include "app/sweep_command.hpp"
#include "cosim/core/error.hpp"
#include "tests/app/figure_checks.hpp"
#include "tests/temp_dir.hpp"

using namespace cosim;
using namespace cosim::test;

namespace {

const std::string kStateFeedback = COSIM_SOURCE_DIR "/scenarios/antenna/state_feedback.yaml";
const std::string kLead = COSIM_SOURCE_DIR "/scenarios/antenna/lead_discretization.yaml";
const std::string kSine = COSIM_SOURCE_DIR "/scenarios/antenna/sine_tracking.yaml";
const std::string kOpenLoop = COSIM_SOURCE_DIR "/scenarios/antenna/open_loop_step.yaml";
const std::string kRamp = COSIM_SOURCE_DIR "/scenarios/discrete/ramp_response.yaml";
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
  // Output panel: r, y_meas, y, the 5% band, the settling time and a verdict per spec (3);
  // command panel: u.
  CHECK(svg_plot_elements(dir.path() / "response.svg") == 9);
  const std::string svg = read_text(dir.path() / "response.svg");
  CHECK(svg.find("PASS  settling_time_5 &lt;= 1.1") != std::string::npos);
  CHECK(svg.find("3/3 specs pass") != std::string::npos);
  CHECK(svg.find("5% band around y_final") != std::string::npos);
  // The antenna's output is the rotor angle [rad], its command the converter voltage [V]
  // (docs/scenario-format.md).
  CHECK(svg.find("output y = rotor.theta [rad]") != std::string::npos);
  CHECK(svg.find("command u = v [V]") != std::string::npos);
  CHECK(svg.find("time [s]") != std::string::npos);
}

TEST_CASE("the response figure draws step overlays for step set-points only", "[plot]") {
  const TempDir sine, open_loop;
  RunRequest request{kSine, sine.path(), {}};
  request.plot = true;
  std::ostringstream terminal;
  run_command(request, terminal);
  // A sinusoidal set-point has no band to settle in (whatever summary.json's
  // settling_time_5 says).
  std::string svg = read_text(sine.path() / "response.svg");
  CHECK(svg.find("5% band") == std::string::npos);
  CHECK(svg.find("settling time") == std::string::npos);

  // A step at t = 0 (a constant r in the trace) and no specs: the band, and no count of
  // specs in the title.
  request = RunRequest{kOpenLoop, open_loop.path(), {}};
  request.plot = true;
  REQUIRE(run_command(request, terminal) == 0);
  svg = read_text(open_loop.path() / "response.svg");
  CHECK(svg.find("5% band around y_final") != std::string::npos);
  CHECK(svg.find("specs pass") == std::string::npos);
  CHECK(svg.find("antenna_open_loop_step: response") != std::string::npos);
}

TEST_CASE("a discrete plant's response is drawn as stairs, its units not given", "[plot]") {
  const TempDir dir;
  RunRequest request{kRamp, dir.path(), {}};
  request.plot = true;
  std::ostringstream terminal;
  run_command(request, terminal);
  check_png(dir.path() / "response.png", kResponseFigure);
  const std::string script = read_text(dir.path() / "response.gp");
  CHECK(script.find("using \"t\":\"y\" with steps") != std::string::npos);
  CHECK(script.find("using \"t\":\"r\" with steps") != std::string::npos);
  const std::string svg = read_text(dir.path() / "response.svg");
  CHECK(svg.find("output y (unit not given)") != std::string::npos);
  // A ramp set-point: no settling band.
  CHECK(svg.find("5% band") == std::string::npos);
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
  // One group of four variants: 60 px of title and 620 px for the group.
  check_png(dir.path() / "compare.png", FigureSize{1200, 680});
  check_png(dir.path() / "compare_metrics.png", kCompareMetricsFigure);
  // The set-point and the four variants' y; their four u. Forward Euler is the unstable
  // one, named by its whole key path.
  const std::string svg = read_text(dir.path() / "compare.svg");
  CHECK(svg_plot_elements(dir.path() / "compare.svg") == 9);
  CHECK(svg.find("controller.discretize.method=forward_euler (unstable)") != std::string::npos);
  CHECK(svg.find("method=tustin (unstable)") == std::string::npos);
  CHECK(svg.find("command u = v [V]") != std::string::npos);
  // Two panels of bars, value labels and "unstable" marks; a legend entry per numbered
  // bar.
  CHECK(svg_plot_elements(dir.path() / "compare_metrics.svg") == 6 + 4);
  CHECK(read_text(dir.path() / "compare_metrics.svg")
            .find("1  controller.discretize.method=forward_euler") != std::string::npos);
}

TEST_CASE("compare --plot splits more than 8 variants into small multiples", "[plot]") {
  const TempDir dir;
  // Three methods at three periods and the analog baseline: 10 variants, two groups.
  std::string scenario = read_text(kLead);
  const std::string methods =
      "controller.discretize.method: [forward_euler, backward_euler, tustin, none]";
  REQUIRE(scenario.find(methods) != std::string::npos);
  scenario.replace(scenario.find(methods), methods.size(),
                   "controller.discretize.method: [forward_euler, backward_euler, tustin]\n"
                   "  controller.period: [0.1, 0.05, 0.02]");
  RunRequest request{dir.write("many.yaml", scenario), dir.path() / "out", {}};
  request.plot = true;
  std::ostringstream terminal;
  compare_command(request, terminal);
  const std::filesystem::path out = dir.path() / "out";
  REQUIRE(data_rows(out / "compare.csv") == 10);
  check_png(out / "compare.png", FigureSize{1200, 60 + 2 * 620});
  // Group 1: the set-point, 8 outputs, 8 commands; group 2: the set-point, 2 and 2.
  CHECK(svg_plot_elements(out / "compare.svg") == 17 + 5);
  CHECK(read_text(out / "compare.svg").find("8 variants per panel") != std::string::npos);
  // The first group's 8 outputs have 8 different colours.
  std::istringstream script(read_text(out / "compare.gp"));
  std::set<std::string> colours;
  std::size_t outputs = 0;
  for (std::string line; std::getline(script, line) && outputs < 8;) {
    if (line.find("using \"t\":\"y\"") == std::string::npos) continue;
    ++outputs;
    const auto at = line.find("lc rgb '");
    REQUIRE(at != std::string::npos);
    colours.insert(line.substr(at, 16));
  }
  CHECK(outputs == 8);
  CHECK(colours.size() == 8);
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

TEST_CASE("sweep --plot draws each spec's histogram and the runs over the sensitive keys",
          "[plot]") {
  const TempDir dir;
  SweepRequest request;
  request.run = {COSIM_SOURCE_DIR "/scenarios/dc_motor/sweep_tolerances.yaml",
                 dir.path(),
                 {"sweep.samples=3", "sweep.keep_traces=none"}};
  request.run.plot = true;
  std::ostringstream terminal;
  REQUIRE(sweep_command(request, terminal) == 0);
  CHECK(terminal.str().find("sweep_histograms.png/.svg") != std::string::npos);
  // Five specs: 60 px of title and 260 px per panel, each panel a histogram.
  check_png(dir.path() / "sweep_histograms.png", FigureSize{900, 60 + 5 * 260});
  CHECK(svg_plot_elements(dir.path() / "sweep_histograms.svg") == 5);
  const std::string histograms = read_text(dir.path() / "sweep_histograms.svg");
  CHECK(histograms.find("peak &lt;= 12: ") != std::string::npos);
  // The pass and fail points, over the two keys most correlated with the failing metric.
  check_png(dir.path() / "sweep_scatter.png", FigureSize{800, 650});
  CHECK(svg_plot_elements(dir.path() / "sweep_scatter.svg") == 2);
  CHECK(read_text(dir.path() / "sweep_scatter.svg").find("runs by their verdict on ") !=
        std::string::npos);
  // `cosim plot DIR` redraws them from the folder.
  std::ostringstream again;
  CHECK(plot_command(dir.path(), again) == 0);
  CHECK(again.str().find("sweep_scatter.png/.svg") != std::string::npos);
}
