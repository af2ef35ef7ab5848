// report.html: written by `run --report` and `compare --report`, self-contained, and
// rendered by headless Chromium (Debian's chromium, installed by setup.sh): the rendered
// DOM has the title, the verdict table and one <svg> per figure, and a screenshot of the
// page is not blank. Without chromium these tests fail, they do not skip.
#include "app/report.hpp"

#include <catch2/catch.hpp>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "app/commands.hpp"
#include "app/compare_command.hpp"
#include "tests/app/figure_checks.hpp"
#include "tests/temp_dir.hpp"

using namespace cosim;
using namespace cosim::test;

namespace {

const std::string kPolePlacement = COSIM_SOURCE_DIR "/scenarios/antenna/pole_placement.yaml";
const std::string kLead = COSIM_SOURCE_DIR "/scenarios/antenna/lead_discretization.yaml";
const std::string kRamp = COSIM_SOURCE_DIR "/scenarios/discrete/ramp_response.yaml";
const char* const kChromium = "/usr/bin/chromium";
constexpr FigureSize kWindow{1200, 2400};

std::size_t occurrences(const std::string& text, const std::string& what) {
  std::size_t count = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++count;
  return count;
}

// Runs headless Chromium on the page with a fresh profile and a time limit, with what it
// needs to render a local file and nothing else (no GPU, sandbox or background network).
// Its stderr (dbus and GPU chatter) is dropped: the outputs are what is checked.
void chromium(const std::filesystem::path& page, const std::string& action,
              const std::filesystem::path& stdout_file = "/dev/null") {
  INFO("Chromium is " << kChromium << " (Debian's chromium; scripts/setup.sh installs it)");
  REQUIRE(std::filesystem::exists(kChromium));
  const TempDir profile;
  const std::string command =
      std::string("timeout 60 ") + kChromium +
      " --headless --no-sandbox --disable-gpu --disable-background-networking"
      " --disable-component-update --no-first-run --hide-scrollbars --user-data-dir='" +
      profile.path().string() + "' " + action + " 'file://" + page.string() + "' > '" +
      stdout_file.string() + "' 2>/dev/null";
  INFO(command);
  REQUIRE(std::system(command.c_str()) == 0);
}

std::string rendered_dom(const std::filesystem::path& page) {
  const TempDir out;
  chromium(page, "--dump-dom", out.path() / "dom.html");
  return read_text(out.path() / "dom.html");
}

// The page's screenshot has the window's size and holds far more than a blank page's
// screenshot of that size, rendered the same way.
void check_screenshot(const std::filesystem::path& page) {
  const TempDir out;
  const std::string window = "--window-size=" + std::to_string(kWindow.width) + "," +
                             std::to_string(kWindow.height) + " --screenshot='";
  chromium(page, window + (out.path() / "page.png").string() + "'");
  const std::filesystem::path blank = out.write("blank.html", "<!DOCTYPE html><html></html>");
  chromium(blank, window + (out.path() / "blank.png").string() + "'");
  const FigureSize size = png_size(out.path() / "page.png");
  CHECK(size.width == kWindow.width);
  CHECK(size.height == kWindow.height);
  CHECK(std::filesystem::file_size(out.path() / "page.png") >
        10 * std::filesystem::file_size(out.path() / "blank.png"));
}

// The unit cell of a metric's row in the page's metrics table ("" when there is none).
std::string metric_unit_cell(const std::string& dom, const std::string& metric) {
  const std::string row = "<tr><th>" + metric + "</th><td>";
  const auto at = dom.find(row);
  if (at == std::string::npos) return "";
  const auto unit = dom.find("</td><td>", at + row.size());
  const auto end = dom.find("</td>", unit + 9);
  return dom.substr(unit + 9, end - unit - 9);
}

// Nothing the page would fetch: no external style sheets, scripts, images or fonts.
void check_self_contained(const std::string& html) {
  CHECK(html.find("<link") == std::string::npos);
  CHECK(html.find("<script") == std::string::npos);
  CHECK(html.find("<img") == std::string::npos);
  CHECK(html.find("@import") == std::string::npos);
  CHECK(html.find("url(http") == std::string::npos);
  CHECK(html.find("href=\"http") == std::string::npos);
}

}  // namespace

TEST_CASE("html_escaped escapes the five special characters", "[report]") {
  CHECK(html_escaped("a < b && c > \"d\" 'e'") ==
        "a &lt; b &amp;&amp; c &gt; &quot;d&quot; &#39;e&#39;");
}

