#include "app/analyze_scripts.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <sstream>
#include <vector>

#include "app/analyze_views.hpp"
#include "app/gnuplot_script.hpp"
#include "app/plot_data.hpp"
#include "cosim/core/error.hpp"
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
  std::vector<std::complex<double>> marked;  // every root the figures mark
};

// A square view of the plane: its centre on the real axis and its half-width.
struct View {
  double centre = 0.0;
  double half_width = 1.0;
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
  plane.marked = std::move(marked);
  return plane;
}

// The slow modes, where a fast-sampled loop crowds its poles: near z = 1 (z = exp(s T)
// with |s T| small), or near s = 0. The view holds the marked roots within `reach` of
// that point (0.2 in z, a fifth of the whole view's half-width in s) with 30% room, and
// is at least a tenth of the reach (a root at z = 1 itself still has a neighbourhood).
View slow_mode_view(const Plane& plane) {
  const std::complex<double> slow = plane.discrete ? 1.0 : 0.0;
  const double reach = plane.discrete ? 0.2 : plane.half_width / 5.0;
  double extent = 0.0;
  for (const auto& p : plane.marked) {
    const double d = std::max(std::abs(p.real() - slow.real()), std::abs(p.imag()));
    if (d < reach) extent = std::max(extent, d);
  }
  const double least = reach / 10.0;
  return {slow.real(), extent > 0.0 ? std::max(1.3 * extent, least) : reach};
}

std::string plane_title(const json& analysis, const Plane& plane, const std::string& what) {
  const double T = analysis.at("loop_gain").at("transfer_function").at("period").get<double>();
  return analysis.at("scenario").get<std::string>() + ": " + what +
         (plane.discrete ? ", z-plane (T = " + brief_number(T) + " s)" : ", s-plane");
}

