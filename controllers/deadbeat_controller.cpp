#include "cosim/controllers/deadbeat_controller.hpp"

#include "cosim/controllers/transfer_function_controller.hpp"
#include "cosim/core/eigen_conversions.hpp"
#include "cosim/core/error.hpp"
#include "cosim/lti/deadbeat.hpp"
#include "cosim/lti/parameter_roots.hpp"

namespace cosim {

ControllerBuild make_deadbeat_controller(ControllerContext& context) {
  ParameterMap& p = context.parameters;
  ParameterMap w = p.map("closed_loop");
  const TransferFunction desired = parameter_transfer_function(
      w, context.period_s, "the closed loop cannot answer before the set-point changes");
  w.reject_unknown_keys();
  TransferFunction c_of_z;
  try {
    c_of_z = design_deadbeat(context.design_plant().discrete_loop, desired).controller;
  } catch (const InputError& e) {
    p.fail("closed_loop", e.what());
  }
  ControllerBuild b =
      output_feedback(p, [&] { return std::make_unique<TransferFunctionController>(c_of_z); });
  b.design = {{"method", "deadbeat"},
              {"closed_loop", {{"num", to_vector(desired.num)}, {"den", to_vector(desired.den)}}}};
  return b;
}

}  // namespace cosim
