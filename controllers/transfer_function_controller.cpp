#include "cosim/controllers/transfer_function_controller.hpp"

#include <cmath>

#include "cosim/core/eigen_conversions.hpp"
#include "cosim/core/error.hpp"
#include "cosim/lti/parameter_roots.hpp"

namespace cosim {

TransferFunctionController::TransferFunctionController(const TransferFunction& c_of_z)
    : c_of_z_(c_of_z) {
  const Eigen::VectorXd& num = c_of_z_.num;
  const Eigen::VectorXd& den = c_of_z_.den;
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

ControllerBuild make_transfer_function_controller(ControllerContext& context) {
  ParameterMap& p = context.parameters;
  const TransferFunction c_of_z =
      parameter_transfer_function(p, context.period_s, "its output would depend on future errors");
  return output_feedback(p, [&] { return std::make_unique<TransferFunctionController>(c_of_z); });
}

}  // namespace cosim
