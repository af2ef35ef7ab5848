#include "cosim/analysis/operating_point.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "analysis/lifted_loop.hpp"
#include "cosim/assembly/scenario_run.hpp"
#include "cosim/core/error.hpp"
#include "cosim/lti/minimal_realization.hpp"

namespace cosim {

namespace {

using Index = Eigen::Index;

// The time average over the run by the trapezoid rule: a sine's offset over whole periods,
// a constant's value. Impulses are not values (Signal::value leaves them out).
double mean_over_run(const Signal& signal, double duration_s) {
  constexpr int kIntervals = 20000;
  const double h = duration_s / kIntervals;
  double sum = 0.5 * (signal.value(0.0) + signal.value(duration_s));
  for (int i = 1; i < kIntervals; ++i) sum += signal.value(i * h);
  return sum / kIntervals;
}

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

// States whose column of A and of the held rows (over the states) is zero feed nothing:
// they integrate the others (a rotor angle) and are left out, repeatedly, so that a chain
// of them goes too.
std::vector<Index> states_at_rest(const LinearBlock& m, const Eigen::MatrixXd& held_rows) {
  std::vector<Index> kept(static_cast<std::size_t>(m.A.rows()));
  for (std::size_t i = 0; i < kept.size(); ++i) kept[i] = static_cast<Index>(i);
  for (bool removed = true; removed;) {
    removed = false;
    for (auto j = kept.begin(); j != kept.end(); ++j) {
      const bool feeds =
          std::any_of(kept.begin(), kept.end(), [&](Index i) { return m.A(i, *j) != 0.0; }) ||
          !held_rows.col(*j).isZero(0.0);
      if (!feeds) {
        kept.erase(j);
        removed = true;
        break;
      }
    }
  }
  return kept;
}

std::size_t index_of(const std::vector<std::string>& names, const std::string& name) {
  return static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
}

// A controller's hold on the equilibrium: the plant input `input` (a column of the
// operating model) takes the value that makes on_state x + on_inputs u = value, on_state
// over the full model's states and on_inputs over the scenario's plant inputs.
struct HeldInput {
  Index input;
  Eigen::RowVectorXd on_state, on_inputs;
  double value;
  std::string source;  // for the report: "holds rooms.T2 at the set-point zone2's final value"
};

// The hold that keeps the model's output `output` at `value`: C_y x + D_y u = value.
HeldInput holding_output(const LinearBlock& full, const std::vector<Index>& columns, Index input,
                         Index output, double value, std::string source) {
  return {input, full.C.row(output), full.D(output, columns), value, std::move(source)};
}

// The holds of a state feedback's commands at set-point r: u_i + K_i x = kr_i r each.
void add_state_feedback(const SampledController& c, double r, const std::string& setpoint,
                        const std::vector<std::string>& names, std::vector<HeldInput>& held) {
  const auto inputs = static_cast<Index>(names.size());
  for (std::size_t i = 0; i < c.drives.size(); ++i) {
    const auto row = static_cast<Index>(i);
    const auto input = static_cast<Index>(index_of(names, c.drives[i]));
    held.push_back({input, c.state_gain->row(row), Eigen::RowVectorXd::Unit(inputs, input),
                    c.law->reference_gain[row] * r,
                    "u = -K x + kr r of " + controller_called(c) + " at the set-point" + setpoint +
                        "'s final value"});
  }
}

// Every plant input a controller drives, with what holds it there: a state feedback's law;
// the scenario's command holds plant.output at the set-point, any other controller's command
// its own feedback at its set-point. Empty, with a note, when a controller driving an input
// follows another controller (a cascade on a second input, not modelled here), or gives
// several commands from a law other than a state feedback over every state.
std::optional<std::vector<HeldInput>> held_inputs(const ScenarioRun& run, OperatingPoint& op,
                                                  const std::vector<std::string>& names,
                                                  const std::vector<Index>& columns, Index y) {
  const Scenario& s = run.scenario();
  const LinearLoop& loop = run.linear_loop();
  for (const SampledController& c : loop.controllers) {
    if (c.command_count() == 1 || c.state_gain) continue;
    op.notes.push_back("no equilibrium modelled: " + controller_called(c) +
                       " gives several commands");
    return std::nullopt;
  }
  const LinearBlock& full = loop.model;
  std::vector<HeldInput> held;
  for (std::size_t i = 0; i < s.outer_controllers.size(); ++i) {
    const ControllerSpec& c = s.outer_controllers[i];
    if (c.command.empty()) continue;
    const std::optional<std::size_t> setpoint = setpoint_index(s, c.reference);
    if (!c.reference.empty() && !setpoint) {
      op.notes.push_back("no equilibrium modelled: the controller '" + c.name + "' driving " +
                         c.command + " follows the controller '" + c.reference + "'");
      return std::nullopt;
    }
    const double r = (setpoint ? *s.setpoints[*setpoint].second : *s.setpoint).value(s.duration_s);
    const std::string named = setpoint ? " " + s.setpoints[*setpoint].first : std::string();
    const SampledController& sampled = loop.controllers[i];
    if (sampled.state_gain) {
      add_state_feedback(sampled, r, named, names, held);
      continue;
    }
    const std::size_t output = sampled.measured;
    held.push_back(holding_output(
        full, columns, static_cast<Index>(index_of(names, c.command)), static_cast<Index>(output),
        r, "holds " + loop.output_names[output] + " at the set-point" + named + "'s final value"));
  }
  const double r = s.setpoint->value(s.duration_s);
  if (!loop.controllers.empty() && loop.controllers.back().state_gain) {
    add_state_feedback(loop.controllers.back(), r, "", names, held);
  } else {
    held.push_back(holding_output(full, columns,
                                  static_cast<Index>(index_of(names, s.controller->command)), y, r,
                                  "holds " + op.output + " at the set-point's final value"));
  }
  return held;
}

// Solves A x + B u = 0 for x (open loop), or with the driven inputs unknown and each
// controller's row added (it holds its output at its set-point, or its state feedback's law
// at rest). Empty, with a note, when the system is singular.
std::optional<Eigen::VectorXd> equilibrium(const ScenarioRun& run, OperatingPoint& op,
                                           const std::vector<std::string>& input_names,
                                           const std::vector<Index>& kept,
                                           const std::optional<std::vector<HeldInput>>& held) {
  const Scenario& s = run.scenario();
  const StateSpace& m = op.model;
  const Index n = m.states();
  Eigen::VectorXd u(static_cast<Index>(op.inputs.size()));
  for (std::size_t i = 0; i < op.inputs.size(); ++i) u[static_cast<Index>(i)] = op.inputs[i].value;
  if (!s.controller) {
    if (numerical_rank(m.A) < n) {
      op.notes.push_back(
          "no isolated equilibrium: A is singular (an integrator or a free mode the output "
          "sees)");
      return std::nullopt;
    }
    return Eigen::VectorXd(m.A.fullPivLu().solve(-m.B * u));
  }
  if (!held) return std::nullopt;
  const auto h = static_cast<Index>(held->size());
  for (const HeldInput& o : *held) u[o.input] = 0.0;
  // Unknowns [x, the driven inputs]; rows [A x + B u = 0, each held row].
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + h, n + h);
  Eigen::VectorXd rhs(n + h);
  M.topLeftCorner(n, n) = m.A;
  rhs.head(n) = -m.B * u;
  for (Index i = 0; i < h; ++i) {
    const HeldInput& o = (*held)[static_cast<std::size_t>(i)];
    M.block(0, n + i, n, 1) = m.B.col(o.input);
    M.row(n + i).head(n) = o.on_state(kept);
    for (Index j = 0; j < h; ++j)
      M(n + i, n + j) = o.on_inputs((*held)[static_cast<std::size_t>(j)].input);
    rhs[n + i] = o.value - o.on_inputs.dot(u);
  }
  if (numerical_rank(M) < n + h) {
    std::string driven;
    for (const HeldInput& o : *held) {
      driven += (driven.empty() ? "" : ", ") + input_names[static_cast<std::size_t>(o.input)];
    }
    op.notes.push_back(
        "no equilibrium: no constant " + driven +
        (h > 1 ? " hold their outputs at their set-points" : " holds the output at the set-point") +
        " (singular system)");
    return std::nullopt;
  }
  const Eigen::VectorXd xu = M.fullPivLu().solve(rhs);
  for (Index i = 0; i < h; ++i) {
    const HeldInput& o = (*held)[static_cast<std::size_t>(i)];
    op.inputs[static_cast<std::size_t>(o.input)].value = xu[n + i];
    op.inputs[static_cast<std::size_t>(o.input)].source = o.source;
  }
  return Eigen::VectorXd(xu.head(n));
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
  const auto y = static_cast<Index>(index_of(loop.output_names, s.plant.output.value));

