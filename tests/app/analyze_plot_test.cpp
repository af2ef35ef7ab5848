// `cosim analyze --plot`: the pole-zero map, the Bode diagram and the root locus are
// rendered for seed scenarios with the documented size, are not blank, draw their data
// rows, and mark the seed's poles. gnuplot must be installed (setup.sh installs it).
#include <algorithm>
#include <catch2/catch.hpp>
#include <complex>
#include <fstream>
#include <sstream>

#include "app/analyze_command.hpp"
#include "app/analyze_figures.hpp"
#include "app/analyze_scripts.hpp"
#include "app/gnuplot_script.hpp"
#include "app/plot_command.hpp"
#include "app/plot_data.hpp"
#include "tests/app/figure_checks.hpp"
#include "tests/temp_dir.hpp"

using namespace cosim;
using namespace cosim::test;

namespace {

const std::string kPolePlacement = COSIM_SOURCE_DIR "/scenarios/antenna/pole_placement.yaml";
const std::string kAnalog = COSIM_SOURCE_DIR "/scenarios/dc_motor/analog_baseline.yaml";
// The seed's design: discrete closed-loop poles 0.35, 0.45, 0.65 at T = 0.1 s.
const std::vector<double> kSeedPoles{0.35, 0.45, 0.65};

std::string analyze_with_plot(const std::string& scenario, const std::filesystem::path& dir) {
  AnalyzeRequest request{scenario, {}, false, false, dir};
  request.plot = true;
  std::ostringstream terminal;
  REQUIRE(analyze_command(request, terminal) == 0);
  return terminal.str();
}

// The rows of pole_zero.csv of one kind, as the real parts, sorted (the seed's poles are
// real).
std::vector<double> real_parts(const std::filesystem::path& csv, const std::string& kind,
                               double* largest_imag) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<double> re;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string k, r, i;
    std::getline(fields, k, ',');
    std::getline(fields, r, ',');
    std::getline(fields, i, ',');
    if (k != kind) continue;
    re.push_back(std::stod(r));
    *largest_imag = std::max(*largest_imag, std::abs(std::stod(i)));
  }
  std::sort(re.begin(), re.end());
  return re;
}

void check_seed_poles(const std::vector<double>& re, double largest_imag, double tolerance) {
  REQUIRE(re.size() == kSeedPoles.size());
  for (std::size_t i = 0; i < re.size(); ++i)
    CHECK(re[i] == Approx(kSeedPoles[i]).margin(tolerance));
  CHECK(largest_imag <= tolerance);
}

}  // namespace

TEST_CASE("analyze --plot draws the pole-placement loop's z-plane figures", "[plot][analyze]") {
  const TempDir dir;
  const std::string terminal = analyze_with_plot(kPolePlacement, dir.path());
  CHECK(terminal.find((dir.path() / "pole_zero").string() + ".png/.svg") != std::string::npos);
  CHECK(terminal.find("analyze.gp") != std::string::npos);
  for (const char* file :
       {"analysis.json", "pole_zero.csv", "root_locus.csv", "bode.csv", "analyze.gp"}) {
    CHECK(std::filesystem::exists(dir.path() / file));
  }
  // Three plant poles and two zeros of L = K (zI - Ad)^-1 Bd, three closed-loop poles and
  // the three requested ones.
  CHECK(data_rows(dir.path() / "pole_zero.csv") == 11);
  double imag = 0.0;
  check_seed_poles(real_parts(dir.path() / "pole_zero.csv", "requested_pole", &imag), imag, 0.0);
  imag = 0.0;
  check_seed_poles(real_parts(dir.path() / "pole_zero.csv", "closed_loop_pole", &imag), imag, 1e-9);
  // Three closed-loop poles per gain factor.
  CHECK(data_rows(dir.path() / "root_locus.csv") == 3 * root_locus_gains().size());
  // The design point k = 1 of the locus (roots of den + num of L) is the seed's design.
  const NumberTable locus = read_number_table(dir.path() / "root_locus.csv");
  std::vector<double> design;
  double design_imag = 0.0;
  for (std::size_t i = 0; i < locus.column("k").size(); ++i) {
    if (locus.column("k")[i] != 1.0) continue;
    design.push_back(locus.column("re")[i]);
    design_imag = std::max(design_imag, std::abs(locus.column("im")[i]));
  }
  std::sort(design.begin(), design.end());
  check_seed_poles(design, design_imag, 1e-9);

  check_png(dir.path() / "pole_zero.png", kPoleZeroFigure);
  check_png(dir.path() / "bode.png", kBodeFigure);
  check_png(dir.path() / "root_locus.png", kRootLocusFigure);
  // Each panel: open-loop poles, zeros, closed-loop poles, requested poles, the unit
  // circle, and the grid: 9 damping curves and their mirror images, the natural
  // frequencies (10 over the whole plane, 4 zoomed) and their mirror images, two legend
  // entries for the grid.
  CHECK(svg_plot_elements(dir.path() / "pole_zero.svg") == (5 + 18 + 20 + 2) + (5 + 18 + 8 + 2));
  const std::string pole_zero = read_text(dir.path() / "pole_zero.svg");
  CHECK(pole_zero.find("z-plane (T = 0.1 s)") != std::string::npos);
  CHECK(pole_zero.find("near z = 1 (zoomed)") != std::string::npos);
  CHECK(pole_zero.find("damping zeta = 0.1 .. 0.9 (grid)") != std::string::npos);
  // |L|, 0 dB, the gain crossover, the gain margin, the Nyquist line; the phase, its
  // -180 deg line and the phase margin.
  CHECK(svg_plot_elements(dir.path() / "bode.svg") == 8);
  const std::string bode = read_text(dir.path() / "bode.svg");
  CHECK(bode.find("phase margin") != std::string::npos);
  // pi / T at T = 0.1 s, to four digits; the margin as analyze reports it.
  CHECK(bode.find("Nyquist frequency pi/T = 31.42 rad/s") != std::string::npos);
  const nlohmann::json analysis = read_json_file(dir.path() / "analysis.json");
  const double gm_db = analysis.at("loop_gain").at("gain_margin_db").get<double>();
  CHECK(bode.find("gain margin " + brief_number(gm_db) + " dB") != std::string::npos);
  // The locus, the design point, open-loop poles and zeros, the unit circle.
  CHECK(svg_plot_elements(dir.path() / "root_locus.svg") == 5);
}

