// What `cosim analyze` reports for a scenario with a continuous plant, built but not run
// (docs/analyze.md): the plant's linear model, its operating point, its ZOH model at the
// controller period, the controller's linear law, the closed-loop poles, the loop gain
// with its margins, and the frequency-domain specs checked on that loop gain.
#pragma once

#include <Eigen/Dense>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "cosim/analysis/cascade_loop_gains.hpp"
#include "cosim/analysis/frequency_specs.hpp"
#include "cosim/analysis/loop_gain.hpp"
#include "cosim/analysis/loop_poles.hpp"
#include "cosim/analysis/operating_point.hpp"
#include "cosim/assembly/scenario.hpp"
#include "cosim/lti/stability_margins.hpp"
#include "cosim/lti/state_space.hpp"
#include "cosim/lti/transfer_function.hpp"

namespace cosim {

class ScenarioRun;

// The continuous model from the loop's command input to the scenario's output.
struct PlantModel {
  StateSpace model;
  std::vector<std::string> states;  // the model's states, in its order
  std::string input, output;
  // Of the minimal realization (lti/minimal_realization.hpp): without the modes the input
  // does not move or the output does not see (a rotor angle under a speed output).
  Eigen::Index minimal_states;
  TransferFunction transfer_function;  // P(s)
  // From the minimal state-space model, because the transfer function's denominator
  // carries the rounding noise of det(sI - A): an integrator's pole comes out near, not
  // at, s = 0. Empty for an integrating plant (infinite gain).
  std::optional<double> dc_gain;
  std::vector<std::string> notes;  // what the linearization leaves out (a converter's limits)
  // The modes the minimal realization leaves out, and those of them that grow
  // (lti/minimal_realization.hpp: MinimalSplit).
  Roots hidden_modes = {};
  Roots growing_hidden_modes = {};
};

// The controller as summary.json describes it, with its linear law.
struct ControllerModel {
  nlohmann::json description;                       // ScenarioRun::controller_description
  std::optional<TransferFunction> error_feedback;   // C(z), or C(s) for the analog baseline
  std::optional<Eigen::RowVectorXd> feedback_gain;  // K over PlantModel::states
};

struct FrequencySpecResult {
  SpecCheck spec;
  FrequencySpecValue value;  // NaN without a loop gain (then it fails)
  bool pass;
};

struct LoopGainAnalysis {
  LoopGain gain;
  StabilityMargins margins;
};

// One loop of a cascade broken at its command (cascade_loop_gains.hpp), with its margins.
struct CascadeLoopAnalysis {
  std::string name;                           // the controller's
  double period_s = 0.0;                      // its period [s], z's
  std::optional<LoopGainAnalysis> loop_gain;  // none: refusal says why
  std::string refusal;
  std::string command = {};  // CascadeLoopGain::command
  // The loop closed alone, its insides closed and its outside open: the roots of 1 + L = 0
  // over T_k (none without a gain).
  Roots closed_loop_poles = {};
};

struct LoopAnalysis {
  std::string scenario;
  PlantModel plant;
  std::optional<OperatingPoint> operating_point;
  std::optional<StateSpace> zoh;         // with a digital controller, with its computation delay
  double delay_s = 0.0;                  // the controller's computation delay, in the ZOH model
  HoldKind hold = HoldKind::zero_order;  // the controller's hold, which the model is through
  // The ZOH model's states: the plant's, then with a delay the held command ("v(k-1)").
  std::vector<std::string> zoh_states;
  std::optional<ControllerModel> controller;
  std::optional<LoopPoles> closed_loop;
  std::string closed_loop_refusal;  // why several controllers' loop has no lifted poles
  std::optional<LoopGainAnalysis> loop_gain;
  // Several controllers: each loop's own, outer loops first (the whole has none).
  std::vector<CascadeLoopAnalysis> cascade_loops;
  // Each controller with several commands broken at all of them at once.
  std::vector<ReturnDifference> return_differences;
  std::vector<FrequencySpecResult> specs;  // the scenario's frequency-domain ones, in order
};

// run must have a continuous plant (run.discrete() null).
LoopAnalysis analyze_loop(const ScenarioRun& run);

}  // namespace cosim
