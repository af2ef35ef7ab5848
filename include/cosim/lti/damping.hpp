// Natural frequency and damping of each pole, as MATLAB's damp: for an s-plane pole s,
// omega_n = |s| and zeta = -cos(arg s) = -Re(s) / |s| (a pole at s = 0: omega_n = 0 and
// zeta = -1, as damp reports it); a z-plane pole of a discrete system is mapped first by
// s = ln(z) / T. A complex pair shares one omega_n and zeta: the second-order factor
// s^2 + 2 zeta omega_n s + omega_n^2.
#pragma once

#include <complex>
#include <vector>

#include "cosim/lti/polynomial.hpp"

namespace cosim {

struct PoleDamping {
  std::complex<double> pole;  // as given (z for a discrete system)
  double natural_frequency_rad_s;
  double damping;  // zeta; negative for an unstable pole
};

// period_s = 0 for s-plane poles, T > 0 for z-plane poles. Throws InputError for a z-plane
// pole at z = 0 (no s-plane image) or a negative period.
std::vector<PoleDamping> pole_damping(const Roots& poles, double period_s = 0.0);

}  // namespace cosim
