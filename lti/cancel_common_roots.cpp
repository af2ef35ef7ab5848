#include "cosim/lti/cancel_common_roots.hpp"

#include <algorithm>
#include <cmath>

#include "cosim/lti/polynomial_division.hpp"

namespace cosim {
namespace {

constexpr double kCancellationTolerance = 1e-6;

}  // namespace

Roots common_roots(const Roots& a, const Roots& b) {
  Roots common;
  std::vector<bool> used(b.size(), false);
  for (const auto r : a) {
    for (std::size_t j = 0; j < b.size(); ++j) {
      if (!used[j] &&
          std::abs(r - b[j]) <= kCancellationTolerance * std::max(1.0, std::abs(b[j]))) {
        used[j] = true;
        common.push_back(r);
        break;
      }
    }
  }
  return common;
}

Cancellation cancel_common_roots(const TransferFunction& tf) {
  const TransferFunction h = make_transfer_function(tf.num, tf.den, tf.period_s);
  const Roots cancelled = common_roots(zeros(h), poles(h));
  if (cancelled.empty()) return Cancellation{h, {}};
  const Eigen::VectorXd factor = poly_from_roots(cancelled);
  return Cancellation{make_transfer_function(poly_divide(h.num, factor).quotient,
                                             poly_divide(h.den, factor).quotient, h.period_s),
                      cancelled};
}

}  // namespace cosim
