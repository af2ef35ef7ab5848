// The holds between a digital controller's commands c_k, written at its ticks t_k = kT, and
// the continuous plant input u(t) on [t_k, t_{k+1}):
//  - zero_order:  u = c_k;
//  - first_order: u = c_k + (c_k - c_{k-1}) (t - t_k) / T, the predictive first-order hold,
//    extrapolating along the slope of the last two commands (it jumps at each tick);
//  - triangle:    u = c_{k-1} + (c_k - c_{k-1}) (t - t_k) / T, the delayed triangle hold,
//    continuous, reaching each command one period after it was computed.
// The first tick takes c_{-1} = 0, the value a hold has before any command.
#pragma once

#include <string_view>

#include "cosim/lti/state_space.hpp"

namespace cosim {

enum class HoldKind { zero_order, first_order, triangle };

// "zoh", "foh", "triangle": the names a scenario gives them.
std::string_view hold_name(HoldKind kind);

// The plant as the loop samples it at T through a first-order or triangle hold: over one
// period u = a + b (t - t_k) / T, so x(k+1) = Phi x(k) + G2 a + G3 b, with Phi, G2, G3 from
// exp([[A T, B T, 0], [0, 0, I], [0, 0, 0]]) (G3: the state at T the ramp t / T drives from
// rest; the triangle hold's discretization, lti c2d foh). Over the states [x; c(k-1)]:
//   A = [[Phi, B1], [0, 0]], B = [B0; I], C = [C, D], D = 0, where
//   first_order: B0 = G2 + G3, B1 = -G3;   triangle: B0 = G3, B1 = G2 - G3,
// and y(k) = C x(k) + D u(t_k-) (u just before the tick, c_{k-1} under the triangle hold).
// Throws InputError for a discrete plant, T <= 0, the zero-order hold (delayed_zoh's), and
// a first-order hold on a plant with feedthrough (u(t_k-) = 2 c_{k-1} - c_{k-2} there).
StateSpace sampled_through_hold(const StateSpace& plant, double period_s, HoldKind kind);

}  // namespace cosim
