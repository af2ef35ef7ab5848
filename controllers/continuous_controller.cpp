#include "cosim/controllers/continuous_controller.hpp"

#include "cosim/controllers/discretize_key.hpp"
#include "cosim/controllers/transfer_function_controller.hpp"
#include "cosim/core/eigen_conversions.hpp"
#include "cosim/core/error.hpp"
#include "cosim/lti/discretize.hpp"
#include "cosim/lti/parameter_roots.hpp"

namespace cosim {

namespace {

TransferFunction parse_c_of_s(ParameterMap& p) {
  const bool by_coefficients = p.has("num") || p.has("den");
  const bool by_roots = p.has("zeros") || p.has("poles") || p.has("gain");
  if (by_coefficients == by_roots) {
    p.fail_here("give C(s) either as num/den or as zeros/poles/gain");
  }
  // Improper, C(s) would have no realization to run analog and no proper discretization.
  const std::string why_proper = "a controller C(s) must be proper";
  if (by_coefficients) return parameter_transfer_function(p, 0.0, why_proper);
  return to_transfer_function(parameter_zero_pole_gain(p, why_proper));
}

}  // namespace

ControllerBuild make_continuous_controller(ControllerContext& context) {
  ParameterMap& p = context.parameters;
  const TransferFunction c_of_s = parse_c_of_s(p);
  const DiscretizeKey d = parse_discretize_key(p, true);
  if (!d.method) {
    ControllerBuild analog;
    analog.analog_c_of_s = c_of_s;
    analog.has_analog_baseline = true;
    return analog;
  }
  TransferFunction c_of_z;
  try {
    c_of_z = c2d(c_of_s, context.period_s, *d.method, d.prewarp_rad_s);
  } catch (const InputError& e) {
    p.fail("discretize", e.what());
  }
  ControllerBuild b =
      output_feedback(p, [&] { return std::make_unique<TransferFunctionController>(c_of_z); });
  b.design = {{"method", std::string(to_string(*d.method))},
              {"c_of_s", {{"num", to_vector(c_of_s.num)}, {"den", to_vector(c_of_s.den)}}}};
  if (d.prewarp_rad_s > 0.0) b.design["prewarp"] = d.prewarp_rad_s;
  b.has_analog_baseline = true;
  return b;
}

}  // namespace cosim
