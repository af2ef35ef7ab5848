// Rotating mass with viscous friction: J dw/dt + b w = torque - tau_load, dtheta/dt = w.
#pragma once

#include "cosim/engine/component.hpp"
#include "cosim/engine/component_registry.hpp"

namespace cosim {

struct RotorParameters {
  double J_kg_m2 = 0.0;         // inertia, > 0
  double b_Nm_s_per_rad = 0.0;  // viscous friction, >= 0
};

class Rotor final : public Component {
 public:
  Rotor(std::string name, const RotorParameters& p);

  // inputs: torque [N m] driving, tau_load [N m] load (opposing)
  // states and outputs: theta [rad], w [rad/s]
  std::vector<std::string> state_names() const override { return {"theta", "w"}; }
  std::vector<std::string> input_names() const override { return {"torque", "tau_load"}; }
  std::vector<std::string> output_names() const override { return {"theta", "w"}; }
  bool has_direct_feedthrough() const override { return false; }
  void outputs(double t_s, std::span<const double> x, std::span<const double> u,
               std::span<double> y) const override;
  void derivatives(double t_s, std::span<const double> x, std::span<const double> u,
                   std::span<double> dxdt) const override;
  LinearBlock linearization() const override;
  nlohmann::json parameters() const override;

 private:
  RotorParameters p_;
};

// The factory of type "rotor": J [kg m^2], b [N m s/rad].
std::unique_ptr<Component> make_rotor(ComponentContext& context);

}  // namespace cosim
