#include "app/analyze_discrete.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <numbers>
#include <optional>
#include <sstream>

#include "app/analysis_text.hpp"
#include "app/lti_json.hpp"
#include "cosim/analysis/loop_poles.hpp"
#include "cosim/assembly/scenario_run.hpp"
#include "cosim/core/eigen_conversions.hpp"
#include "cosim/core/error.hpp"
#include "cosim/engine/signal_samples.hpp"
#include "cosim/lti/difference_equation.hpp"
#include "cosim/lti/discrete_response.hpp"
#include "cosim/lti/realization.hpp"
#include "cosim/lti/state_space_response.hpp"

namespace cosim {

namespace {

using nlohmann::json;

json complex_json(std::complex<double> c) { return {{"re", c.real()}, {"im", c.imag()}}; }

// The scenario's input as c times a standard input, recognized from its samples (every one
// must agree), so that its closed form is exact; nullopt for any other sequence.
struct ScaledInput {
  DiscreteInput input;
  double scale;
};

std::optional<ScaledInput> recognize_input(const std::vector<double>& u) {
  if (u.size() < 3) return std::nullopt;
  double size = 1.0;
  for (const double v : u) size = std::max(size, std::abs(v));
  const auto matches = [&](const ScaledInput& c) {
    for (std::size_t k = 0; k < u.size(); ++k) {
      const double expected = c.scale * input_sample(c.input, static_cast<int>(k));
      if (!(std::abs(expected - u[k]) <= 1e-9 * size)) return false;
    }
    return true;
  };
  std::vector<ScaledInput> candidates{{DiscreteInput::impulse(), u[0]},
                                      {DiscreteInput::step(), u[0]},
                                      {DiscreteInput::ramp(), u[1]},
                                      {DiscreteInput::alternating(), u[0]}};
  if (u[0] != 0.0 && u[1] != 0.0) {
    candidates.push_back({DiscreteInput::geometric(u[1] / u[0]), u[0]});
  }
  if (u[0] == 0.0 && u[1] != 0.0 && std::abs(u[2] / (2.0 * u[1])) < 1.0) {
    const double w = std::acos(u[2] / (2.0 * u[1]));
    candidates.push_back({DiscreteInput::sine(w), u[1] / std::sin(w)});
  }
  for (const ScaledInput& c : candidates) {
    if (matches(c)) return c;
  }
  return std::nullopt;
}

std::string input_text(const ScaledInput& in, const std::string& name) {
  std::ostringstream s;
  s << std::setprecision(6) << name << "(k) = " << in.scale;
  switch (in.input.kind) {
    case DiscreteInput::Kind::impulse:
      s << " * delta(k)";
      break;
    case DiscreteInput::Kind::step:
      s << " (step)";
      break;
    case DiscreteInput::Kind::ramp:
      s << " * k";
      break;
    case DiscreteInput::Kind::alternating:
      s << " * (-1)^k";
      break;
    case DiscreteInput::Kind::geometric:
      s << " * (" << in.input.parameter << ")^k";
      break;
    case DiscreteInput::Kind::sine:
      s << " * sin(" << in.input.parameter << " k)";
      break;
  }
  return s.str();
}

ModalResponse scaled(ModalResponse r, double c) {
  for (Mode& m : r.modes) m.coefficient *= c;
  for (DelayedImpulse& i : r.impulses) i.coefficient *= c;
  return r;
}

std::string kind_name(DiscreteInput::Kind kind) {
  switch (kind) {
    case DiscreteInput::Kind::impulse:
      return "impulse";
    case DiscreteInput::Kind::step:
      return "step";
    case DiscreteInput::Kind::ramp:
      return "ramp";
    case DiscreteInput::Kind::alternating:
      return "alternating";
    case DiscreteInput::Kind::geometric:
      return "geometric";
    case DiscreteInput::Kind::sine:
      return "sine";
  }
  return "";
}

double max_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) d = std::max(d, std::abs(a[k] - b[k]));
  return d;
}

// A closed form with its sequence by recursion, the two compared sample by sample.
json closed_form_json(const ModalResponse& r, const std::vector<double>& sequence,
                      const std::string& name) {
  const std::vector<double> closed = samples(r, static_cast<int>(sequence.size()));
  json j{{"formula", format_response(r, name)},
         {"closed_form", closed},
         {"sequence", sequence},
         {"max_difference", max_difference(closed, sequence)}};
  if (r.no_split_reason) {
    j["no_split_reason"] = *r.no_split_reason;
  } else {
    j["transient"] = format_response(transient_part(r), name + "_tr");
    j["steady_state"] = format_response(steady_state_part(r), name + "_ss");
  }
  return j;
}

