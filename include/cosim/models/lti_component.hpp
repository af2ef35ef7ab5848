// A continuous linear block dx/dt = A x + B u, y = C x + D u as a plant component, with
// any number of inputs and outputs: the analog baseline controller and the sensor filter
// run this way inside the CVODE state, and so do the scenario's `transfer_function`,
// `zpk` and `state_space` components (models/linear_components.hpp). The model is fixed
// at construction; outputs() and derivatives() are matrix-vector products through
// Eigen::Map over the spans, allocating nothing.
#pragma once

#include "cosim/engine/component.hpp"

namespace cosim {

// The names of a block's ports; an empty list takes the default names: states x1..xn,
// inputs u (one input) or u1..um, outputs y (one output) or y1..yp.
struct LinearPortNames {
  std::vector<std::string> states;
  std::vector<std::string> inputs;
  std::vector<std::string> outputs;
};

class LtiComponent final : public Component {
 public:
  // `given`: the parameters as the scenario gave them, for reports; null reports the
  // number of states. Throws InputError for mismatched sizes or a list of names whose
  // length is not the matrix's.
  LtiComponent(std::string name, LinearBlock model, LinearPortNames names = {},
               nlohmann::json given = nullptr);

  std::vector<std::string> state_names() const override { return names_.states; }
  std::vector<std::string> input_names() const override { return names_.inputs; }
  std::vector<std::string> output_names() const override { return names_.outputs; }
  bool has_direct_feedthrough() const override { return feedthrough_; }
  void outputs(double t_s, std::span<const double> x, std::span<const double> u,
               std::span<double> y) const override;
  void derivatives(double t_s, std::span<const double> x, std::span<const double> u,
                   std::span<double> dxdt) const override;
  LinearBlock linearization() const override { return model_; }
  nlohmann::json parameters() const override { return given_; }

 private:
  // The component's slices of the state and input vectors, as Eigen vectors (no copy).
  Eigen::Map<const Eigen::VectorXd> states(std::span<const double> x) const;
  Eigen::Map<const Eigen::VectorXd> inputs(std::span<const double> u) const;

  LinearBlock model_;
  LinearPortNames names_;
  nlohmann::json given_;
  bool feedthrough_;  // D != 0
};

}  // namespace cosim
