#include "cosim/analysis/final_value.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "cosim/analysis/loop_poles.hpp"
#include "cosim/assembly/scenario_run.hpp"
#include "cosim/core/text.hpp"
#include "cosim/lti/minimal_realization.hpp"
#include "cosim/lti/polynomial.hpp"

namespace cosim {
namespace {

// Relative size below which a pivot, a residual or a coupling counts as zero: far above the
// rounding of an elimination on a model of a few dozen states (n eps), far below any gain a
// model means.
constexpr double kRelativeZero = 1e-10;

// The steady state, or why it does not apply.
struct SteadyOutcome {
  std::optional<double> value;
  std::string reason;
};

SteadyOutcome not_exact(std::string reason) { return {std::nullopt, std::move(reason)}; }

// The value a piecewise-constant signal keeps after its last jump: its value at the end of
// the run. Empty for any other signal (a ramp, a sinusoid never ends constant).
std::optional<double> end_value(const Signal& signal, double duration_s) {
  if (!signal.is_piecewise_constant()) return std::nullopt;
  return signal.value(duration_s);
}

// The steady state of the modes y can see must exist: every eigenvalue of the observable
// part of (A, C_y) in the open left half-plane. (Inputs and the initial state together
// move every mode, so only observability decides.)
bool open_loop_settles(const LinearBlock& model, Eigen::Index y) {
  const Eigen::Index n = model.A.rows();
  if (n == 0) return true;
  const StateSpace seen = minimal_realization(
      {model.A, Eigen::MatrixXd::Identity(n, n), model.C.row(y), Eigen::MatrixXd::Zero(1, n)});
  return LoopPoles{poles(seen), false, 0.0}.stable();
}

// 1 / v for each entry, 1 where v is 0 (a row or column of zeros stays as it is).
Eigen::VectorXd inverse_largest(const Eigen::VectorXd& v) {
  return v.unaryExpr([](double x) { return x > 0.0 ? 1.0 / x : 1.0; });
}

// The closed loop's equilibrium on the plant's part that y, the measurement and a state
// feedback see (its minimal realization over every input): a mode they do not see either
// decays (stable: it ends at 0) or drifts without bearing on y (a rotor angle under a
// speed loop, whose rate is not 0 at rest). Solved for z = [x; x_c; u] (those plant
// states, the controller's states, the command) from
//   A x + B_u u = -B w                 (the plant at rest, w the other inputs' end values)
//   the controller at rest on e = r - n - y_m, y_m = C_m x + D_mu u + D_m w
//   u = its law (C(z) e, -K x + kr r, or r in open loop)
// and y = C_y x + D_yu u + D_y w. Where z is not unique, y must not depend on the freedom.
class SteadyState {
 public:
  SteadyState(const LinearLoop& loop, Eigen::Index command, Eigen::Index y, Eigen::Index measured)
      : loop_(loop), u_(command), seen_(seen_plant(loop, y, measured)) {}

  struct Rest {
    double y;  // units of y
    double u;  // the command, units of u
  };

