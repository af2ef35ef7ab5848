// State feedback designed by pole placement on the plant's exact ZOH model at the
// controller period (the model the sampled loop really sees), with the reference gain
// for unit DC gain of the closed loop.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>

#include "cosim/lti/polynomial.hpp"
#include "cosim/lti/state_space.hpp"

namespace cosim {

struct StateFeedbackDesign {
  Eigen::RowVectorXd K;  // u = -K x + kr r, states in the plant model's order
  double kr;
  StateSpace zoh_plant;  // the discrete model the design used
};

// continuous_plant: SISO and continuous; desired_poles in the z-plane. kr: given, or
// computed (nullopt) for unit DC gain. Throws InputError when (Ad, Bd) is not
// controllable or no reference gain gives unit DC gain.
StateFeedbackDesign design_state_feedback(const StateSpace& continuous_plant, double period_s,
                                          const Roots& desired_poles, std::optional<double> kr);

}  // namespace cosim