// y = G u from rest for u = c * input: residues of Y(z)/z, closed form, recursion.
json forced_json(const TransferFunction& g, const ScaledInput& u, int count,
                 const std::string& name) {
  const PartialFractions f = forced_response_fractions(g, u.input);
  json residues = json::array();
  for (const PoleTerm& t : f.terms) {
    json r = json::array();
    for (const auto& c : t.residues) r.push_back(complex_json(c * u.scale));
    residues.push_back(
        {{"pole", complex_json(t.pole)}, {"multiplicity", t.multiplicity()}, {"residues", r}});
  }
  std::vector<double> sequence = forced_response_sequence(g, u.input, count);
  for (double& v : sequence) v *= u.scale;
  json j = closed_form_json(scaled(forced_response(g, u.input), u.scale), sequence, name);
  j["transfer_function"] = transfer_function_json(g);
  j["y_over_z_residues"] = residues;
  j["y_over_z_direct"] = vector_json(f.direct * u.scale);
  return j;
}

std::vector<double> free_output(const StateSpace& ss, const Eigen::VectorXd& x0, int count) {
  return simulate(ss, x0, std::vector<double>(static_cast<std::size_t>(count), 0.0)).outputs;
}

// Each state x_i(k) as a closed form (the output row e_i') and as the recursion's sequence:
// free from x0 when input is null, else forced from x0 = 0 by c times the input.
json state_evolution(const StateSpace& ss, const Eigen::VectorXd& x0, const ScaledInput* input,
                     int count) {
  std::vector<double> u(static_cast<std::size_t>(count), 0.0);
  if (input) {
    for (int k = 0; k < count; ++k) {
      u[static_cast<std::size_t>(k)] = input->scale * input_sample(input->input, k);
    }
  }
  const StateTrajectory trajectory = simulate(ss, x0, u);
  json states = json::array();
  for (Eigen::Index i = 0; i < ss.states(); ++i) {
    const std::string name = "x" + std::to_string(i + 1);
    StateSpace row = ss;
    row.C = Eigen::RowVectorXd::Unit(ss.states(), i);
    row.D = Eigen::MatrixXd::Zero(1, 1);
    std::vector<double> sequence;
    for (int k = 0; k < count; ++k) {
      sequence.push_back(trajectory.states[static_cast<std::size_t>(k)][i]);
    }
    const ModalResponse closed =
        input ? scaled(forced_response(row, input->input), input->scale) : free_response(row, x0);
    json j = closed_form_json(closed, sequence, name);
    j["state"] = name;
    states.push_back(j);
  }
  return states;
}

json plant_json(const DiscreteScenario& d, const DiscretePlantSpec& spec) {
  const TransferFunction& P = d.plant();
  const ForwardDifferenceEquation fwd = to_forward_difference_equation(P);
  const DelayDifferenceEquation del = to_delay_difference_equation(P);
  const StateSpace canonical = to_state_space(P);
  json j{{"transfer_function", transfer_function_json(P)},
         {"forward_difference_equation",
          {{"y", vector_json(fwd.y_coefficients)}, {"u", vector_json(fwd.u_coefficients)}}},
         {"delay_difference_equation",
          {{"y", vector_json(del.y_coefficients)}, {"u", vector_json(del.u_coefficients)}}},
         {"realization", state_space_json(canonical)}};
  j["realization"]["form"] = "controllable canonical";
  j["realization"]["error"] = realization_error(canonical, P);
  j["realization"]["realizes"] = realizes(canonical, P);
  if (d.plant_state_space()) {
    j["state_space"] = state_space_json(*d.plant_state_space());
    j["state_space"]["x0"] = vector_json(spec.x0);
  }
  const auto nonzero = [](const std::vector<double>& v) {
    return std::any_of(v.begin(), v.end(), [](double x) { return x != 0.0; });
  };
  if (nonzero(spec.initial_y) || nonzero(spec.past_y) || nonzero(spec.past_u)) {
    j["note"] =
        "the difference equation starts from given initial values; the closed forms below are "
        "from rest (the run's trace includes the initial values)";
  }
  return j;
}

}  // namespace

