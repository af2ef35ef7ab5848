#include "cosim/analysis/loop_gain.hpp"

#include "cosim/assembly/scenario_run.hpp"
#include "cosim/lti/cancel_common_roots.hpp"
#include "cosim/lti/discretize.hpp"

namespace cosim {

namespace {

// The plant as the loop sees it: the modes the output does not see (a rotor angle in a
// speed loop) cancelled, as the loop poles have them. Left in, their pole and zero at
// s = 0 / z = 1 agree only to rounding and spoil |L| at low frequency.
TransferFunction loop_plant(const StateSpace& plant) {
  return cancel_common_roots(to_transfer_function(plant)).reduced;
}

}  // namespace

// The discrete loop sees the plant through the hold; the analog baseline does not. A
// discrete plant has no continuous model to sample (app/analyze_discrete analyses it).
std::optional<StateSpace> zoh_model(const ScenarioRun& run) {
  if (run.discrete()) return std::nullopt;
  const auto& c = run.scenario().controller;
  const LinearLoop& loop = run.linear_loop();
  if (!c || (loop.controller && !loop.controller->is_discrete())) return std::nullopt;
  return c2d(loop.plant, c->period_s, DiscretizationMethod::zoh);
}

std::optional<LoopGain> loop_gain(const ScenarioRun& run) {
  const LinearLoop& loop = run.linear_loop();
  const std::optional<StateSpace> zoh = zoh_model(run);
  if (loop.feedback_gain && zoh) {
    // At the plant input: u = -K x, so L(z) = K (zI - Ad)^-1 Bd.
    const StateSpace broken{zoh->A, zoh->B, *loop.feedback_gain, Eigen::MatrixXd::Zero(1, 1),
                            zoh->period_s};
    return LoopGain{to_transfer_function(broken), "K (zI - Ad)^-1 Bd"};
  }
  if (loop.controller && zoh) {
    return LoopGain{series(*loop.controller, loop_plant(*zoh)), "C(z) P_zoh(z)"};
  }
  if (loop.controller) {
    return LoopGain{series(*loop.controller, loop_plant(loop.plant)), "C(s) P(s)"};
  }
  return std::nullopt;
}

}  // namespace cosim
