#include "cosim/assembly/continuous_controller.hpp"

#include "cosim/core/eigen_conversions.hpp"
#include "cosim/core/error.hpp"

namespace cosim {

namespace {

Roots real_roots(const std::vector<double>& values) { return {values.begin(), values.end()}; }

TransferFunction parse_c_of_s(ParameterMap& p) {
  const bool by_coefficients = p.has("num") || p.has("den");
  const bool by_roots = p.has("zeros") || p.has("poles") || p.has("gain");
  if (by_coefficients == by_roots) {
    p.fail_here("give C(s) either as num/den or as zeros/poles/gain");
  }
  try {
    if (by_coefficients)
      return make_transfer_function(to_eigen(p.numbers("num")), to_eigen(p.numbers("den")));
    const std::vector<double> zeros = p.has("zeros") ? p.numbers("zeros") : std::vector<double>{};
    p.allow("zeros");
    return to_transfer_function(
        ZeroPoleGain{real_roots(zeros), real_roots(p.numbers("poles")), p.number("gain"), 0.0});
  } catch (const InputError& e) {
    if (std::string(e.what()).rfind(p.file(), 0) == 0) throw;
    p.fail_here(e.what());
  }
}

}  // namespace

ContinuousControllerSpec parse_continuous_controller(ParameterMap& p) {
  ContinuousControllerSpec spec;
  spec.c_of_s = parse_c_of_s(p);
  const DiscretizeKey d = parse_discretize_key(p, true);
  spec.method = d.method;
  spec.prewarp_rad_s = d.prewarp_rad_s;
  return spec;
}

DiscretizeKey parse_discretize_key(ParameterMap& p, bool analog_allowed) {
  DiscretizeKey key;
  const YAML::Node d = p.node("discretize");
  std::string method;
  if (d.IsScalar()) {
    method = d.Scalar();
  } else {
    ParameterMap m(d, p.file(), p.key_path("discretize"));
    method = m.string("method");
    if (m.has("prewarp")) key.prewarp_rad_s = m.positive_number("prewarp");
    m.allow("prewarp");
    m.reject_unknown_keys();
  }
  if (analog_allowed && method == "none") return key;
  try {
    key.method = parse_discretization_method(method);
  } catch (const InputError& e) {
    p.fail("discretize",
           std::string(e.what()) + (analog_allowed ? " (or none: the analog baseline)" : ""));
  }
  if ((*key.method == DiscretizationMethod::tustin_prewarp) != (key.prewarp_rad_s > 0.0)) {
    p.fail("discretize", "prewarp [rad/s] goes with method prewarp, and only with it");
  }
  return key;
}

}  // namespace cosim
