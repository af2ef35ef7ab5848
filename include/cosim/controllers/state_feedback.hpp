// Controller type `state_feedback`: u = -K x + kr r from the sampled states (in C++ also
// with several commands, one row of K and one kr each). Parameters:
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
  // Several commands u = -K x + kr r: one row of K and one entry of kr per command; throws
  // InputError when K is empty, not finite, or kr's size is not K's rows.
  StateFeedback(Eigen::MatrixXd K, Eigen::VectorXd kr);

  std::size_t measurement_count() const override { return static_cast<std::size_t>(K_.cols()); }
  std::size_t command_count() const override { return static_cast<std::size_t>(K_.rows()); }
  double update(double reference, std::span<const double> states) override;
  void update_commands(double reference, std::span<const double> states,
                       std::span<double> commands) override;
  nlohmann::json describe() const override;
  std::optional<ControlLaw> control_law() const override;

 private:
  // commands x measured states, by rows: each command's gains contiguous, as the tick reads
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> K_;
  Eigen::VectorXd kr_;  // one per command
};

ControllerBuild make_state_feedback(ControllerContext& context);

}  // namespace cosim
