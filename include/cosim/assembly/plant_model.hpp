// The single-input single-output linear model of an assembled plant, from the command
// input to the measured output, as the lti toolkit's StateSpace (continuous). States in
// Plant::state_names() order.
#pragma once

#include "cosim/engine/plant.hpp"
#include "cosim/lti/state_space.hpp"

namespace cosim {

StateSpace siso_plant_model(const Plant& plant, std::size_t input, std::size_t output);

}  // namespace cosim
