#include "cosim/engine/tracking_metrics.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>

namespace cosim {

namespace {

// The phasor b + j a of a sin(w t) + b cos(w t) + c fitted to v over [t_from, end].
std::complex<double> fitted_phasor(std::span<const double> t_s, std::span<const double> v,
                                   double omega, double t_from_s) {
  Eigen::Index first = 0;
  while (first < static_cast<Eigen::Index>(t_s.size()) && t_s[first] < t_from_s) ++first;
  const Eigen::Index n = static_cast<Eigen::Index>(t_s.size()) - first;
  Eigen::MatrixXd basis(n, 3);
  Eigen::VectorXd values(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double t = t_s[first + i];
    basis(i, 0) = std::sin(omega * t);
    basis(i, 1) = std::cos(omega * t);
    basis(i, 2) = 1.0;
    values[i] = v[first + i];
  }
  const Eigen::Vector3d coef = basis.colPivHouseholderQr().solve(values);
  // a sin(w t) + b cos(w t) = A sin(w t + phi) with A e^{j phi} = a + j b.
  return {coef[0], coef[1]};
}

}  // namespace

TrackingMetrics compute_tracking_metrics(std::span<const double> t_s, std::span<const double> r,
                                         std::span<const double> y,
                                         std::optional<double> omega_rad_per_s) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  if (!omega_rad_per_s || t_s.size() < 8) return {nan, nan};
  const double omega = *omega_rad_per_s;
  const double period = 2.0 * std::numbers::pi / omega;
  const double end = t_s.back();
  const double half = 0.5 * (end - t_s.front());
  const double whole_periods = std::floor(half / period);
  const double window = whole_periods >= 1.0 ? whole_periods * period : half;
  const std::complex<double> pr = fitted_phasor(t_s, r, omega, end - window);
  const std::complex<double> py = fitted_phasor(t_s, y, omega, end - window);
  if (std::abs(pr) == 0.0) return {nan, nan};
  double lag_deg = std::arg(pr / py) * 180.0 / std::numbers::pi;
  if (lag_deg <= -180.0) lag_deg += 360.0;
  return {lag_deg, std::abs(py) / std::abs(pr)};
}

}  // namespace cosim
