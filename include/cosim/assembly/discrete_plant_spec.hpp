// The `plant: {discrete: ...}` section of a scenario (docs/scenario-format.md): a plant in
// discrete time given as a difference equation (forward or delay form), a transfer
// function in z or a state-space model, with its initial conditions, as parsed numbers.
// The linear-system meaning (conversions, properness) is checked where the models are
// built (app/discrete_scenario.cpp), at the locations recorded here.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "cosim/core/parameter_map.hpp"

namespace cosim {

struct ControllerSpec;  // engine/scenario.hpp

struct DiscretePlantSpec {
  enum class Kind { forward_difference, delay_difference, transfer_function, state_space };
  Kind kind = Kind::transfer_function;
  std::optional<double> period_s;  // absent: time in samples (the period is 1)
  // Difference equations: y and u coefficients as written (forward: [a_n..a_0], [b_m..b_0];
  // delay: [a_0..a_n], [b_0..b_m]). Transfer function: num and den in descending powers.
  Eigen::VectorXd first, second;
  // Forward form: y(0..n-1) as given (the recursion starts at k = n); empty: from rest.
  std::vector<double> initial_y;
  // Delay form: y(-1), y(-2), ... and u(-1), u(-2), ...; missing values are 0.
  std::vector<double> past_y, past_u;
  // State space x(k+1) = A x + B u, y = C x + D u, single input and output.
  Eigen::MatrixXd A, B, C, D;
  Eigen::VectorXd x0;
  std::string location;  // "file:line: plant.discrete.<kind>" for model errors

  double sample_period_s() const { return period_s.value_or(1.0); }
};

// Parses plant.discrete (the plant map holds only that key). Throws InputError with the
// file, line and key for a wrong shape, size or unknown key.
DiscretePlantSpec parse_discrete_plant(ParameterMap plant);

// The controller section of a scenario with a discrete plant: type and its keys; period,
// when given, must be the plant's (the controller runs at every sample).
ControllerSpec parse_discrete_controller(ParameterMap m, const DiscretePlantSpec& plant);

}  // namespace cosim
