// The plant's operating point for `cosim analyze`: the equilibrium for the scenario's
// constant inputs, the linear model around it over every plant input, and the transfer
// function from each input to the output with its poles, natural frequency, damping and
// static gain (docs/analyze.md). Generic over the plant: nothing here knows a DC motor.
#pragma once

#include <Eigen/Dense>
#include <optional>
#include <string>
#include <vector>

#include "cosim/lti/damping.hpp"
#include "cosim/lti/state_space.hpp"
#include "cosim/lti/transfer_function.hpp"

namespace cosim {

class ScenarioRun;

struct OperatingInput {
  std::string name;
  double value;
  std::string source;  // where the value comes from, for the report
};

// A state that integrates others and feeds nothing back (a rotor angle): it has no rest
// value, only a rate at the operating point.
struct DriftingState {
  std::string name;
  double rate_per_s;  // NaN when the equilibrium does not exist
};

// From one plant input to the output, over the minimal realization: without the modes it
// does not move or the output does not see (lti/minimal_realization.hpp).
struct InputChannel {
  std::string input;
  TransferFunction G;
  std::vector<PoleDamping> poles;
  double static_gain;  // +-infinity for an integrating channel
};

struct OperatingPoint {
  std::string output;
  std::vector<OperatingInput> inputs;
  std::vector<std::string> state_names;  // the states at rest, the model's order
  std::optional<Eigen::VectorXd> state;  // the equilibrium; empty when there is none
  std::vector<DriftingState> drifting;
  StateSpace model;  // over state_names, every plant input, the output
  std::vector<InputChannel> channels;
  std::vector<std::string> notes;  // why there is no equilibrium, and the like
};

// Constant inputs: a disturbance's mean over the run; the set-point's final value on the
// input it drives in open loop; with controllers, the commands of every controller at rest
// together with the plant (analysis/steady_state.hpp), each on its own measurement and
// reference: integral action holds it there, a law without rests at u = C(1) e.
OperatingPoint operating_point(const ScenarioRun& run);

}  // namespace cosim
