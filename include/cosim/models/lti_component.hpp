// A continuous single-input single-output linear block dx/dt = A x + B u, y = C x + D u
// as a plant component: the analog baseline controller runs this way inside the CVODE
// state. Input "u", output "y", states "x1".."xn".
#pragma once

#include "cosim/engine/component.hpp"

namespace cosim {

class LtiComponent final : public Component {
 public:
  // B: n x 1, C: 1 x n, D: 1 x 1; throws InputError for mismatched sizes.
  LtiComponent(std::string name, LinearBlock model);

  std::vector<std::string> state_names() const override;
  std::vector<std::string> input_names() const override { return {"u"}; }
  std::vector<std::string> output_names() const override { return {"y"}; }
  bool has_direct_feedthrough() const override { return model_.D(0, 0) != 0.0; }
  void outputs(double t_s, std::span<const double> x, std::span<const double> u,
               std::span<double> y) const override;
  void derivatives(double t_s, std::span<const double> x, std::span<const double> u,
                   std::span<double> dxdt) const override;
  LinearBlock linearization() const override { return model_; }
  nlohmann::json parameters() const override;

 private:
  LinearBlock model_;
};

}  // namespace cosim
