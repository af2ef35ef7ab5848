#include "cosim/analysis/final_value.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <variant>

#include "analysis/lifted_loop.hpp"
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

// A controller at rest, as the steady state solves it: an error feedback u = C e on
// e = reference - n - y_m (C in z, or in s when analog), or a state feedback u_i = -K_i x +
// kr_i reference; neither in open loop, where the set-point drives the command.
struct RestController {
  std::optional<StateSpace> law;     // C's realization, error feedback
  std::optional<Eigen::MatrixXd> K;  // state feedback, over the model's states, a row per command
  Eigen::VectorXd kr;
  Eigen::Index measured = 0;             // the model's output an error feedback reads
  double noise = 0.0;                    // n: its sensor's noise signal at the end
  std::optional<std::size_t> reference;  // the controller whose output is its reference
  double setpoint = 0.0;                 // else the set-point's end value
  std::vector<Eigen::Index> drives;      // the model's inputs of its commands; none: a reference
  double u_min = -std::numeric_limits<double>::infinity();
  double u_max = std::numeric_limits<double>::infinity();

  Eigen::Index commands() const { return std::max<Eigen::Index>(1, std::ssize(drives)); }
};

// The closed loop's equilibrium on the plant's part that y, the measurements and the state
// feedbacks see (its minimal realization over every input): a mode they do not see either
// decays (stable: it ends at 0) or drifts without bearing on y (a rotor angle under a speed
// loop, whose rate is not 0 at rest). Solved for z = [x; x_c; u] (those plant states, every
// controller's states, every command) from
//   A x + B_u u = -B w                 (the plant at rest, w the other inputs' end values)
//   each error feedback at rest on e = reference - n - y_m, y_m = C_m x + D_mu u + D_m w,
//   and u = C(z) e there
//   each state feedback's u_i = -K_i x + kr_i reference
// and y = C_y x + D_yu u + D_y w, the reference a set-point's end value or an outer
// controller's u. The equilibrium of the loop of constant inputs is its steady state however
// the controllers' rates differ: a stable loop has one rest over any common period, and a
// constant one is it. Where z is not unique, y must not depend on the freedom.
class SteadyState {
 public:
  SteadyState(const LinearBlock& model, Eigen::Index y, std::vector<RestController> controllers)
      : controllers_(std::move(controllers)), seen_(seen_plant(model, y)) {}

  struct Rest {
    double y;           // units of y
    Eigen::VectorXd u;  // every command, in the controllers' order
  };

  // The rest state of y and the commands for the other inputs w (0 where no signal adds
  // to an input); empty when y has no unique steady state.
  std::optional<Rest> solve(const Eigen::VectorXd& w) const {
    const StateSpace& P = seen_;
    const Eigen::Index nx = P.A.rows();
    Eigen::Index size = nx;
    std::vector<Eigen::Index> law_at, u_at;
    for (const RestController& c : controllers_) {
      law_at.push_back(size);
      if (c.law) size += c.law->states();
    }
    for (const RestController& c : controllers_) {
      u_at.push_back(size);
      size += c.commands();
    }
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(size, size);
    Eigen::VectorXd b = Eigen::VectorXd::Zero(size);
    Eigen::RowVectorXd g = Eigen::RowVectorXd::Zero(size);

    M.topLeftCorner(nx, nx) = P.A;
    b.head(nx) = -P.B * w;
    g.head(nx) = P.C.row(kOutput);
    for (std::size_t j = 0; j < controllers_.size(); ++j) {
      for (std::size_t i = 0; i < controllers_[j].drives.size(); ++i) {
        const Eigen::Index slot = u_at[j] + static_cast<Eigen::Index>(i);
        const Eigen::Index input = controllers_[j].drives[i];
        M.block(0, slot, nx, 1) = P.B.col(input);
        g(slot) = P.D(kOutput, input);
      }
    }
    for (std::size_t j = 0; j < controllers_.size(); ++j) {
      const RestController& c = controllers_[j];
      const Eigen::Index ui = u_at[j];
      const double reference = c.reference ? 0.0 : c.setpoint;
      if (!c.K && !c.law) {  // open loop: u = r
        M(ui, ui) = 1.0;
        b(ui) = reference;
        continue;
      }
      if (c.K) {
        // u_i + K_i x - kr_i reference = 0
        for (Eigen::Index i = 0; i < c.K->rows(); ++i) {
          M.block(ui + i, 0, 1, nx) = P.C.row(gain_row_[j] + i);
          M(ui + i, ui + i) = 1.0;
          if (c.reference) M(ui + i, u_at[*c.reference]) -= c.kr[i];
          b(ui + i) = c.kr[i] * reference;
        }
        continue;
      }
      // e = e0 + E z, E = -C_m x - D_mu u (+ the reference's u)
      const Eigen::Index m = measured_row(j);
      const double e0 = reference - c.noise - P.D.row(m).dot(w);
      Eigen::RowVectorXd E = -row_over(P.C.row(m), P.D.row(m), u_at, size);
      if (c.reference) E(u_at[*c.reference]) += 1.0;
      const StateSpace& C = *c.law;
      const Eigen::Index xc = law_at[j], nc = C.states();
      // At rest: x_c = A_c x_c + B_c e in z, 0 = A_c x_c + B_c e in s.
      M.block(xc, xc, nc, nc) = C.A;
      if (C.is_discrete()) M.block(xc, xc, nc, nc).diagonal().array() -= 1.0;
      M.middleRows(xc, nc) += C.B * E;
      b.segment(xc, nc) = -C.B * e0;
      // u - C_c x_c - D_c e = 0
      M.row(ui) -= C.D(0, 0) * E;
      M.block(ui, xc, 1, nc) -= C.C;
      M(ui, ui) += 1.0;
      b(ui) = C.D(0, 0) * e0;
    }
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
    const Eigen::Index commands = size - u_at.front();
    return Rest{scaled_g.dot(z) + y_offset,
                column_scale.tail(commands).cwiseProduct(z.tail(commands))};
  }

