#include "app/plot_scripts.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <vector>

#include "app/gnuplot_script.hpp"
#include "app/plant_report.hpp"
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

// The 5% band |y - y_final| <= 0.05 |y_final - y0| and the settling time, as
// docs/metrics.md defines them: drawn when the run has a settling time, which it has for a
// step set-point only (a ramp's or a sinusoid's is undefined, null in summary.json).
// y_final is summary.json's final_value (the loop's steady state, or the last logged y);
// a folder written before cosim reported it has the last logged y.
void settling_elements(std::ostream& panel, const json& summary, const TraceExtent& trace,
                       std::vector<std::string>& elements) {
  const json& metrics = summary.at("metrics");
  if (!has_number(metrics, "settling_time_5")) return;
  const double y_final = summary.contains("final_value")
                             ? summary.at("final_value").at("value").get<double>()
                             : trace.y_last;
  const double half_width = 0.05 * std::abs(y_final - trace.y_first);
  const double settling = metrics.at("settling_time_5").get<double>();
  panel << "  # 5% band around the final value y_final = " << exact_number(y_final) << "\n"
        << "  set object 1 rect from graph 0, first " << exact_number(y_final - half_width)
        << " to graph 1, first " << exact_number(y_final + half_width) << " fc rgb '" << kPassColour
        << "' fillstyle transparent solid 0.15 noborder behind\n"
        << "  set arrow 1 from first " << exact_number(settling) << ", graph 0 to first "
        << exact_number(settling) << ", graph 1 nohead dt 2 lw 1.5 lc rgb '" << kPassColour
        << "'\n";
  elements.push_back("keyentry with boxes fillstyle transparent solid 0.15 lc rgb '" +
                     std::string(kPassColour) + "' title '5% band around y_final'");
  elements.push_back("keyentry with lines dt 2 lw 1.5 lc rgb '" + std::string(kPassColour) +
                     "' title " +
                     gnuplot_quoted("settling time (5%) " + brief_number(settling) + " s"));
}

// Limits a reader checks by eye: a peak bound as a horizontal line, a time_in_band spec
// as the band around the final set-point that y must be in from its time bound on.
void spec_limit_elements(std::ostream& panel, const json& specs, const TraceExtent& trace,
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
      panel << "  set object " << object++ << " rect from first " << exact_number(bound)
            << ", first " << exact_number(trace.r_last - band) << " to graph 1, first "
            << exact_number(trace.r_last + band)
            << " fc rgb '#17becf' fillstyle transparent solid 0.2 noborder behind\n";
      elements.push_back(
          "keyentry with boxes fillstyle transparent solid 0.2 lc rgb '#17becf' title " +
          gnuplot_quoted("r +- " + brief_number(band) + " from " + brief_number(bound) + " s on"));
    }
  }
}

// A constant command (an open-loop step) has no range to autoscale to: 10% of its value
// (at least 0.1) on either side.
std::string command_range(const TraceExtent& trace) {
  if (trace.u_min != trace.u_max) return "";
  const double half = std::max(0.1, 0.1 * std::abs(trace.u_min));
  return "  set yrange [" + exact_number(trace.u_min - half) + ":" +
         exact_number(trace.u_max + half) + "]\n";
}

// ", 2/3 specs pass"; nothing for a run without specs.
std::string passed_text(const json& specs) {
  if (specs.empty()) return "";
  std::size_t passed = 0;
  for (const json& spec : specs) passed += spec.at("pass").get<bool>() ? 1 : 0;
  return ", " + std::to_string(passed) + "/" + std::to_string(specs.size()) + " specs pass";
}

// Both panels share the left and right edges (so their time axes line up) and keep the
// right part of the figure for the legends, where no label can cover a curve.
const char* const kPanelEdges = "  set lmargin at screen 0.09\n  set rmargin at screen 0.66\n";
const char* const kKeyBeside = "left top Left reverse samplen 2 spacing 1.1";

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
  const json plant = summary.value("plant", json());
  // A discrete plant's y and r exist at the samples only: held between them, as stairs.
  const std::string sampled = trace.sample_index ? "steps" : "lines";
  std::ostringstream gp;
  gp << "# response.gp: written by cosim from trace.csv and summary.json (" << trace.rows
     << " rows).\n# Restyle it and re-render with `gnuplot response.gp` in this folder.\n"
     << "set datafile separator comma\nset grid\n";
  std::ostringstream drawing;
  drawing << "  set multiplot title "
          << gnuplot_quoted(summary.at("scenario").get<std::string>() + ": response" +
                            passed_text(specs))
          << "\n"
          << kPanelEdges << "  # Output panel: the upper 55% of the figure.\n"
          << "  set tmargin at screen 0.93\n  set bmargin at screen 0.40\n"
          << "  set format x ''\n  unset xlabel\n"
          << "  set ylabel " << gnuplot_quoted(signal_label(plant, "output", "y")) << "\n"
          << "  set key at screen 0.68, screen 0.93 " << kKeyBeside << "\n"
          << "  set offsets 0, 0, graph 0.05, graph 0.05\n  set yrange [*:*]\n";
  std::vector<std::string> output{
      "'trace.csv' using \"t\":\"r\" with " + sampled +
          " lw 1.5 dt 2 lc rgb '#444444' title 'set-point r'",
      // Held between the sensor's samples, as the controller sees it: thin stairs under y.
      "'' using \"t\":\"y_meas\" with steps lw 1 lc rgb '#ff7f0e' title 'measurement y_meas "
      "(held samples)'",
      "'' using \"t\":\"y\" with " + sampled + " lw 2 lc rgb '#1f77b4' title " +
          gnuplot_quoted(trace.sample_index ? "output y (at the samples)" : "output y")};
  settling_elements(drawing, summary, trace, output);
  spec_limit_elements(drawing, specs, trace, output);
  for (const json& spec : specs) output.push_back(verdict_entry(spec));
  drawing << plot_line(output) << "  # Command panel: the lower 30%, on the same time axis.\n"
          << "  unset object\n  unset arrow\n  set offsets 0, 0, graph 0.08, graph 0.08\n"
          << command_range(trace) << "  set tmargin at screen 0.36\n  set bmargin at screen 0.08\n"
          << "  set format x '% h'\n  set xlabel "
          << gnuplot_quoted("time [" + plant.value("time_unit", std::string("s")) + "]") << "\n"
          << "  set ylabel " << gnuplot_quoted(signal_label(plant, "command", "u")) << "\n"
          << "  set key at screen 0.68, screen 0.36 " << kKeyBeside << "\n"
          << plot_line({"'trace.csv' using \"t\":\"u\" with steps lw 1.5 lc rgb '#9467bd' title "
                        "'held command u'"})
          << "  unset multiplot\n";
  render_as_png_and_svg(gp, "response", kResponseFigure, drawing.str());
  write_file_atomically(dir / "response.gp", gp.str());
  return "response.gp";
}

}  // namespace cosim
