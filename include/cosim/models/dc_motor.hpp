// Permanent-magnet DC motor, electrical side: L di/dt + R i + k w = v, torque = k i.
// With L = 0 the current is algebraic, i = (v - k w) / R: the state disappears and the
// torque output depends directly on the inputs (as in the antenna seed case).
#pragma once

#include "cosim/engine/component.hpp"
#include "cosim/engine/component_registry.hpp"

namespace cosim {

struct DcMotorParameters {
  double R_ohm = 0.0;     // armature resistance, > 0
  double L_H = 0.0;       // armature inductance, >= 0 (0: current is algebraic)
  double k_Nm_per_A = 0;  // torque constant = back-emf constant [V s/rad], > 0
};

class DcMotor final : public Component {
 public:
  DcMotor(std::string name, const DcMotorParameters& p);

  // inputs: v [V] armature voltage, w [rad/s] shaft speed (for the back-emf)
  // outputs: torque [N m], i [A]; state (L > 0 only): i [A]
  std::vector<std::string> state_names() const override;
  std::vector<std::string> input_names() const override { return {"v", "w"}; }
  std::vector<std::string> output_names() const override { return {"torque", "i"}; }
  bool has_direct_feedthrough() const override { return p_.L_H == 0.0; }
  void outputs(double t_s, std::span<const double> x, std::span<const double> u,
               std::span<double> y) const override;
  void derivatives(double t_s, std::span<const double> x, std::span<const double> u,
                   std::span<double> dxdt) const override;
  LinearBlock linearization() const override;
  nlohmann::json parameters() const override;

 private:
  DcMotorParameters p_;
};

// The factory of type "dc_motor": R [ohm], L [H] (0: no current state), k [N m/A].
std::unique_ptr<Component> make_dc_motor(ComponentContext& context);

}  // namespace cosim
