// Controller type `deadbeat`: C(z) = W / (P (1 - W)) designed from a wanted closed loop W(z)
// (closed_loop: {num, den}) and the plant's discrete model P(z) (lti/deadbeat.hpp), run as
// a transfer-function controller on e = r - y. A design that cannot be realized (non-causal,
// or cancelling a plant zero outside the unit circle) is refused with the reason.
#pragma once

#include "cosim/controllers/controller_registry.hpp"

namespace cosim {

ControllerBuild make_deadbeat_controller(ControllerContext& context);

}  // namespace cosim