  const std::vector<RestController>& controllers() const { return controllers_; }

 private:
  // The rows of seen_'s C and D: y, each controller's measurement, each state feedback's K.
  static constexpr Eigen::Index kOutput = 0;
  Eigen::Index measured_row(std::size_t j) const { return 1 + static_cast<Eigen::Index>(j); }

  // A row over z from a measurement's rows over the plant's states (c) and inputs (d): c on
  // x, d's driven columns on their commands.
  Eigen::RowVectorXd row_over(const Eigen::RowVectorXd& c, const Eigen::RowVectorXd& d,
                              const std::vector<Eigen::Index>& u_at, Eigen::Index size) const {
    Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(size);
    row.head(c.size()) = c;
    for (std::size_t j = 0; j < controllers_.size(); ++j) {
      for (std::size_t i = 0; i < controllers_[j].drives.size(); ++i) {
        row(u_at[j] + static_cast<Eigen::Index>(i)) = d(controllers_[j].drives[i]);
      }
    }
    return row;
  }

  StateSpace seen_plant(const LinearBlock& P, Eigen::Index y) {
    Eigen::Index rows = 1 + std::ssize(controllers_);
    for (const RestController& c : controllers_) {
      gain_row_.push_back(rows);
      if (c.K) rows += c.K->rows();
    }
    StateSpace outputs{P.A, P.B, Eigen::MatrixXd(rows, P.A.cols()),
                       Eigen::MatrixXd::Zero(rows, P.B.cols())};
    outputs.C.row(kOutput) = P.C.row(y);
    outputs.D.row(kOutput) = P.D.row(y);
    for (std::size_t j = 0; j < controllers_.size(); ++j) {
      const RestController& c = controllers_[j];
      outputs.C.row(measured_row(j)) = P.C.row(c.measured);
      outputs.D.row(measured_row(j)) = P.D.row(c.measured);
      if (c.K) outputs.C.middleRows(gain_row_[j], c.K->rows()) = *c.K;
    }
    return minimal_realization(outputs);
  }

