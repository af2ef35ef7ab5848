#include "cosim/analysis/operating_point.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "analysis/lifted_loop.hpp"
#include "analysis/steady_state.hpp"
#include "cosim/assembly/scenario_run.hpp"
#include "cosim/core/error.hpp"
#include "cosim/core/text.hpp"
#include "cosim/lti/minimal_realization.hpp"
#include "cosim/lti/polynomial.hpp"

namespace cosim {

namespace {

using Index = Eigen::Index;

// The time average over the run by the midpoint rule: a sine's offset over whole periods,
// a constant's value, a step on the grid's points (every kIntervals-th of the run) exactly.
// Impulses are not values (Signal::value leaves them out).
double mean_over_run(const Signal& signal, double duration_s) {
  constexpr int kIntervals = 20000;
  const double h = duration_s / kIntervals;
  double sum = 0.0;
  for (int i = 0; i < kIntervals; ++i) sum += signal.value((i + 0.5) * h);
  return sum / kIntervals;
}

// Every plant input's constant apart from any controller's command: a disturbance's mean,
// and in open loop the set-point's final value on the input it drives.
std::vector<OperatingInput> constant_inputs(const Scenario& s,
                                            const std::vector<std::string>& names) {
  std::vector<OperatingInput> inputs;
  const std::string open_loop_input = s.controller ? "" : s.plant.inputs.front().name;
  for (const std::string& name : names) {
    OperatingInput in{name, 0.0, "no signal"};
    if (name == open_loop_input) {
      in.value = s.setpoint->value(s.duration_s);
      in.source = "the set-point's final value";
    }
    for (const auto& [input, signal] : s.input_disturbances) {
      if (input != name) continue;
      in.value += mean_over_run(*signal, s.duration_s);
      in.source = in.source == "no signal" ? "the disturbance's mean over the run"
                                           : in.source + " + the disturbance's mean";
    }
    inputs.push_back(in);
  }
  return inputs;
}

// |den(1)| below this fraction of |num(1)| is integral action (a Tustin PI's den(1) is 0
// exactly; a design's computed polynomial carries rounding).
constexpr double kIntegralActionRatio = 1e-12;

// What holds a controller's command at rest, for the report: a state feedback's law, an
// error feedback's measurement held at its reference (integral action, or assumed for a law
// the analysis cannot read), its law's DC gain C(1) (C(0) when analog) on the error, or a
// law over the reference and the measurement (an observer-based one; `law` null).
std::string held_by(const RestController& c, const TransferFunction* law,
                    const std::string& measured, const std::string& reference,
                    const std::string& called) {
  if (c.K) return "u = -K x + kr r of " + called + " at " + reference;
  if (c.assumed_holding)
    return "holds " + measured + " at " + reference + " (assumed: no linear law to read)";
  if (!law) return "its law at rest on r and " + measured + " (an observer's), r " + reference;
  const double at_rest = law->is_discrete() ? 1.0 : 0.0;
  const double num = poly_evaluate(law->num, at_rest).real();
  const double den = poly_evaluate(law->den, at_rest).real();
  if (std::abs(den) <= kIntegralActionRatio * std::abs(num)) {
    return "holds " + measured + " at " + reference;
  }
  const std::string C = "C(" + number_text(at_rest) + ")";
  return "its law at rest, u = " + C + " (r - " + measured + "), " + C + " = " +
         number_text(num / den) + ", r " + reference;
}

// The loop at rest, each command's value and source written into op.inputs (with any
// disturbance on the same input added); empty, with a note, when it has none.
std::optional<SteadyState::Rest> rest_of_loop(const ScenarioRun& run, const SteadyState& steady,
                                              const std::vector<Index>& columns,
                                              OperatingPoint& op) {
  const Scenario& s = run.scenario();
  const LinearLoop& loop = run.linear_loop();
  Eigen::VectorXd w = Eigen::VectorXd::Zero(static_cast<Index>(loop.input_names.size()));
  for (std::size_t i = 0; i < columns.size(); ++i) w(columns[i]) = op.inputs[i].value;
  const std::optional<SteadyState::Rest> rest = steady.solve(w);
  if (!rest || !rest->unique) {
    op.notes.push_back(s.controller ? "no equilibrium: no constant commands hold the loop at rest "
                                      "(singular system)"
                                    : "no isolated equilibrium: A is singular (an integrator or "
                                      "a free mode the output sees)");
    return std::nullopt;
  }
  // The specs' set-point names, outer loops first, as the controllers are listed.
  std::vector<std::string> setpoints;
  for (const ControllerSpec& c : s.outer_controllers) {
    const std::optional<std::size_t> named = setpoint_index(s, c.reference);
    setpoints.push_back(named ? " " + s.setpoints[*named].first : "");
  }
  setpoints.emplace_back();
  Index slot = 0;
  for (std::size_t j = 0; j < steady.controllers().size(); ++j) {
    const RestController& c = steady.controllers()[j];
    const SampledController* sampled = loop.controllers.empty() ? nullptr : &loop.controllers[j];
    const TransferFunction* law =
        sampled ? (sampled->law && sampled->law->error_feedback ? &*sampled->law->error_feedback
                                                                : nullptr)
                : (loop.controller ? &*loop.controller : nullptr);
    const std::string reference =
        c.reference ? "the output of " + controller_called(loop.controllers[*c.reference])
                    : "the set-point" + setpoints[j] + "'s final value";
    const std::string source =
        held_by(c, law, loop.output_names[static_cast<std::size_t>(c.measured)], reference,
                sampled ? controller_called(*sampled) : "the controller");
    for (const Index input : c.drives) {
      const auto at = static_cast<std::size_t>(std::find(columns.begin(), columns.end(), input) -
                                               columns.begin());
      OperatingInput& in = op.inputs[at];
      in.source = in.source == "no signal" ? source : source + " + " + in.source;
      in.value += rest->u(slot++);
    }
    if (c.drives.empty()) ++slot;  // a reference of an inner loop
  }
  return rest;
}

// The static gain from the minimal state-space model, D - C A^-1 B: the transfer
// function's constant terms carry the rounding noise of det(sI - A), so an integrator's
// pole comes out near, not at, s = 0 and G(0) would be a huge finite number.
double static_gain(const StateSpace& siso) {
  try {
    return dc_gain(siso)(0, 0);
  } catch (const InputError&) {  // A is singular: an integrator the output sees
    return std::numeric_limits<double>::infinity();
  }
}

InputChannel channel(const StateSpace& m, Index input, const std::string& name) {
  const StateSpace minimal =
      minimal_realization(StateSpace{m.A, m.B.col(input), m.C, m.D.col(input), 0.0});
  const TransferFunction G = to_transfer_function(minimal);
  return {name, G, pole_damping(poles(G)), static_gain(minimal)};
}

}  // namespace

OperatingPoint operating_point(const ScenarioRun& run) {
  const Scenario& s = run.scenario();
  const LinearLoop& loop = run.linear_loop();
  const LinearBlock& full = loop.model;
  const Index y = name_index(loop.output_names, s.plant.output.value);

  OperatingPoint op;
  op.output = s.plant.output.value;
  // The scenario's plant inputs, not the ones the scenario wires internally (the analog
  // controller's, the filtered noise's).
  std::vector<std::string> names;
  std::vector<Index> columns;
  for (const auto& input : s.plant.inputs) {
    names.push_back(input.name);
    columns.push_back(name_index(loop.input_names, input.name));
  }
  op.inputs = constant_inputs(s, names);

  // The controllers' specs, outer loops first as LinearLoop::controllers lists them.
  std::vector<const ControllerSpec*> specs;
  for (const ControllerSpec& c : s.outer_controllers) specs.push_back(&c);
  if (s.controller) specs.push_back(&*s.controller);
  RestTerms terms{[&](const Signal& signal) { return std::optional(signal.value(s.duration_s)); },
                  std::vector<double>(std::max<std::size_t>(1, specs.size()), 0.0), true};
  // In open loop the set-point is one of the constant inputs above: no controller rests.
  auto controllers =
      s.controller ? rest_controllers(run, specs, terms) : std::vector<RestController>{};
  if (const std::string* why = std::get_if<std::string>(&controllers)) {
    op.notes.push_back("no equilibrium modelled: " + *why);
    controllers = std::vector<RestController>{};
  }
  const SteadyState steady(full, y, std::get<std::vector<RestController>>(std::move(controllers)),
                           SteadyState::Over::resting_states);
  const std::vector<Index>& kept = steady.states();
  const std::optional<SteadyState::Rest> rest =
      op.notes.empty() ? rest_of_loop(run, steady, columns, op) : std::nullopt;
  if (rest) op.state = rest->x;

  const auto m = static_cast<Index>(columns.size());
  op.model = StateSpace{full.A(kept, kept), full.B(kept, columns), full.C(y, kept),
                        full.D(y, columns), 0.0};
  for (const Index i : kept)
    op.state_names.push_back(loop.state_names[static_cast<std::size_t>(i)]);

  Eigen::VectorXd u(m);
  for (Index j = 0; j < m; ++j) u[j] = op.inputs[static_cast<std::size_t>(j)].value;
  for (Index i = 0; i < full.A.rows(); ++i) {
    if (std::find(kept.begin(), kept.end(), i) != kept.end()) continue;
    double rate = std::numeric_limits<double>::quiet_NaN();
    if (op.state) rate = full.B(i, columns).dot(u) + full.A(i, kept).dot(*op.state);
    op.drifting.push_back({loop.state_names[static_cast<std::size_t>(i)], rate});
  }
  for (std::size_t i = 0; i < names.size(); ++i) {
    try {
      op.channels.push_back(channel(op.model, static_cast<Index>(i), names[i]));
    } catch (const InputError& e) {  // e.g. an input that does not reach the output
      op.notes.push_back("G_" + names[i] + ": " + e.what());
    }
  }
  return op;
}

}  // namespace cosim
