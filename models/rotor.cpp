#include "cosim/models/rotor.hpp"

#include <cmath>

#include "cosim/core/error.hpp"
#include "cosim/models/nonlinear_blocks.hpp"

namespace cosim {

Rotor::Rotor(std::string name, const RotorParameters& p) : Component(std::move(name)), p_(p) {
  if (!(p.J_kg_m2 > 0.0)) throw InputError("rotor '" + this->name() + "': J must be > 0");
  if (!(p.b_Nm_s_per_rad >= 0.0)) throw InputError("rotor '" + this->name() + "': b must be >= 0");
  if (!(p.coulomb_Nm >= 0.0))
    throw InputError("rotor '" + this->name() + "': coulomb must be >= 0");
  if (!(p.static_Nm >= p.coulomb_Nm)) {
    throw InputError("rotor '" + this->name() + "': static must be >= coulomb");
  }
}

void Rotor::outputs(double, std::span<const double> x, std::span<const double>,
                    std::span<double> y) const {
  y[0] = x[0];
  y[1] = x[1];
}

void Rotor::derivatives(double, std::span<const double> x, std::span<const double> u,
                        std::span<double> dxdt) const {
  if (motion_ == Motion::stuck) {
    dxdt[0] = 0.0;
    dxdt[1] = 0.0;
    return;
  }
  const double coulomb = motion_ == Motion::forward    ? p_.coulomb_Nm
                         : motion_ == Motion::backward ? -p_.coulomb_Nm
                                                       : 0.0;
  dxdt[0] = x[1];
  dxdt[1] = (u[0] - u[1] - p_.b_Nm_s_per_rad * x[1] - coulomb) / p_.J_kg_m2;
}

std::string Rotor::linearization_note() const {
  if (p_.coulomb_Nm > 0.0) return "rotor '" + name() + "': Coulomb friction ignored";
  return {};
}

bool Rotor::acts_linearly(std::span<const double>, std::span<const double>) const {
  return p_.coulomb_Nm == 0.0;
}

// g0: the speed, while slipping (it comes to rest); g1, g2: the net torque against the
// static friction either way, while stuck (it breaks away). The functions of the other
// mode are held at 1, so that their crossings stop no step.
void Rotor::crossings(double, std::span<const double> x, std::span<const double> u,
                      std::span<double> g) const {
  const double net = u[0] - u[1];
  const bool stuck = motion_ == Motion::stuck;
  g[0] = stuck ? 1.0 : x[1];
  g[1] = stuck ? net - p_.static_Nm : 1.0;
  g[2] = stuck ? net + p_.static_Nm : 1.0;
}

// The speed is a state, so it changes sign only at a located crossing; the net torque
// may jump at any event (a held command), so sticking also breaks on its value.
const char* Rotor::update_mode(double, std::span<double> x, std::span<const double> u,
                               std::span<const int> crossed) {
  const double net = u[0] - u[1];
  const double band = kThresholdBand * (p_.static_Nm + std::abs(net));
  const auto breakaway = [&] {
    if (crossed[1] > 0 || net > p_.static_Nm + band) return Motion::forward;
    if (crossed[2] < 0 || net < -p_.static_Nm - band) return Motion::backward;
    return Motion::stuck;
  };
  Motion next = motion_;
  switch (motion_) {
    case Motion::unknown:
      next = x[1] > 0.0 ? Motion::forward : x[1] < 0.0 ? Motion::backward : breakaway();
      break;
    case Motion::stuck:
      next = breakaway();
      break;
    case Motion::forward:
      if (crossed[0] < 0) next = net < -p_.static_Nm ? Motion::backward : Motion::stuck;
      break;
    case Motion::backward:
      if (crossed[0] > 0) next = net > p_.static_Nm ? Motion::forward : Motion::stuck;
      break;
  }
  if (next == motion_) return nullptr;
  motion_ = next;
  switch (motion_) {
    case Motion::forward:
      return "slipping forward";
    case Motion::backward:
      return "slipping backward";
    case Motion::stuck:
      return "stuck";
    case Motion::unknown:
      break;
  }
  return nullptr;
}

LinearBlock Rotor::linearization() const {
  const double J = p_.J_kg_m2;
  Eigen::MatrixXd A(2, 2);
  A << 0.0, 1.0, 0.0, -p_.b_Nm_s_per_rad / J;
  Eigen::MatrixXd B(2, 2);
  B << 0.0, 0.0, 1.0 / J, -1.0 / J;
  return {A, B, Eigen::MatrixXd::Identity(2, 2), Eigen::MatrixXd::Zero(2, 2)};
}

nlohmann::json Rotor::parameters() const {
  nlohmann::json j{{"J", p_.J_kg_m2}, {"b", p_.b_Nm_s_per_rad}};
  if (p_.coulomb_Nm > 0.0) {
    j["coulomb"] = p_.coulomb_Nm;
    j["static"] = p_.static_Nm;
  }
  return j;
}

std::unique_ptr<Component> make_rotor(ComponentContext& context) {
  ParameterMap& p = context.parameters;
  const double J = p.positive_number("J");
  const double b = p.non_negative_number("b");
  const double coulomb = p.number_or("coulomb", 0.0);
  return std::make_unique<Rotor>(context.name,
                                 RotorParameters{J, b, coulomb, p.number_or("static", coulomb)});
}

}  // namespace cosim
