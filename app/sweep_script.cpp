#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "app/gnuplot_script.hpp"
#include "app/plot_data.hpp"
#include "app/plot_scripts.hpp"
#include "cosim/engine/atomic_file.hpp"

namespace cosim {

namespace {

using nlohmann::json;

constexpr int kBins = 20;

// A sweep.csv column by name, for gnuplot's `column("...")`.
std::string column(const std::string& name) { return "column(" + gnuplot_quoted(name) + ")"; }

// One histogram panel per spec: its metric over the runs where it exists, in kBins bins
// from the lowest to the highest value, and the spec's bound as a vertical line.
void write_histograms(std::ostream& gp, const json& sweep) {
  const json& specs = sweep.at("specs");
  std::ostringstream drawing;
  drawing << "  set multiplot layout " << specs.size() << ",1 title "
          << gnuplot_quoted(sweep.at("scenario").get<std::string>() + ": " +
                            std::to_string(sweep.at("runs").get<std::size_t>()) + " runs")
          << "\n  set style fill solid 0.6 border -1\n  set ylabel 'runs'\n  set format x '%.3g'\n";
  for (const json& spec : specs) {
    const std::string metric = spec.at("metric").get<std::string>();
    const json& m = sweep.at("metrics").at(metric);
    const double bound =
        spec.contains("max") ? spec.at("max").get<double>() : spec.at("min").get<double>();
    const std::string title = spec.at("spec").get<std::string>() + ": " +
                              std::to_string(spec.at("passed").get<std::size_t>()) + "/" +
                              std::to_string(spec.at("runs").get<std::size_t>()) + " pass";
    drawing << "  unset arrow\n  set xlabel " << gnuplot_quoted(metric) << "\n";
    if (m.at("defined").get<std::size_t>() == 0) {
      drawing << "  set title " << gnuplot_quoted(title + " (no run where it exists)") << "\n"
              << "  plot [0:1] NaN notitle\n";
      continue;
    }
    const double low = std::min(m.at("min").at("value").get<double>(), bound);
    const double high = std::max(m.at("max").at("value").get<double>(), bound);
    const double width = std::max(high - low, 1e-12 * std::max(1.0, std::abs(high))) / kBins;
    drawing << "  set title " << gnuplot_quoted(title) << "\n"
            << "  set arrow from " << exact_number(bound) << ", graph 0 to " << exact_number(bound)
            << ", graph 1 nohead lw 2 lc rgb '#d62728'\n"
            << "  set boxwidth " << exact_number(width) << " absolute\n"
            << "  set xrange [" << exact_number(low - width) << ":" << exact_number(high + width)
            << "]\n"
            << "  plot 'sweep.csv' using (" << exact_number(low) << " + " << exact_number(width)
            << " * (floor((" << column(metric) << " - " << exact_number(low) << ") / "
            << exact_number(width)
            << ") + 0.5)):(1.0) smooth frequency with boxes lc rgb "
               "'#1f77b4' notitle\n  set xrange [*:*]\n";
  }
  drawing << "  unset multiplot\n";
  render_as_png_and_svg(gp, "sweep_histograms",
                        FigureSize{900, 60 + 260 * static_cast<int>(specs.size())}, drawing.str());
}

// The spec most runs fail, and the two keys its metric is most rank-correlated with.
struct Scatter {
  json spec;
  std::vector<std::string> keys;
};

std::optional<Scatter> scatter_of(const json& sweep) {
  const json* worst = nullptr;
  for (const json& spec : sweep.at("specs")) {
    if (!worst || spec.at("passed").get<std::size_t>() < worst->at("passed").get<std::size_t>())
      worst = &spec;
  }
  if (!worst) return std::nullopt;
  const std::string metric = worst->at("metric").get<std::string>();
  std::vector<std::pair<double, std::string>> strength;
  for (const auto& [key, metrics] : sweep.at("sensitivity").items()) {
    if (!metrics.contains(metric) || metrics.at(metric).at("spearman").is_null()) continue;
    strength.emplace_back(-std::abs(metrics.at(metric).at("spearman").get<double>()), key);
  }
  std::sort(strength.begin(), strength.end());
  if (strength.empty()) return std::nullopt;
  Scatter s{*worst, {}};
  for (std::size_t i = 0; i < std::min<std::size_t>(2, strength.size()); ++i) {
    s.keys.push_back(strength[i].second);
  }
  return s;
}

// The two most sensitive keys against each other (or the one against the metric), each
// run a point coloured by its verdict on the spec most runs fail.
void write_scatter(std::ostream& gp, const Scatter& s) {
  const std::string metric = s.spec.at("metric").get<std::string>();
  const std::string verdict = s.spec.at("spec").get<std::string>();
  const std::string x = s.keys[0];
  const std::string y = s.keys.size() > 1 ? s.keys[1] : metric;
  std::ostringstream drawing;
  drawing << "  set title " << gnuplot_quoted("runs by their verdict on " + verdict) << "\n"
          << "  set xlabel " << gnuplot_quoted(x) << "\n  set ylabel " << gnuplot_quoted(y)
          << "\n  set format x '%.3g'\n  set format y '%.3g'\n"
          << "  set key outside top center horizontal\n"
          << "  plot 'sweep.csv' using (strcol(" << gnuplot_quoted(verdict) << ") eq 'pass' ? "
          << column(x) << " : NaN):(" << column(y)
          << ") with points pt 7 ps 0.8 lc rgb '#2ca02c' title 'pass', \\\n"
          << "       'sweep.csv' using (strcol(" << gnuplot_quoted(verdict) << ") eq 'fail' ? "
          << column(x) << " : NaN):(" << column(y)
          << ") with points pt 7 ps 0.8 lc rgb '#d62728' title 'fail'\n";
  render_as_png_and_svg(gp, "sweep_scatter", FigureSize{800, 650}, drawing.str());
}

}  // namespace

std::vector<std::string> write_sweep_script(const std::filesystem::path& dir) {
  const json sweep = read_json_file(dir / "sweep.json");
  AtomicFile file(dir / "sweep.gp");
  std::ostream& gp = file.stream();
  gp << "# cosim sweep figures: gnuplot sweep.gp in this folder redraws them.\n"
     << "set datafile separator comma\nset datafile missing ''\n";
  std::vector<std::string> figures;
  if (!sweep.at("specs").empty()) {
    write_histograms(gp, sweep);
    figures.emplace_back("sweep_histograms");
  }
  if (const std::optional<Scatter> s = scatter_of(sweep)) {
    write_scatter(gp, *s);
    figures.emplace_back("sweep_scatter");
  }
  file.commit();
  return figures;
}

}  // namespace cosim
