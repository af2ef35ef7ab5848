// Rotating mass with viscous friction: J dw/dt + b w = torque - tau_load, dtheta/dt = w;
// with Coulomb friction, J dw/dt + b w + coulomb sign(w) = torque - tau_load while it
// slips, and it sticks (dw/dt = 0 at w = 0) while the net torque torque - tau_load stays
// within the static friction (Karnopp's model). The switches between slipping forward,
// sticking and slipping backward are events located by the integrator (docs/timing.md).
#pragma once

#include "cosim/engine/component.hpp"
#include "cosim/engine/component_registry.hpp"

namespace cosim {

struct RotorParameters {
  double J_kg_m2 = 0.0;         // inertia, > 0
  double b_Nm_s_per_rad = 0.0;  // viscous friction, >= 0
  double coulomb_Nm = 0.0;      // Coulomb (sliding) friction, >= 0
  double static_Nm = 0.0;       // static (break-away) friction, >= coulomb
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
  std::string linearization_note() const override;
  bool acts_linearly(std::span<const double> x, std::span<const double> u) const override;
  std::size_t crossing_count() const override { return p_.coulomb_Nm > 0.0 ? 3 : 0; }
  void crossings(double t_s, std::span<const double> x, std::span<const double> u,
                 std::span<double> g) const override;
  const char* update_mode(double t_s, std::span<double> x, std::span<const double> u,
                          std::span<const int> crossed) override;
  nlohmann::json parameters() const override;

 private:
  enum class Motion { unknown, forward, stuck, backward };  // unknown: before the first event
  RotorParameters p_;
  Motion motion_ = Motion::unknown;
};

// The factory of type "rotor": J [kg m^2], b [N m s/rad], optional coulomb and static [N m]
// (static defaults to coulomb).
std::unique_ptr<Component> make_rotor(ComponentContext& context);

}  // namespace cosim
