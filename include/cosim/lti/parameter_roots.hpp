// Zeros, poles and transfer functions as a scenario gives them (real numbers, or complex
// ones written "re+imj"; coefficients in descending powers), for the components and
// controllers that take them, read through a ParameterMap so that each error names the
// file, the line and the key.
#pragma once

#include <string>
#include <string_view>

#include "cosim/core/parameter_map.hpp"
#include "cosim/lti/transfer_function.hpp"

namespace cosim {

// The roots under `key`, at most Limit::model_order of them; a complex one needs its
// conjugate with the same multiplicity (no real polynomial has them otherwise), refused at
// the key.
Roots conjugate_closed_roots(ParameterMap& parameters, std::string_view key);

// `num` and `den` (parameter_coefficients), proper: deg num <= deg den, else refused at
// `num` with both degrees and `why_proper` ("a plant must be proper"); den not zero.
TransferFunction parameter_transfer_function(ParameterMap& parameters, double period_s,
                                             const std::string& why_proper);

// `zeros` (none when absent), `poles` and `gain`, at most as many zeros as poles, else
// refused at `zeros` with `why_proper`.
ZeroPoleGain parameter_zero_pole_gain(ParameterMap& parameters, const std::string& why_proper);

}  // namespace cosim
