// The response of a discrete system Y(z) = G(z) U(z) from rest to the standard test inputs,
// in closed form (a ModalResponse, from the partial fractions of Y(z)/z) and as a sequence by
// direct recursion of G's difference equation (the definition, to check the closed form).
// The input's poles enter the expansion exactly (1, -1, a, e^(+-i w)), not re-rooted from a
// product polynomial, so the ramp's double pole at z = 1 stays exact.
#pragma once

#include <string>
#include <vector>

#include "cosim/lti/modal_response.hpp"
#include "cosim/lti/transfer_function.hpp"

namespace cosim {

struct DiscreteInput {
  enum class Kind { impulse, step, ramp, alternating, geometric, sine };
  Kind kind = Kind::step;
  double parameter = 0.0;  // geometric: the ratio a; sine: the frequency w in rad/sample

  static DiscreteInput impulse() { return {Kind::impulse, 0.0}; }                    // delta(k)
  static DiscreteInput step() { return {Kind::step, 0.0}; }                          // 1
  static DiscreteInput ramp() { return {Kind::ramp, 0.0}; }                          // k
  static DiscreteInput alternating() { return {Kind::alternating, 0.0}; }            // (-1)^k
  static DiscreteInput geometric(double ratio) { return {Kind::geometric, ratio}; }  // a^k
  static DiscreteInput sine(double rad_per_sample) { return {Kind::sine, rad_per_sample}; }
};

// u(k) for k >= 0.
double input_sample(const DiscreteInput& input, int k);
std::vector<double> input_sequence(const DiscreteInput& input, int count);

// U(z)/z = numerator(z) / prod (z - poles): delta 1/z, step 1/(z-1), ramp 1/(z-1)^2,
// (-1)^k 1/(z+1), a^k 1/(z-a), sin(w k) sin(w)/((z - e^(iw))(z - e^(-iw))).
// Throws InputError for a geometric ratio of 0 (use the impulse) or a sine frequency that is
// not in (0, pi) (sin(w k) is then identically 0).
struct InputTransform {
  Eigen::VectorXd numerator;
  Roots poles;
};
InputTransform input_transform(const DiscreteInput& input);

// Y(z)/z of y = G u from rest in partial fractions: the residues of the closed form.
// G must be discrete and proper (InputError otherwise).
PartialFractions forced_response_fractions(const TransferFunction& g, const DiscreteInput& input);

// Closed form of y = G u from rest. G must be discrete and proper (InputError otherwise).
ModalResponse forced_response(const TransferFunction& g, const DiscreteInput& input);

// y(0..count-1) by the recursion of G's delay-form difference equation from rest.
std::vector<double> forced_response_sequence(const TransferFunction& g, const DiscreteInput& input,
                                             int count);

}  // namespace cosim