TEST_CASE("analyze --plot on a cascade draws each loop's figures, the outermost closed the whole",
          "[plot][analyze][cascade]") {
  // Each loop of cascade.yaml broken at its command has its own pole_zero_NAME, bode_NAME
  // and root_locus_NAME. The position loop (the outermost) closed alone is the whole
  // cascade: the roots of 1 + L = 0 of its minimal L(z) are the lifted loop's poles over
  // the common period (the monodromy matrix's eigenvalues, multirate_poles.hpp).
  const TempDir dir;
  const std::string terminal =
      analyze_with_plot(COSIM_SOURCE_DIR "/scenarios/dc_motor/cascade.yaml", dir.path());
  const nlohmann::json analysis = read_json_file(dir.path() / "analysis.json");
  REQUIRE(analysis.at("loop_gains").size() == 3);
  for (const std::string name : {"position", "speed", "current"}) {
    INFO(name);
    CHECK(terminal.find((dir.path() / ("bode_" + name)).string() + ".png/.svg") !=
          std::string::npos);
    check_png(dir.path() / ("pole_zero_" + name + ".png"), kPoleZeroFigure);
    check_png(dir.path() / ("bode_" + name + ".png"), kBodeFigure);
    check_png(dir.path() / ("root_locus_" + name + ".png"), kRootLocusFigure);
    CHECK(read_text(dir.path() / ("bode_" + name + ".svg"))
              .find("dc_motor_cascade, loop " + name + ": loop gain") != std::string::npos);
  }
  CHECK(!std::filesystem::exists(dir.path() / "bode.png"));
  const nlohmann::json& lifted = analysis.at("closed_loop");
  std::vector<std::complex<double>> whole;
  for (std::size_t i = 0; i < lifted.at("re").size(); ++i)
    whole.emplace_back(lifted["re"][i].get<double>(), lifted["im"][i].get<double>());
  const NumberTable rows = read_number_table(dir.path() / "root_locus_position.csv");
  std::vector<std::complex<double>> alone;
  for (std::size_t i = 0; i < rows.column("k").size(); ++i) {
    if (rows.column("k")[i] == 1.0) alone.emplace_back(rows.column("re")[i], rows.column("im")[i]);
  }
  REQUIRE(alone.size() == whole.size());
  for (const std::complex<double>& p : whole) {
    INFO(p);
    CHECK(std::any_of(alone.begin(), alone.end(),
                      [&](std::complex<double> q) { return std::abs(p - q) < 1e-9; }));
  }
  // `cosim plot DIR` redraws them from the files alone.
  std::filesystem::remove(dir.path() / "bode_speed.png");
  std::ostringstream again;
  CHECK(plot_command(dir.path(), again) == 0);
  check_png(dir.path() / "bode_speed.png", kBodeFigure);
}

TEST_CASE("the Bode figure shades the forbidden side of bode.csv's spec bounds",
          "[plot][analyze]") {
  const TempDir dir;
  analyze_with_plot(kPolePlacement, dir.path());
  // bode.csv as it is with loop_gain_min / loop_gain_max specs: the bound in dB where a
  // spec covers the frequency, nan elsewhere. Here 30 dB below 0.1 rad/s, -20 dB above
  // 10 rad/s.
  const NumberTable bode = read_number_table(dir.path() / "bode.csv");
  std::ostringstream csv;
  csv << std::setprecision(12)
      << "frequency_rad_s,magnitude_db,phase_deg,min_bound_db,max_bound_db\n";
  const auto& w = bode.column("frequency_rad_s");
  for (std::size_t i = 0; i < w.size(); ++i) {
    csv << w[i] << "," << bode.column("magnitude_db")[i] << "," << bode.column("phase_deg")[i]
        << "," << (w[i] <= 0.1 ? "30" : "nan") << "," << (w[i] >= 10.0 ? "-20" : "nan") << "\n";
  }
  std::ofstream(dir.path() / "bode.csv") << csv.str();
  std::ostringstream terminal;
  REQUIRE(plot_command(dir.path(), terminal) == 0);
  check_png(dir.path() / "bode.png", kBodeFigure);
  // The two shaded regions and the two bound lines join the eight elements.
  CHECK(svg_plot_elements(dir.path() / "bode.svg") == 12);
  const std::string svg = read_text(dir.path() / "bode.svg");
  CHECK(svg.find("forbidden: below loop_gain_min") != std::string::npos);
  CHECK(svg.find("forbidden: above loop_gain_max") != std::string::npos);
}

TEST_CASE("analyze --plot draws an analog loop in the s-plane", "[plot][analyze]") {
  const TempDir dir;
  analyze_with_plot(kAnalog, dir.path());
  const std::string svg = read_text(dir.path() / "pole_zero.svg");
  CHECK(svg.find("s-plane") != std::string::npos);
  CHECK(svg.find("imaginary axis (stability boundary)") != std::string::npos);
  check_png(dir.path() / "pole_zero.png", kPoleZeroFigure);
  check_png(dir.path() / "root_locus.png", kRootLocusFigure);
  check_png(dir.path() / "bode.png", kBodeFigure);
}
