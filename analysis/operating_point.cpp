#include "cosim/analysis/operating_point.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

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

// States whose column of A and of the output row of C is zero feed nothing: they integrate
// the others (a rotor angle) and are left out, repeatedly, so that a chain of them goes too.
std::vector<Index> states_at_rest(const LinearBlock& m, Index output) {
  std::vector<Index> kept(static_cast<std::size_t>(m.A.rows()));
  for (std::size_t i = 0; i < kept.size(); ++i) kept[i] = static_cast<Index>(i);
  for (bool removed = true; removed;) {
    removed = false;
    for (auto j = kept.begin(); j != kept.end(); ++j) {
      const bool feeds =
          std::any_of(kept.begin(), kept.end(), [&](Index i) { return m.A(i, *j) != 0.0; }) ||
          m.C(output, *j) != 0.0;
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

// Solves A x + B u = 0 for x (open loop), or with the command unknown and C x + D u = r
// added (a controller holds the output at the set-point). Empty, with a note, when the
// system is singular.
std::optional<Eigen::VectorXd> equilibrium(const Scenario& s, OperatingPoint& op,
                                           const std::vector<std::string>& input_names) {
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
  const auto c = static_cast<Index>(index_of(input_names, s.controller->command));
  const double r = s.setpoint->value(s.duration_s);
  u[c] = 0.0;
  Eigen::MatrixXd M(n + 1, n + 1);
  M << m.A, m.B.col(c), m.C, m.D.col(c);
  Eigen::VectorXd rhs(n + 1);
  rhs << -m.B * u, r - (m.D * u)(0);
  if (numerical_rank(M) < n + 1) {
    op.notes.push_back("no equilibrium: no constant " + s.controller->command +
                       " holds the output at the set-point (singular system)");
    return std::nullopt;
  }
  const Eigen::VectorXd xu = M.fullPivLu().solve(rhs);
  op.inputs[static_cast<std::size_t>(c)].value = xu[n];
  op.inputs[static_cast<std::size_t>(c)].source =
      "holds " + op.output + " at the set-point's final value";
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
  const std::vector<Index> kept = states_at_rest(full, y);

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
  op.state = equilibrium(s, op, names);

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
