// Controller type `transfer_function`: a discrete transfer function C(z) = num(z) / den(z)
// acting on the error e = r - y, run as a difference equation in direct form II transposed
// (one delay line of max(deg num, deg den) entries, the form with the least state and good
// numerics). Parameters: num, den (descending powers of z).
#pragma once

#include <Eigen/Dense>

#include "cosim/controllers/controller_registry.hpp"
#include "cosim/engine/discrete_controller.hpp"
#include "cosim/lti/transfer_function.hpp"

namespace cosim {

class TransferFunctionController final : public DiscreteController {
 public:
  // c_of_z normalized (lti/transfer_function.hpp). Throws InputError when C(z) is improper
  // (non-causal: deg num > deg den).
  explicit TransferFunctionController(const TransferFunction& c_of_z);

  std::size_t measurement_count() const override { return 1; }
  double update(double reference, std::span<const double> measurement) override;
  nlohmann::json describe() const override;
  std::optional<ControlLaw> control_law() const override { return ControlLaw{c_of_z_, {}, {}}; }

 private:
  TransferFunction c_of_z_;
  Eigen::VectorXd b_;      // numerator, padded to den's length
  Eigen::VectorXd a_;      // denominator, monic
  Eigen::VectorXd delay_;  // the DF2T state
};

ControllerBuild make_transfer_function_controller(ControllerContext& context);

}  // namespace cosim
