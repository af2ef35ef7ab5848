// What `cosim analyze` reports for a scenario with a discrete plant (docs/analyze.md,
// "Discrete plants"): P(z) with both difference-equation forms, the controllable
// canonical realization and its check, the controller and the closed loop, and for the
// scenario's input (recognized from its samples) the residues of Y(z)/z and the closed
// form against the recursion; for a state-space plant the free response from x0.
#pragma once

#include <Eigen/Dense>
#include <optional>
#include <string>
#include <vector>

#include "cosim/analysis/loop_poles.hpp"
#include "cosim/lti/difference_equation.hpp"
#include "cosim/lti/discrete_response.hpp"
#include "cosim/lti/modal_response.hpp"
#include "cosim/lti/residue.hpp"
#include "cosim/lti/state_space.hpp"
#include "cosim/lti/transfer_function.hpp"

namespace cosim {

class ScenarioRun;

// The input as c times a standard input, so that its closed form is exact.
struct ScaledInput {
  DiscreteInput input;
  double scale;  // c
};

// From its samples, every one agreeing to 1e-9 of the largest; nullopt for any other
// sequence (then there is no closed form).
std::optional<ScaledInput> recognize_input(const std::vector<double>& u);

// "impulse", "step", "ramp", "alternating", "geometric", "sine".
std::string input_kind_name(const DiscreteInput& input);
// "u(k) = 2 * k", "r(k) = 1 (step)": the input as a formula in the signal `name`.
std::string input_formula(const ScaledInput& input, const std::string& name);

// A closed form next to the recursion's sequence, compared sample by sample.
struct CheckedClosedForm {
  std::string name;  // the signal it gives: "y", "u", "x1"
  ModalResponse closed_form;
  std::vector<double> closed_form_samples;  // k = 0 .. samples - 1
  std::vector<double> sequence;             // the recursion's
  double max_difference;
};

// y = G u from rest for the recognized input, scaled by its c.
struct ForcedTerms {
  TransferFunction system;    // G
  PartialFractions y_over_z;  // Y(z)/z: the residues of the closed form
};

struct DiscreteResponse {
  std::string of;  // which response, as a formula: "y = T r, T = C P / (1 + C P)"
  std::optional<ForcedTerms> forced;  // empty for the free response
  CheckedClosedForm output;
  std::vector<CheckedClosedForm> states;  // a state-space plant's x_i(k), when reported
};

struct DiscreteLoopModel {
  TransferFunction controller;                          // C(z) on e = r - y
  TransferFunction closed_loop;                         // unity_feedback(series(C, P))
  LoopPoles poles;                                      // without cancellations
  std::optional<TransferFunction> desired_closed_loop;  // a deadbeat design's W(z)
};

struct DiscreteAnalysis {
  std::string scenario;
  double period_s;
  bool period_in_seconds;  // false: the plant counts samples (period 1)
  int samples;
  TransferFunction plant;
  ForwardDifferenceEquation forward;
  DelayDifferenceEquation delay;
  StateSpace realization;  // controllable canonical
  double realization_error;
  bool realizes;
  std::optional<StateSpace> state_space;  // the plant as given, with x0
  Eigen::VectorXd x0;
  // Says so when the difference equation starts from given values, while the closed
  // forms are from rest; empty otherwise.
  std::string plant_note;
  std::string input_name;  // "r" in closed loop, "u" open loop
  std::optional<ScaledInput> input;
  std::string input_note;  // why there is no closed form, when input is empty
  std::optional<DiscreteLoopModel> loop;
  std::optional<DiscreteResponse> response;  // y
  std::optional<DiscreteResponse> control;   // u, in closed loop
  std::optional<DiscreteResponse> free;      // y from x0, for a state-space plant
};

// run.discrete() must be set.
DiscreteAnalysis analyze_discrete(const ScenarioRun& run);

}  // namespace cosim
