#include "cosim/controllers/discretize_key.hpp"

#include "cosim/core/error.hpp"

namespace cosim {

DiscretizeKey parse_discretize_key(ParameterMap& p, bool analog_allowed) {
  DiscretizeKey key;
  const ParameterNode& d = p.node("discretize");
  std::string method;
  if (d.is_scalar()) {
    method = d.text();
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
