// Zeros and poles as a scenario gives them (real numbers, or complex ones written "re+imj"),
// for the components and controllers that take a zero-pole-gain form.
#pragma once

#include <string_view>

#include "cosim/core/parameter_map.hpp"
#include "cosim/lti/transfer_function.hpp"

namespace cosim {

// The roots under `key`; a complex one needs its conjugate with the same multiplicity (no
// real polynomial has them otherwise), refused at the key.
Roots conjugate_closed_roots(ParameterMap& parameters, std::string_view key);

}  // namespace cosim
