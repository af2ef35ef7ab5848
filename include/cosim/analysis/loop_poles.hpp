// The closed-loop poles of a scenario's loop, from the linear models (not from a run):
// what `cosim compare` reports as the loop's stability next to what the trace shows.
//  - error feedback, digital: the roots of den_C den_P + num_C num_P with P the ZOH model
//    (or the discrete plant), so that no pole is lost to a cancellation between C and P;
//  - the analog baseline: the same in s with P(s);
//  - state feedback over every state: eig(Ad - Bd K).
// P is the plant's minimal realization (lti/minimal_realization.hpp): a mode the loop can
// neither move nor see (a rotor angle) is not a loop pole. One that grows, though, makes
// the loop unstable whatever its poles: it is kept apart (growing_hidden) and decides the
// verdict. With a computation delay the
// ZOH model carries the held command u(k-1) as a state (lti/delayed_zoh.hpp): one more pole.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>

#include "cosim/lti/polynomial.hpp"
#include "cosim/lti/state_space.hpp"
#include "cosim/lti/transfer_function.hpp"

namespace cosim {

class ScenarioRun;

struct LoopPoles {
  Roots poles;
  bool discrete;  // z-plane (stable inside the unit circle) or s-plane (left half-plane)
  // z's period: the controller's, or a cascade's common period (multirate_poles.hpp); 0 in s.
  double period_s;
  // The plant's growing modes that the loop cannot move or cannot see, in the same plane:
  // no loop pole, but the loop is unstable with them (lti/minimal_realization.hpp).
  Roots growing_hidden = {};

  double largest_magnitude() const;
  bool stable() const;
  // "closed loop stable (largest |z| = 0.9321)" or "closed loop UNSTABLE (pole 1.02+0.3j,
  // |z| = 1.063)": the deciding pole is the largest |z| in z, the largest Re s in s; a
  // growing hidden mode decides before any pole.
  std::string verdict() const;
  nlohmann::json to_json() const;
};

// eig(Ad - Bd K) for u = -K x + kr r on the discrete plant.
LoopPoles state_feedback_loop_poles(const StateSpace& discrete_plant, const Eigen::RowVectorXd& K);
// Unity negative feedback of controller C and plant P (both in z or both in s).
LoopPoles unity_feedback_loop_poles(const TransferFunction& controller,
                                    const TransferFunction& plant);

// The loop's poles; none when the controller has no linear law the plant model covers (no
// controller, state feedback over part of the states). Several controllers: their loop
// lifted to the common period (multirate_loop_poles).
std::optional<LoopPoles> loop_poles(const ScenarioRun& run);

// The controller's description (ScenarioRun::controller_description) with the loop's
// poles as closed_loop_poles, as summary.json and compare.json report it; null without a
// controller.
nlohmann::json controller_report(const ScenarioRun& run);

}  // namespace cosim
