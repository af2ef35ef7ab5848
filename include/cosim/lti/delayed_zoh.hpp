// The plant as a digital loop with a computation delay samples it. The output is read at
// t = kT (with the hold as it was just before), and the command u(k) computed from that
// sample reaches the zero-order hold at kT + tau, 0 <= tau < T (docs/timing.md). Over
// [kT, kT + tau) the hold still has u(k-1), so, with Gamma(h) = int_0^h e^{As} ds B,
//   x(k+1) = Ad x(k) + B1 u(k-1) + B0 u(k),   y(k) = C x(k) + D u(k-1),
//   Ad = e^{AT},  B0 = Gamma(T - tau),  B1 = e^{A(T - tau)} Gamma(tau):
// the modified z-transform in state-space form, exact for any tau in [0, T).
#pragma once

#include "cosim/lti/state_space.hpp"

namespace cosim {

// The sampled model over the states [x; u(k-1)] (n + m of them, the plant's first):
//   A = [[Ad, B1], [0, 0]], B = [B0; I], C = [C, D], D = 0.
// The held command u(k-1) is a state only when something reads it (tau > 0, or D != 0);
// otherwise the result is c2d(plant, T, zoh) itself. Throws InputError for a discrete plant,
// T <= 0, or tau outside [0, T).
StateSpace delayed_zoh(const StateSpace& plant, double period_s, double delay_s);

}  // namespace cosim
