// A component type the project does not have: a backlash-free gearbox between a motor
// (the input side) and a load (the output side), with ratio n and efficiency eta:
//   torque_out = eta n torque_in      [N m], the torque it applies to the load
//   w_in       = n w_out              [rad/s], the motor-side speed it imposes
// No state; both outputs read the inputs (direct feedthrough); linear, so linearization()
// is exact. Seen from the motor, a load J, b becomes J / (eta n^2), b / (eta n^2) (the
// reflected inertia and friction). eta is constant whatever the direction of the power
// flow (a real gear loses more when the load drives the motor): the model stays linear.
// Everything of the type is in this file: the class and the factory of type "gearbox".
#pragma once

#include <cmath>
#include <memory>
#include <string>

#include "cosim/cosim.hpp"

namespace custom {

class Gearbox final : public cosim::Component {
 public:
  // n > 0 (w_in / w_out), 0 < eta <= 1; throws cosim::InputError otherwise.
  Gearbox(std::string name, double n, double eta) : Component(std::move(name)), n_(n), eta_(eta) {
    if (!(n > 0.0) || !std::isfinite(n)) {
      throw cosim::InputError("gearbox '" + this->name() + "': n must be > 0");
    }
    if (!(eta > 0.0 && eta <= 1.0)) {
      throw cosim::InputError("gearbox '" + this->name() + "': eta must be in (0, 1]");
    }
  }

  // inputs: torque_in [N m] from the motor, w_out [rad/s] of the load;
  // outputs: torque_out [N m] to the load, w_in [rad/s] to the motor
  std::vector<std::string> state_names() const override { return {}; }
  std::vector<std::string> input_names() const override { return {"torque_in", "w_out"}; }
  std::vector<std::string> output_names() const override { return {"torque_out", "w_in"}; }
  bool has_direct_feedthrough() const override { return true; }

  void outputs(double, std::span<const double>, std::span<const double> u,
               std::span<double> y) const override {
    y[0] = eta_ * n_ * u[0];
    y[1] = n_ * u[1];
  }
  void derivatives(double, std::span<const double>, std::span<const double>,
                   std::span<double>) const override {}

  cosim::LinearBlock linearization() const override {
    Eigen::MatrixXd D(2, 2);
    D << eta_ * n_, 0.0, 0.0, n_;
    return {Eigen::MatrixXd::Zero(0, 0), Eigen::MatrixXd::Zero(0, 2), Eigen::MatrixXd::Zero(2, 0),
            D};
  }
  nlohmann::json parameters() const override { return {{"n", n_}, {"eta", eta_}}; }

 private:
  double n_;
  double eta_;
};

// Type "gearbox": n (required, > 0), eta (default 1, in (0, 1]).
inline std::unique_ptr<cosim::Component> make_gearbox(cosim::ComponentContext& context) {
  cosim::ParameterMap& p = context.parameters;
  const double n = p.positive_number("n");
  const double eta = p.number_or("eta", 1.0);
  if (!(eta > 0.0 && eta <= 1.0)) p.fail("eta", "must be in (0, 1]");
  return std::make_unique<Gearbox>(context.name, n, eta);
}

}  // namespace custom
