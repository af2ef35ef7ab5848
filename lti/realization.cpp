#include "cosim/lti/realization.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "cosim/core/error.hpp"

namespace cosim {

double realization_error(const StateSpace& ss, const TransferFunction& tf, Eigen::Index input,
                         Eigen::Index output) {
  validate(ss);
  if (input < 0 || input >= ss.inputs() || output < 0 || output >= ss.outputs()) {
    throw InputError("realization check: input " + std::to_string(input) + " / output " +
                     std::to_string(output) + " out of range");
  }
  const TransferFunction h = make_transfer_function(tf.num, tf.den, tf.period_s);
  double largest_pole = 0.0;
  for (const auto p : poles(ss)) largest_pole = std::max(largest_pole, std::abs(p));
  for (const auto p : poles(h)) largest_pole = std::max(largest_pole, std::abs(p));
  const double radius = 1.0 + 2.0 * largest_pole;
  const Eigen::Index n = ss.states();
  const Eigen::Index count = n + (h.den.size() - 1) + 1;
  const Eigen::MatrixXcd A = ss.A.cast<std::complex<double>>();
  const Eigen::VectorXcd b = ss.B.col(input).cast<std::complex<double>>();
  const Eigen::RowVectorXcd c = ss.C.row(output).cast<std::complex<double>>();
  double largest_difference = 0.0;
  double largest_value = 0.0;
  for (Eigen::Index i = 0; i < count; ++i) {
    // Angles strictly inside (0, pi): conjugate points would repeat the same information.
    const double angle =
        std::numbers::pi * (static_cast<double>(i) + 0.5) / static_cast<double>(count);
    const std::complex<double> z = std::polar(radius, angle);
    const Eigen::MatrixXcd resolvent = z * Eigen::MatrixXcd::Identity(n, n) - A;
    const std::complex<double> from_ss =
        (n == 0 ? std::complex<double>(0.0) : (c * resolvent.partialPivLu().solve(b))(0)) +
        ss.D(output, input);
    const std::complex<double> from_tf = evaluate(h, z);
    largest_difference = std::max(largest_difference, std::abs(from_ss - from_tf));
    largest_value = std::max(largest_value, std::abs(from_tf));
  }
  return largest_difference / (largest_value > 0.0 ? largest_value : 1.0);
}

bool realizes(const StateSpace& ss, const TransferFunction& tf, double relative_tol) {
  return realization_error(ss, tf) <= relative_tol;
}

}  // namespace cosim
