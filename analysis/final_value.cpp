#include "cosim/analysis/final_value.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <variant>

#include "analysis/steady_state.hpp"
#include "cosim/analysis/loop_poles.hpp"
#include "cosim/assembly/scenario_run.hpp"
#include "cosim/core/text.hpp"
#include "cosim/lti/minimal_realization.hpp"
#include "cosim/lti/polynomial.hpp"

namespace cosim {
namespace {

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
  Eigen::VectorXd w = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(loop.input_names.size()));
  for (const auto& [input, signal] : loop.input_signals) {
    const std::optional<double> end = end_value(*signal, s.duration_s);
    if (!end) return not_exact("the input '" + loop.input_names[input] + "' does not end constant");
    w(static_cast<Eigen::Index>(input)) += *end;
  }
  const Eigen::Index y = name_index(loop.output_names, s.plant.output.value);
  if (!stability.closed_loop && !open_loop_settles(loop.model, y)) {
    return not_exact("the plant's output does not settle in open loop");
  }
  auto controllers = rest_controllers(
      run, specs, {[&](const Signal& signal) { return end_value(signal, s.duration_s); }, noise});
  if (const std::string* why = std::get_if<std::string>(&controllers)) return not_exact(*why);
  const SteadyState steady(loop.model, y,
                           std::get<std::vector<RestController>>(std::move(controllers)),
                           SteadyState::Over::seen_modes);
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
