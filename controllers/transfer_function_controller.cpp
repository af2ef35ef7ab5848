#include "cosim/controllers/transfer_function_controller.hpp"

#include <cmath>

#include "cosim/core/eigen_conversions.hpp"
#include "cosim/core/error.hpp"

namespace cosim {

namespace {

// Drops leading zero coefficients so that degrees are the true ones.
Eigen::VectorXd without_leading_zeros(const Eigen::VectorXd& p) {
  Eigen::Index first = 0;
  while (first + 1 < p.size() && p[first] == 0.0) ++first;
  return p.tail(p.size() - first);
}

}  // namespace

TransferFunctionController::TransferFunctionController(Eigen::VectorXd num, Eigen::VectorXd den) {
  if (num.size() == 0 || den.size() == 0) {
    throw InputError("transfer function controller: num and den must not be empty");
  }
  if (!num.allFinite() || !den.allFinite()) {
    throw InputError("transfer function controller: coefficients must be finite");
  }
  num = without_leading_zeros(num);
  den = without_leading_zeros(den);
  if (den[0] == 0.0) throw InputError("transfer function controller: den is zero");
  if (num.size() > den.size()) {
    throw InputError("transfer function controller: C(z) is improper (deg num " +
                     std::to_string(num.size() - 1) + " > deg den " +
                     std::to_string(den.size() - 1) +
                     "): its output would depend on future errors");
  }
  a_ = den / den[0];
  b_ = Eigen::VectorXd::Zero(den.size());
  b_.tail(num.size()) = num / den[0];
  delay_ = Eigen::VectorXd::Zero(den.size() - 1);
}

double TransferFunctionController::update(double reference, std::span<const double> measurement) {
  const double e = reference - measurement[0];
  const Eigen::Index n = delay_.size();
  const double u = b_[0] * e + (n > 0 ? delay_[0] : 0.0);
  for (Eigen::Index i = 0; i + 1 < n; ++i) {
    delay_[i] = delay_[i + 1] + b_[i + 1] * e - a_[i + 1] * u;
  }
  if (n > 0) delay_[n - 1] = b_[n] * e - a_[n] * u;
  return u;
}

nlohmann::json TransferFunctionController::describe() const {
  return {{"type", "transfer_function"}, {"num", to_vector(b_)}, {"den", to_vector(a_)}};
}

}  // namespace cosim
