#include "cosim/engine/tracking_metrics.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>

namespace cosim {

namespace {

// The least-squares fits v ~ a sin(w t) + b cos(w t) + c of r and y together (one basis),
// a row at a time by Givens rotations: the triangular factor R of the basis and Q^T r,
// Q^T y, three numbers each whatever the number of rows, and as accurate as a
// Householder QR of the whole basis.
class SinusoidFits {
 public:
  void add(double sin_wt, double cos_wt, double r, double y) {
    std::array<double, 3> row{sin_wt, cos_wt, 1.0};
    std::array<double, 2> rhs{r, y};
    for (std::size_t i = 0; i < 3; ++i) {
      if (row[i] == 0.0) continue;
      const double h = std::hypot(R_[i][i], row[i]);
      const double c = R_[i][i] / h, s = row[i] / h;
      for (std::size_t j = i; j < 3; ++j) {
        const double a = R_[i][j];
        R_[i][j] = c * a + s * row[j];
        row[j] = c * row[j] - s * a;
      }
      for (std::size_t v = 0; v < 2; ++v) {
        const double a = qt_[v][i];
        qt_[v][i] = c * a + s * rhs[v];
        rhs[v] = c * rhs[v] - s * a;
      }
    }
  }

  // The phasor b + j a of fit v (0: r, 1: y). A basis function that the points do not
  // tell apart from the others (a pivot below the rounding of R) gets coefficient 0.
  std::complex<double> phasor(std::size_t v) const {
    double largest = 0.0;
    for (std::size_t i = 0; i < 3; ++i) largest = std::max(largest, std::abs(R_[i][i]));
    const double negligible = 3.0 * std::numeric_limits<double>::epsilon() * largest;
    std::array<double, 3> coef{};
    for (std::size_t i = 3; i-- > 0;) {
      if (std::abs(R_[i][i]) <= negligible) continue;
      double sum = qt_[v][i];
      for (std::size_t j = i + 1; j < 3; ++j) sum -= R_[i][j] * coef[j];
      coef[i] = sum / R_[i][i];
    }
    // a sin(w t) + b cos(w t) = A sin(w t + phi) with A e^{j phi} = a + j b.
    return {coef[0], coef[1]};
  }

 private:
  std::array<std::array<double, 3>, 3> R_{};
  std::array<std::array<double, 3>, 2> qt_{};
};

}  // namespace

TrackingMetrics compute_tracking_metrics(std::span<const double> t_s, std::span<const double> r,
                                         std::span<const double> y,
                                         std::optional<double> omega_rad_per_s) {
  return compute_tracking_metrics(ColumnPoints(t_s, r, y), omega_rad_per_s);
}

TrackingMetrics compute_tracking_metrics(const OutputPoints& points,
                                         std::optional<double> omega_rad_per_s) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  if (!omega_rad_per_s || points.size() < 8) return {nan, nan};
  const double omega = *omega_rad_per_s;
  const double period = 2.0 * std::numbers::pi / omega;
  const double end = points.last().t_s;
  const double half = 0.5 * (end - points.first().t_s);
  const double whole_periods = std::floor(half / period);
  const double window = whole_periods >= 1.0 ? whole_periods * period : half;
  const double from_s = end - window;
  SinusoidFits fits;
  for_each_point(points, [&](const OutputPoint& p) {
    if (p.t_s >= from_s) fits.add(std::sin(omega * p.t_s), std::cos(omega * p.t_s), p.r, p.y);
  });
  const std::complex<double> pr = fits.phasor(0);
  const std::complex<double> py = fits.phasor(1);
  if (std::abs(pr) == 0.0) return {nan, nan};
  double lag_deg = std::arg(pr / py) * 180.0 / std::numbers::pi;
  if (lag_deg <= -180.0) lag_deg += 360.0;
  return {lag_deg, std::abs(py) / std::abs(pr)};
}

}  // namespace cosim