TEST_CASE("run --report: the pole-placement design in one page Chromium renders", "[report]") {
  const TempDir dir;
  RunRequest request{kPolePlacement, dir.path(), {}};
  request.report = true;
  std::ostringstream terminal;
  REQUIRE(run_command(request, terminal) == 0);
  CHECK(terminal.str().find("report      " + (dir.path() / "report.html").string()) !=
        std::string::npos);
  const std::string html = read_text(dir.path() / "report.html");
  check_self_contained(html);
  const std::string dom = rendered_dom(dir.path() / "report.html");
  CHECK(dom.find("<title>cosim report: antenna_pole_placement</title>") != std::string::npos);
  CHECK(dom.find("pole placement (0.35, 0.45, 0.65) at T = 0.1 s") != std::string::npos);
  // Two specs, both met.
  CHECK(dom.find("<table class=\"verdicts\">") != std::string::npos);
  CHECK(dom.find("settling_time_5 &lt;= 1.1") != std::string::npos);
  CHECK(occurrences(dom, "<td class=\"pass\">PASS</td>") == 2);
  CHECK(occurrences(dom, "FAIL") == 0);
  // The design as a table: the seed's gains K = [171.6021, 15.1769, 0.1630] (6
  // significant digits) beside the states of the file's `states`; no raw JSON.
  CHECK(dom.find("<table class=\"design\">") != std::string::npos);
  CHECK(dom.find("171.602 (rotor.theta), 15.1769 (rotor.w), 0.163") != std::string::npos);
  CHECK(dom.find("{&quot;") == std::string::npos);
  CHECK(dom.find("&quot;re&quot;") == std::string::npos);
  // Metrics with units (docs/metrics.md; the antenna's y is an angle in rad, u a voltage).
  CHECK(metric_unit_cell(dom, "settling_time_5") == "s");
  CHECK(metric_unit_cell(dom, "overshoot_pct") == "%");
  CHECK(metric_unit_cell(dom, "peak") == "rad");
  CHECK(metric_unit_cell(dom, "iae") == "rad s");
  CHECK(metric_unit_cell(dom, "max_abs_u") == "V");
  // The plant model: the file's components with units, and P(s) from analysis.json.
  CHECK(dom.find("J = 20 kg m^2, b = 240 N m s/rad") != std::string::npos);
  CHECK(dom.find("P(s) from v to rotor.theta") != std::string::npos);
  // The response and the three analyze figures.
  CHECK(occurrences(dom, "<svg") == 4);
  for (const char* figure : {"response", "pole_zero", "bode", "root_locus"}) {
    CHECK(dom.find(std::string("<figure id=\"") + figure + "\">") != std::string::npos);
  }
  check_screenshot(dir.path() / "report.html");
}

TEST_CASE("compare --report: the lead discretizations side by side", "[report]") {
  const TempDir dir;
  RunRequest request{kLead, dir.path(), {}};
  request.report = true;
  std::ostringstream terminal;
  REQUIRE(compare_command(request, terminal) == 0);
  const std::string html = read_text(dir.path() / "report.html");
  check_self_contained(html);
  const std::string dom = rendered_dom(dir.path() / "report.html");
  CHECK(dom.find("<title>cosim report: antenna_lead_discretization</title>") != std::string::npos);
  CHECK(dom.find("<table class=\"verdicts\">") != std::string::npos);
  for (const char* variant :
       {"method=forward_euler", "method=backward_euler", "method=tustin", "analog baseline"}) {
    CHECK(dom.find(variant) != std::string::npos);
  }
  CHECK(occurrences(dom, "<svg") == 2);
  // Metric headings carry their units.
  CHECK(dom.find("<th>settling_time_5 [s]</th>") != std::string::npos);
  CHECK(dom.find("<th>overshoot_pct [%]</th>") != std::string::npos);
  CHECK(dom.find("{&quot;") == std::string::npos);
  check_screenshot(dir.path() / "report.html");
}

TEST_CASE("run --report of a discrete plant: the response figure alone", "[report]") {
  const TempDir dir;
  RunRequest request{kRamp, dir.path(), {}};
  request.report = true;
  std::ostringstream terminal;
  run_command(request, terminal);
  const std::string html = read_text(dir.path() / "report.html");
  CHECK(html.find("<title>cosim report: ") != std::string::npos);
  CHECK(occurrences(html, "<svg") == 1);
  CHECK_FALSE(std::filesystem::exists(dir.path() / "pole_zero.svg"));
  // No specs: no verdict table. The plant is the file's 4 y(k+2) - 3 y(k) = u(k).
  CHECK(html.find("<table class=\"verdicts\">") == std::string::npos);
  CHECK(html.find("P(z)") != std::string::npos);
}

TEST_CASE("run --report of a cascade: each loop's figures, named and captioned by its loop",
          "[report][cascade]") {
  const TempDir dir;
  RunRequest request{COSIM_SOURCE_DIR "/scenarios/dc_motor/cascade.yaml", dir.path(), {}};
  request.report = true;
  std::ostringstream terminal;
  run_command(request, terminal);
  const std::string html = read_text(dir.path() / "report.html");
  // The response and three figures for each of the three loops.
  CHECK(occurrences(html, "<svg") == 1 + 3 * 3);
  for (const std::string loop : {"position", "speed", "current"}) {
    INFO(loop);
    CHECK(html.find("<figure id=\"bode_" + loop + "\">") != std::string::npos);
    CHECK(html.find("<figcaption>Bode diagram of the gain of loop " + loop) != std::string::npos);
  }
  check_self_contained(html);
}

TEST_CASE("report.html escapes the scenario's strings", "[report]") {
  const TempDir dir;
  std::string scenario = read_text(kPolePlacement);
  const std::string description =
      "description: antenna elevation, state feedback by pole placement (0.35, 0.45, 0.65) at T "
      "= 0.1 s";
  REQUIRE(scenario.find(description) != std::string::npos);
  scenario.replace(scenario.find(description), description.size(),
                   "description: \"<script>alert('x')</script> & <b>bold</b>\"");
  const std::filesystem::path file = dir.write("escaped.yaml", scenario);
  RunRequest request{file, dir.path() / "out", {}};
  request.report = true;
  std::ostringstream terminal;
  REQUIRE(run_command(request, terminal) == 0);
  const std::string html = read_text(dir.path() / "out" / "report.html");
  CHECK(
      html.find("&lt;script&gt;alert(&#39;x&#39;)&lt;/script&gt; &amp; &lt;b&gt;bold&lt;/b&gt;") !=
      std::string::npos);
  CHECK(html.find("<script>") == std::string::npos);
}
