// Deadbeat / finite-settling design by the closed loop one wants: given the plant P(z) and
// the desired reference-to-output transfer function W(z) of the unity-feedback loop, the
// controller is C = W / (P (1 - W)), with common numerator/denominator roots cancelled
// numerically (cancel_common_roots). The design is refused (InputError saying why) when
//  - P or W is continuous or improper, their periods differ, W = 0 or W = 1;
//  - W's relative degree is below P's (the plant's delay): C would need future errors;
//  - C comes out improper (W(infinity) = 1 with a proper plant);
//  - C would cancel a plant pole or zero on or outside the unit circle: the cancelled mode
//    stays in the loop, hidden from the output and unstable (or undamped). An unstable plant
//    pole must be a zero of 1 - W, an unstable plant zero a zero of W.
// Cancelling stable plant poles and zeros is what the method does and is accepted.
#pragma once

#include "cosim/lti/transfer_function.hpp"

namespace cosim {

struct DeadbeatDesign {
  TransferFunction controller;
  // C P / (1 + C P) as unity_feedback(series(C, P)) forms it: the stable cancellations
  // stay visible (equal to W once they are cancelled).
  TransferFunction closed_loop;
};

DeadbeatDesign design_deadbeat(const TransferFunction& plant,
                               const TransferFunction& desired_closed_loop);

// deg den - deg num of the trimmed polynomials (the delay in samples of a discrete system).
Eigen::Index relative_degree(const TransferFunction& tf);

}  // namespace cosim
