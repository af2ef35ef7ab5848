#include "app/analysis_text.hpp"

#include <cmath>
#include <complex>
#include <iomanip>
#include <sstream>
#include <type_traits>

#include "app/controller_text.hpp"
#include "app/lti_text.hpp"
#include "cosim/analysis/run_metrics.hpp"
#include "cosim/core/eigen_conversions.hpp"
#include "cosim/core/text.hpp"
#include "cosim/lti/minimal_realization.hpp"

namespace cosim {

namespace {

using nlohmann::json;

constexpr int kLabelWidth = 13;

void title(std::ostream& out, const std::string& name, const std::string& text) {
  out << std::left << std::setw(kLabelWidth) << name << text << "\n";
}

void line(std::ostream& out, const std::string& label, const std::string& text) {
  // A label as wide as the column keeps a gap before its text.
  out << "  " << std::left << std::setw(kLabelWidth)
      << (label.size() >= kLabelWidth ? label + " " : label) << text << "\n";
}

// "[1, 0.5, 0.25]"
template <typename Values>
std::string list_text(const Values& values) {
  std::string text;
  for (const auto& v : values) {
    if constexpr (std::is_same_v<std::decay_t<decltype(v)>, double>) {
      text += (text.empty() ? "" : ", ") + number_text(v);
    } else {
      text += (text.empty() ? "" : ", ") + number_text(v);
    }
  }
  return "[" + text + "]";
}

std::string gain_text(double gain) { return std::isinf(gain) ? "infinite" : number_text(gain); }

void print_matrix(std::ostream& out, const std::string& label, const Eigen::MatrixXd& m) {
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    std::string row;
    for (Eigen::Index j = 0; j < m.cols(); ++j) {
      std::ostringstream cell;
      cell << std::right << std::setw(13) << number_text(m(i, j));
      row += cell.str();
    }
    line(out, i == 0 ? label : "", "[" + row + " ]");
  }
}

void print_state_space(std::ostream& out, const StateSpace& ss, const std::string& suffix) {
  print_matrix(out, "A" + suffix, ss.A);
  print_matrix(out, "B" + suffix, ss.B);
  print_matrix(out, "C" + suffix, ss.C);
  print_matrix(out, "D" + suffix, ss.D);
}

void print_transfer_function(std::ostream& out, const std::string& name,
                             const TransferFunction& tf) {
  const std::string variable = tf.is_discrete() ? "z" : "s";
  const ZeroPoleGain zpk = to_zero_pole_gain(tf);
  line(out, name,
       "(" + polynomial_text(tf.num, variable) + ") / (" + polynomial_text(tf.den, variable) + ")");
  line(out, "zeros", roots_text(zpk.zeros));
  line(out, "poles", roots_text(zpk.poles));
  line(out, "gain", number_text(zpk.gain));
}

// ---- a continuous plant's loop ----

void print_plant(std::ostream& out, const PlantModel& p) {
  title(out, "plant", "continuous linear model from input " + p.input + " to output " + p.output);
  line(out, "states", joined(p.states));
  print_state_space(out, p.model, "");
  line(out, "minimal",
       std::to_string(p.minimal_states) + " of " + std::to_string(p.model.states()) +
           " states controllable and observable; P(s) and the DC gain are theirs");
  if (!p.hidden_modes.empty()) {
    std::vector<std::string> modes;
    for (const std::complex<double>& m : p.hidden_modes) {
      const bool grows = std::find(p.growing_hidden_modes.begin(), p.growing_hidden_modes.end(),
                                   m) != p.growing_hidden_modes.end();
      modes.push_back(number_text(m) + (grows ? " (grows: no loop on this input and output "
                                                "stabilizes it)"
                                              : ""));
    }
    line(out, "left out", "s = " + joined(modes));
  }
  print_transfer_function(out, "P(s)", p.transfer_function);
  line(out, "DC gain", p.dc_gain ? number_text(*p.dc_gain) : "infinite");
  for (const auto& note : p.notes) line(out, "note", note);
}

void print_operating_point(std::ostream& out, const OperatingPoint& op) {
  title(out, "equilibrium",
        "of the plant for constant inputs, the model around it over every input");
  std::vector<std::string> names;
  for (const auto& in : op.inputs) {
    names.push_back(in.name);
    line(out, "input", in.name + " = " + number_text(in.value) + " (" + in.source + ")");
  }
  for (std::size_t i = 0; i < op.state_names.size() && op.state; ++i) {
    line(out, i == 0 ? "state" : "",
         op.state_names[i] + " = " + number_text((*op.state)[static_cast<Eigen::Index>(i)]));
  }
  for (const auto& d : op.drifting) {
    line(out, "drifting",
         d.name + " at " + (std::isnan(d.rate_per_s) ? "none" : number_text(d.rate_per_s)) +
             " per s (no rest value)");
  }
  for (const auto& note : op.notes) line(out, "note", note);
  line(out, "states", joined(op.state_names));
  line(out, "inputs", joined(names));
  print_state_space(out, op.model, "");
  for (const auto& c : op.channels) {
    print_transfer_function(out, "G_" + c.input + "(s)", c.G);
    for (const auto& m : c.poles) {
      if (m.pole.imag() < 0.0) continue;  // a pair is printed once
      line(out, "wn, zeta",
           number_text(m.natural_frequency_rad_s) + " rad/s, " + number_text(m.damping) +
               " (pole " + number_text(m.pole) + ")");
    }
    const double g = c.static_gain;
    line(out, "static gain",
         std::isinf(g)
             ? gain_text(g)
             : number_text(g) + " (" +
                   (g == 0.0 ? "-inf" : gain_text(20.0 * std::log10(std::abs(g)))) + " dB)");
  }
}

// Several controllers: one line each, outer loops first, with what each reads and follows.
void print_loops(std::ostream& out, const json& loops) {
  title(out, "controllers",
        std::to_string(loops.size()) + (loops_nest(loops) ? ", outer loops first" : ""));
  for (const json& l : loops) {
    std::string text = l.at("type").get<std::string>() + ", period " + number_text(l.at("period")) +
                       " s, reference " + l.at("reference").get<std::string>() + ", feedback " +
                       l.value("feedback", std::string("plant.output (the sensor)"));
    if (l.contains("command")) text += ", drives " + l["command"].get<std::string>();
    line(out, l.at("name").get<std::string>(), text);
  }
}

// "171.602 (theta), 15.1769 (omega)": gains on the states they multiply.
std::string gains_text(const Eigen::VectorXd& gains, const std::vector<std::string>& states) {
  std::string text;
  for (Eigen::Index i = 0; i < gains.size(); ++i) {
    text += (i == 0 ? "" : ", ") + number_text(gains[i]) + " (" +
            states.at(static_cast<std::size_t>(i)) + ")";
  }
  return text;
}

void print_controller(std::ostream& out, const ControllerModel& c,
                      const std::vector<std::string>& states) {
  const json& d = c.description;
  if (d.contains("loops")) return print_loops(out, d["loops"]);
  std::string text = d.at("type").get<std::string>();
  if (d.contains("period")) text += ", period " + number_text(d["period"]) + " s";
  // A design of K has a method; with K given only an observer's design may be there.
  if (d.contains("design") && d["design"].contains("method"))
    text += ", " + d["design"]["method"].get<std::string>();
  if (d.contains("discretize")) text += ", discretize " + d["discretize"].get<std::string>();
  title(out, "controller", text);
  const json& c_of_s = d.contains("design") ? d["design"].value("c_of_s", json()) : json();
  if (!c_of_s.is_null()) {
    const auto polynomial = [&](const char* key) {
      return polynomial_text(to_eigen(c_of_s.at(key).get<std::vector<double>>()), "s");
    };
    line(out, "C(s)", "(" + polynomial("num") + ") / (" + polynomial("den") + ")");
  }
  if (c.error_feedback) {
    print_transfer_function(out, c.error_feedback->is_discrete() ? "C(z)" : "C(s)",
                            *c.error_feedback);
  }
  // K on the states its description names (an observer's estimates), else the plant's.
  const auto gain_states = d.value("states", states);
  const auto gains_on_states = [&](const json& row) {
    return gains_text(to_eigen(row.get<std::vector<double>>()), gain_states);
  };
  if (c.feedback_gain) {
    line(out, "K", gains_text(*c.feedback_gain, states));
  } else if (d.contains("K") && d.contains("commands")) {
    const auto commands = d["commands"].get<std::vector<std::string>>();
    for (std::size_t i = 0; i < commands.size(); ++i) {
      line(out, "K " + commands[i], gains_on_states(d["K"].at(i)));  // a row per command
    }
  } else if (d.contains("K") && d["K"].size() == gain_states.size()) {
    line(out, "K", gains_on_states(d["K"]));
  } else if (d.contains("K")) {
    line(out, "K", description_value_text(d["K"]));
  }
  // One kr, or one per command with several.
  if (d.contains("kr")) line(out, "kr", description_value_text(d["kr"]));
  if (d.contains("observer")) line(out, "observer", description_entries_text(d["observer"]));
}

// lifted: several controllers' loop, over their common period (multirate_poles.hpp).
void print_closed_loop(std::ostream& out, const LoopPoles& l, bool lifted) {
  title(out, "closed loop",
        std::string(l.discrete ? "z" : "s") + "-plane poles " + roots_text(l.poles));
  if (lifted) {
    line(out, "period",
         number_text(l.period_s) +
             " s, the controllers' common period: z of the loop lifted over it");
  } else if (l.discrete) {
    line(out, "period", number_text(l.period_s) + " s");
  }
  line(out, "largest |p|", number_text(l.largest_magnitude()));
  line(out, "stable", l.stable() ? "yes" : "no");
  line(out, "verdict", l.verdict());
}

// L's coefficients, roots and margins, under its title.
void print_loop_gain_lines(std::ostream& out, const LoopGainAnalysis& g) {
  const std::string variable = g.gain.L.is_discrete() ? "z" : "s";
  print_transfer_function(out, "L(" + variable + ")", g.gain.L);
  const auto margin = [](const std::optional<double>& value, const char* unit,
                         const std::optional<double>& at) {
    if (!value) return std::string("none");
    return number_text(*value) + " " + unit + " at " + number_text(*at) + " rad/s";
  };
  line(out, "gain margin", margin(g.margins.gain_margin_db, "dB", g.margins.phase_crossover_rad_s));
  line(out, "phase margin",
       margin(g.margins.phase_margin_deg, "deg", g.margins.gain_crossover_rad_s));
}

void print_loop_gain(std::ostream& out, const LoopGainAnalysis& g) {
  const std::string variable = g.gain.L.is_discrete() ? "z" : "s";
  title(out, "loop gain", "L(" + variable + ") = " + g.gain.form + ", negative feedback");
  print_loop_gain_lines(out, g);
}

// Loop k of several, broken at its command with the loops inside and beside it closed and
// those outside it open (cascade_loop_gains.hpp).
// A single controller lifted (it has no name) is headed by its gain alone; one of several
// commands by the command, after the controller's name.
void print_cascade_loop(std::ostream& out, const CascadeLoopAnalysis& l) {
  const std::string called =
      l.name.empty() || l.command.empty() ? l.name + l.command : l.name + "." + l.command;
  const std::string head = called.empty() ? "" : called + ": ";
  if (!l.loop_gain) return title(out, "loop gain", head + "none: " + l.refusal);
  const std::string broken =
      l.command.empty() ? "broken at its command, the loops inside and beside closed"
                        : "broken at its command " + l.command +
                              ", its other commands and the loops inside and beside closed";
  title(out, "loop gain",
        head + "L(z) = " + l.loop_gain->gain.form + " at T = " + number_text(l.period_s) +
            " s, negative feedback, " + broken + ", the loops outside open");
  print_loop_gain_lines(out, *l.loop_gain);
}

// A controller broken at all its commands, at each of its ticks in T (cascade_loop_gains.hpp).
void print_return_difference(std::ostream& out, const ReturnDifference& d) {
  const std::string head = d.name.empty() ? "" : d.name + ": ";
  if (!d.least_singular_value) return title(out, "return diff", head + "none: " + d.refusal);
  const bool ticks = d.ticks > 1;
  title(out, "return diff",
        head + "I + L(z) at T = " + number_text(d.period_s) + " s, broken at " +
            (ticks ? "each of its " + std::to_string(d.ticks) + " ticks in T"
                   : std::string("all its commands at once")) +
            ", the loops inside and beside closed");
  line(out, "least sigma",
       number_text(*d.least_singular_value) + " at " + number_text(d.at_rad_s) + " rad/s");
  const double high = d.gain_margin_high_db();
  line(out, "margins",
       std::string(ticks ? "its gain at every tick" : "every command's gain") + " within [" +
           number_text(d.gain_margin_low_db()) + ", " +
           (std::isinf(high) ? std::string("inf") : number_text(high)) +
           "] dB, or its phase within +-" + number_text(d.phase_margin_deg()) +
           " deg, all at once");
}

void print_frequency_specs(std::ostream& out, const std::vector<FrequencySpecResult>& specs) {
  title(out, "specs", "frequency domain, on the loop gain");
  for (const FrequencySpecResult& s : specs) {
    std::string text = metric_label(s.spec) + (s.spec.is_upper_bound ? " <= " : " >= ") +
                       number_text(s.spec.bound) + ": " +
                       (std::isnan(s.value.value) ? "none" : number_text(s.value.value));
    if (s.value.at_rad_s) text += " at " + number_text(*s.value.at_rad_s) + " rad/s";
    text += s.pass ? "  PASS" : "  FAIL";
    if (!s.value.note.empty()) text += " (" + s.value.note + ")";
    line(out, "", text);
  }
}

// ---- a discrete plant ----

// "a_0 y(k) + a_1 y(k-1)" (delay) or "a_n y(k+n) + ... + a_0 y(k)" (forward).
std::string equation_side(const Eigen::VectorXd& c, const std::string& signal, bool forward) {
  std::string text;
  for (Eigen::Index i = 0; i < c.size(); ++i) {
    const double v = c[i];
    if (v == 0.0) continue;
    const long shift = forward ? static_cast<long>(c.size() - 1 - i) : -static_cast<long>(i);
    text += text.empty() ? (v < 0.0 ? "-" : "") : (v < 0.0 ? " - " : " + ");
    if (std::abs(v) != 1.0) text += number_text(std::abs(v)) + " ";
    text += signal + "(k" +
            (shift == 0 ? "" : (shift > 0 ? "+" : "-") + std::to_string(std::abs(shift))) + ")";
  }
  return text.empty() ? "0" : text;
}

void print_closed_form(std::ostream& out, const CheckedClosedForm& c) {
  line(out, "closed form", format_response(c.closed_form, c.name));
  if (c.closed_form.no_split_reason) {
    line(out, "split", "none: " + *c.closed_form.no_split_reason);
  } else {
    line(out, "transient", format_response(transient_part(c.closed_form), c.name + "_tr"));
    line(out, "steady state", format_response(steady_state_part(c.closed_form), c.name + "_ss"));
  }
  line(out, "sequence", list_text(c.sequence));
  line(out, "check", "closed form - recursion: max " + number_text(c.max_difference));
}

void print_response(std::ostream& out, const std::string& name, const DiscreteResponse& r) {
  title(out, name, r.of);
  if (r.forced) {
    print_transfer_function(out, "system", r.forced->system);
    for (const PoleTerm& t : r.forced->y_over_z.terms) {
      line(out, "residues",
           "pole " + number_text(t.pole) + " (multiplicity " + std::to_string(t.multiplicity()) +
               "): " + list_text(t.residues));
    }
  }
  print_closed_form(out, r.output);
  for (const CheckedClosedForm& x : r.states) {
    line(out, "state", format_response(x.closed_form, x.name));
    line(out, "", list_text(x.sequence));
  }
}

}  // namespace