json analyze_discrete(const ScenarioRun& run) {
  const DiscreteScenario& d = *run.discrete();
  const Scenario& s = run.scenario();
  const int count = static_cast<int>(d.samples());
  json a{{"period", d.period_s()},
         {"time_unit", s.discrete_plant->period_s ? "s" : "samples"},
         {"samples", count},
         {"plant", plant_json(d, *s.discrete_plant)}};
  const std::optional<ScaledInput> r =
      recognize_input(signal_samples(*s.setpoint, d.period_s(), d.samples()));
  const std::string input_name = d.controller() ? "r" : "u";
  a["input"] = r ? json{{"kind", kind_name(r->input.kind)},
                        {"scale", r->scale},
                        {"parameter", r->input.parameter},
                        {"text", input_text(*r, input_name)}}
                 : json(nullptr);
  if (!r) {
    a["input_note"] =
        "the set-point is not c times an impulse, step, ramp k, (-1)^k, a^k or sin(w k) "
        "from k = 0: no closed form (the run's trace has the sequence)";
  }
  if (d.controller()) {
    const TransferFunction closed = unity_feedback(series(*d.controller(), d.plant()));
    json c{{"transfer_function", transfer_function_json(*d.controller())},
           {"closed_loop", transfer_function_json(closed)},
           {"loop_poles", loop_poles(run)->to_json()}};
    // A deadbeat design's wanted closed loop W(z), as its design reports it.
    const json& design = d.controller_description().value("design", json::object());
    if (design.contains("closed_loop")) {
      const json& w = design["closed_loop"];
      c["desired_closed_loop"] = transfer_function_json(
          make_transfer_function(to_eigen(w.at("num").get<std::vector<double>>()),
                                 to_eigen(w.at("den").get<std::vector<double>>()), d.period_s()));
    }
    a["controller"] = c;
    if (r) {
      a["response"] = forced_json(closed, *r, count, "y");
      a["response"]["of"] = "y = T r, T = C P / (1 + C P)";
      a["control"] = forced_json(feedback(*d.controller(), d.plant()), *r, count, "u");
      a["control"]["of"] = "u = C / (1 + C P) r";
    }
  } else if (r) {
    a["response"] = forced_json(d.plant(), *r, count, "y");
    a["response"]["of"] = d.plant_state_space() ? "forced: y = C (zI - A)^-1 B u + D u from x = 0"
                                                : "y = P u from rest";
  }
  if (d.plant_state_space()) {
    const StateSpace& ss = *d.plant_state_space();
    const Eigen::VectorXd& x0 = s.discrete_plant->x0;
    a["free"] = closed_form_json(free_response(ss, x0), free_output(ss, x0, count), "y");
    a["free"]["of"] = "free: y = C A^k x0";
    a["free"]["states"] = state_evolution(ss, x0, nullptr, count);
    if (r && !d.controller()) {
      a["response"]["states"] = state_evolution(ss, Eigen::VectorXd::Zero(x0.size()), &*r, count);
    }
  }
  return {{"scenario", s.name}, {"discrete", a}};
}

