#include "cosim/analysis/discrete_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "cosim/assembly/scenario_run.hpp"
#include "cosim/core/eigen_conversions.hpp"
#include "cosim/engine/signal_samples.hpp"
#include "cosim/lti/realization.hpp"
#include "cosim/lti/state_space_response.hpp"

namespace cosim {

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

namespace {

struct InputText {
  std::string kind;     // its name
  std::string formula;  // what multiplies c in u(k) = c ...
};

InputText input_text(const DiscreteInput& in) {
  std::ostringstream parameter;
  parameter << std::setprecision(6) << in.parameter;
  switch (in.kind) {
    case DiscreteInput::Kind::impulse:
      return {"impulse", " * delta(k)"};
    case DiscreteInput::Kind::step:
      return {"step", " (step)"};
    case DiscreteInput::Kind::ramp:
      return {"ramp", " * k"};
    case DiscreteInput::Kind::alternating:
      return {"alternating", " * (-1)^k"};
    case DiscreteInput::Kind::geometric:
      return {"geometric", " * (" + parameter.str() + ")^k"};
    case DiscreteInput::Kind::sine:
      return {"sine", " * sin(" + parameter.str() + " k)"};
  }
  return {};
}

}  // namespace

std::string input_kind_name(const DiscreteInput& input) { return input_text(input).kind; }

std::string input_formula(const ScaledInput& in, const std::string& name) {
  std::ostringstream s;
  s << std::setprecision(6) << name << "(k) = " << in.scale << input_text(in.input).formula;
  return s.str();
}

namespace {

ModalResponse scaled(ModalResponse r, double c) {
  for (Mode& m : r.modes) m.coefficient *= c;
  for (DelayedImpulse& i : r.impulses) i.coefficient *= c;
  return r;
}

PartialFractions scaled(PartialFractions f, double c) {
  for (PoleTerm& t : f.terms) {
    for (auto& r : t.residues) r *= c;
  }
  f.direct *= c;
  return f;
}

CheckedClosedForm checked(const std::string& name, ModalResponse closed_form,
                          std::vector<double> sequence) {
  std::vector<double> closed = samples(closed_form, static_cast<int>(sequence.size()));
  double difference = 0.0;
  for (std::size_t k = 0; k < closed.size(); ++k) {
    difference = std::max(difference, std::abs(closed[k] - sequence[k]));
  }
  return {name, std::move(closed_form), std::move(closed), std::move(sequence), difference};
}

// y = G u from rest for u = c * input: residues of Y(z)/z, closed form, recursion.
DiscreteResponse forced(const std::string& of, const TransferFunction& g, const ScaledInput& u,
                        int count, const std::string& name) {
  std::vector<double> sequence = forced_response_sequence(g, u.input, count);
  for (double& v : sequence) v *= u.scale;
  return {of,
          ForcedTerms{g, scaled(forced_response_fractions(g, u.input), u.scale)},
          checked(name, scaled(forced_response(g, u.input), u.scale), std::move(sequence)),
          {}};
}

// Each state x_i(k) as a closed form (the output row e_i') and as the recursion's
// trajectory: free from x0 when input is null, else forced from x0 = 0 by c times the input.
std::vector<CheckedClosedForm> state_evolution(const StateSpace& ss, const Eigen::VectorXd& x0,
                                               const ScaledInput* input,
                                               const StateTrajectory& trajectory, int count) {
  std::vector<CheckedClosedForm> states;
  for (Eigen::Index i = 0; i < ss.states(); ++i) {
    StateSpace row = ss;
    row.C = Eigen::RowVectorXd::Unit(ss.states(), i);
    row.D = Eigen::MatrixXd::Zero(1, 1);
    std::vector<double> sequence;
    for (int k = 0; k < count; ++k) {
      sequence.push_back(trajectory.states[static_cast<std::size_t>(k)][i]);
    }
    ModalResponse closed =
        input ? scaled(forced_response(row, input->input), input->scale) : free_response(row, x0);
    states.push_back(checked("x" + std::to_string(i + 1), std::move(closed), std::move(sequence)));
  }
  return states;
}

DiscreteResponse free_from(const StateSpace& ss, const Eigen::VectorXd& x0, int count) {
  const StateTrajectory trajectory =
      simulate(ss, x0, std::vector<double>(static_cast<std::size_t>(count), 0.0));
  return {"free: y = C A^k x0", std::nullopt,
          checked("y", free_response(ss, x0), trajectory.outputs),
          state_evolution(ss, x0, nullptr, trajectory, count)};
}

// The states forced from x0 = 0 by c times the input, by the recursion and in closed form.
std::vector<CheckedClosedForm> forced_states(const StateSpace& ss, const ScaledInput& input,
                                             int count) {
  std::vector<double> u(static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k) {
    u[static_cast<std::size_t>(k)] = input.scale * input_sample(input.input, k);
  }
  const Eigen::VectorXd x0 = Eigen::VectorXd::Zero(ss.states());
  return state_evolution(ss, x0, &input, simulate(ss, x0, u), count);
}

bool any_nonzero(const std::vector<double>& v) {
  return std::any_of(v.begin(), v.end(), [](double x) { return x != 0.0; });
}

// A deadbeat design's wanted closed loop W(z), as its design reports it.
std::optional<TransferFunction> desired_closed_loop(const DiscreteScenario& d) {
  const nlohmann::json& design = d.controller_description().value("design", nlohmann::json());
  if (!design.contains("closed_loop")) return std::nullopt;
  const nlohmann::json& w = design["closed_loop"];
  return make_transfer_function(to_eigen(w.at("num").get<std::vector<double>>()),
                                to_eigen(w.at("den").get<std::vector<double>>()), d.period_s());
}

}  // namespace

DiscreteAnalysis analyze_discrete(const ScenarioRun& run) {
  const DiscreteScenario& d = *run.discrete();
  const Scenario& s = run.scenario();
  const DiscretePlantSpec& spec = *s.discrete_plant;
  const TransferFunction& P = d.plant();
  const int count = static_cast<int>(d.samples());
  DiscreteAnalysis a;
  a.scenario = s.name;
  a.period_s = d.period_s();
  a.period_in_seconds = spec.period_s.has_value();
  a.samples = count;
  a.plant = P;
  a.forward = to_forward_difference_equation(P);
  a.delay = to_delay_difference_equation(P);
  a.realization = to_state_space(P);
  a.realization_error = realization_error(a.realization, P);
  a.realizes = realizes(a.realization, P);
  a.state_space = d.plant_state_space();
  a.x0 = spec.x0;
  if (any_nonzero(spec.initial_y) || any_nonzero(spec.past_y) || any_nonzero(spec.past_u)) {
    a.plant_note =
        "the difference equation starts from given initial values; the closed forms below are "
        "from rest (the run's trace includes the initial values)";
  }
  a.input_name = d.controller() ? "r" : "u";
  a.input = recognize_input(signal_samples(*s.setpoint, d.period_s(), d.samples()));
  if (!a.input) {
    a.input_note =
        "the set-point is not c times an impulse, step, ramp k, (-1)^k, a^k or sin(w k) from "
        "k = 0: no closed form (the run's trace has the sequence)";
  }
  if (d.controller()) {
    const TransferFunction& C = *d.controller();
    a.loop = DiscreteLoopModel{C, unity_feedback(series(C, P)), *loop_poles(run),
                               desired_closed_loop(d)};
    if (a.input) {
      a.response =
          forced("y = T r, T = C P / (1 + C P)", a.loop->closed_loop, *a.input, count, "y");
      a.control = forced("u = C / (1 + C P) r", feedback(C, P), *a.input, count, "u");
    }
  } else if (a.input) {
    a.response = forced(
        a.state_space ? "forced: y = C (zI - A)^-1 B u + D u from x = 0" : "y = P u from rest", P,
        *a.input, count, "y");
  }
  if (a.state_space) {
    a.free = free_from(*a.state_space, a.x0, count);
    if (a.input && !a.loop) {
      a.response->states = forced_states(*a.state_space, *a.input, count);
    }
  }
  return a;
}

}  // namespace cosim
