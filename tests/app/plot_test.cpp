// Figures: each is rendered by gnuplot for a seed scenario, has the documented size, is
// not blank, and draws the rows the run produced. gnuplot must be installed (setup.sh
// installs gnuplot-nox): without it these tests fail, they do not skip.
#include "app/plot_command.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>

#include "app/commands.hpp"
#include "app/compare_command.hpp"
#include "app/plot_scripts.hpp"
#include "engine/error.hpp"
#include "tests/app/temp_dir.hpp"

using namespace cosim;
using namespace cosim::test;

namespace {

const std::string kStateFeedback = COSIM_SOURCE_DIR "/scenarios/antenna/state_feedback.yaml";
const std::string kLead = COSIM_SOURCE_DIR "/scenarios/antenna/lead_discretization.yaml";
// 5 s logged every 1 ms, both ends included; the 0.1 s ticks fall on log points.
constexpr std::size_t kTraceRows = 5001;

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::size_t data_rows(const std::filesystem::path& csv) {
  const std::string text = read_text(csv);
  const auto lines = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
  return lines == 0 ? 0 : lines - 1;  // the header
}

// Width and height from the PNG's IHDR chunk, which follows the 8-byte signature: length
// and type (8 bytes), then width and height as big-endian 32-bit numbers.
FigureSize png_size(const std::filesystem::path& png) {
  const std::string bytes = read_text(png);
  REQUIRE(bytes.size() > 24);
  REQUIRE(bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0);
  REQUIRE(bytes.compare(12, 4, "IHDR") == 0);
  const auto be32 = [&](std::size_t at) {
    int v = 0;
    for (std::size_t i = 0; i < 4; ++i) v = v * 256 + static_cast<unsigned char>(bytes[at + i]);
    return v;
  };
  return {be32(16), be32(20)};
}

// An empty page of that size, rendered by the same terminal: a figure with curves,
// axes and text compresses to a much larger file.
std::uintmax_t blank_png_bytes(const std::filesystem::path& dir, FigureSize size) {
  std::ofstream(dir / "blank.gp") << "set terminal pngcairo size " << size.width << ","
                                  << size.height << "\nset output 'blank.png'\n"
                                  << "set multiplot\nunset multiplot\n";
  run_gnuplot(dir, "blank.gp");
  return std::filesystem::file_size(dir / "blank.png");
}

void check_png(const std::filesystem::path& png, FigureSize expected) {
  INFO(png.string());
  REQUIRE(std::filesystem::exists(png));
  const FigureSize size = png_size(png);
  CHECK(size.width == expected.width);
  CHECK(size.height == expected.height);
  const TempDir scratch;
  CHECK(std::filesystem::file_size(png) > 4 * blank_png_bytes(scratch.path(), expected));
}

// gnuplot's SVG has one group per plot element, legend entries included.
std::size_t svg_plot_elements(const std::filesystem::path& svg) {
  const std::string text = read_text(svg);
  std::size_t count = 0;
  for (auto at = text.find("<g id=\"gnuplot_plot_"); at != std::string::npos;
       at = text.find("<g id=\"gnuplot_plot_", at + 1)) {
    ++count;
  }
  return count;
}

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
