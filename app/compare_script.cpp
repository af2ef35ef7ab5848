#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <vector>

#include "app/gnuplot_script.hpp"
#include "app/plant_report.hpp"
#include "app/plot_data.hpp"
#include "app/plot_scripts.hpp"
#include "cosim/engine/atomic_file.hpp"

namespace cosim {

namespace {

using nlohmann::json;

// Distinct colours, one per variant of a panel (gnuplot's default cycle has a pale
// yellow); a panel never holds more variants than there are colours.
constexpr std::array<const char*, kVariantsPerPanel> kVariantColours{
    "#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd", "#8c564b", "#e377c2", "#17becf", "#7f7f7f"};

// A variant as the legend names it: a label of assignments ("method=tustin") as the
// whole key paths of its `--set` assignments ("controller.discretize.method=tustin"); a
// named variant ("analog baseline") by its name.
std::string variant_title(const json& v) {
  const std::string label = v.at("variant").get<std::string>();
  const std::vector<std::string> overrides = v.value("overrides", std::vector<std::string>());
  if (label.find('=') == std::string::npos || overrides.empty()) return label;
  std::string title;
  for (const std::string& o : overrides) title += (title.empty() ? "" : " ") + o;
  return title;
}

// What a panel of the overlay draws: up to kVariantsPerPanel variants' y or u, with the
// range of the stable ones (plus 10%), so that a diverging variant leaves the axes
// instead of flattening the others.
struct Range {
  double low = INFINITY, high = -INFINITY;
  void add(double l, double h) {
    low = std::min(low, l);
    high = std::max(high, h);
  }
};

std::string range_command(const Range& range) {
  if (!(range.low <= range.high)) return "";
  const double margin = 0.1 * std::max(range.high - range.low, 1e-9);
  return "  set yrange [" + exact_number(range.low - margin) + ":" +
         exact_number(range.high + margin) + "]\n";
}

// One group of variants: y above (with the set-point and the legend), u below.
void write_group(std::ostream& drawing, const std::filesystem::path& dir,
                 const std::vector<const json*>& group, double top, double height,
                 const json& plant) {
  std::vector<std::string> outputs, commands;
  std::string setpoint;
  Range y_range, u_range;
  for (std::size_t i = 0; i < group.size(); ++i) {
    const json& v = *group[i];
    const std::string colour = std::string(" lc rgb '") + kVariantColours[i] + "'";
    const std::string trace = v.at("folder").get<std::string>() + "/trace.csv";
    const std::string title = variant_title(v);
    const bool stable = v.at("stable").get<bool>();
    if (!std::filesystem::exists(dir / trace)) {
      outputs.push_back("keyentry with lines dt 2 lw 1.5" + colour + " title " +
                        gnuplot_quoted(title + " (unstable: the simulation failed)"));
      continue;
    }
    if (stable) {
      const TraceExtent extent = read_trace_extent(dir / trace);
      y_range.add(extent.y_min, extent.y_max);
      u_range.add(extent.u_min, extent.u_max);
    }
    if (setpoint.empty()) {
      setpoint = gnuplot_quoted(trace) +
                 " using \"t\":\"r\" with lines lw 1.5 dt 2 lc rgb '#444444' title 'set-point r'";
    }
    const std::string style = std::string(" lw ") + (stable ? "2" : "1.5 dt 2") + colour;
    outputs.push_back(gnuplot_quoted(trace) + " using \"t\":\"y\" with lines" + style + " title " +
                      gnuplot_quoted(stable ? title : title + " (unstable)"));
    commands.push_back(gnuplot_quoted(trace) + " using \"t\":\"u\" with steps" + style +
                       " notitle");
  }
  if (!setpoint.empty()) outputs.insert(outputs.begin(), setpoint);
  // Screen fractions: y takes 50% of the group's height, u 27%, the rest is the gaps and
  // the time axis' label.
  const auto at = [](double v) { return exact_number(std::round(v * 1e4) / 1e4); };
  drawing << "  set tmargin at screen " << at(top) << "\n  set bmargin at screen "
          << at(top - 0.50 * height) << "\n  set format x ''\n  unset xlabel\n"
          << "  set ylabel " << gnuplot_quoted(signal_label(plant, "output", "y")) << "\n"
          << "  set key at screen 0.54, screen " << at(top)
          << " left top Left reverse samplen 2 font ',9'\n"
          << (range_command(y_range).empty() ? "  set yrange [*:*]\n" : range_command(y_range))
          << plot_line(outputs);
  if (commands.empty()) return;
  drawing << "  set tmargin at screen " << at(top - 0.57 * height) << "\n  set bmargin at screen "
          << at(top - 0.84 * height) << "\n  set format x '% h'\n  set xlabel 'time [s]'\n"
          << "  set ylabel " << gnuplot_quoted(signal_label(plant, "command", "u")) << "\n"
          << "  unset key\n"
          << (range_command(u_range).empty() ? "  set yrange [*:*]\n" : range_command(u_range))
          << plot_line(commands);
}

// Every variant's y and u; more than kVariantsPerPanel variants are split into groups
// (small multiples), one below the other, each with its own legend and colours.
void write_overlay(std::ostream& gp, const std::filesystem::path& dir, const json& compare) {
  const json& variants = compare.at("variants");
  json plant;  // the units: every variant runs the same plant
  for (const json& v : variants) {
    const std::filesystem::path summary = dir / v.at("folder").get<std::string>() / "summary.json";
    if (!std::filesystem::exists(summary)) continue;
    plant = read_json_file(summary).value("plant", json());
    break;
  }
  const std::size_t groups = compare_groups(variants.size());
  const FigureSize size = compare_figure_size(variants.size());
  const double title = 60.0 / size.height;  // the figure's title, in screen fractions
  const double height = (1.0 - title) / static_cast<double>(groups);
  std::ostringstream drawing;
  drawing << "  set multiplot title "
          << gnuplot_quoted(compare.at("scenario").get<std::string>() +
                            ": output y and command u of each variant" +
                            (groups > 1
                                 ? ", " + std::to_string(kVariantsPerPanel) + " variants per panel"
                                 : ""))
          << "\n  set lmargin at screen 0.08\n  set rmargin at screen 0.52\n";
  for (std::size_t g = 0; g < groups; ++g) {
    std::vector<const json*> group;
    for (std::size_t i = g * kVariantsPerPanel;
         i < std::min(variants.size(), (g + 1) * kVariantsPerPanel); ++i) {
      group.push_back(&variants[i]);
    }
    write_group(drawing, dir, group, 1.0 - title - static_cast<double>(g) * height, height, plant);
  }
  drawing << "  unset multiplot\n";
  gp << "set grid\n";
  render_as_png_and_svg(gp, "compare", size, drawing.str());
}

struct MetricPanel {
  const char* column;  // of compare.csv
  const char* title;
};

// Step metrics for a step set-point, tracking metrics for a sinusoid (as `cosim compare`
// prints them).
std::array<MetricPanel, 2> metric_panels(const json& compare) {
  for (const json& v : compare.at("variants")) {
    if (has_number(v.at("metrics"), "phase_lag_deg")) {
      return {
          {{"phase_lag_deg", "phase lag [deg]"}, {"amplitude_ratio", "amplitude ratio |y|/|r|"}}};
    }
  }
  return {{{"settling_time_5", "settling time (5% band) [s]"}, {"overshoot_pct", "overshoot [%]"}}};
}

// One bar per variant from compare.csv; an unstable variant's metrics mean nothing, so it
// has no bar but the word "unstable".
void write_metric_bars(std::ostream& gp, const json& compare) {
  const std::size_t count = compare.at("variants").size();
  gp << "\n# compare_metrics: bars from compare.csv\nreset\n"
     << "set datafile separator comma\nset datafile columnheaders\n"
     << "stable_value(name) = strcol(\"stable\") eq \"true\" ? column(name) : NaN\n"
     << "set style fill solid 0.75 border -1\nset boxwidth 0.6\nset grid ytics\n"
     << "set xrange [-0.6:" << exact_number(static_cast<double>(count) - 0.4) << "]\n"
     << "set yrange [0:*]\nset offsets 0, 0, graph 0.15, 0\nset xlabel 'variant'\n"
     << "set tmargin at screen 0.84\nset bmargin at screen 0.14\n";
  // The bars are numbered; the legend beside them names each variant by its whole key
  // paths, which are too long to stand under a bar.
  std::vector<std::string> names;
  std::size_t number = 1;
  for (const json& v : compare.at("variants")) {
    names.push_back("keyentry with boxes lc rgb '#1f77b4' title " +
                    gnuplot_quoted(std::to_string(number++) + "  " + variant_title(v)));
  }
  std::ostringstream drawing;
  drawing << "  set multiplot title "
          << gnuplot_quoted(compare.at("scenario").get<std::string>() + ": metrics per variant")
          << "\n";
  bool first = true;
  for (const MetricPanel& panel : metric_panels(compare)) {
    const std::string value = "stable_value(\"" + std::string(panel.column) + "\")";
    drawing << (first ? "  set lmargin at screen 0.05\n  set rmargin at screen 0.25\n  unset key\n"
                      : "  set lmargin at screen 0.30\n  set rmargin at screen 0.50\n"
                        "  set key at screen 0.52, screen 0.84 left top Left reverse samplen 1 "
                        "font ',9'\n");
    std::vector<std::string> elements{
        "'compare.csv' using 0:(" + value +
            "):xtic(sprintf(\"%d\", column(0) + 1)) with boxes lc rgb '#1f77b4' notitle",
        "'' using 0:(" + value + "):(sprintf(\"%.4g\", " + value +
            ")) with labels offset 0,0.8 notitle",
        "'' using 0:(0):(strcol(\"stable\") eq \"true\" ? \"\" : \"unstable\") "
        "with labels rotate by 90 left offset 0,0.5 tc rgb '" +
            std::string(kFailColour) + "' notitle"};
    if (!first) elements.insert(elements.end(), names.begin(), names.end());
    drawing << "  set title " << gnuplot_quoted(panel.title) << "\n" << plot_line(elements);
    first = false;
  }
  drawing << "  unset multiplot\n";
  render_as_png_and_svg(gp, "compare_metrics", kCompareMetricsFigure, drawing.str());
}

}  // namespace

std::size_t compare_groups(std::size_t variants) {
  return std::max<std::size_t>(1, (variants + kVariantsPerPanel - 1) / kVariantsPerPanel);
}

FigureSize compare_figure_size(std::size_t variants) {
  return {1200, 60 + 620 * static_cast<int>(compare_groups(variants))};
}

std::string write_compare_script(const std::filesystem::path& dir) {
  const json compare = read_json_file(dir / "compare.json");
  std::ostringstream gp;
  gp << "# compare.gp: written by cosim from compare.csv, compare.json and the variants'\n"
     << "# trace.csv. Restyle it and re-render with `gnuplot compare.gp` in this folder.\n"
     << "set datafile separator comma\n";
  write_overlay(gp, dir, compare);
  write_metric_bars(gp, compare);
  write_file_atomically(dir / "compare.gp", gp.str());
  return "compare.gp";
}

}  // namespace cosim
