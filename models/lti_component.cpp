#include "cosim/models/lti_component.hpp"

#include "cosim/core/error.hpp"

namespace cosim {

namespace {

// `names`, or prefix1..prefixN (the bare prefix when `single` names the only one).
std::vector<std::string> names_or_defaults(std::vector<std::string> names, Eigen::Index count,
                                           const std::string& prefix, bool single,
                                           const std::string& what, const std::string& block) {
  if (names.empty()) {
    if (count == 1 && single) return {prefix};
    for (Eigen::Index i = 1; i <= count; ++i) names.push_back(prefix + std::to_string(i));
    return names;
  }
  if (static_cast<Eigen::Index>(names.size()) != count) {
    throw InputError("linear block '" + block + "': " + std::to_string(names.size()) + " " + what +
                     " names for " + std::to_string(count) + " " + what + "s");
  }
  return names;
}

}  // namespace

LtiComponent::LtiComponent(std::string name, LinearBlock model, LinearPortNames names,
                           nlohmann::json given)
    : Component(std::move(name)), model_(std::move(model)), given_(std::move(given)) {
  const Eigen::Index n = model_.A.rows();
  const Eigen::Index m = model_.B.cols();
  const Eigen::Index p = model_.C.rows();
  if (model_.A.cols() != n || model_.B.rows() != n || model_.C.cols() != n ||
      model_.D.rows() != p || model_.D.cols() != m) {
    throw InputError("linear block '" + this->name() + "': A, B, C, D sizes do not match");
  }
  names_.states = names_or_defaults(std::move(names.states), n, "x", false, "state", this->name());
  names_.inputs = names_or_defaults(std::move(names.inputs), m, "u", true, "input", this->name());
  names_.outputs =
      names_or_defaults(std::move(names.outputs), p, "y", true, "output", this->name());
  if (given_.is_null()) given_ = {{"states", n}};
  feedthrough_ = !model_.D.isZero(0.0);
}

Eigen::Map<const Eigen::VectorXd> LtiComponent::states(std::span<const double> x) const {
  return {x.data(), model_.A.rows()};
}

Eigen::Map<const Eigen::VectorXd> LtiComponent::inputs(std::span<const double> u) const {
  return {u.data(), model_.B.cols()};
}

void LtiComponent::outputs(double, std::span<const double> x, std::span<const double> u,
                           std::span<double> y) const {
  Eigen::Map<Eigen::VectorXd> ys(y.data(), model_.C.rows());
  ys.noalias() = model_.C * states(x);
  ys.noalias() += model_.D * inputs(u);
}

void LtiComponent::derivatives(double, std::span<const double> x, std::span<const double> u,
                               std::span<double> dxdt) const {
  Eigen::Map<Eigen::VectorXd> dx(dxdt.data(), model_.A.rows());
  dx.noalias() = model_.A * states(x);
  dx.noalias() += model_.B * inputs(u);
}

}  // namespace cosim
