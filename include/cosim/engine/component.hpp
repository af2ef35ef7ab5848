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
  // Events inside the plant (docs/timing.md). A component with a discontinuity (a relay's
  // switching, a quantizer's step, a saturation's corner) gives functions g(t, x, u) that
  // cross zero there; CVODE locates each crossing, the integrator stops and restarts there,
  // and update_mode() sets the mode the component runs in from then on. The mode is the
  // only thing a component may keep: it changes at events only, never inside the
  // right-hand side, and outputs() and derivatives() read it.
  virtual std::size_t crossing_count() const { return 0; }
  virtual void crossings(double t_s, std::span<const double> x, std::span<const double> u,
                         std::span<double> g) const {
    (void)t_s, (void)x, (void)u, (void)g;
  }
  // At a located crossing (crossed[i] is +1 where g[i] rose through zero, -1 where it fell,
  // 0 elsewhere) and at every event of the run (crossed all zero: the inputs may have
  // jumped past a threshold): moves to the mode that (x, u) calls for, and may set its
  // own state there (a stop: the speed). Returns what changed ("on", "above upper"...; a
  // string literal) or nullptr when nothing did.
  virtual const char* update_mode(double t_s, std::span<double> x, std::span<const double> u,
                                  std::span<const int> crossed) {
    (void)t_s, (void)x, (void)u, (void)crossed;
    return nullptr;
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