void print_analysis(std::ostream& out, const LoopAnalysis& a) {
  title(out, "scenario", a.scenario);
  print_plant(out, a.plant);
  if (a.operating_point) print_operating_point(out, *a.operating_point);
  const bool several = a.controller && a.controller->description.contains("loops");
  if (a.zoh) {
    title(out, "zoh model",
          std::string("the plant sampled through a ") +
              (a.hold == HoldKind::zero_order ? "zero-order"
               : a.hold == HoldKind::triangle ? "triangle"
                                              : "first-order") +
              " hold, T = " + number_text(a.zoh->period_s) + " s" +
              (several ? " (the last controller's)" : "") +
              (a.delay_s > 0.0 ? ", computation delay " + number_text(a.delay_s) + " s" : ""));
    line(out, "states", joined(a.zoh_states));
    print_state_space(out, *a.zoh, "d");
    print_transfer_function(out, "P(z)", minimal_transfer_function(*a.zoh));
  }
  if (a.controller) print_controller(out, *a.controller, a.plant.states);
  if (a.closed_loop) print_closed_loop(out, *a.closed_loop, several);
  if (!a.closed_loop_refusal.empty()) title(out, "closed loop", "none: " + a.closed_loop_refusal);
  if (a.loop_gain) print_loop_gain(out, *a.loop_gain);
  if (several) {
    title(out, "loop gain",
          "none: several controllers have no one loop to break; each loop's own follows");
  }
  for (const CascadeLoopAnalysis& l : a.cascade_loops) print_cascade_loop(out, l);
  for (const ReturnDifference& d : a.return_differences) print_return_difference(out, d);
  if (!a.specs.empty()) print_frequency_specs(out, a.specs);
}