  OperatingPoint op;
  op.output = s.plant.output.value;
  // The scenario's plant inputs, not the ones the scenario wires internally (the analog
  // controller's, the filtered noise's).
  std::vector<std::string> names;
  std::vector<Index> columns;
  for (const auto& input : s.plant.inputs) {
    names.push_back(input.name);
    columns.push_back(static_cast<Index>(index_of(loop.input_names, input.name)));
  }
  op.inputs = constant_inputs(s, names);
  // The rows the controllers hold, whose states are not at rest either.
  const std::optional<std::vector<HeldInput>> held =
      s.controller ? held_inputs(run, op, names, columns, y) : std::nullopt;
  Eigen::MatrixXd held_rows(1 + (held ? held->size() : 0), full.A.cols());
  held_rows.row(0) = full.C.row(y);
  for (std::size_t i = 0; held && i < held->size(); ++i) {
    held_rows.row(static_cast<Index>(i) + 1) = (*held)[i].on_state;
  }
  const std::vector<Index> kept = states_at_rest(full, held_rows);
  const auto k = static_cast<Index>(kept.size());
  const auto m = static_cast<Index>(columns.size());
  op.model = StateSpace{Eigen::MatrixXd(k, k), Eigen::MatrixXd(k, m), Eigen::MatrixXd(1, k),
                        Eigen::MatrixXd(1, m), 0.0};
  for (Index j = 0; j < m; ++j) op.model.D(0, j) = full.D(y, columns[static_cast<std::size_t>(j)]);
  for (Index i = 0; i < k; ++i) {
    op.state_names.push_back(loop.state_names[static_cast<std::size_t>(kept[i])]);
    for (Index j = 0; j < m; ++j) {
      op.model.B(i, j) = full.B(kept[i], columns[static_cast<std::size_t>(j)]);
    }
    op.model.C(0, i) = full.C(y, kept[i]);
    for (Index j = 0; j < k; ++j) op.model.A(i, j) = full.A(kept[i], kept[j]);
  }
  op.state = equilibrium(run, op, names, kept, held);

  Eigen::VectorXd u(static_cast<Index>(op.inputs.size()));
  for (std::size_t i = 0; i < op.inputs.size(); ++i) u[static_cast<Index>(i)] = op.inputs[i].value;
  for (Index i = 0; i < full.A.rows(); ++i) {
    if (std::find(kept.begin(), kept.end(), i) != kept.end()) continue;
    double rate = std::numeric_limits<double>::quiet_NaN();
    if (op.state) {
      rate = 0.0;
      for (Index j = 0; j < m; ++j) rate += full.B(i, columns[static_cast<std::size_t>(j)]) * u[j];
      for (Index j = 0; j < k; ++j) rate += full.A(i, kept[j]) * (*op.state)[j];
    }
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
