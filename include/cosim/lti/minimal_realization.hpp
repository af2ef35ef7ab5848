// The minimal realization of a state-space model: its controllable and observable part,
// found by orthogonal staircase reductions (Rosenbrock's controllability staircase, and
// the same on the dual (A', C', B') for observability), never by matching the roots of a
// transfer function's numerator and denominator (which agree only to rounding).
//
// Tolerance: a singular value of a staircase block counts where it exceeds
// 10 n^2 eps max(||A||_F, ||B||_F) (||C||_F for the observability pass), n the number of
// states: ten times the rounding that up to n orthogonal transformations per pass leave
// (each a few n eps ||A||), far below any coupling a model means. A mode coupled more
// weakly than that is taken as not coupled at all.
#pragma once

#include "cosim/lti/polynomial.hpp"
#include "cosim/lti/state_space.hpp"
#include "cosim/lti/transfer_function.hpp"

namespace cosim {

// (A, B, C, D) on the controllable and observable states, in orthogonally transformed
// coordinates: the same transfer matrix, no mode that the inputs do not move or the outputs
// do not see (a rotor angle that integrates the speed of a speed loop). A model that is
// minimal already comes back unchanged.
StateSpace minimal_realization(const StateSpace& ss);

// The minimal realization with the modes it leaves out.
struct MinimalSplit {
  StateSpace minimal;  // as minimal_realization gives it
  // Those the inputs do not move, then those the outputs do not see: eigenvalues of the
  // parts the staircases split off (in s, or in z for a discrete model). A rotor angle's
  // integrator under a speed output is one (near 0).
  Roots hidden;
  // Those of them that grow: Re s, or |z| - 1, above sqrt(eps) max(1, ||A||_F). No loop
  // around the model can stabilize them, and no loop pole shows them.
  Roots growing;
};
MinimalSplit minimal_split(const StateSpace& ss);

// The transfer function of a SISO model's minimal realization: the plant as a loop around
// it sees it. Its poles are the modes the loop can move and see, and its DC gain is finite
// unless an integrator is among them.
TransferFunction minimal_transfer_function(const StateSpace& siso);

}  // namespace cosim
