#include "cosim/models/converter.hpp"

#include <algorithm>
#include <limits>

#include "cosim/core/error.hpp"

namespace cosim {

Converter::Converter(std::string name, const ConverterParameters& p)
    : Component(std::move(name)), p_(p) {
  if (!(p.tau_s > 0.0)) throw InputError("converter '" + this->name() + "': tau must be > 0");
  if (p.v_min_V && p.v_max_V && !(*p.v_min_V < *p.v_max_V)) {
    throw InputError("converter '" + this->name() + "': v_min must be below v_max");
  }
}

void Converter::outputs(double, std::span<const double> x, std::span<const double>,
                        std::span<double> y) const {
  y[0] = x[0];
}

void Converter::derivatives(double, std::span<const double> x, std::span<const double> u,
                            std::span<double> dxdt) const {
  constexpr double inf = std::numeric_limits<double>::infinity();
  const double v = std::clamp(u[0], p_.v_min_V.value_or(-inf), p_.v_max_V.value_or(inf));
  dxdt[0] = (v - x[0]) / p_.tau_s;
}

LinearBlock Converter::linearization() const {
  LinearBlock block{Eigen::MatrixXd::Constant(1, 1, -1.0 / p_.tau_s),
                    Eigen::MatrixXd::Constant(1, 1, 1.0 / p_.tau_s),
                    Eigen::MatrixXd::Identity(1, 1), Eigen::MatrixXd::Zero(1, 1)};
  return block;
}

bool Converter::acts_linearly(std::span<const double>, std::span<const double> u) const {
  return !(p_.v_min_V && u[0] < *p_.v_min_V) && !(p_.v_max_V && u[0] > *p_.v_max_V);
}

std::string Converter::linearization_note() const {
  if (p_.v_min_V || p_.v_max_V) return "converter '" + name() + "': voltage limits ignored";
  return {};
}

nlohmann::json Converter::parameters() const {
  nlohmann::json j{{"tau", p_.tau_s}};
  if (p_.v_min_V) j["v_min"] = *p_.v_min_V;
  if (p_.v_max_V) j["v_max"] = *p_.v_max_V;
  return j;
}

std::unique_ptr<Component> make_converter(ComponentContext& context) {
  ParameterMap& p = context.parameters;
  return std::make_unique<Converter>(
      context.name, ConverterParameters{p.positive_number("tau"), p.optional_number("v_min"),
                                        p.optional_number("v_max")});
}

}  // namespace cosim
