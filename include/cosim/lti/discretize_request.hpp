// Internal to the discretize implementation: the checks shared by the state-space and
// transfer-function c2d/d2c, and the bilinear substitution constant.
#pragma once

#include "cosim/lti/discretization_method.hpp"

namespace cosim::detail {

// Throws InputError for a discrete input, a period that is not positive and finite, a
// prewarp frequency out of (0, pi/T), or a prewarp frequency given to another method.
void check_c2d_request(bool input_is_discrete, double period_s, DiscretizationMethod method,
                       double prewarp_rad_s);

// Throws InputError for a continuous input or a d2c method other than zoh and tustin.
void check_d2c_request(bool input_is_discrete, DiscretizationMethod method);

// k in s = k (z - 1)/(z + 1): 2/T for tustin, w0/tan(w0 T/2) for tustin_prewarp.
double bilinear_constant(double period_s, DiscretizationMethod method, double prewarp_rad_s);

}  // namespace cosim::detail