  // The rest state of y and u for set-point r, other inputs w (0 at the command) and
  // measurement offset n; empty when y has no unique steady state.
  std::optional<Rest> solve(double r, const Eigen::VectorXd& w, double n) const {
    const StateSpace& P = seen_;
    const Eigen::Index nx = P.A.rows();
    const std::optional<StateSpace> C =
        loop_.controller ? std::optional(to_state_space(*loop_.controller)) : std::nullopt;
    const Eigen::Index nc = C ? C->A.rows() : 0;
    const Eigen::Index size = nx + nc + 1, ui = nx + nc;
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(size, size);
    Eigen::VectorXd b = Eigen::VectorXd::Zero(size);

    M.topLeftCorner(nx, nx) = P.A;
    M.block(0, ui, nx, 1) = P.B.col(u_);
    b.head(nx) = -P.B * w;

    // e = e0 - C_m x - D_mu u
    const double e0 = r - n - P.D.row(kMeasured).dot(w);
    if (C) {
      // At rest: x_c = A_c x_c + B_c e in z, 0 = A_c x_c + B_c e in s.
      M.block(nx, nx, nc, nc) = C->A;
      if (C->is_discrete()) M.block(nx, nx, nc, nc).diagonal().array() -= 1.0;
      M.block(nx, 0, nc, nx) = -C->B * P.C.row(kMeasured);
      M.block(nx, ui, nc, 1) = -C->B * P.D(kMeasured, u_);
      b.segment(nx, nc) = -C->B * e0;
      // u - C_c x_c - D_c e = 0
      M.block(ui, 0, 1, nx) = C->D(0, 0) * P.C.row(kMeasured);
      M.block(ui, nx, 1, nc) = -C->C;
      M(ui, ui) = 1.0 + C->D(0, 0) * P.D(kMeasured, u_);
      b(ui) = C->D(0, 0) * e0;
    } else if (loop_.feedback_gain) {
      M.block(ui, 0, 1, nx) = P.C.row(kStateFeedback);
      M(ui, ui) = 1.0;
      b(ui) = loop_.reference_gain * r;
    } else {  // open loop: the set-point drives the command
      M(ui, ui) = 1.0;
      b(ui) = r;
    }

    Eigen::RowVectorXd g = Eigen::RowVectorXd::Zero(size);
    g.head(nx) = P.C.row(kOutput);
    g(ui) = P.D(kOutput, u_);
    const double y_offset = P.D.row(kOutput).dot(w);

    // Equilibrated (rows, then columns, to largest entry 1), so that the rank decision does
    // not mistake a controller row (entries ~1) for zero beside a plant row (1 / J ~ 1e6):
    // R M S z' = R b with z = S z'.
    const Eigen::VectorXd row_scale = inverse_largest(M.rowwise().lpNorm<Eigen::Infinity>());
    const Eigen::MatrixXd RM = row_scale.asDiagonal() * M;
    const Eigen::VectorXd column_scale =
        inverse_largest(RM.colwise().lpNorm<Eigen::Infinity>().transpose());
    const Eigen::MatrixXd scaled = RM * column_scale.asDiagonal();
    const Eigen::VectorXd scaled_b = row_scale.asDiagonal() * b;
    const Eigen::RowVectorXd scaled_g = g * column_scale.asDiagonal();

    Eigen::FullPivLU<Eigen::MatrixXd> lu(scaled);
    lu.setThreshold(kRelativeZero);
    const Eigen::VectorXd z = lu.solve(scaled_b);
    const double residual = (scaled * z - scaled_b).norm();
    if (!(residual <= kRelativeZero * (scaled.norm() * z.norm() + scaled_b.norm()))) {
      return std::nullopt;  // no state is at rest for these inputs (an integrator driven)
    }
    if (!lu.isInvertible()) {
      const Eigen::MatrixXd free = lu.kernel();
      if (!((scaled_g * free).norm() <= kRelativeZero * scaled_g.norm() * free.norm())) {
        return std::nullopt;  // y moves along a state the loop leaves free
      }
    }
    return Rest{scaled_g.dot(z) + y_offset, column_scale(ui) * z(ui)};
  }

 private:
  // The rows of seen_'s C and D.
  static constexpr Eigen::Index kOutput = 0, kMeasured = 1, kStateFeedback = 2;

  static StateSpace seen_plant(const LinearLoop& loop, Eigen::Index y, Eigen::Index measured) {
    const LinearBlock& P = loop.model;
    const Eigen::Index rows = loop.feedback_gain ? 3 : 2;
    StateSpace outputs{P.A, P.B, Eigen::MatrixXd(rows, P.A.cols()),
                       Eigen::MatrixXd::Zero(rows, P.B.cols())};
    outputs.C.row(kOutput) = P.C.row(y);
    outputs.C.row(kMeasured) = P.C.row(measured);
    outputs.D.row(kOutput) = P.D.row(y);
    outputs.D.row(kMeasured) = P.D.row(measured);
    if (loop.feedback_gain) outputs.C.row(kStateFeedback) = *loop.feedback_gain;
    return minimal_realization(outputs);
  }

