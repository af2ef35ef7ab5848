// A controller type the project does not have: a discrete PI on e = r - y with a
// feed-forward of the set-point, run at the controller's period T:
//   e(k) = r(k) - y(k)
//   I(k) = I(k-1) + Ki T e(k)          (backward Euler of Ki/s: Ki T z / (z - 1); I(-1) = 0)
//   u(k) = kff r(k) + Kp e(k) + I(k)
// No limits, no anti-windup. With kff = 0 it is the built-in `pid` with Kd = 0, no limits
// and `discretize: backward_euler`, operation for operation (main.cpp checks the traces).
// Everything of the type is in this file: the class and the factory of type "pi_feedforward".
#pragma once

#include <cmath>
#include <memory>
#include <string>

#include "cosim/cosim.hpp"

namespace custom {

struct PiFeedforwardParameters {
  double Kp = 0.0;        // units of u per unit of y
  double Ki = 0.0;        // per s
  double kff = 0.0;       // units of u per unit of r
  double period_s = 0.0;  // T
};

class PiFeedforward final : public cosim::DiscreteController {
 public:
  explicit PiFeedforward(const PiFeedforwardParameters& p) : p_(p), KiT_(p.Ki * p.period_s) {}

  std::size_t measurement_count() const override { return 1; }

  double update(double reference, std::span<const double> measurements) override {
    const double e = reference - measurements[0];
    integral_ = integral_ + KiT_ * e;
    return p_.kff * reference + p_.Kp * e + integral_;
  }

  nlohmann::json describe() const override {
    return {{"type", "pi_feedforward"},
            {"Kp", p_.Kp},
            {"Ki", p_.Ki},
            {"kff", p_.kff},
            {"method", "backward_euler"}};
  }

  // C(z) = Kp + Ki T z / (z - 1) = ((Kp + Ki T) z - Kp) / (z - 1) on e, the law the loop
  // analysis (closed-loop poles, margins) reads as u = C(z) e. With kff != 0 the law is
  // u = C(z) e + kff r, which ControlLaw cannot state (error feedback has no reference
  // term, and its state feedback is static): then there is none, rather than one that
  // leaves the feed-forward out. The feed-forward does not move the loop's poles (r is an
  // input of the loop), so C(z) alone would give the right poles and margins; but a
  // reader of ControlLaw is promised u = C(z) e, and r -> y would come out wrong.
  std::optional<cosim::ControlLaw> control_law() const override {
    if (p_.kff != 0.0) return std::nullopt;
    return cosim::ControlLaw{cosim::make_transfer_function(Eigen::Vector2d(p_.Kp + KiT_, -p_.Kp),
                                                           Eigen::Vector2d(1.0, -1.0), p_.period_s),
                             {},
                             {}};
  }

  double integral() const { return integral_; }

 private:
  PiFeedforwardParameters p_;
  double KiT_;             // Ki T, the integral's gain per tick
  double integral_ = 0.0;  // I(k-1) before an update, I(k) after
};

// Type "pi_feedforward": Kp (required), Ki [1/s] (default 0), kff (default 0); the
// controller section's type, period, offset, delay and command are read by cosim.
inline cosim::ControllerBuild make_pi_feedforward(cosim::ControllerContext& context) {
  cosim::ParameterMap& p = context.parameters;
  PiFeedforwardParameters pi;
  pi.Kp = p.number("Kp");
  pi.Ki = p.number_or("Ki", 0.0);
  pi.kff = p.number_or("kff", 0.0);
  pi.period_s = context.period_s;
  for (const auto& [key, value] : {std::pair{"Kp", pi.Kp}, {"Ki", pi.Ki}, {"kff", pi.kff}}) {
    if (!std::isfinite(value)) p.fail(key, "must be finite");
  }
  cosim::ControllerBuild build;
  build.controller = std::make_unique<PiFeedforward>(pi);
  // Its one measurement: the scenario's output through the sensor.
  build.samplers.emplace_back(cosim::Sampler::Source::measured_output, 0);
  build.design = {{"method", "backward_euler"}};
  return build;
}

}  // namespace custom
