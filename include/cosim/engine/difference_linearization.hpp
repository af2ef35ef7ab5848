// The linear model of a component at an operating point by central differences, for a
// component that has no exact one (a user-written ODE). Column j of [A B; C D] is
//
//   ([f; g](z + h_j e_j) - [f; g](z - h_j e_j)) / (2 h_j),   z = (x, u),
//   h_j = cbrt(eps) * max(1, |z_j|)   (eps = 2^-52, so h_j is about 6.1e-6 at |z_j| <= 1),
//
// where f is derivatives() and g outputs(). The truncation error of the quotient is
// h^2 |f'''| / 6 and the rounding error eps |f| / h; the cube root of eps balances the two,
// about 1e-11 of the functions' scale for smooth ones. The divisor is the difference of the
// two perturbed points as stored, so the rounding of z +- h does not bias the quotient.
#pragma once

#include <span>

#include "cosim/engine/component.hpp"

namespace cosim {

// The linear model of `component` around (x, u) at time t_s, as above. Allocates (it runs
// while the plant is built, not on the integrator's hot path).
LinearBlock central_difference_linearization(const Component& component, double t_s,
                                             std::span<const double> x, std::span<const double> u);

}  // namespace cosim
