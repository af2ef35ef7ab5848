// The linear model of an assembled plant from its command inputs to one output, as the lti
// toolkit's StateSpace (continuous). States in Plant::state_names() order.
#pragma once

#include <vector>

#include "cosim/engine/plant.hpp"
#include "cosim/lti/state_space.hpp"

namespace cosim {

// From one input (the command's) to one output (the measured one).
StateSpace siso_plant_model(const Plant& plant, std::size_t input, std::size_t output);
// From several inputs (a controller's commands), one column of B each in their order.
StateSpace plant_model(const Plant& plant, const std::vector<std::size_t>& inputs,
                       std::size_t output);

}  // namespace cosim
