// The loop broken where the controller meets the plant, with negative feedback, as the
// margins and the frequency-domain specs read it (docs/analyze.md):
//  - a continuous or transfer-function controller, discrete: L(z) = C(z) P_zoh(z);
//  - the analog baseline: L(s) = C(s) P(s);
//  - state feedback over every state, broken at the plant input: L(z) = K (zI - Ad)^-1 Bd.
// With a computation delay, P_zoh and (Ad, Bd) are the sampled model with the held command
// u(k-1) as a state (lti/delayed_zoh.hpp), so L is exact for the delayed loop too.
#pragma once

#include <optional>
#include <string>

#include "cosim/lti/state_space.hpp"
#include "cosim/lti/transfer_function.hpp"

namespace cosim {

class ScenarioRun;

struct LoopGain {
  TransferFunction L;
  std::string form;  // "C(z) P_zoh(z)", "C(s) P(s)" or "K (zI - Ad)^-1 Bd"
};

// The plant sampled through the hold at the controller period, with the computation delay
// (LinearLoop::zoh); empty for the analog baseline and without a controller.
std::optional<StateSpace> zoh_model(const ScenarioRun& run);

// A state-feedback law's K over the sampled model's states: the plant's, then the held
// command u(k-1) of a computation delay, which the law does not feed back (gain 0).
Eigen::RowVectorXd sampled_feedback_gain(const Eigen::RowVectorXd& K, const StateSpace& zoh);

// Empty when the loop has no linear form (no controller, state feedback over part of the
// states).
std::optional<LoopGain> loop_gain(const ScenarioRun& run);

}  // namespace cosim
