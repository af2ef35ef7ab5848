#include "cosim/controllers/state_feedback_design.hpp"

#include "cosim/lti/discretize.hpp"
#include "cosim/lti/pole_placement.hpp"

namespace cosim {

StateFeedbackDesign design_state_feedback(const StateSpace& continuous_plant, double period_s,
                                          const Roots& desired_poles, std::optional<double> kr) {
  StateFeedbackDesign d;
  d.zoh_plant = c2d(continuous_plant, period_s, DiscretizationMethod::zoh);
  d.K = place(d.zoh_plant.A, d.zoh_plant.B, desired_poles);
  d.kr = kr ? *kr : reference_gain(d.zoh_plant, d.K);
  return d;
}

}  // namespace cosim
