// The closed-loop poles of a designed loop, from the linear models (not from a run):
// what `cosim compare` reports as the loop's stability next to what the trace shows.
#pragma once

#include <nlohmann/json.hpp>

#include "cosim/lti/polynomial.hpp"
#include "cosim/lti/state_space.hpp"
#include "cosim/lti/transfer_function.hpp"

namespace cosim {

struct LoopPoles {
  Roots poles;
  bool discrete;  // z-plane (stable inside the unit circle) or s-plane (left half-plane)

  double largest_magnitude() const;
  bool stable() const;
  nlohmann::json to_json() const;
};

// eig(Ad - Bd K) for u = -K x + kr r on the discrete plant.
LoopPoles state_feedback_loop_poles(const StateSpace& discrete_plant, const Eigen::RowVectorXd& K);
// Unity negative feedback of controller C and plant P (both in z or both in s): the roots
// of den_C den_P + num_C num_P, so that no pole is lost to a cancellation.
LoopPoles unity_feedback_loop_poles(const TransferFunction& controller,
                                    const TransferFunction& plant);

}  // namespace cosim
