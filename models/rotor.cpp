#include "cosim/models/rotor.hpp"

#include "cosim/core/error.hpp"

namespace cosim {

Rotor::Rotor(std::string name, const RotorParameters& p) : Component(std::move(name)), p_(p) {
  if (!(p.J_kg_m2 > 0.0)) throw InputError("rotor '" + this->name() + "': J must be > 0");
  if (!(p.b_Nm_s_per_rad >= 0.0)) throw InputError("rotor '" + this->name() + "': b must be >= 0");
}

void Rotor::outputs(double, std::span<const double> x, std::span<const double>,
                    std::span<double> y) const {
  y[0] = x[0];
  y[1] = x[1];
}

void Rotor::derivatives(double, std::span<const double> x, std::span<const double> u,
                        std::span<double> dxdt) const {
  dxdt[0] = x[1];
  dxdt[1] = (u[0] - u[1] - p_.b_Nm_s_per_rad * x[1]) / p_.J_kg_m2;
}

LinearBlock Rotor::linearization() const {
  const double J = p_.J_kg_m2;
  Eigen::MatrixXd A(2, 2);
  A << 0.0, 1.0, 0.0, -p_.b_Nm_s_per_rad / J;
  Eigen::MatrixXd B(2, 2);
  B << 0.0, 0.0, 1.0 / J, -1.0 / J;
  return {A, B, Eigen::MatrixXd::Identity(2, 2), Eigen::MatrixXd::Zero(2, 2)};
}

nlohmann::json Rotor::parameters() const { return {{"J", p_.J_kg_m2}, {"b", p_.b_Nm_s_per_rad}}; }

std::unique_ptr<Component> make_rotor(ComponentContext& context) {
  ParameterMap& p = context.parameters;
  return std::make_unique<Rotor>(
      context.name, RotorParameters{p.positive_number("J"), p.non_negative_number("b")});
}

}  // namespace cosim