namespace {

std::string complex_text(const json& c) {
  const double re = c.at("re"), im = c.at("im");
  if (im == 0.0) return number_text(re);
  return number_text(re) + (im < 0.0 ? " - " : " + ") + number_text(std::abs(im)) + "j";
}

std::string list_text(const json& values) {
  std::string text;
  for (const auto& v : values) {
    text += (text.empty() ? "" : ", ") + (v.is_object() ? complex_text(v) : number_text(v));
  }
  return "[" + text + "]";
}

// "a_0 y(k) + a_1 y(k-1)" (delay) or "a_n y(k+n) + ... + a_0 y(k)" (forward).
std::string equation_side(const json& c, const std::string& signal, bool forward) {
  std::string text;
  for (std::size_t i = 0; i < c.size(); ++i) {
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

void line(std::ostream& out, const std::string& label, const std::string& text) {
  out << "  " << std::left << std::setw(14) << label << text << "\n";
}

void print_tf(std::ostream& out, const std::string& name, const json& tf) {
  line(out, name,
       "(" + polynomial_text(tf.at("num"), "z") + ") / (" + polynomial_text(tf.at("den"), "z") +
           ")");
  line(out, "zeros", roots_text(tf.at("zeros")));
  line(out, "poles", roots_text(tf.at("poles")));
}

void print_matrices(std::ostream& out, const json& ss) {
  for (const char* m : {"A", "B", "C", "D"}) {
    std::string rows;
    for (const auto& row : ss.at(m)) rows += (rows.empty() ? "" : "; ") + list_text(row);
    line(out, m, "[" + rows + "]");
  }
}

void print_response(std::ostream& out, const std::string& title, const json& r) {
  out << title << "  " << r.at("of").get<std::string>() << "\n";
  if (r.contains("transfer_function")) print_tf(out, "system", r["transfer_function"]);
  if (r.contains("y_over_z_residues")) {
    for (const auto& t : r["y_over_z_residues"]) {
      line(out, "residues",
           "pole " + complex_text(t.at("pole")) + " (multiplicity " +
               std::to_string(t.at("multiplicity").get<int>()) +
               "): " + list_text(t.at("residues")));
    }
  }
  line(out, "closed form", r.at("formula").get<std::string>());
  if (r.contains("no_split_reason")) {
    line(out, "split", "none: " + r["no_split_reason"].get<std::string>());
  } else {
    line(out, "transient", r.at("transient").get<std::string>());
    line(out, "steady state", r.at("steady_state").get<std::string>());
  }
  line(out, "sequence", list_text(r.at("sequence")));
  line(out, "check", "closed form - recursion: max " + number_text(r.at("max_difference")));
  if (r.contains("states")) {
    for (const auto& x : r["states"]) {
      line(out, "state", x.at("formula").get<std::string>());
      line(out, "", list_text(x.at("sequence")));
    }
  }
}

}  // namespace

void print_discrete_analysis(std::ostream& out, const json& analysis) {
  const json& a = analysis.at("discrete");
  out << "scenario     " << analysis.at("scenario").get<std::string>() << "\n";
  out << "plant        discrete, period "
      << (a.at("time_unit") == "s" ? number_text(a.at("period")) + " s" : "1 sample") << ", "
      << a.at("samples").get<int>() << " samples\n";
  const json& p = a.at("plant");
  print_tf(out, "P(z)", p.at("transfer_function"));
  const json& fwd = p.at("forward_difference_equation");
  line(out, "forward",
       equation_side(fwd.at("y"), "y", true) + " = " + equation_side(fwd.at("u"), "u", true));
  const json& del = p.at("delay_difference_equation");
  line(out, "delay",
       equation_side(del.at("y"), "y", false) + " = " + equation_side(del.at("u"), "u", false));
  if (p.contains("state_space")) {
    out << "state space  as given, x0 = " << list_text(p["state_space"].at("x0")) << "\n";
    print_matrices(out, p["state_space"]);
  }
  const json& real = p.at("realization");
  out << "realization  controllable canonical: C (zI - A)^-1 B + D = P(z) "
      << (real.at("realizes").get<bool>() ? "holds" : "DOES NOT hold") << " (relative error "
      << number_text(real.at("error")) << ")\n";
  print_matrices(out, real);
  if (p.contains("note")) line(out, "note", p["note"].get<std::string>());
  if (a.contains("controller")) {
    const json& c = a["controller"];
    out << "controller   unity feedback, e(k) = r(k) - y(k)\n";
    if (c.contains("desired_closed_loop")) print_tf(out, "W(z) wanted", c["desired_closed_loop"]);
    print_tf(out, "C(z)", c.at("transfer_function"));
    print_tf(out, "T(z)", c.at("closed_loop"));
    line(out, "stable", c.at("loop_poles").at("stable").get<bool>() ? "yes" : "no");
  }
  if (a.at("input").is_null()) {
    line(out, "input", a.at("input_note").get<std::string>());
  } else {
    out << "input        " << a["input"].at("text").get<std::string>() << "\n";
  }
  if (a.contains("response")) print_response(out, "response    ", a["response"]);
  if (a.contains("control")) print_response(out, "control     ", a["control"]);
  if (a.contains("free")) print_response(out, "free        ", a["free"]);
}

int analyze_discrete_command(const AnalyzeRequest& request, const ScenarioRun& run,
                             std::ostream& out) {
  if (request.bode || request.plot) {
    throw InputError(request.scenario_file.string() + (request.plot ? ": --plot" : ": --bode") +
                     ": not available for a discrete plant yet (its report is text and JSON; "
                     "`cosim run --plot` draws its response)");
  }
  const json analysis = analyze_discrete(run);
  if (request.json) {
    out << analysis.dump(2) << "\n";
  } else {
    print_discrete_analysis(out, analysis);
  }
  return 0;
}

}  // namespace cosim
