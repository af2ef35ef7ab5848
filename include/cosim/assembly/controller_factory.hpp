// Builds the discrete controller of a scenario (the `controller:` section) and says
// which plant signals it samples.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "cosim/assembly/scenario.hpp"
#include "cosim/controllers/loop_poles.hpp"
#include "cosim/engine/discrete_controller.hpp"
#include "cosim/engine/plant.hpp"
#include "cosim/engine/ports.hpp"
#include "cosim/lti/transfer_function.hpp"

namespace cosim {

struct ControllerBuild {
  std::unique_ptr<DiscreteController> controller;
  std::vector<Sampler> samplers;  // one per measurement
  nlohmann::json design;          // how the controller was obtained, for summaries
  std::optional<LoopPoles> loop;  // the closed loop on the plant's ZOH model, when known
  // C(z) of a controller acting on e = r - y (transfer_function, continuous, pid: its
  // linear part, limits ignored); nullopt for state feedback.
  std::optional<TransferFunction> c_of_z;
};

// Types: state_feedback (states, K or poles/poles_s, kr or auto), transfer_function
// (num, den in z), continuous (C(s) discretized at the period); the last two act on
// e = r - y with y through the sensor. command_input and output say where the loop is
// closed (the design methods use the plant's linear model between them). Rejects unknown
// keys of the section. The analog baseline (continuous with discretize: none) is not a
// discrete controller: see analog_controller().
ControllerBuild make_controller(ControllerSpec spec, const Plant& plant, std::size_t command_input,
                                std::size_t output);

// C(s) when the scenario's controller is the analog baseline, else nullopt.
std::optional<TransferFunction> analog_controller(const ControllerSpec& spec);
// The analog loop's poles (s-plane): C(s) in unity feedback with the plant's model from the
// command input to the output (plant_siso, continuous).
LoopPoles analog_loop_poles(const TransferFunction& c_of_s, const StateSpace& plant_siso);

}  // namespace cosim