  const LinearLoop& loop_;
  Eigen::Index u_;
  StateSpace seen_;
};

Eigen::Index index_of(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) - names.begin();
}

SteadyOutcome discrete_steady_state(const DiscreteScenario& d, double r) {
  // y = T(1) r with T = P in open loop, C P / (1 + C P) in closed loop.
  const TransferFunction& P = d.plant();
  const auto at_one = [](const Eigen::VectorXd& p) { return poly_evaluate(p, 1.0).real(); };
  if (!d.controller()) {
    if (!LoopPoles{poly_roots(P.den), true, P.period_s}.stable())
      return not_exact("the plant is not stable");
    return {at_one(P.num) / at_one(P.den) * r, {}};
  }
  const TransferFunction& C = *d.controller();
  const double forward = at_one(C.num) * at_one(P.num);
  return {forward / (at_one(C.den) * at_one(P.den) + forward) * r, {}};
}

SteadyOutcome steady_state(const ScenarioRun& run, const Stability& stability) {
  const Scenario& s = run.scenario();
  const std::optional<double> r = end_value(*s.setpoint, s.duration_s);
  if (!r) return not_exact("the set-point does not end constant");
  if (stability.closed_loop && !(stability.loop && stability.stable())) {
    return not_exact("the closed loop is not known to be stable");
  }
  if (const DiscreteScenario* d = run.discrete()) return discrete_steady_state(*d, *r);
  // SteadyState solves one controller's rest state with one command; several rest together
  // (not modelled).
  const std::vector<SampledController>& controllers = run.linear_loop().controllers;
  if (controllers.size() > 1) {
    return not_exact("the steady state of several controllers is not modelled");
  }
  if (!controllers.empty() && controllers.front().command_count() > 1) {
    return not_exact("the steady state of a controller with several commands is not modelled");
  }

  if (s.quantization_step > 0.0) return not_exact("the sensor quantizes");
  const LinearLoop& loop = run.linear_loop();
  if (loop.closed_loop)
    return not_exact("the steady state of an observer-based loop is not modelled");
  // Limits that act only in the transient leave the steady state to the linear loop.
  std::vector<std::string> nonlinear = run.plant().linearization_notes();
  if (std::isfinite(loop.u_min) || std::isfinite(loop.u_max)) {
    nonlinear.push_back("the controller's output limits");
  }

  Eigen::VectorXd w = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(loop.input_names.size()));
  for (const auto& [input, signal] : loop.input_signals) {
    const std::optional<double> end = end_value(*signal, s.duration_s);
    if (!end) return not_exact("the input '" + loop.input_names[input] + "' does not end constant");
    w(static_cast<Eigen::Index>(input)) += *end;
  }
  double n = 0.0;  // the sensor's noise signal, when the sensor adds it (no filter)
  if (s.sensor_noise.signal && !s.anti_aliasing_cutoff_hz) {
    const std::optional<double> end = end_value(*s.sensor_noise.signal, s.duration_s);
    if (!end) return not_exact("the sensor's noise signal does not end constant");
    n = *end;
  }
  const Eigen::Index y = index_of(loop.output_names, s.plant.output.value);
  if (!stability.closed_loop && !open_loop_settles(loop.model, y)) {
    return not_exact("the plant's output does not settle in open loop");
  }
  const SteadyState steady(loop, index_of(loop.input_names, loop.command), y,
                           index_of(loop.output_names, loop.measured));
  const std::optional<SteadyState::Rest> rest = steady.solve(*r, w, n);
  if (!rest) return not_exact("the output has no unique steady state");
  if (!nonlinear.empty()) {
    const std::string parts = " (" + joined(nonlinear, "; ") + ")";
    if (!(loop.u_min < rest->u && rest->u < loop.u_max)) {
      return not_exact("the linear loop's steady state is outside the controller's limits");
    }
    // A loop with limits or other nonlinear parts must act linearly over the last quarter
    // (ScenarioRun::kLinearTail) for its linear steady state to be its end: there the
    // tail is the linear loop, which converges to it.
    if (!run.acts_linearly_at_end()) {
      return not_exact("the loop is not linear over the last quarter of the run" + parts);
    }
  }
  return {rest->y, {}};
}

}  // namespace

std::optional<double> FinalValue::exact_value() const {
  return exact ? std::optional(value) : std::nullopt;
}

std::string FinalValue::text() const {
  if (exact) return number_text(value) + " (the linear loop's steady state)";
  return number_text(value) + " (the last logged y: " + reason + ")";
}

nlohmann::json FinalValue::to_json() const {
  nlohmann::json j{{"value", value}, {"source", exact ? "linear_loop" : "last_log_point"}};
  if (!exact) j["reason"] = reason;
  return j;
}

FinalValue final_value(const ScenarioRun& run, const Stability& stability) {
  const SteadyOutcome steady = steady_state(run, stability);
  if (steady.value) return {*steady.value, true, {}};
  return {run.points().last().y, false, steady.reason};
}

}  // namespace cosim
