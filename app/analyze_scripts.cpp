#include "app/analyze_scripts.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <sstream>
#include <vector>

#include "app/gnuplot_script.hpp"
#include "app/plot_data.hpp"
#include "cosim/engine/atomic_file.hpp"

namespace cosim {

namespace {

using nlohmann::json;

const char* const kPoleColour = "#1f77b4";
const char* const kZeroColour = "#ff7f0e";
const char* const kClosedColour = "#2ca02c";
const char* const kRequestedColour = "#d62728";
const char* const kGuideColour = "#888888";

std::vector<std::complex<double>> points(const json& roots) {
  std::vector<std::complex<double>> p;
  for (std::size_t i = 0; i < roots.at("re").size(); ++i) {
    p.emplace_back(roots["re"][i].get<double>(), roots["im"][i].get<double>());
  }
  return p;
}

const json* requested_poles(const json& analysis) {
  const json& c = analysis.at("controller");
  if (!c.is_object() || !c.contains("design") || !c["design"].contains("requested_poles")) {
    return nullptr;
  }
  return &c["design"]["requested_poles"];
}

// What the two plane figures share: which plane, and a square view around every marked
// point (the whole unit circle for the z-plane), so that the axes have equal scales.
struct Plane {
  bool discrete = false;
  double half_width = 1.0;
  bool has_zeros = false;
  bool has_requested = false;
};

Plane plane_of(const json& analysis) {
  const json& L = analysis.at("loop_gain").at("transfer_function");
  Plane plane;
  plane.discrete = L.at("period").get<double>() > 0.0;
  std::vector<std::complex<double>> marked = points(L.at("poles"));
  const auto add = [&marked](const json& roots) {
    const auto p = points(roots);
    marked.insert(marked.end(), p.begin(), p.end());
  };
  add(L.at("zeros"));
  if (!analysis.at("closed_loop").is_null()) add(analysis["closed_loop"]);
  plane.has_zeros = !L.at("zeros").at("re").empty();
  if (const json* requested = requested_poles(analysis)) {
    add(*requested);
    plane.has_requested = !requested->at("re").empty();
  }
  double extent = plane.discrete ? 1.0 : 0.0;
  for (const auto& p : marked) extent = std::max({extent, std::abs(p.real()), std::abs(p.imag())});
  plane.half_width = extent > 0.0 ? 1.2 * extent : 1.0;
  return plane;
}

std::string plane_title(const json& analysis, const Plane& plane, const std::string& what) {
  const double T = analysis.at("loop_gain").at("transfer_function").at("period").get<double>();
  return analysis.at("scenario").get<std::string>() + ": " + what +
         (plane.discrete ? ", z-plane (T = " + brief_number(T) + " s)" : ", s-plane");
}

// Axes, the square view and the stability boundary: the unit circle in z, the imaginary
// axis in s. Returns the boundary's legend entry.
std::string plane_settings(std::ostream& gp, const Plane& plane, const std::string& title) {
  const std::string range =
      "[" + exact_number(-plane.half_width) + ":" + exact_number(plane.half_width) + "]";
  gp << "reset\nset datafile separator comma\nset datafile columnheaders\n"
     << "set title " << gnuplot_quoted(title) << "\n"
     << "set xlabel 'real part'\nset ylabel 'imaginary part'\n"
     << "set size ratio -1\nset xrange " << range << "\nset yrange " << range << "\n"
     << "set grid\nset key below Left reverse maxcols 2 width 2\n"
     << "set xzeroaxis lt 1 lc rgb '#cccccc'\nset yzeroaxis lt 1 lc rgb '#cccccc'\n";
  if (plane.discrete) {
    gp << "set object 1 circle at first 0,0 size first 1 fillstyle empty border lc rgb '"
       << kGuideColour << "' lw 1.5 dt 2 front\n";
    return "keyentry with lines dt 2 lw 1.5 lc rgb '" + std::string(kGuideColour) +
           "' title 'unit circle |z| = 1 (stability boundary)'";
  }
  gp << "set arrow 1 from first 0, graph 0 to first 0, graph 1 nohead dt 2 lw 1.5 lc rgb '"
     << kGuideColour << "' front\n";
  return "keyentry with lines dt 2 lw 1.5 lc rgb '" + std::string(kGuideColour) +
         "' title 'imaginary axis (stability boundary)'";
}

// The rows of pole_zero.csv of one kind as points.
std::string kind_points(const std::string& first, const char* kind, const std::string& style,
                        const std::string& title) {
  return first + " using \"re\":(strcol(\"kind\") eq \"" + kind +
         "\" ? column(\"im\") : NaN) with points " + style + " title " + gnuplot_quoted(title);
}

std::vector<std::string> open_loop_elements(const std::string& first, const Plane& plane) {
  std::vector<std::string> elements{kind_points(
      first, "open_loop_pole", "pt 2 ps 2.2 lw 2 lc rgb '" + std::string(kPoleColour) + "'",
      "open-loop poles of L (x)")};
  if (plane.has_zeros) {
    elements.push_back(kind_points("''", "open_loop_zero",
                                   "pt 6 ps 2.2 lw 2 lc rgb '" + std::string(kZeroColour) + "'",
                                   "open-loop zeros of L (o)"));
  }
  return elements;
}

void write_pole_zero(std::ostream& gp, const json& analysis, const Plane& plane) {
  gp << "\n# pole_zero: the loop gain's poles and zeros and the closed loop's poles\n";
  const std::string boundary =
      plane_settings(gp, plane, plane_title(analysis, plane, "poles and zeros"));
  std::vector<std::string> elements = open_loop_elements("'pole_zero.csv'", plane);
  elements.push_back(kind_points("''", "closed_loop_pole",
                                 "pt 7 ps 1.6 lc rgb '" + std::string(kClosedColour) + "'",
                                 "closed-loop poles"));
  if (plane.has_requested) {
    elements.push_back(kind_points("''", "requested_pole",
                                   "pt 12 ps 3 lw 2 lc rgb '" + std::string(kRequestedColour) + "'",
                                   "requested poles of the design (diamond)"));
  }
  elements.push_back(boundary);
  render_as_png_and_svg(gp, "pole_zero", kPoleZeroFigure, plot_line(elements));
}

void write_root_locus(std::ostream& gp, const json& analysis, const Plane& plane) {
  gp << "\n# root_locus: the closed-loop poles of 1 + k L = 0 over the gain factor k\n";
  const std::string boundary =
      plane_settings(gp, plane, plane_title(analysis, plane, "root locus of 1 + k L = 0"));
  gp << "set cblabel 'log10 k (k = 1: the design)'\nset cbrange [-3:3]\n"
     << "set palette defined (0 '#9ecae1', 1 '#08519c', 2 '#000000')\n";
  std::vector<std::string> elements{
      "'root_locus.csv' using \"re\":\"im\":(log10(column(\"k\"))) with points pt 7 ps 0.35 lc "
      "palette title 'closed-loop poles, k = 1e-3 .. 1e3'",
      "'' using \"re\":(column(\"k\") == 1 ? column(\"im\") : NaN) with points pt 7 ps 1.8 lc "
      "rgb '" +
          std::string(kRequestedColour) + "' title 'design point k = 1'"};
  const std::vector<std::string> open = open_loop_elements("'pole_zero.csv'", plane);
  elements.insert(elements.end(), open.begin(), open.end());
  elements.push_back(boundary);
  render_as_png_and_svg(gp, "root_locus", kRootLocusFigure, plot_line(elements));
}

// The phase at w, interpolated in log w between the rows of bode.csv around it.
double phase_at(const NumberTable& bode, double w) {
  const std::vector<double>& f = bode.column("frequency_rad_s");
  const std::vector<double>& phase = bode.column("phase_deg");
  const auto hi = std::lower_bound(f.begin(), f.end(), w);
  if (hi == f.begin()) return phase.front();
  if (hi == f.end()) return phase.back();
  const std::size_t i = static_cast<std::size_t>(hi - f.begin());
  const double a = std::log(f[i - 1]), b = std::log(f[i]);
  const double s = (std::log(w) - a) / (b - a);
  return phase[i - 1] + s * (phase[i] - phase[i - 1]);
}

// The finite range of the given columns (the magnitude and the bounds) with room around it.
std::pair<double, double> magnitude_range(const NumberTable& bode,
                                          const std::vector<std::string>& columns) {
  double low = INFINITY, high = -INFINITY;
  for (const std::string& name : columns) {
    for (const double v : bode.column(name)) {
      if (!std::isfinite(v)) continue;
      low = std::min(low, v);
      high = std::max(high, v);
    }
  }
  if (!(low <= high)) return {-1.0, 1.0};
  const double margin = std::max(0.1 * (high - low), 5.0);
  return {low - margin, high + margin};
}

void write_bode(std::ostream& gp, const std::filesystem::path& dir, const json& analysis) {
  const NumberTable bode = read_number_table(dir / "bode.csv");
  const json& gain = analysis.at("loop_gain");
  const bool discrete = gain.at("transfer_function").at("period").get<double>() > 0.0;
  const bool has_min = bode.has("min_bound_db"), has_max = bode.has("max_bound_db");
  std::vector<std::string> range_columns{"magnitude_db"};
  if (has_min) range_columns.push_back("min_bound_db");
  if (has_max) range_columns.push_back("max_bound_db");
  const auto [low, high] = magnitude_range(bode, range_columns);
  const std::string w = "\"frequency_rad_s\"";
  const std::string variable = discrete ? "z" : "s";
  gp << "\n# bode: the loop gain's magnitude and phase from bode.csv";
  gp << (has_min || has_max ? ", the spec bounds' forbidden side shaded\n" : "\n");
  gp << "reset\nset datafile separator comma\nset datafile columnheaders\n"
     << "set logscale x\nset grid xtics mxtics ytics\nset xlabel 'frequency [rad/s]'\n"
     << "set key outside right top Left reverse width 2\nset lmargin 12\nset rmargin 38\n"
     << "# Shaded from a bound to the panel's edge, where the spec covers the frequency.\n"
     << "low = " << exact_number(low) << "\nhigh = " << exact_number(high) << "\n";
  const bool crossover = has_number(gain, "gain_crossover_rad_s");
  const bool margin = crossover && has_number(gain, "phase_margin_deg");
  double wc = 0.0, phase_c = 0.0, pm = 0.0;
  if (crossover) {
    wc = gain.at("gain_crossover_rad_s").get<double>();
    phase_c = phase_at(bode, wc);
    gp << "wc = " << exact_number(wc) << "\n";
  }
  if (margin) {
    pm = gain.at("phase_margin_deg").get<double>();
    // The -180 deg line on the phase's branch at the crossover (bode.csv's phase is
    // unwrapped): the margin is the distance from it.
    gp << "phase_c = " << exact_number(phase_c) << "\nphase_180 = " << exact_number(phase_c - pm)
       << "\n";
  }
  std::ostringstream drawing;
  drawing << "  set multiplot layout 2,1 title "
          << gnuplot_quoted(analysis.at("scenario").get<std::string>() + ": loop gain L(" +
                            variable + ") = " + gain.at("form").get<std::string>() +
                            ", Bode diagram")
          << "\n";
  // Magnitude panel.
  drawing << "  set ylabel 'magnitude |L| [dB]'\n  set yrange [low:high]\n  unset arrow\n";
  std::vector<std::string> magnitude;
  if (has_min) {
    magnitude.push_back("'bode.csv' using " + w +
                        ":\"min_bound_db\":(low) with filledcurves fc rgb '" + kFailColour +
                        "' fillstyle transparent solid 0.2 noborder title 'forbidden: below "
                        "loop_gain_min'");
    magnitude.push_back("'' using " + w + ":\"min_bound_db\" with lines lw 1.5 lc rgb '" +
                        kFailColour + "' notitle");
  }
  if (has_max) {
    magnitude.push_back("'bode.csv' using " + w +
                        ":\"max_bound_db\":(high) with filledcurves fc rgb '#9467bd' "
                        "fillstyle transparent solid 0.2 noborder title 'forbidden: above "
                        "loop_gain_max'");
    magnitude.push_back("'' using " + w +
                        ":\"max_bound_db\" with lines lw 1.5 lc rgb '#9467bd' "
                        "notitle");
  }
  magnitude.push_back("'bode.csv' using " + w + ":\"magnitude_db\" with lines lw 2 lc rgb '" +
                      std::string(kPoleColour) + "' title '|L| [dB]'");
  magnitude.push_back("0 with lines dt 2 lc rgb '" + std::string(kGuideColour) + "' title '0 dB'");
  if (crossover) {
    drawing << "  set arrow 1 from wc, graph 0 to wc, graph 1 nohead dt 4 lw 1.5 lc rgb '"
            << kClosedColour << "'\n";
    magnitude.push_back("keyentry with lines dt 4 lw 1.5 lc rgb '" + std::string(kClosedColour) +
                        "' title " +
                        gnuplot_quoted("gain crossover " + brief_number(wc) + " rad/s"));
  }
  drawing << plot_line(magnitude);
  // Phase panel.
  drawing << "  set ylabel 'phase [deg]'\n  set yrange [*:*]\n  set ytics autofreq\n";
  std::vector<std::string> phase{"'bode.csv' using " + w +
                                 ":\"phase_deg\" with lines lw 2 lc rgb '" +
                                 std::string(kPoleColour) + "' title 'phase of L [deg]'"};
  if (margin) {
    drawing << "  set arrow 2 from wc, phase_180 to wc, phase_c heads size screen 0.008,90 lw 2 "
               "lc rgb '"
            << kClosedColour << "' front\n";
    phase.push_back("phase_180 with lines dt 2 lc rgb '" + std::string(kGuideColour) + "' title " +
                    gnuplot_quoted(brief_number(phase_c - pm) + " deg"));
    phase.push_back("keyentry with lines lw 2 lc rgb '" + std::string(kClosedColour) + "' title " +
                    gnuplot_quoted("phase margin " + brief_number(pm) + " deg"));
  } else {
    phase.push_back("-180 with lines dt 2 lc rgb '" + std::string(kGuideColour) +
                    "' title '-180 deg'");
  }
  drawing << plot_line(phase) << "  unset multiplot\n";
  render_as_png_and_svg(gp, "bode", kBodeFigure, drawing.str());
}

}  // namespace

std::string write_analyze_script(const std::filesystem::path& dir) {
  const json analysis = read_json_file(dir / "analysis.json");
  const Plane plane = plane_of(analysis);
  std::ostringstream gp;
  gp << "# analyze.gp: written by cosim from analysis.json, pole_zero.csv, root_locus.csv and\n"
     << "# bode.csv. Restyle it and re-render with `gnuplot analyze.gp` in this folder.\n";
  write_pole_zero(gp, analysis, plane);
  write_bode(gp, dir, analysis);
  write_root_locus(gp, analysis, plane);
  write_file_atomically(dir / "analyze.gp", gp.str());
  return "analyze.gp";
}

}  // namespace cosim
