#include "app/analyze_command.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <numbers>
#include <optional>
#include <sstream>

#include "app/analysis_text.hpp"
#include "app/analyze_discrete.hpp"
#include "app/analyze_figures.hpp"
#include "app/lti_json.hpp"
#include "app/run_output.hpp"
#include "app/summary.hpp"
#include "cosim/analysis/frequency_specs.hpp"
#include "cosim/analysis/loop_gain.hpp"
#include "cosim/analysis/loop_poles.hpp"
#include "cosim/analysis/operating_point.hpp"
#include "cosim/assembly/scenario_run.hpp"
#include "cosim/core/error.hpp"
#include "cosim/core/text.hpp"
#include "cosim/engine/atomic_file.hpp"
#include "cosim/lti/frequency_response.hpp"
#include "cosim/lti/stability_margins.hpp"

namespace cosim {

namespace {

using nlohmann::json;

// ---- the analysis as JSON: the one source the text report is printed from ----

json optional_json(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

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

json gain_json(double gain) { return std::isinf(gain) ? json("infinite") : json(gain); }

json operating_point_json(const OperatingPoint& op) {
  json inputs = json::array(), drifting = json::array(), channels = json::array();
  for (const auto& in : op.inputs) {
    inputs.push_back({{"name", in.name}, {"value", in.value}, {"source", in.source}});
  }
  for (const auto& d : op.drifting) {
    drifting.push_back(
        {{"state", d.name},
         {"rate_per_s", std::isnan(d.rate_per_s) ? json(nullptr) : json(d.rate_per_s)}});
  }
  for (const auto& c : op.channels) {
    json modes = json::array();
    for (const auto& p : c.poles) {
      modes.push_back({{"re", p.pole.real()},
                       {"im", p.pole.imag()},
                       {"natural_frequency_rad_s", p.natural_frequency_rad_s},
                       {"damping", p.damping}});
    }
    channels.push_back(
        {{"input", c.input},
         {"transfer_function", transfer_function_json(c.G)},
         {"modes", modes},
         {"static_gain", gain_json(c.static_gain)},
         {"static_gain_db", c.static_gain == 0.0
                                ? json(nullptr)
                                : gain_json(20.0 * std::log10(std::abs(c.static_gain)))}});
  }
  return {{"output", op.output},
          {"inputs", inputs},
          {"states", op.state_names},
          {"equilibrium", op.state ? vector_json(*op.state) : json(nullptr)},
          {"drifting", drifting},
          {"A", matrix_json(op.model.A)},
          {"B", matrix_json(op.model.B)},
          {"C", matrix_json(op.model.C)},
          {"D", matrix_json(op.model.D)},
          {"channels", channels},
          {"notes", op.notes}};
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

// The scenario's frequency-domain specs checked on L, each with its worst value and where.
json frequency_specs_json(const std::vector<SpecCheck>& specs, const std::optional<LoopGain>& g) {
  json out = json::array();
  for (const SpecCheck& spec : specs) {
    if (!is_frequency_spec(spec)) continue;
    const FrequencySpecValue v =
        g ? evaluate_frequency_spec(spec, g->L)
          : FrequencySpecValue{std::nan(""), std::nullopt, "the loop has no loop gain"};
    const bool pass = spec.is_upper_bound ? v.value <= spec.bound : v.value >= spec.bound;
    out.push_back({{"metric", spec.metric},
                   {"label", metric_label(spec)},
                   {spec.is_upper_bound ? "max" : "min", spec.bound},
                   {"above_rad_s", optional_json(spec.above_rad_s)},
                   {"below_rad_s", optional_json(spec.below_rad_s)},
                   {"value", std::isnan(v.value) ? json(nullptr) : json(v.value)},
                   {"at_rad_s", optional_json(v.at_rad_s)},
                   {"pass", pass},
                   {"note", v.note}});
  }
  return out;
}

json controller_json(const ScenarioRun& run) {
  json c = run.controller_description();  // its loop poles are reported as closed_loop
  const LinearLoop& loop = run.linear_loop();
  if (loop.controller) c["transfer_function"] = transfer_function_json(*loop.controller);
  if (loop.feedback_gain) {
    c["feedback_gain"] = {{"states", loop.state_names},
                          {"K", vector_json(loop.feedback_gain->transpose())}};
  }
  return c;
}

// ---- the text report ----

std::string value_text(const json& v) {
  if (v.is_null()) return "none";
  if (v.is_string()) return v.get<std::string>();
  return number_text(v.get<double>());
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
  const std::string variable = tf.at("period").get<double>() > 0.0 ? "z" : "s";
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

void print_plant(std::ostream& out, const json& p) {
  out << "plant        continuous linear model from input " << p.at("input").get<std::string>()
      << " to output " << p.at("output").get<std::string>() << "\n";
  print_line(out, "states", joined(p.at("states").get<std::vector<std::string>>()));
  print_state_space(out, p, "");
  print_transfer_function(out, "P(s)", p.at("transfer_function"));
  print_line(out, "DC gain", value_text(p.at("dc_gain")));
  for (const auto& note : p.at("notes")) print_line(out, "note", note.get<std::string>());
}

void print_operating_point(std::ostream& out, const json& op) {
  out << "equilibrium  of the plant for constant inputs, the model around it over every input\n";
  std::vector<std::string> names;
  for (const auto& in : op.at("inputs")) {
    names.push_back(in.at("name").get<std::string>());
    print_line(out, "input",
               names.back() + " = " + number_text(in.at("value")) + " (" +
                   in.at("source").get<std::string>() + ")");
  }
  const json& x = op.at("equilibrium");
  for (std::size_t i = 0; i < op.at("states").size() && !x.is_null(); ++i) {
    print_line(out, i == 0 ? "state" : "",
               op["states"][i].get<std::string>() + " = " + number_text(x[i]));
  }
  for (const auto& d : op.at("drifting")) {
    print_line(out, "drifting",
               d.at("state").get<std::string>() + " at " + value_text(d.at("rate_per_s")) +
                   " per s (no rest value)");
  }
  for (const auto& note : op.at("notes")) print_line(out, "note", note.get<std::string>());
  print_line(out, "states", joined(op.at("states").get<std::vector<std::string>>()));
  print_line(out, "inputs", joined(names));
  print_state_space(out, op, "");
  for (const auto& c : op.at("channels")) {
    const std::string input = c.at("input").get<std::string>();
    std::string label = "G_" + input + "(s)";
    if (label.size() >= 13) label += " ";  // print_line pads to 13: keep a gap
    print_transfer_function(out, label, c.at("transfer_function"));
    for (const auto& m : c.at("modes")) {
      if (m.at("im").get<double>() < 0.0) continue;  // a pair is printed once
      print_line(out, "wn, zeta",
                 number_text(m.at("natural_frequency_rad_s")) + " rad/s, " +
                     number_text(m.at("damping")) + " (pole " +
                     roots_text({{"re", json::array({m["re"]})}, {"im", json::array({m["im"]})}}) +
                     ")");
    }
    const json& g = c.at("static_gain");
    print_line(out, "static gain",
               value_text(g) + (g.is_number() ? " (" + value_text(c.at("static_gain_db")) + " dB)"
                                              : std::string()));
  }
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
               "(" + polynomial_text(c_of_s.at("num"), "s") + ") / (" +
                   polynomial_text(c_of_s.at("den"), "s") + ")");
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

void print_frequency_specs(std::ostream& out, const json& specs) {
  out << "specs        frequency domain, on the loop gain\n";
  for (const auto& s : specs) {
    const bool upper = s.contains("max");
    std::string text = s.at("label").get<std::string>() + (upper ? " <= " : " >= ") +
                       number_text(s.at(upper ? "max" : "min")) + ": " + value_text(s.at("value"));
    if (!s.at("at_rad_s").is_null()) text += " at " + number_text(s["at_rad_s"]) + " rad/s";
    text += s.at("pass").get<bool>() ? "  PASS" : "  FAIL";
    if (!s.at("note").get<std::string>().empty()) text += " (" + s["note"].get<std::string>() + ")";
    print_line(out, "", text);
  }
}

void print_analysis(std::ostream& out, const json& a) {
  out << "scenario     " << a.at("scenario").get<std::string>() << "\n";
  print_plant(out, a.at("plant"));
  if (!a.at("operating_point").is_null()) print_operating_point(out, a["operating_point"]);
  if (!a.at("zoh").is_null()) print_zoh(out, a["zoh"]);
  if (!a.at("controller").is_null()) print_controller(out, a["controller"]);
  if (!a.at("closed_loop").is_null()) print_closed_loop(out, a["closed_loop"]);
  if (!a.at("loop_gain").is_null()) print_loop_gain(out, a["loop_gain"]);
  if (!a.at("specs").empty()) print_frequency_specs(out, a["specs"]);
}

// ---- bode.csv ----

// 100 points per decade. Discrete: the five decades below the Nyquist frequency pi/T,
// where the response ends. Continuous: three decades either side of the crossovers (or
// 0.01 to 1000 rad/s without any), widened to a decade beyond the given ends of the
// loop-gain specs' ranges so that each bound shows over its whole range.
std::vector<double> bode_grid(const TransferFunction& L, const std::vector<SpecCheck>& specs) {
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
    for (const SpecCheck& s : specs) {
      for (const auto& end : {s.above_rad_s, s.below_rad_s}) {
        if (end && *end > 0.0) {
          first = std::min(first, std::floor(std::log10(*end)) - 1.0);
          last = std::max(last, std::ceil(std::log10(*end)) + 1.0);
        }
      }
    }
  }
  return logspace(first, last,
                  static_cast<std::size_t>(std::lround((last - first) * kPerDecade)) + 1);
}

// With loop_gain_min / loop_gain_max specs, their bounds as columns min_bound_db and
// max_bound_db: the bound at each frequency their range covers, nan elsewhere.
void write_bode_csv(const TransferFunction& L, const std::vector<SpecCheck>& specs,
                    const std::filesystem::path& file) {
  const FrequencyResponse r = frequency_response(L, bode_grid(L, specs));
  const auto has = [&](const char* metric) {
    return std::any_of(specs.begin(), specs.end(),
                       [&](const SpecCheck& s) { return s.metric == metric; });
  };
  const bool lower = has("loop_gain_min"), upper = has("loop_gain_max");
  std::ostringstream csv;
  const auto write_bound = [&](bool is_lower, double w) {
    const double b = loop_gain_bound_db(specs, is_lower, w);
    if (std::isnan(b)) {
      csv << ",nan";
    } else {
      csv << "," << b;
    }
  };
  csv << std::setprecision(12) << "frequency_rad_s,magnitude_db,phase_deg"
      << (lower ? ",min_bound_db" : "") << (upper ? ",max_bound_db" : "") << "\n";
  for (std::size_t i = 0; i < r.frequency_rad_s.size(); ++i) {
    const double w = r.frequency_rad_s[i];
    csv << w << "," << r.magnitude_db[i] << "," << r.phase_deg[i];
    if (lower) write_bound(true, w);
    if (upper) write_bound(false, w);
    csv << "\n";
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
  const std::optional<LoopGain> gain = loop_gain(run);
  const std::optional<LoopPoles> poles = loop_poles(run);
  return {{"scenario", run.scenario().name},
          {"plant", plant_json(run)},
          {"operating_point", run.linear_loop().output_names.empty()
                                  ? json(nullptr)  // no continuous plant
                                  : operating_point_json(operating_point(run))},
          {"zoh", zoh_json},
          {"controller", c ? controller_json(run) : json(nullptr)},
          {"closed_loop", poles ? poles->to_json() : json(nullptr)},
          {"loop_gain", gain ? loop_gain_json(*gain) : json(nullptr)},
          {"specs", frequency_specs_json(run.scenario().specs, gain)}};
}

namespace {

// Where bode.csv goes, the folder created; throws InputError when there is no loop gain.
std::filesystem::path bode_file(const AnalyzeRequest& request, const ScenarioRun& run,
                                const std::optional<LoopGain>& gain) {
  if (!gain) {
    throw InputError(request.scenario_file.string() + (request.plot ? ": --plot" : ": --bode") +
                     ": the scenario's loop has no loop gain (no controller, or state feedback "
                     "over part of the states)");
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
  if (request.bode || request.plot) {
    const std::optional<LoopGain> gain = loop_gain(run);
    bode = bode_file(request, run, gain);
    write_bode_csv(gain->L, run.scenario().specs, *bode);
  }
  if (request.json) {
    out << analysis.dump(2) << "\n";
  } else {
    print_analysis(out, analysis);
    if (bode) out << "wrote        " << bode->string() << "\n";
  }
  if (request.plot) {
    // The figures' line would break the one JSON object --json prints.
    std::ostringstream quiet;
    write_analyze_figures(analysis, bode->parent_path(), request.json ? quiet : out);
  }
  return 0;
}

}  // namespace cosim
