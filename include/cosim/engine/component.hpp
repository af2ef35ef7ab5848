// A continuous plant component: a block with named states, inputs and outputs that
// holds no state of its own. The Plant gives it a slice of the global state vector
// that CVODE integrates; outputs() and derivatives() run on the integrator's hot path,
// so they allocate nothing and throw nothing.
#pragma once

#include <Eigen/Dense>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <vector>

namespace cosim {

// dx/dt = A x + B u, y = C x + D u, in the component's own state/input/output order.
struct LinearBlock {
  Eigen::MatrixXd A, B, C, D;
};

class Component {
 public:
  explicit Component(std::string name) : name_(std::move(name)) {}
  virtual ~Component() = default;
  Component(const Component&) = delete;
  Component& operator=(const Component&) = delete;

  const std::string& name() const { return name_; }

  // Local names (without the component prefix), fixed at construction.
  virtual std::vector<std::string> state_names() const = 0;
  virtual std::vector<std::string> input_names() const = 0;
  virtual std::vector<std::string> output_names() const = 0;
  // The state at t = 0 that the scenario's plant.initial_state starts from: zeros, or what
  // the component's parameters give (an ode's `states`).
  virtual std::vector<double> initial_state() const {
    return std::vector<double>(state_names().size(), 0.0);
  }
  // True when outputs() reads the inputs (the plant orders evaluation by it).
  virtual bool has_direct_feedthrough() const = 0;

  virtual void outputs(double t_s, std::span<const double> x, std::span<const double> u,
                       std::span<double> y) const = 0;
  virtual void derivatives(double t_s, std::span<const double> x, std::span<const double> u,
                           std::span<double> dxdt) const = 0;

  // The exact linear model of a linear component; for a nonlinear one (a saturation),
  // the model of its linear region, with linearization_note() saying what was dropped.
  virtual LinearBlock linearization() const = 0;
  virtual std::string linearization_note() const { return {}; }
  // True when at (x, u) the component is inside the region linearization() models (a
  // saturation within its limits); always for a linear component.
  virtual bool acts_linearly(std::span<const double> x, std::span<const double> u) const {
    (void)x;
    (void)u;
    return true;
  }
  // The parameters as given, for reports.
  virtual nlohmann::json parameters() const = 0;
  // Why outputs() or derivatives() failed, for a component that can fail there (it cannot
  // throw: it writes NaN and keeps its reason); empty when it has not failed.
  virtual std::string failure() const { return {}; }

 private:
  std::string name_;
};

}  // namespace cosim
