#include "cosim/engine/difference_linearization.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace cosim {

namespace {

// [dx/dt; y] of the component at (t, x, u).
Eigen::VectorXd stacked_functions(const Component& component, double t_s, std::span<const double> x,
                                  std::span<const double> u, std::size_t output_count) {
  Eigen::VectorXd f(static_cast<Eigen::Index>(x.size() + output_count));
  const std::span<double> all(f.data(), static_cast<std::size_t>(f.size()));
  if (!x.empty()) component.derivatives(t_s, x, u, all.first(x.size()));
  component.outputs(t_s, x, u, all.subspan(x.size()));
  return f;
}

}  // namespace

LinearBlock central_difference_linearization(const Component& component, double t_s,
                                             std::span<const double> x, std::span<const double> u) {
  const std::size_t n = x.size(), m = u.size();
  const std::size_t p = component.output_names().size();
  std::vector<double> z(x.begin(), x.end());
  z.insert(z.end(), u.begin(), u.end());
  const std::span<const double> xs(z.data(), n), us(z.data() + n, m);
  const double relative_step = std::cbrt(std::numeric_limits<double>::epsilon());
  Eigen::MatrixXd jacobian(static_cast<Eigen::Index>(n + p), static_cast<Eigen::Index>(n + m));
  for (std::size_t j = 0; j < n + m; ++j) {
    const double at = z[j];
    const double h = relative_step * std::max(1.0, std::abs(at));
    const double up = at + h, down = at - h;
    z[j] = up;
    const Eigen::VectorXd plus = stacked_functions(component, t_s, xs, us, p);
    z[j] = down;
    const Eigen::VectorXd minus = stacked_functions(component, t_s, xs, us, p);
    z[j] = at;
    jacobian.col(static_cast<Eigen::Index>(j)) = (plus - minus) / (up - down);
  }
  const auto rows = static_cast<Eigen::Index>(n), cols = static_cast<Eigen::Index>(n);
  return {jacobian.topLeftCorner(rows, cols), jacobian.topRightCorner(rows, jacobian.cols() - cols),
          jacobian.bottomLeftCorner(jacobian.rows() - rows, cols),
          jacobian.bottomRightCorner(jacobian.rows() - rows, jacobian.cols() - cols)};
}

}  // namespace cosim
