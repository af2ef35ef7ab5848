// State feedback with a reference gain: u = -K x + kr r, from the sampled states.
#pragma once

#include <Eigen/Dense>

#include "cosim/engine/discrete_controller.hpp"

namespace cosim {

class StateFeedback final : public DiscreteController {
 public:
  // K has one entry per measured state; throws InputError when K is empty or not finite.
  StateFeedback(Eigen::RowVectorXd K, double kr);

  std::size_t measurement_count() const override { return static_cast<std::size_t>(K_.size()); }
  double update(double reference, std::span<const double> states) override;
  nlohmann::json describe() const override;

 private:
  Eigen::RowVectorXd K_;
  double kr_;
};

}  // namespace cosim
