// Builds the discrete controller of a scenario (the `controller:` section) and says
// which plant signals it samples.
#pragma once

#include <memory>
#include <vector>

#include "engine/discrete_controller.hpp"
#include "engine/plant.hpp"
#include "engine/ports.hpp"
#include "engine/scenario.hpp"

namespace cosim {

struct ControllerBuild {
  std::unique_ptr<DiscreteController> controller;
  std::vector<Sampler> samplers;  // one per measurement
};

// Types: state_feedback (states, K, kr), transfer_function (num, den in z, on e = r - y
// with y through the sensor). Rejects unknown keys of the section.
ControllerBuild make_controller(ControllerSpec spec, const Plant& plant);

}  // namespace cosim
