#include "cosim/lti/discretize_request.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "cosim/core/error.hpp"
#include "cosim/core/text.hpp"

namespace cosim::detail {

void check_c2d_request(bool input_is_discrete, double period_s, DiscretizationMethod method,
                       double prewarp_rad_s) {
  const std::string what = "c2d (" + std::string(to_string(method)) + ")";
  if (input_is_discrete) {
    throw InputError(what + ": the system is already discrete; c2d needs a continuous one");
  }
  if (!(period_s > 0.0) || !std::isfinite(period_s)) {
    throw InputError(what + ": the sample period must be positive and finite, got " +
                     time_text(period_s) + " s");
  }
  if (method != DiscretizationMethod::tustin_prewarp) {
    if (prewarp_rad_s != 0.0) {
      throw InputError(what + ": a prewarp frequency (" + number_text(prewarp_rad_s) +
                       " rad/s) is only used by the 'prewarp' method");
    }
    return;
  }
  const double half_angle = prewarp_rad_s * period_s / 2.0;
  if (!(prewarp_rad_s > 0.0) || !(half_angle < std::numbers::pi / 2.0)) {
    throw InputError(what + ": the prewarp frequency must be in (0, pi/T) = (0, " +
                     number_text(std::numbers::pi / period_s) + ") rad/s so that w0 T/2 < " +
                     "pi/2, got " + number_text(prewarp_rad_s) + " rad/s");
  }
}

void check_d2c_request(bool input_is_discrete, DiscretizationMethod method) {
  const std::string what = "d2c (" + std::string(to_string(method)) + ")";
  if (!input_is_discrete) {
    throw InputError(what + ": the system is continuous; d2c needs a discrete one");
  }
  if (method != DiscretizationMethod::zoh && method != DiscretizationMethod::tustin) {
    throw InputError(what + ": only zoh and tustin can be inverted");
  }
}

double bilinear_constant(double period_s, DiscretizationMethod method, double prewarp_rad_s) {
  if (method == DiscretizationMethod::tustin_prewarp) {
    return prewarp_rad_s / std::tan(prewarp_rad_s * period_s / 2.0);
  }
  return 2.0 / period_s;
}

}  // namespace cosim::detail
