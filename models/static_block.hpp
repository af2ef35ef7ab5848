// What the nonlinear blocks (models/corner_block.cpp, quantizer_block.cpp, relay.cpp)
// share: one input u, one output y, no states, a linear model that is a static gain, and
// a region where that model holds exactly only for a saturation within its limits.
#pragma once

#include <string>

#include "cosim/engine/component.hpp"

namespace cosim {

class StaticBlock : public Component {
 public:
  // linear_gain: the D of its linear model; feedthrough: whether it counts as one for the
  // plant's evaluation order (as its model does when linear_gain is not 0).
  StaticBlock(std::string name, double linear_gain, bool feedthrough)
      : Component(std::move(name)), linear_gain_(linear_gain), feedthrough_(feedthrough) {}

  std::vector<std::string> state_names() const override { return {}; }
  std::vector<std::string> input_names() const override { return {"u"}; }
  std::vector<std::string> output_names() const override { return {"y"}; }
  bool has_direct_feedthrough() const override { return feedthrough_; }
  void derivatives(double, std::span<const double>, std::span<const double>,
                   std::span<double>) const override {}
  LinearBlock linearization() const override {
    return {Eigen::MatrixXd(0, 0), Eigen::MatrixXd(0, 1), Eigen::MatrixXd(1, 0),
            Eigen::MatrixXd::Constant(1, 1, linear_gain_)};
  }
  bool acts_linearly(std::span<const double>, std::span<const double>) const override {
    return false;
  }

 private:
  double linear_gain_;
  bool feedthrough_;
};

}  // namespace cosim
