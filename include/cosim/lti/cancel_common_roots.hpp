// Numerical pole-zero cancellation of a transfer function: roots of the numerator and the
// denominator that agree to 1e-6 relative (|z - p| <= 1e-6 max(1, |p|): well above the
// ~1e-8 spread of a computed double root, well below any designed pole or zero spacing) are
// taken out of both polynomials by exact division by their common factor. Promises: with
// nothing to cancel the coefficients come back unchanged (not rebuilt from roots).
#pragma once

#include "cosim/lti/polynomial.hpp"
#include "cosim/lti/transfer_function.hpp"

namespace cosim {

struct Cancellation {
  TransferFunction reduced;
  Roots cancelled;  // conjugate-closed (a complex pair cancels as a pair)
};

Cancellation cancel_common_roots(const TransferFunction& tf);

// The roots of `a` that agree with a root of `b` under the same tolerance, matched one to one.
Roots common_roots(const Roots& a, const Roots& b);

}  // namespace cosim
