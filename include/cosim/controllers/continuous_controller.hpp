// Controller type `continuous`: C(s) designed in continuous time, given as num/den or as
// zeros/poles/gain, discretized at the controller period by one of the lti methods into a
// transfer-function controller on e = r - y, or (`discretize: none`) run in continuous time
// inside the plant as the analog baseline.
#pragma once

#include "cosim/controllers/controller_registry.hpp"

namespace cosim {

ControllerBuild make_continuous_controller(ControllerContext& context);

}  // namespace cosim
