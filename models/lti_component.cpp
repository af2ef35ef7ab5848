#include "cosim/models/lti_component.hpp"

#include "cosim/core/error.hpp"

namespace cosim {

LtiComponent::LtiComponent(std::string name, LinearBlock model)
    : Component(std::move(name)), model_(std::move(model)) {
  const Eigen::Index n = model_.A.rows();
  if (model_.A.cols() != n || model_.B.rows() != n || model_.B.cols() != 1 ||
      model_.C.rows() != 1 || model_.C.cols() != n || model_.D.rows() != 1 ||
      model_.D.cols() != 1) {
    throw InputError("linear block '" + this->name() + "': A, B, C, D sizes do not match");
  }
}

std::vector<std::string> LtiComponent::state_names() const {
  std::vector<std::string> names;
  for (Eigen::Index i = 1; i <= model_.A.rows(); ++i) names.push_back("x" + std::to_string(i));
  return names;
}

void LtiComponent::outputs(double, std::span<const double> x, std::span<const double> u,
                           std::span<double> y) const {
  const Eigen::Map<const Eigen::VectorXd> xs(x.data(), model_.A.rows());
  y[0] = model_.C.row(0).dot(xs) + model_.D(0, 0) * u[0];
}

void LtiComponent::derivatives(double, std::span<const double> x, std::span<const double> u,
                               std::span<double> dxdt) const {
  const Eigen::Map<const Eigen::VectorXd> xs(x.data(), model_.A.rows());
  Eigen::Map<Eigen::VectorXd> dx(dxdt.data(), model_.A.rows());
  dx.noalias() = model_.A * xs;
  dx += model_.B.col(0) * u[0];
}

nlohmann::json LtiComponent::parameters() const { return {{"states", model_.A.rows()}}; }

}  // namespace cosim
