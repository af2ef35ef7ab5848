// A discrete transfer function C(z) = num(z) / den(z) acting on the error e = r - y,
// run as a difference equation in direct form II transposed (one delay line of
// max(deg num, deg den) entries, the form with the least state and good numerics).
#pragma once

#include <Eigen/Dense>

#include "cosim/engine/discrete_controller.hpp"

namespace cosim {

class TransferFunctionController final : public DiscreteController {
 public:
  // Coefficients in descending powers of z. Throws InputError when C(z) is improper
  // (non-causal: deg num > deg den) or den's leading coefficient is 0.
  TransferFunctionController(Eigen::VectorXd num, Eigen::VectorXd den);

  std::size_t measurement_count() const override { return 1; }
  double update(double reference, std::span<const double> measurement) override;
  nlohmann::json describe() const override;

 private:
  Eigen::VectorXd b_;      // numerator, padded to den's length and divided by den[0]
  Eigen::VectorXd a_;      // denominator divided by den[0]
  Eigen::VectorXd delay_;  // the DF2T state
};

}  // namespace cosim
