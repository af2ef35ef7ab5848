// Controller types by name (the `type` of the controller section). A factory builds one
// controller from its parameters and what the assembly knows of the plant it will control;
// keys the factory did not read are refused after it returns, with the file, line and key.
#pragma once

#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "cosim/core/error.hpp"
#include "cosim/core/parameter_map.hpp"
#include "cosim/core/registry.hpp"
#include "cosim/engine/discrete_controller.hpp"
#include "cosim/engine/ports.hpp"
#include "cosim/lti/state_space.hpp"
#include "cosim/lti/transfer_function.hpp"

namespace cosim {

// The plant as a controller's design sees it: the loop from the command input (or inputs) to
// the measured output (through the sensor's anti-aliasing filter when there is one), computed
// once by the assembly.
struct ControlledPlant {
  std::vector<std::string> state_names;  // what a Sampler of Source::state indexes
  // The continuous model; absent for a plant in discrete time.
  std::optional<StateSpace> continuous;
  // The model at the controller period: the continuous one sampled through the zero-order
  // hold, or the discrete plant itself. States in state_names order; an input per command
  // (the first command's alone but with `commands`).
  StateSpace discrete;
  // Its transfer function from the first command, from the minimal realization (without the
  // modes the output does not see), as the loop sees the plant (lti/minimal_realization.hpp).
  TransferFunction discrete_loop;
  // Why these models are not what the controller acts on, when they are not: an outer
  // loop of a cascade acts on the closed inner loops. "" when they are.
  std::string not_acted_on;
};

struct ControllerContext {
  std::string type;
  double period_s;           // the controller's sample period T
  double delay_s;            // its computation delay: the hold is written delay_s after a tick
  ParameterMap& parameters;  // its keys; type, period, offset, delay and command already read
  const ControlledPlant& plant;
  // How many plant inputs it drives (`commands`), one command each; plant is the model from
  // the first.
  std::size_t commands = 1;

  // The plant models for a design from them (pole placement, deadbeat, an observer's
  // model); throws InputError at the controller's section when they are not what it acts
  // on (ControlledPlant::not_acted_on).
  const ControlledPlant& design_plant() const;
};

struct ControllerBuild {
  std::unique_ptr<DiscreteController> controller;  // null for an analog controller
  std::vector<Sampler> samplers;                   // one per measurement, in its order
  nlohmann::json design;  // how it was obtained (method, requested poles, C(s)), for reports
  // C(s) on e = r - y run in continuous time inside the plant instead of a discrete
  // controller (the analog baseline).
  std::optional<TransferFunction> analog_c_of_s;
  // The controller is a C(s) that `discretize: none` runs in continuous time: a digital
  // one was discretized from it, an analog one is it. `cosim compare` then adds that
  // analog run as the baseline its digital variants are judged against.
  bool has_analog_baseline = false;
};

// The build of a controller that feeds back the measured output (y through the sensor),
// made by `make`: an InputError its constructor throws (a relation between parameters) is
// reported at the controller's mapping, with the file and line.
template <typename Make>
ControllerBuild output_feedback(ParameterMap& parameters, Make make) {
  ControllerBuild b;
  try {
    b.controller = make();
  } catch (const InputError& e) {
    if (std::string(e.what()).rfind(parameters.file(), 0) == 0) throw;  // located already
    parameters.fail_here(e.what());
  }
  b.samplers.emplace_back(Sampler::Source::measured_output, 0);
  return b;
}

// The samplers of the plant states listed under `key`, read exactly, in the listed order. A
// name that is not a plant state is refused at the key, and so is one listed twice (its
// gains would add up on one state, which no list means).
std::vector<Sampler> state_samplers(ParameterMap& parameters, std::string_view key,
                                    const std::vector<std::string>& plant_states);

using ControllerFactory = std::function<ControllerBuild(ControllerContext&)>;
using ControllerRegistry = Registry<ControllerFactory>;

}  // namespace cosim