// Axes, the square view and the stability boundary: the unit circle in z, the imaginary
// axis in s. Returns the boundary's legend entry.
std::string plane_settings(std::ostream& gp, const Plane& plane, const View& view,
                           const std::string& title) {
  const std::string range =
      "[" + exact_number(-view.half_width) + ":" + exact_number(view.half_width) + "]";
  const std::string x_range = "[" + exact_number(view.centre - view.half_width) + ":" +
                              exact_number(view.centre + view.half_width) + "]";
  gp << "set title " << gnuplot_quoted(title) << "\n"
     << "set xlabel 'real part'\nset ylabel 'imaginary part'\n"
     << "set size ratio -1\nset xrange " << x_range << "\nset yrange " << range << "\n"
     << "set grid\n"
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

// The curves of constant damping zeta and constant natural frequency wn of a pole pair
// s = wn (-zeta +- j sqrt(1 - zeta^2)), in z = exp(s T) for a discrete loop (MATLAB's
// zgrid; wn T as the frequency) and in s (sgrid).
void write_grid_functions(std::ostream& gp, bool discrete) {
  gp << "# Damping and natural-frequency grid: zeta = 0.1 .. 0.9 and wn in steps.\n"
     << "set samples 400\n";
  if (discrete) {
    gp << "# Constant zeta, over the damped angle p = wn T sqrt(1 - zeta^2) in [0, pi]:\n"
       << "zeta_re(zeta, p) = exp(-zeta * p / sqrt(1 - zeta**2)) * cos(p)\n"
       << "zeta_im(zeta, p) = exp(-zeta * p / sqrt(1 - zeta**2)) * sin(p)\n"
       << "# Constant wn T = w, over zeta in [0, 1]:\n"
       << "wn_re(w, zeta) = exp(-zeta * w) * cos(w * sqrt(1 - zeta**2))\n"
       << "wn_im(w, zeta) = exp(-zeta * w) * sin(w * sqrt(1 - zeta**2))\n";
  } else {
    gp << "# Constant zeta: a ray at distance q from 0; constant wn: a half circle.\n"
       << "zeta_re(zeta, q) = -zeta * q\nzeta_im(zeta, q) = q * sqrt(1 - zeta**2)\n"
       << "wn_re(w, f) = -w * cos(f)\nwn_im(w, f) = w * sin(f)\n";
  }
}

// The grid over one view: 9 damping curves and 4 to 10 natural frequencies spread over
// the view (pi/10 .. pi in wn T over the whole z-plane), both halves of the plane.
std::vector<std::string> grid_elements(const Plane& plane, const View& view, bool whole) {
  const std::string zeta_colour = " lc rgb '#c8c8c8'", wn_colour = " lc rgb '#c6cbe8'";
  const std::string reach = exact_number(2.0 * (std::abs(view.centre) + view.half_width));
  const std::string zeta_range = plane.discrete ? "[p=0:pi]" : "[p=0:" + reach + "]";
  const std::string wn_range = plane.discrete ? "[q=0:1]" : "[q=-pi/2:pi/2]";
  const bool unit_steps = plane.discrete && whole;
  const int count = unit_steps ? 10 : 4;
  const std::string step = unit_steps ? "pi/10" : exact_number(view.half_width / count);
  std::vector<std::string> elements;
  for (const char* sign : {"", "-"}) {
    elements.push_back("for [i=1:9] " + zeta_range + " '+' using (zeta_re(i/10.0, p)):(" + sign +
                       "zeta_im(i/10.0, p)) with lines lw 1" + zeta_colour + " notitle");
    elements.push_back("for [k=1:" + std::to_string(count) + "] " + wn_range +
                       " '+' using (wn_re(k*" + step + ", q)):(" + sign + "wn_im(k*" + step +
                       ", q)) with lines lw 1" + wn_colour + " notitle");
  }
  const std::string wn = plane.discrete ? "wn T" : "wn";
  const std::string wn_values = unit_steps ? "pi/10 .. pi"
                                           : brief_number(view.half_width / count) + " .. " +
                                                 brief_number(view.half_width) +
                                                 (plane.discrete ? "" : " rad/s");
  elements.push_back("keyentry with lines lw 1" + zeta_colour +
                     " title 'damping zeta = 0.1 .. 0.9 (grid)'");
  elements.push_back("keyentry with lines lw 1" + wn_colour + " title " +
                     gnuplot_quoted("natural frequency " + wn + " = " + wn_values + " (grid)"));
  return elements;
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

// Two panels side by side: the whole plane and the slow modes near z = 1 (s = 0), each
// with its grid; one legend below both.
void write_pole_zero(std::ostream& gp, const json& analysis, const Plane& plane,
                     const std::string& suffix) {
  gp << "\n# pole_zero: the loop gain's poles and zeros and the closed loop's poles\n"
     << "reset\nset datafile separator comma\nset datafile columnheaders\n";
  write_grid_functions(gp, plane.discrete);
  const View whole{0.0, plane.half_width};
  const View slow = slow_mode_view(plane);
  const std::string near = plane.discrete ? "near z = 1" : "near s = 0";
  std::ostringstream drawing;
  drawing << "  set multiplot title "
          << gnuplot_quoted(plane_title(analysis, plane, "poles and zeros"))
          << "\n  set tmargin at screen 0.90\n  set bmargin at screen 0.27\n";
  for (const bool left : {true, false}) {
    const View& view = left ? whole : slow;
    drawing << (left ? "  set lmargin at screen 0.07\n  set rmargin at screen 0.48\n"
                     : "  set lmargin at screen 0.57\n  set rmargin at screen 0.98\n");
    const std::string boundary =
        plane_settings(drawing, plane, view, left ? "whole plane" : near + " (zoomed)");
    // One legend, below both panels; the right panel repeats the marks without it.
    drawing << (left ? "  set key at screen 0.07, screen 0.19 left top Left reverse horizontal "
                       "maxcols 3 width 2\n"
                     : "  unset key\n");
    std::vector<std::string> elements = grid_elements(plane, view, left);
    const std::vector<std::string> open =
        open_loop_elements("'pole_zero" + suffix + ".csv'", plane);
    elements.insert(elements.end(), open.begin(), open.end());
    elements.push_back(kind_points("''", "closed_loop_pole",
                                   "pt 7 ps 1.6 lc rgb '" + std::string(kClosedColour) + "'",
                                   "closed-loop poles"));
    if (plane.has_requested) {
      elements.push_back(kind_points(
          "''", "requested_pole", "pt 12 ps 3 lw 2 lc rgb '" + std::string(kRequestedColour) + "'",
          "requested poles of the design (diamond)"));
    }
    elements.push_back(boundary);
    drawing << plot_line(elements);
  }
  drawing << "  unset multiplot\n";
  render_as_png_and_svg(gp, "pole_zero" + suffix, kPoleZeroFigure, drawing.str());
}

void write_root_locus(std::ostream& gp, const json& analysis, const Plane& plane,
                      const std::string& suffix) {
  gp << "\n# root_locus: the closed-loop poles of 1 + k L = 0 over the gain factor k\n"
     << "reset\nset datafile separator comma\nset datafile columnheaders\n"
     << "set key below Left reverse maxcols 2 width 2\n";
  const std::string boundary =
      plane_settings(gp, plane, View{0.0, plane.half_width},
                     plane_title(analysis, plane, "root locus of 1 + k L = 0"));
  gp << "set cblabel 'log10 k (k = 1: the design)'\nset cbrange [-3:3]\n"
     << "set palette defined (0 '#9ecae1', 1 '#08519c', 2 '#000000')\n";
  std::vector<std::string> elements{
      "'root_locus" + suffix +
          ".csv' using \"re\":\"im\":(log10(column(\"k\"))) with points pt 7 ps 0.35 lc "
          "palette title 'closed-loop poles, k = 1e-3 .. 1e3'",
      "'' using \"re\":(column(\"k\") == 1 ? column(\"im\") : NaN) with points pt 7 ps 1.8 lc "
      "rgb '" +
          std::string(kRequestedColour) + "' title 'design point k = 1'"};
  const std::vector<std::string> open = open_loop_elements("'pole_zero" + suffix + ".csv'", plane);
  elements.insert(elements.end(), open.begin(), open.end());
  elements.push_back(boundary);
  render_as_png_and_svg(gp, "root_locus" + suffix, kRootLocusFigure, plot_line(elements));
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

void write_bode(std::ostream& gp, const std::filesystem::path& dir, const json& analysis,
                const std::string& suffix) {
  const std::string file = "bode" + suffix + ".csv";
  const NumberTable bode = read_number_table(dir / file);
  const json& gain = analysis.at("loop_gain");
  const bool discrete = gain.at("transfer_function").at("period").get<double>() > 0.0;
  const bool has_min = bode.has("min_bound_db"), has_max = bode.has("max_bound_db");
  std::vector<std::string> range_columns{"magnitude_db"};
  if (has_min) range_columns.push_back("min_bound_db");
  if (has_max) range_columns.push_back("max_bound_db");
  const auto [low, high] = magnitude_range(bode, range_columns);
  const std::string w = "\"frequency_rad_s\"";
  const std::string variable = discrete ? "z" : "s";
  gp << "\n# bode" << suffix << ": the loop gain's magnitude and phase from " << file;
  gp << (has_min || has_max ? ", the spec bounds' forbidden side shaded\n" : "\n");
  gp << "reset\nset datafile separator comma\nset datafile columnheaders\n"
     << "set logscale x\nset grid xtics mxtics ytics\nset xlabel 'frequency [rad/s]'\n"
     << "# The panels share their edges; the legends sit beside them, clear of the curves.\n"
     << "set lmargin at screen 0.08\nset rmargin at screen 0.62\n"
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
  // The gain margin: at the phase crossover |L| is -GM dB, a double arrow up to 0 dB.
  const bool gain_margin =
      has_number(gain, "phase_crossover_rad_s") && has_number(gain, "gain_margin_db");
  if (gain_margin) {
    gp << "wpc = " << exact_number(gain.at("phase_crossover_rad_s").get<double>()) << "\n"
       << "gm_db = " << exact_number(gain.at("gain_margin_db").get<double>()) << "\n";
  }
  // L(z) repeats above the Nyquist frequency pi/T: the diagram ends there.
  const double period = gain.at("transfer_function").at("period").get<double>();
  if (discrete) gp << "w_nyquist = " << exact_number(std::numbers::pi / period) << "\n";
  std::ostringstream drawing;
  drawing << "  set multiplot title "
          << gnuplot_quoted(analysis.at("scenario").get<std::string>() + ": loop gain L(" +
                            variable + ") = " + gain.at("form").get<std::string>() +
                            ", Bode diagram")
          << "\n";
  // Magnitude panel.
  drawing << "  set tmargin at screen 0.93\n  set bmargin at screen 0.56\n"
          << "  set key at screen 0.64, screen 0.93 left top Left reverse samplen 2\n"
          << "  set ylabel 'magnitude |L| [dB]'\n  set yrange [low:high]\n  unset arrow\n";
  std::vector<std::string> magnitude;
  if (has_min) {
    magnitude.push_back("'" + file + "' using " + w +
                        ":\"min_bound_db\":(low) with filledcurves fc rgb '" + kFailColour +
                        "' fillstyle transparent solid 0.2 noborder title 'forbidden: below "
                        "loop_gain_min'");
    magnitude.push_back("'' using " + w + ":\"min_bound_db\" with lines lw 1.5 lc rgb '" +
                        kFailColour + "' notitle");
  }
  if (has_max) {
    magnitude.push_back("'" + file + "' using " + w +
                        ":\"max_bound_db\":(high) with filledcurves fc rgb '#9467bd' "
                        "fillstyle transparent solid 0.2 noborder title 'forbidden: above "
                        "loop_gain_max'");
    magnitude.push_back("'' using " + w +
                        ":\"max_bound_db\" with lines lw 1.5 lc rgb '#9467bd' "
                        "notitle");
  }
  magnitude.push_back("'" + file + "' using " + w + ":\"magnitude_db\" with lines lw 2 lc rgb '" +
                      std::string(kPoleColour) + "' title '|L| [dB]'");
  magnitude.push_back("0 with lines dt 2 lc rgb '" + std::string(kGuideColour) + "' title '0 dB'");
  if (crossover) {
    drawing << "  set arrow 1 from wc, graph 0 to wc, graph 1 nohead dt 4 lw 1.5 lc rgb '"
            << kClosedColour << "'\n";
    magnitude.push_back("keyentry with lines dt 4 lw 1.5 lc rgb '" + std::string(kClosedColour) +
                        "' title " +
                        gnuplot_quoted("gain crossover " + brief_number(wc) + " rad/s"));
  }
  if (gain_margin) {
    drawing << "  set arrow 3 from wpc, graph 0 to wpc, graph 1 nohead dt 5 lw 1.5 lc rgb '"
            << kRequestedColour << "'\n"
            << "  set arrow 4 from wpc, -gm_db to wpc, 0 heads size screen 0.008,90 lw 2 lc rgb '"
            << kRequestedColour << "' front\n";
    magnitude.push_back(
        "keyentry with lines lw 2 lc rgb '" + std::string(kRequestedColour) + "' title " +
        gnuplot_quoted("gain margin " + brief_number(gain.at("gain_margin_db").get<double>()) +
                       " dB at " + brief_number(gain.at("phase_crossover_rad_s").get<double>()) +
                       " rad/s"));
  }
  if (discrete) {
    drawing << "  set arrow 5 from w_nyquist, graph 0 to w_nyquist, graph 1 nohead lw 1.5 lc rgb "
               "'#000000'\n";
    magnitude.push_back("keyentry with lines lw 1.5 lc rgb '#000000' title " +
                        gnuplot_quoted("Nyquist frequency pi/T = " +
                                       brief_number(std::numbers::pi / period) + " rad/s"));
  }
  drawing << plot_line(magnitude);
  // Phase panel: the crossovers' and Nyquist's vertical lines stay, the margin arrow goes.
  drawing << "  unset arrow 4\n";
  drawing << "  set tmargin at screen 0.47\n  set bmargin at screen 0.08\n"
          << "  set key at screen 0.64, screen 0.47 left top Left reverse samplen 2\n"
          << "  set ylabel 'phase [deg]'\n  set yrange [*:*]\n  set ytics autofreq\n";
  std::vector<std::string> phase{"'" + file + "' using " + w +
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
  render_as_png_and_svg(gp, "bode" + suffix, kBodeFigure, drawing.str());
}

}  // namespace

std::vector<std::string> write_analyze_script(const std::filesystem::path& dir) {
  const json analysis = read_json_file(dir / "analysis.json");
  std::ostringstream gp;
  gp << "# analyze.gp: written by cosim from analysis.json, pole_zero.csv, root_locus.csv and\n"
     << "# bode.csv (each lifted loop's with its name). Restyle it and re-render with\n"
     << "# `gnuplot analyze.gp` in this folder.\n";
  std::vector<std::string> figures;
  for (const FigureLoop& loop : figure_loops(analysis)) {
    const Plane plane = plane_of(loop.analysis);
    write_pole_zero(gp, loop.analysis, plane, loop.suffix);
    write_bode(gp, dir, loop.analysis, loop.suffix);
    write_root_locus(gp, loop.analysis, plane, loop.suffix);
    for (const char* figure : {"pole_zero", "bode", "root_locus"})
      figures.push_back(figure + loop.suffix);
  }
  if (figures.empty())
    throw InputError((dir / "analysis.json").string() + ": no loop gain to draw");
  write_file_atomically(dir / "analyze.gp", gp.str());
  return figures;
}

}  // namespace cosim
