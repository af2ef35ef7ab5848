// Controller type `state_feedback`: u = -K x + kr r from the sampled states. Parameters:
// states (the plant states it samples, in its order), and either K (given gains) or poles
// (z-plane) / poles_s (s-plane, mapped by z = exp(s T)) for a pole-placement design on the
// plant's exact ZOH model at the controller period (the model the sampled loop really
// sees); kr a number, or auto for unit DC gain of the designed loop.
#pragma once

#include <Eigen/Dense>

#include "cosim/controllers/controller_registry.hpp"
#include "cosim/engine/discrete_controller.hpp"

namespace cosim {

class StateFeedback final : public DiscreteController {
 public:
  // K has one entry per measured state; throws InputError when K is empty or not finite.
  StateFeedback(Eigen::RowVectorXd K, double kr);

  std::size_t measurement_count() const override { return static_cast<std::size_t>(K_.size()); }
  double update(double reference, std::span<const double> states) override;
  nlohmann::json describe() const override;
  std::optional<ControlLaw> control_law() const override { return ControlLaw{{}, K_, kr_}; }

 private:
  Eigen::RowVectorXd K_;
  double kr_;
};

ControllerBuild make_state_feedback(ControllerContext& context);

}  // namespace cosim
