#include "cosim/models/dc_motor.hpp"

#include "cosim/core/error.hpp"

namespace cosim {

DcMotor::DcMotor(std::string name, const DcMotorParameters& p) : Component(std::move(name)), p_(p) {
  if (!(p.R_ohm > 0.0)) throw InputError("dc_motor '" + this->name() + "': R must be > 0");
  if (!(p.L_H >= 0.0)) throw InputError("dc_motor '" + this->name() + "': L must be >= 0");
  if (!(p.k_Nm_per_A > 0.0)) throw InputError("dc_motor '" + this->name() + "': k must be > 0");
}

std::vector<std::string> DcMotor::state_names() const {
  if (p_.L_H == 0.0) return {};
  return {"i"};
}

void DcMotor::outputs(double, std::span<const double> x, std::span<const double> u,
                      std::span<double> y) const {
  const double i = p_.L_H == 0.0 ? (u[0] - p_.k_Nm_per_A * u[1]) / p_.R_ohm : x[0];
  y[0] = p_.k_Nm_per_A * i;
  y[1] = i;
}

void DcMotor::derivatives(double, std::span<const double> x, std::span<const double> u,
                          std::span<double> dxdt) const {
  if (p_.L_H == 0.0) return;
  dxdt[0] = (u[0] - p_.R_ohm * x[0] - p_.k_Nm_per_A * u[1]) / p_.L_H;
}

LinearBlock DcMotor::linearization() const {
  const double k = p_.k_Nm_per_A;
  const double R = p_.R_ohm;
  if (p_.L_H == 0.0) {
    Eigen::MatrixXd D(2, 2);
    D << k / R, -k * k / R, 1.0 / R, -k / R;
    return {Eigen::MatrixXd(0, 0), Eigen::MatrixXd(0, 2), Eigen::MatrixXd(2, 0), D};
  }
  const double L = p_.L_H;
  Eigen::MatrixXd B(1, 2);
  B << 1.0 / L, -k / L;
  Eigen::MatrixXd C(2, 1);
  C << k, 1.0;
  return {Eigen::MatrixXd::Constant(1, 1, -R / L), B, C, Eigen::MatrixXd::Zero(2, 2)};
}

nlohmann::json DcMotor::parameters() const {
  return {{"R", p_.R_ohm}, {"L", p_.L_H}, {"k", p_.k_Nm_per_A}};
}

std::unique_ptr<Component> make_dc_motor(ComponentContext& context) {
  ParameterMap& p = context.parameters;
  return std::make_unique<DcMotor>(
      context.name, DcMotorParameters{p.positive_number("R"), p.non_negative_number("L"),
                                      p.positive_number("k")});
}

}  // namespace cosim
