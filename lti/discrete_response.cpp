#include "cosim/lti/discrete_response.hpp"

#include <cmath>
#include <numbers>

#include "cosim/core/error.hpp"
#include "cosim/lti/difference_equation.hpp"

namespace cosim {

double input_sample(const DiscreteInput& input, int k) {
  switch (input.kind) {
    case DiscreteInput::Kind::impulse:
      return k == 0 ? 1.0 : 0.0;
    case DiscreteInput::Kind::step:
      return 1.0;
    case DiscreteInput::Kind::ramp:
      return static_cast<double>(k);
    case DiscreteInput::Kind::alternating:
      return k % 2 == 0 ? 1.0 : -1.0;
    case DiscreteInput::Kind::geometric:
      return std::pow(input.parameter, k);
    case DiscreteInput::Kind::sine:
      return std::sin(input.parameter * static_cast<double>(k));
  }
  return 0.0;
}

std::vector<double> input_sequence(const DiscreteInput& input, int count) {
  std::vector<double> u;
  for (int k = 0; k < count; ++k) u.push_back(input_sample(input, k));
  return u;
}

InputTransform input_transform(const DiscreteInput& input) {
  const Eigen::VectorXd one = Eigen::VectorXd::Ones(1);
  switch (input.kind) {
    case DiscreteInput::Kind::impulse:
      return {one, {0.0}};
    case DiscreteInput::Kind::step:
      return {one, {1.0}};
    case DiscreteInput::Kind::ramp:
      return {one, {1.0, 1.0}};
    case DiscreteInput::Kind::alternating:
      return {one, {-1.0}};
    case DiscreteInput::Kind::geometric:
      if (input.parameter == 0.0 || !std::isfinite(input.parameter)) {
        throw InputError(
            "geometric input a^k: the ratio a must be finite and nonzero (0^k is "
            "the impulse)");
      }
      return {one, {input.parameter}};
    case DiscreteInput::Kind::sine: {
      const double w = input.parameter;
      if (!(w > 0.0 && w < std::numbers::pi)) {
        throw InputError("sine input sin(w k): w must be in (0, pi) rad/sample (got " +
                         std::to_string(w) + "); at 0 and pi the samples are all zero");
      }
      return {Eigen::VectorXd::Constant(1, std::sin(w)), {std::polar(1.0, w), std::polar(1.0, -w)}};
    }
  }
  throw InputError("unknown discrete input kind");
}

namespace {

// G normalized, after the checks a closed form in k needs.
TransferFunction discrete_proper(const TransferFunction& g) {
  const TransferFunction h = make_transfer_function(g.num, g.den, g.period_s);
  if (!h.is_discrete()) {
    throw InputError(
        "forced response: the transfer function is continuous; a closed form in k "
        "needs a discrete one");
  }
  if (h.num.size() > h.den.size()) {
    throw InputError(
        "forced response: improper transfer function (numerator degree above "
        "denominator degree): y(k) would depend on future inputs");
  }
  return h;
}

}  // namespace

PartialFractions forced_response_fractions(const TransferFunction& g, const DiscreteInput& input) {
  const TransferFunction h = discrete_proper(g);
  const InputTransform u = input_transform(input);
  Roots all_poles = poles(h);
  all_poles.insert(all_poles.end(), u.poles.begin(), u.poles.end());
  return residue(poly_multiply(h.num, u.numerator), all_poles, h.den[0]);
}

ModalResponse forced_response(const TransferFunction& g, const DiscreteInput& input) {
  return inverse_z_transform(forced_response_fractions(g, input), poles(discrete_proper(g)),
                             input_transform(input).poles);
}

std::vector<double> forced_response_sequence(const TransferFunction& g, const DiscreteInput& input,
                                             int count) {
  return simulate_from_rest(to_delay_difference_equation(g), input_sequence(input, count));
}

}  // namespace cosim
