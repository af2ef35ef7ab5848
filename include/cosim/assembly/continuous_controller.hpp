// A controller designed in continuous time, C(s) given as num/den or zeros/poles/gain,
// and how it runs: discretized at the controller period by one of the lti methods, or
// (`discretize: none`) in continuous time inside the CVODE state as the analog baseline.
#pragma once

#include <optional>

#include "cosim/core/parameter_map.hpp"
#include "cosim/lti/discretization_method.hpp"
#include "cosim/lti/transfer_function.hpp"

namespace cosim {

struct ContinuousControllerSpec {
  TransferFunction c_of_s;
  std::optional<DiscretizationMethod> method;  // nullopt: the analog baseline
  double prewarp_rad_s = 0.0;                  // for method prewarp
};

// Reads num/den or zeros/poles/gain and discretize from the controller section.
ContinuousControllerSpec parse_continuous_controller(ParameterMap& controller);

// The `discretize` key of a controller section: a method name, or {method: ..., prewarp: w0}
// (prewarp [rad/s] with method prewarp and only with it). `none` (the analog baseline,
// method nullopt) is accepted only when analog_allowed.
struct DiscretizeKey {
  std::optional<DiscretizationMethod> method;
  double prewarp_rad_s = 0.0;
};
DiscretizeKey parse_discretize_key(ParameterMap& controller, bool analog_allowed);

}  // namespace cosim
