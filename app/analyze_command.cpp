#include "app/analyze_command.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <numbers>
#include <optional>
#include <sstream>

#include "app/analyze_discrete.hpp"
#include "app/run_output.hpp"
#include "app/scenario_run.hpp"
#include "engine/atomic_file.hpp"
#include "engine/error.hpp"
#include "lti/discretize.hpp"
#include "lti/frequency_response.hpp"
#include "lti/stability_margins.hpp"

namespace cosim {

namespace {

using nlohmann::json;

// ---- the analysis as JSON: the one source the text report is printed from ----

json vector_json(const Eigen::VectorXd& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

// Matrices are arrays of rows, a column vector included.
json matrix_json(const Eigen::MatrixXd& m) {
  json rows = json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) rows.push_back(vector_json(m.row(i).transpose()));
  return rows;
}

json roots_json(const Roots& roots) {
  json re = json::array(), im = json::array();
  for (const auto& r : roots) {
    re.push_back(r.real());
    im.push_back(r.imag());
  }
  return {{"re", re}, {"im", im}};
}

json optional_json(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

json transfer_function_json(const TransferFunction& tf) {
  const ZeroPoleGain zpk = to_zero_pole_gain(tf);
  return {{"num", vector_json(tf.num)},     {"den", vector_json(tf.den)},
          {"period", tf.period_s},          {"zeros", roots_json(zpk.zeros)},
          {"poles", roots_json(zpk.poles)}, {"gain", zpk.gain}};
}

json state_space_json(const StateSpace& ss) {
  return {{"A", matrix_json(ss.A)},
          {"B", matrix_json(ss.B)},
          {"C", matrix_json(ss.C)},
          {"D", matrix_json(ss.D)},
          {"transfer_function", transfer_function_json(to_transfer_function(ss))}};
}

// From the state-space model, because the transfer function's denominator carries the
// rounding noise of det(sI - A): an integrator's pole comes out near, not at, s = 0. JSON
// has no infinity, so an integrating plant's gain is the string "infinite".
json dc_gain_json(const StateSpace& ss) {
  try {
    return dc_gain(ss)(0, 0);
  } catch (const InputError&) {
    return "infinite";
  }
}

json plant_json(const ScenarioRun& run) {
  const LinearLoop& loop = run.linear_loop();
  json j = state_space_json(loop.plant);
  j["states"] = loop.state_names;
  j["input"] = loop.command;
  j["output"] = run.scenario().plant.output.value;
  j["dc_gain"] = dc_gain_json(loop.plant);
  j["notes"] = run.plant().linearization_notes();
  return j;
}

// The loop broken where the controller meets the plant, with negative feedback, as the
// margins read it.
struct LoopGain {
  TransferFunction L;
  std::string form;
};

std::optional<LoopGain> loop_gain(const LinearLoop& loop, const std::optional<StateSpace>& zoh) {
  if (loop.feedback_gain && zoh) {
    // At the plant input: u = -K x, so L(z) = K (zI - Ad)^-1 Bd.
    const StateSpace broken{zoh->A, zoh->B, *loop.feedback_gain, Eigen::MatrixXd::Zero(1, 1),
                            zoh->period_s};
    return LoopGain{to_transfer_function(broken), "K (zI - Ad)^-1 Bd"};
  }
  if (loop.controller && zoh) {
    return LoopGain{series(*loop.controller, to_transfer_function(*zoh)), "C(z) P_zoh(z)"};
  }
  if (loop.controller) {
    return LoopGain{series(*loop.controller, to_transfer_function(loop.plant)), "C(s) P(s)"};
  }
  return std::nullopt;
}

// The discrete loop sees the plant through the hold; the analog baseline does not.
std::optional<StateSpace> zoh_model(const ScenarioRun& run) {
  const auto& c = run.scenario().controller;
  const LinearLoop& loop = run.linear_loop();
  if (!c || (loop.controller && !loop.controller->is_discrete())) return std::nullopt;
  return c2d(loop.plant, c->period_s, DiscretizationMethod::zoh);
}

json loop_gain_json(const LoopGain& g) {
  const StabilityMargins m = stability_margins(g.L);
  return {{"form", g.form},
          {"transfer_function", transfer_function_json(g.L)},
          {"gain_margin_db", optional_json(m.gain_margin_db)},
          {"gain_margin", optional_json(m.gain_margin)},
          {"phase_crossover_rad_s", optional_json(m.phase_crossover_rad_s)},
          {"phase_margin_deg", optional_json(m.phase_margin_deg)},
          {"gain_crossover_rad_s", optional_json(m.gain_crossover_rad_s)}};
}

json controller_json(const ScenarioRun& run) {
  json c = run.controller_description();
  c.erase("closed_loop_poles");  // reported once, as closed_loop
  const LinearLoop& loop = run.linear_loop();
  if (loop.controller) c["transfer_function"] = transfer_function_json(*loop.controller);
  if (loop.feedback_gain) {
    c["feedback_gain"] = {{"states", loop.state_names},
                          {"K", vector_json(loop.feedback_gain->transpose())}};
  }
  return c;
}

// ---- the text report ----

std::string number_text(double v) {
  std::ostringstream s;
  s << std::setprecision(6) << v;
  return s.str();
}

std::string value_text(const json& v) {
  if (v.is_null()) return "none";
  if (v.is_string()) return v.get<std::string>();
  return number_text(v.get<double>());
}

// "2 s^2 - 3 s + 1", skipping zero coefficients.
std::string polynomial_text(const json& coefficients, char variable) {
  const std::size_t n = coefficients.size();
  std::string text;
  for (std::size_t i = 0; i < n; ++i) {
    const double c = coefficients[i];
    const std::size_t power = n - 1 - i;
    if (c == 0.0 && !(text.empty() && power == 0)) continue;
    if (text.empty()) {
      text += c < 0.0 ? "-" : "";
    } else {
      text += c < 0.0 ? " - " : " + ";
    }
    const bool unit = std::abs(c) == 1.0 && power > 0;
    if (!unit) text += number_text(std::abs(c)) + (power > 0 ? " " : "");
    if (power > 0) text += std::string(1, variable);
    if (power > 1) text += "^" + std::to_string(power);
  }
  return text;
}

std::string roots_text(const json& roots) {
  if (roots.at("re").empty()) return "none";
  std::string text;
  for (std::size_t i = 0; i < roots.at("re").size(); ++i) {
    const double re = roots["re"][i], im = roots["im"][i];
    text += (text.empty() ? "" : ", ") + number_text(re);
    if (im != 0.0) text += (im < 0.0 ? "-" : "+") + number_text(std::abs(im)) + "j";
  }
  return text;
}

void print_line(std::ostream& out, const std::string& label, const std::string& text) {
  out << "  " << std::left << std::setw(13) << label << text << "\n";
}

void print_matrix(std::ostream& out, const std::string& label, const json& rows) {
  for (std::size_t i = 0; i < rows.size(); ++i) {
    std::string row;
    for (const auto& v : rows[i]) {
      std::ostringstream cell;
      cell << std::right << std::setw(13) << number_text(v);
      row += cell.str();
    }
    print_line(out, i == 0 ? label : "", "[" + row + " ]");
  }
}

void print_transfer_function(std::ostream& out, const std::string& name, const json& tf) {
  const char variable = tf.at("period").get<double>() > 0.0 ? 'z' : 's';
  print_line(out, name,
             "(" + polynomial_text(tf.at("num"), variable) + ") / (" +
                 polynomial_text(tf.at("den"), variable) + ")");
  print_line(out, "zeros", roots_text(tf.at("zeros")));
  print_line(out, "poles", roots_text(tf.at("poles")));
  print_line(out, "gain", number_text(tf.at("gain")));
}

void print_state_space(std::ostream& out, const json& ss, const std::string& suffix) {
  print_matrix(out, "A" + suffix, ss.at("A"));
  print_matrix(out, "B" + suffix, ss.at("B"));
  print_matrix(out, "C" + suffix, ss.at("C"));
  print_matrix(out, "D" + suffix, ss.at("D"));
}

std::string joined(const json& names) {
  std::string text;
  for (const auto& n : names) text += (text.empty() ? "" : ", ") + n.get<std::string>();
  return text;
}

void print_plant(std::ostream& out, const json& p) {
  out << "plant        continuous linear model from input " << p.at("input").get<std::string>()
      << " to output " << p.at("output").get<std::string>() << "\n";
  print_line(out, "states", joined(p.at("states")));
  print_state_space(out, p, "");
  print_transfer_function(out, "P(s)", p.at("transfer_function"));
  print_line(out, "DC gain", value_text(p.at("dc_gain")));
  for (const auto& note : p.at("notes")) print_line(out, "note", note.get<std::string>());
}

void print_zoh(std::ostream& out, const json& z) {
  out << "zoh model    the plant sampled through a zero-order hold, T = "
      << number_text(z.at("period")) << " s\n";
  print_state_space(out, z, "d");
  print_transfer_function(out, "P(z)", z.at("transfer_function"));
}

void print_controller(std::ostream& out, const json& c) {
  out << "controller   " << c.at("type").get<std::string>();
  if (c.contains("period")) out << ", period " << number_text(c["period"]) << " s";
  if (c.contains("design")) out << ", " << c["design"].at("method").get<std::string>();
  if (c.contains("discretize")) out << ", discretize " << c["discretize"].get<std::string>();
  out << "\n";
  const json& c_of_s = c.contains("design") ? c["design"].value("c_of_s", json()) : json();
  if (!c_of_s.is_null()) {
    print_line(out, "C(s)",
               "(" + polynomial_text(c_of_s.at("num"), 's') + ") / (" +
                   polynomial_text(c_of_s.at("den"), 's') + ")");
  }
  if (c.contains("transfer_function")) {
    const bool discrete = c["transfer_function"].at("period").get<double>() > 0.0;
    print_transfer_function(out, discrete ? "C(z)" : "C(s)", c["transfer_function"]);
  }
  if (c.contains("feedback_gain")) {
    const json& fb = c["feedback_gain"];
    std::string text;
    for (std::size_t i = 0; i < fb.at("K").size(); ++i) {
      text += (i == 0 ? "" : ", ") + number_text(fb["K"][i]) + " (" +
              fb.at("states")[i].get<std::string>() + ")";
    }
    print_line(out, "K", text);
  } else if (c.contains("K")) {
    print_line(out, "K", c["K"].dump());
  }
  if (c.contains("kr")) print_line(out, "kr", number_text(c["kr"]));
}

void print_closed_loop(std::ostream& out, const json& l) {
  out << "closed loop  " << l.at("plane").get<std::string>() << "-plane poles " << roots_text(l)
      << "\n";
  print_line(out, "largest |p|", number_text(l.at("largest_magnitude")));
  print_line(out, "stable", l.at("stable").get<bool>() ? "yes" : "no");
}

void print_loop_gain(std::ostream& out, const json& g) {
  const bool discrete = g.at("transfer_function").at("period").get<double>() > 0.0;
  out << "loop gain    L(" << (discrete ? "z" : "s") << ") = " << g.at("form").get<std::string>()
      << ", negative feedback\n";
  print_transfer_function(out, discrete ? "L(z)" : "L(s)", g.at("transfer_function"));
  const auto margin = [&](const char* value, const char* unit, const char* at) {
    if (g.at(value).is_null()) return std::string("none");
    return number_text(g[value]) + " " + unit + " at " + number_text(g.at(at)) + " rad/s";
  };
  print_line(out, "gain margin", margin("gain_margin_db", "dB", "phase_crossover_rad_s"));
  print_line(out, "phase margin", margin("phase_margin_deg", "deg", "gain_crossover_rad_s"));
}

void print_analysis(std::ostream& out, const json& a) {
  out << "scenario     " << a.at("scenario").get<std::string>() << "\n";
  print_plant(out, a.at("plant"));
  if (!a.at("zoh").is_null()) print_zoh(out, a["zoh"]);
  if (!a.at("controller").is_null()) print_controller(out, a["controller"]);
  if (!a.at("closed_loop").is_null()) print_closed_loop(out, a["closed_loop"]);
  if (!a.at("loop_gain").is_null()) print_loop_gain(out, a["loop_gain"]);
}

// ---- bode.csv ----

// 100 points per decade. Discrete: the five decades below the Nyquist frequency pi/T,
// where the response ends. Continuous: three decades either side of the crossovers (or
// 0.01 to 1000 rad/s without any), wide enough for bounds far from crossover.
std::vector<double> bode_grid(const TransferFunction& L) {
  constexpr double kPerDecade = 100.0;
  double first = -2.0, last = 3.0;
  if (L.is_discrete()) {
    last = std::log10(std::numbers::pi / L.period_s);
    first = last - 5.0;
  } else {
    const StabilityMargins m = stability_margins(L);
    std::vector<double> crossovers;
    for (const auto& w : {m.gain_crossover_rad_s, m.phase_crossover_rad_s}) {
      if (w) crossovers.push_back(std::log10(*w));
    }
    if (!crossovers.empty()) {
      first = std::floor(*std::min_element(crossovers.begin(), crossovers.end())) - 3.0;
      last = std::ceil(*std::max_element(crossovers.begin(), crossovers.end())) + 3.0;
    }
  }
  return logspace(first, last,
                  static_cast<std::size_t>(std::lround((last - first) * kPerDecade)) + 1);
}

void write_bode_csv(const TransferFunction& L, const std::filesystem::path& file) {
  const FrequencyResponse r = frequency_response(L, bode_grid(L));
  std::ostringstream csv;
  csv << std::setprecision(12) << "frequency_rad_s,magnitude_db,phase_deg\n";
  for (std::size_t i = 0; i < r.frequency_rad_s.size(); ++i) {
    csv << r.frequency_rad_s[i] << "," << r.magnitude_db[i] << "," << r.phase_deg[i] << "\n";
  }
  write_file_atomically(file, csv.str());
}

}  // namespace

json analyze(const ScenarioRun& run) {
  const auto& c = run.scenario().controller;
  const std::optional<StateSpace> zoh = zoh_model(run);
  json zoh_json = nullptr;
  if (zoh) {
    zoh_json = state_space_json(*zoh);
    zoh_json["period"] = zoh->period_s;
  }
  const std::optional<LoopGain> gain = loop_gain(run.linear_loop(), zoh);
  return {{"scenario", run.scenario().name},
          {"plant", plant_json(run)},
          {"zoh", zoh_json},
          {"controller", c ? controller_json(run) : json(nullptr)},
          {"closed_loop", run.loop_poles() ? run.loop_poles()->to_json() : json(nullptr)},
          {"loop_gain", gain ? loop_gain_json(*gain) : json(nullptr)}};
}

namespace {

// Where bode.csv goes, the folder created; throws InputError when there is no loop gain.
std::filesystem::path bode_file(const AnalyzeRequest& request, const ScenarioRun& run,
                                const std::optional<LoopGain>& gain) {
  if (!gain) {
    throw InputError(request.scenario_file.string() +
                     ": --bode: the scenario's loop has no loop gain (no controller, or state "
                     "feedback over part of the states)");
  }
  const std::filesystem::path dir =
      request.out_dir.value_or(std::filesystem::path("results") / run.scenario().name);
  create_output_folder(dir);
  return dir / "bode.csv";
}

}  // namespace

int analyze_command(const AnalyzeRequest& request, std::ostream& out) {
  const ScenarioRun run(load_scenario(request.scenario_file, request.overrides));
  if (run.discrete()) return analyze_discrete_command(request, run, out);
  const json analysis = analyze(run);
  std::optional<std::filesystem::path> bode;
  if (request.bode) {
    const std::optional<LoopGain> gain = loop_gain(run.linear_loop(), zoh_model(run));
    bode = bode_file(request, run, gain);
    write_bode_csv(gain->L, *bode);
  }
  if (request.json) {
    out << analysis.dump(2) << "\n";
  } else {
    print_analysis(out, analysis);
    if (bode) out << "wrote        " << bode->string() << "\n";
  }
  return 0;
}

}  // namespace cosim
