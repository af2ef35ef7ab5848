#include "app/plot_scripts.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <vector>

#include "app/gnuplot_script.hpp"
#include "app/plot_data.hpp"
#include "cosim/engine/atomic_file.hpp"

namespace cosim {

namespace {

using nlohmann::json;

std::string verdict_entry(const json& spec) {
  const bool pass = spec.at("pass").get<bool>();
  const std::string value =
      has_number(spec, "value") ? brief_number(spec.at("value").get<double>()) : "none";
  return "keyentry with points pt 7 ps 1.3 lc rgb '" +
         std::string(pass ? kPassColour : kFailColour) + "' title " +
         gnuplot_quoted(std::string(pass ? "PASS  " : "FAIL  ") + spec_text(spec) + ": " + value);
}

// The sampled measurement: at the controller ticks when the summary gives the period
// (offset 0 unless it says otherwise), else every so many log points.
std::string measurement_element(std::ostream& gp, const json& controller, std::size_t rows) {
  const std::string style = " with points pt 7 ps 0.7 lc rgb '#ff7f0e' title ";
  if (has_number(controller, "period")) {
    const double offset =
        has_number(controller, "offset") ? controller.at("offset").get<double>() : 0.0;
    gp << "# Controller ticks: t = t0 + k T (the rows of trace.csv also include the log points).\n"
       << "T = " << exact_number(controller.at("period").get<double>()) << "\n"
       << "t0 = " << exact_number(offset) << "\n"
       << "is_tick(t) = abs((t - t0) / T - floor((t - t0) / T + 0.5)) < 1e-6\n";
    return "'' using \"t\":(is_tick(column(\"t\")) ? column(\"y_meas\") : NaN)" + style +
           "'measurement y_meas at the controller ticks'";
  }
  const std::size_t every = std::max<std::size_t>(1, rows / 60);
  return "'' every " + std::to_string(every) + " using \"t\":\"y_meas\"" + style +
         "'measurement y_meas'";
}

// The 5% band |y - y_final| <= 0.05 |y_final - y0| and the settling time, as
// docs/metrics.md defines them.
void settling_elements(std::ostream& gp, const json& metrics, const TraceExtent& trace,
                       std::vector<std::string>& elements) {
  if (!has_number(metrics, "settling_time_5")) return;
  const double half_width = 0.05 * std::abs(trace.y_last - trace.y_first);
  const double settling = metrics.at("settling_time_5").get<double>();
  gp << "# 5% band around the final value y_final = " << exact_number(trace.y_last) << "\n"
     << "set object 1 rect from graph 0, first " << exact_number(trace.y_last - half_width)
     << " to graph 1, first " << exact_number(trace.y_last + half_width) << " fc rgb '"
     << kPassColour << "' fillstyle transparent solid 0.15 noborder behind\n"
     << "set arrow 1 from first " << exact_number(settling) << ", graph 0 to first "
     << exact_number(settling) << ", graph 1 nohead dt 2 lw 1.5 lc rgb '" << kPassColour << "'\n";
  elements.push_back("keyentry with boxes fillstyle transparent solid 0.15 lc rgb '" +
                     std::string(kPassColour) + "' title '5% band around y_final'");
  elements.push_back("keyentry with lines dt 2 lw 1.5 lc rgb '" + std::string(kPassColour) +
                     "' title " +
                     gnuplot_quoted("settling time (5%) " + brief_number(settling) + " s"));
}

// Limits a reader checks by eye: a peak bound as a horizontal line, a time_in_band spec
// as the band around the final set-point that y must be in from its time bound on.
void spec_limit_elements(std::ostream& gp, const json& specs, const TraceExtent& trace,
                         std::vector<std::string>& elements) {
  int object = 2;
  for (const json& spec : specs) {
    const std::string metric = spec.at("metric").get<std::string>();
    const double bound = spec.at(spec.contains("max") ? "max" : "min").get<double>();
    if (metric == "peak") {
      elements.push_back(exact_number(bound) + " with lines dt 4 lw 1.5 lc rgb '" + kFailColour +
                         "' title " + gnuplot_quoted("peak limit " + brief_number(bound)));
    } else if (metric == "time_in_band" && has_number(spec, "band")) {
      const double band = spec.at("band").get<double>();
      gp << "set object " << object++ << " rect from first " << exact_number(bound) << ", first "
         << exact_number(trace.r_last - band) << " to graph 1, first "
         << exact_number(trace.r_last + band)
         << " fc rgb '#17becf' fillstyle transparent solid 0.2 noborder behind\n";
      elements.push_back(
          "keyentry with boxes fillstyle transparent solid 0.2 lc rgb '#17becf' title " +
          gnuplot_quoted("r +- " + brief_number(band) + " from " + brief_number(bound) + " s on"));
    }
  }
}

std::string passed_text(const json& specs) {
  std::size_t passed = 0;
  for (const json& spec : specs) passed += spec.at("pass").get<bool>() ? 1 : 0;
  return std::to_string(passed) + "/" + std::to_string(specs.size()) + " specs pass";
}

}  // namespace

std::string spec_text(const nlohmann::json& spec) {
  std::string text = spec.at("metric").get<std::string>();
  if (has_number(spec, "band"))
    text += "(band=" + brief_number(spec.at("band").get<double>()) + ")";
  if (has_number(spec, "after"))
    text += "(after=" + brief_number(spec.at("after").get<double>()) + ")";
  const bool upper = spec.contains("max");
  return text + (upper ? " <= " : " >= ") +
         brief_number(spec.at(upper ? "max" : "min").get<double>());
}

std::string write_response_script(const std::filesystem::path& dir) {
  const TraceExtent trace = read_trace_extent(dir / "trace.csv");
  const json summary = read_json_file(dir / "summary.json");
  const json& specs = summary.at("specs");
  std::ostringstream gp;
  gp << "# response.gp: written by cosim from trace.csv and summary.json (" << trace.rows
     << " rows).\n# Restyle it and re-render with `gnuplot response.gp` in this folder.\n"
     << "set datafile separator comma\n"
     << "set title "
     << gnuplot_quoted(summary.at("scenario").get<std::string>() + ": response, " +
                       passed_text(specs))
     << "\n"
     << "set xlabel 'time [s]'\nset ylabel 'output y, set-point r'\nset y2label 'command u'\n"
     << "set ytics nomirror\nset y2tics\nset grid\n"
     << "set key below Left reverse maxcols 2 width 4\n"
     << "set offsets 0, 0, graph 0.05, graph 0.05\n";
  std::vector<std::string> elements{
      "'trace.csv' using \"t\":\"r\" with lines lw 1.5 dt 2 lc rgb '#444444' title 'set-point r'",
      "'' using \"t\":\"y\" with lines lw 2 lc rgb '#1f77b4' title 'output y (continuous)'"};
  elements.push_back(measurement_element(gp, summary.at("controller"), trace.rows));
  elements.push_back(
      "'' using \"t\":\"u\" axes x1y2 with steps lw 1.2 lc rgb '#9467bd' title 'held command u "
      "(right axis)'");
  settling_elements(gp, summary.at("metrics"), trace, elements);
  spec_limit_elements(gp, specs, trace, elements);
  for (const json& spec : specs) elements.push_back(verdict_entry(spec));
  render_as_png_and_svg(gp, "response", kResponseFigure, plot_line(elements));
  write_file_atomically(dir / "response.gp", gp.str());
  return "response.gp";
}

namespace {

// The variants' outputs overlaid; the y range comes from the stable ones, so that a
// diverging variant is clipped instead of flattening the others.
void write_overlay(std::ostream& gp, const std::filesystem::path& dir, const json& compare) {
  // Distinct colours in variant order (gnuplot's default cycle has a pale yellow).
  static const std::array<const char*, 8> colours{"#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd",
                                                  "#8c564b", "#e377c2", "#17becf", "#7f7f7f"};
  std::vector<std::string> elements;
  std::string setpoint;
  double low = INFINITY, high = -INFINITY;
  std::size_t index = 0;
  for (const json& v : compare.at("variants")) {
    const std::string colour = std::string(" lc rgb '") + colours[index++ % colours.size()] + "'";
    const std::string trace = v.at("folder").get<std::string>() + "/trace.csv";
    const std::string label = v.at("variant").get<std::string>();
    const bool stable = v.at("stable").get<bool>();
    if (!std::filesystem::exists(dir / trace)) {
      elements.push_back("keyentry with lines dt 2 lw 1.5" + colour + " title " +
                         gnuplot_quoted(label + " (unstable: the simulation failed)"));
      continue;
    }
    if (stable) {
      const TraceExtent extent = read_trace_extent(dir / trace);
      low = std::min(low, extent.y_min);
      high = std::max(high, extent.y_max);
    }
    if (setpoint.empty()) {
      setpoint = gnuplot_quoted(trace) +
                 " using \"t\":\"r\" with lines lw 1.5 dt 2 lc rgb '#444444' title 'set-point r'";
    }
    elements.push_back(gnuplot_quoted(trace) + " using \"t\":\"y\" with lines lw " +
                       (stable ? "2" : "1.5 dt 2") + colour + " title " +
                       gnuplot_quoted(stable ? label : label + " (unstable)"));
  }
  if (!setpoint.empty()) elements.insert(elements.begin(), setpoint);
  gp << "set title "
     << gnuplot_quoted(compare.at("scenario").get<std::string>() + ": output y of each variant")
     << "\n"
     << "set xlabel 'time [s]'\nset ylabel 'output y'\nset grid\n"
     << "set key outside right top Left reverse\n";
  if (low <= high) {
    const double margin = 0.1 * std::max(high - low, 1e-9);
    gp << "# The stable variants' range: an unstable one leaves the axes.\n"
       << "set yrange [" << exact_number(low - margin) << ":" << exact_number(high + margin)
       << "]\n";
  }
  render_as_png_and_svg(gp, "compare", kCompareFigure, plot_line(elements));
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
     << "set yrange [0:*]\nset offsets 0, 0, graph 0.15, 0\nset xtics rotate by -15\n";
  std::ostringstream drawing;
  drawing << "  set multiplot layout 1,2 title "
          << gnuplot_quoted(compare.at("scenario").get<std::string>() + ": metrics per variant")
          << "\n";
  for (const MetricPanel& panel : metric_panels(compare)) {
    const std::string value = "stable_value(\"" + std::string(panel.column) + "\")";
    drawing << "  set title " << gnuplot_quoted(panel.title) << "\n"
            << plot_line({"'compare.csv' using 0:(" + value +
                              "):xtic(1) with boxes lc rgb '#1f77b4' notitle",
                          "'' using 0:(" + value + "):(sprintf(\"%.4g\", " + value +
                              ")) with labels offset 0,0.8 notitle",
                          "'' using 0:(0):(strcol(\"stable\") eq \"true\" ? \"\" : \"unstable\") "
                          "with labels offset 0,1 tc rgb '" +
                              std::string(kFailColour) + "' notitle"});
  }
  drawing << "  unset multiplot\n";
  render_as_png_and_svg(gp, "compare_metrics", kCompareMetricsFigure, drawing.str());
}

}  // namespace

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
