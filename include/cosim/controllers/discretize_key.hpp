// The `discretize` key of a controller section: a method name, or {method: ..., prewarp: w0}
// (prewarp [rad/s] with method prewarp and only with it). `none` (run in continuous time,
// the analog baseline: method nullopt) is accepted only when analog_allowed.
#pragma once

#include <optional>

#include "cosim/core/parameter_map.hpp"
#include "cosim/lti/discretization_method.hpp"

namespace cosim {

struct DiscretizeKey {
  std::optional<DiscretizationMethod> method;
  double prewarp_rad_s = 0.0;
};

DiscretizeKey parse_discretize_key(ParameterMap& controller, bool analog_allowed);

}  // namespace cosim
