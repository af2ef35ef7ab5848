// Root locus of a loop over a gain factor: the closed-loop poles of 1 + k L = 0, i.e. the
// roots of den(L) + k num(L), as k runs over the given factors. The design loop is k = 1;
// k -> 0 starts on the open-loop poles, k -> infinity ends on the zeros (and infinity).
#pragma once

#include <span>
#include <vector>

#include "cosim/lti/polynomial.hpp"
#include "cosim/lti/transfer_function.hpp"

namespace cosim {

// One entry per gain, each with deg(den) roots (poly_roots' order, not sorted into
// branches). Throws InputError for an improper L (deg num > deg den: the number of
// closed-loop poles would change with k) or a gain that is not positive and finite.
std::vector<Roots> root_locus(const TransferFunction& L, std::span<const double> gains);

}  // namespace cosim