  // In this order: seen_plant reads controllers_ and fills gain_row_ as seen_ is built.
  std::vector<RestController> controllers_;
  std::vector<Eigen::Index> gain_row_;  // where each state feedback's K rows start in seen_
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

// What the sensor a controller reads through (its feedback: "" for plant.output's sensor)
// adds to its measurement at the end: its deterministic noise signal's end value, 0 with
// none or when the signal enters the plant through its filter; or why that is no constant.
struct SensorAtEnd {
  double noise = 0.0;
  std::string refusal;
};

SensorAtEnd sensor_at_end(const Scenario& s, const std::string& feedback) {
  const auto at_end = [&](const SignalPtr& noise, bool filtered, double quantization_step,
                          const std::string& sensor) -> SensorAtEnd {
    if (quantization_step > 0.0) return {0.0, sensor + " quantizes"};
    if (!noise || filtered) return {};
    const std::optional<double> end = end_value(*noise, s.duration_s);
    if (!end) return {0.0, sensor + "'s noise signal does not end constant"};
    return {*end, ""};
  };
  if (feedback.empty() || feedback == s.plant.output.value) {
    return at_end(s.sensor_noise.signal, s.anti_aliasing_cutoff_hz.has_value(), s.quantization_step,
                  "the sensor");
  }
  for (const SensorSpec& sensor : s.sensors) {
    if (sensor.name != feedback) continue;
    return at_end(sensor.noise.signal, sensor.anti_aliasing_cutoff_hz.has_value(),
                  sensor.quantization_step, "the sensor '" + sensor.name + "'");
  }
  return {};  // a plant output sampled exactly
}

// The set-point a controller of the spec c follows, when its reference is not another
// controller's output.
const Signal& setpoint_of(const Scenario& s, const ControllerSpec& c) {
  const std::optional<std::size_t> named = setpoint_index(s, c.reference);
  return named ? *s.setpoints[*named].second : *s.setpoint;
}

// The loop's controllers at rest: the digital ones (LinearLoop::controllers, with the specs
// of the same order), the analog one, or the open loop's set-point on the command. `noise`
// is what each one's sensor adds. Empty, with a reason, when one has no linear law or its
// set-point does not end constant.
std::variant<std::vector<RestController>, std::string> rest_controllers(
    const ScenarioRun& run, const std::vector<const ControllerSpec*>& specs,
    const std::vector<double>& noise) {
  const Scenario& s = run.scenario();
  const LinearLoop& loop = run.linear_loop();
  const double duration_s = s.duration_s;
  const Eigen::Index command = index_of(loop.input_names, loop.command);
  if (loop.controllers.empty()) {
    RestController c;
    if (loop.controller) c.law = to_state_space(*loop.controller);  // analog; else open loop
    c.measured = index_of(loop.output_names, loop.measured);
    c.noise = noise.front();
    c.setpoint = *end_value(*s.setpoint, duration_s);
    c.drives = {command};
    return std::vector<RestController>{c};
  }
  std::vector<RestController> rest;
  for (std::size_t j = 0; j < loop.controllers.size(); ++j) {
    const SampledController& sampled = loop.controllers[j];
    RestController c;
    if (sampled.state_gain) {
      c.K = sampled.state_gain;
      c.kr = sampled.law->reference_gain;
    } else if (sampled.law && sampled.law->error_feedback) {
      c.law = to_state_space(*sampled.law->error_feedback);
    } else {
      return controller_called(sampled) + " has no linear law";
    }
    c.measured = static_cast<Eigen::Index>(sampled.measured);
    c.noise = noise[j];
    c.reference = sampled.reference;
    if (!c.reference) {
      const std::optional<double> end = end_value(setpoint_of(s, *specs[j]), duration_s);
      if (!end) return "the set-point of " + controller_called(sampled) + " does not end constant";
      c.setpoint = *end;
    }
    for (const std::string& input : sampled.drives)
      c.drives.push_back(index_of(loop.input_names, input));
    if (sampled.law) c.u_min = sampled.law->u_min, c.u_max = sampled.law->u_max;
    rest.push_back(std::move(c));
  }
  return rest;
}

SteadyOutcome steady_state(const ScenarioRun& run, const Stability& stability) {
  const Scenario& s = run.scenario();
  const std::optional<double> r = end_value(*s.setpoint, s.duration_s);
  if (!r) return not_exact("the set-point does not end constant");
  if (stability.closed_loop && !(stability.loop && stability.stable())) {
    return not_exact("the closed loop is not known to be stable");
  }
  if (const DiscreteScenario* d = run.discrete()) return discrete_steady_state(*d, *r);

  // The digital controllers' specs, outer loops first as LinearLoop::controllers lists them
  // (the analog controller's or none: the sensor of plant.output).
  std::vector<const ControllerSpec*> specs;
  for (const ControllerSpec& c : s.outer_controllers) specs.push_back(&c);
  if (s.controller) specs.push_back(&*s.controller);
  std::vector<std::string> feedbacks;
  for (const ControllerSpec* c : specs) feedbacks.push_back(c->feedback);
  if (specs.empty()) feedbacks.emplace_back();
  std::vector<double> noise;
  for (const std::string& feedback : feedbacks) {
    const SensorAtEnd at_end = sensor_at_end(s, feedback);
    if (!at_end.refusal.empty()) return not_exact(at_end.refusal);
    noise.push_back(at_end.noise);
  }
  const LinearLoop& loop = run.linear_loop();
  if (loop.closed_loop)
    return not_exact("the steady state of an observer-based loop is not modelled");
  Eigen::VectorXd w = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(loop.input_names.size()));
  for (const auto& [input, signal] : loop.input_signals) {
    const std::optional<double> end = end_value(*signal, s.duration_s);
    if (!end) return not_exact("the input '" + loop.input_names[input] + "' does not end constant");
    w(static_cast<Eigen::Index>(input)) += *end;
  }
  const Eigen::Index y = index_of(loop.output_names, s.plant.output.value);
  if (!stability.closed_loop && !open_loop_settles(loop.model, y)) {
    return not_exact("the plant's output does not settle in open loop");
  }
  auto controllers = rest_controllers(run, specs, noise);
  if (const std::string* why = std::get_if<std::string>(&controllers)) return not_exact(*why);
  const SteadyState steady(loop.model, y,
                           std::get<std::vector<RestController>>(std::move(controllers)));
  const std::optional<SteadyState::Rest> rest = steady.solve(w);
  if (!rest) return not_exact("the output has no unique steady state");

  // Limits that act only in the transient leave the steady state to the linear loop.
  std::vector<std::string> nonlinear = run.plant().linearization_notes();
  bool limited = false, inside_limits = true;
  Eigen::Index slot = 0;
  for (const RestController& c : steady.controllers()) {
    limited = limited || std::isfinite(c.u_min) || std::isfinite(c.u_max);
    for (Eigen::Index i = 0; i < c.commands(); ++i, ++slot) {
      inside_limits = inside_limits && c.u_min < rest->u(slot) && rest->u(slot) < c.u_max;
    }
  }
  if (limited) nonlinear.push_back("the controller's output limits");
  if (!nonlinear.empty()) {
    const std::string parts = " (" + joined(nonlinear, "; ") + ")";
    if (!inside_limits) {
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
