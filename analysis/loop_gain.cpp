#include "cosim/analysis/loop_gain.hpp"

#include "cosim/assembly/scenario_run.hpp"
#include "cosim/lti/minimal_realization.hpp"

namespace cosim {

// The discrete loop sees the plant through the hold; the analog baseline does not. A
// discrete plant has no continuous model to sample (the discrete analysis analyses it).
std::optional<StateSpace> zoh_model(const ScenarioRun& run) {
  if (run.discrete()) return std::nullopt;
  return run.linear_loop().zoh;
}

Eigen::RowVectorXd sampled_feedback_gain(const Eigen::RowVectorXd& K, const StateSpace& zoh) {
  Eigen::RowVectorXd padded = Eigen::RowVectorXd::Zero(zoh.states());
  padded.head(K.size()) = K;
  return padded;
}

std::optional<LoopGain> loop_gain(const ScenarioRun& run) {
  if (run.discrete()) return std::nullopt;
  const LinearLoop& loop = run.linear_loop();
  // A lifted loop's gains are its controllers' own (cascade_loop_gains.hpp).
  if (loop.lifted()) return std::nullopt;
  if (loop.feedback_gain && loop.zoh) {
    // At the plant input: u = -K x, so L(z) = K (zI - Ad)^-1 Bd.
    const StateSpace broken{loop.zoh->A, loop.zoh->B,
                            sampled_feedback_gain(*loop.feedback_gain, *loop.zoh),
                            Eigen::MatrixXd::Zero(1, 1), loop.zoh->period_s};
    return LoopGain{to_transfer_function(broken), "K (zI - Ad)^-1 Bd"};
  }
  if (loop.output_feedback && loop.zoh) {
    // At the plant input: u = -C(z) y, the observer and the gain together.
    return LoopGain{series(*loop.output_feedback, minimal_transfer_function(*loop.zoh)),
                    "C_obs(z) P_zoh(z)"};
  }
  if (loop.controller && loop.zoh) {
    return LoopGain{series(*loop.controller, minimal_transfer_function(*loop.zoh)),
                    "C(z) P_zoh(z)"};
  }
  if (loop.controller) {
    return LoopGain{series(*loop.controller, minimal_transfer_function(loop.plant)), "C(s) P(s)"};
  }
  return std::nullopt;
}

}  // namespace cosim
