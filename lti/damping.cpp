#include "cosim/lti/damping.hpp"

#include <cmath>

#include "cosim/core/error.hpp"

namespace cosim {

std::vector<PoleDamping> pole_damping(const Roots& poles, double period_s) {
  if (period_s < 0.0) throw InputError("pole_damping: negative period");
  std::vector<PoleDamping> out;
  out.reserve(poles.size());
  for (const std::complex<double>& p : poles) {
    if (period_s > 0.0 && p == 0.0) {
      throw InputError("pole_damping: a z-plane pole at z = 0 has no s-plane image");
    }
    const std::complex<double> s = period_s > 0.0 ? std::log(p) / period_s : p;
    const double wn = std::abs(s);
    out.push_back({p, wn, wn == 0.0 ? -1.0 : -s.real() / wn});
  }
  return out;
}

}  // namespace cosim
