// Continuous-to-discrete (c2d) and discrete-to-continuous (d2c) conversion of state-space
// models and transfer functions. Conventions (see docs/lti.md):
//  - zoh/foh via the matrix exponential of an augmented matrix; foh in the state coordinates
//    x - Gamma2 u so the result is an ordinary state-space model (scipy, Octave);
//  - impulse: h_d[k] = T h(kT) for k >= 0 (scipy and MATLAB scale by T, so the discrete DC
//    gain approaches the continuous one as T -> 0); needs D = 0;
//  - tustin, prewarp, forward and backward Euler are the substitutions named in
//    DiscretizationMethod; for a state-space model they are the generalized bilinear
//    transform (scipy's gbt state coordinates);
//  - matched (SISO): z = exp(s T) for poles and finite zeros, zeros at infinity to z = -1
//    except one, the gain matched at s = 0 / z = 1, or, when a pole or zero lies within
//    sqrt(eps) of it, at the first real s = k 0.1/T (z = exp(k 0.1)) clear of them: the
//    convention of Octave's control package. A matched state-space model comes back in
//    controllable canonical form.
// Errors (InputError): period <= 0, a discrete input to c2d (continuous to d2c), prewarp
// frequency <= 0 or w0 T/2 >= pi/2, a prewarp frequency given to another method, impulse with
// D != 0, matched on a MIMO model.
#pragma once

#include "cosim/lti/discretization_method.hpp"
#include "cosim/lti/state_space.hpp"
#include "cosim/lti/transfer_function.hpp"

namespace cosim {

StateSpace c2d(const StateSpace& ss, double period_s, DiscretizationMethod method,
               double prewarp_rad_s = 0.0);
TransferFunction c2d(const TransferFunction& tf, double period_s, DiscretizationMethod method,
                     double prewarp_rad_s = 0.0);

// Inverse of zoh (matrix logarithm; Ad must have no eigenvalue on the closed negative real
// axis) and of tustin (Ad must have no eigenvalue at -1). Other methods throw InputError.
StateSpace d2c(const StateSpace& ss, DiscretizationMethod method);
TransferFunction d2c(const TransferFunction& tf, DiscretizationMethod method);

}  // namespace cosim