void print_analysis(std::ostream& out, const DiscreteAnalysis& a) {
  title(out, "scenario", a.scenario);
  title(out, "plant",
        "discrete, period " + (a.period_in_seconds ? number_text(a.period_s) + " s" : "1 sample") +
            ", " + std::to_string(a.samples) + " samples");
  print_transfer_function(out, "P(z)", a.plant);
  line(out, "forward",
       equation_side(a.forward.y_coefficients, "y", true) + " = " +
           equation_side(a.forward.u_coefficients, "u", true));
  line(out, "delay",
       equation_side(a.delay.y_coefficients, "y", false) + " = " +
           equation_side(a.delay.u_coefficients, "u", false));
  if (a.state_space) {
    title(out, "state space", "as given, x0 = " + list_text(a.x0));
    print_state_space(out, *a.state_space, "");
  }
  title(out, "realization",
        std::string("controllable canonical: C (zI - A)^-1 B + D = P(z) ") +
            (a.realizes ? "holds" : "DOES NOT hold") + " (relative error " +
            number_text(a.realization_error) + ")");
  print_state_space(out, a.realization, "");
  if (!a.plant_note.empty()) line(out, "note", a.plant_note);
  if (a.loop) {
    title(out, "controller", "unity feedback, e(k) = r(k) - y(k)");
    if (a.loop->desired_closed_loop) {
      print_transfer_function(out, "W(z) wanted", *a.loop->desired_closed_loop);
    }
    print_transfer_function(out, "C(z)", a.loop->controller);
    print_transfer_function(out, "T(z)", a.loop->closed_loop);
    line(out, "stable", a.loop->poles.stable() ? "yes" : "no");
  }
  title(out, "input", a.input ? input_formula(*a.input, a.input_name) : a.input_note);
  if (a.response) print_response(out, "response", *a.response);
  if (a.control) print_response(out, "control", *a.control);
  if (a.free) print_response(out, "free", *a.free);
}

}  // namespace cosim
