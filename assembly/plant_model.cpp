#include "cosim/assembly/plant_model.hpp"

namespace cosim {

StateSpace siso_plant_model(const Plant& plant, std::size_t input, std::size_t output) {
  return plant_model(plant, {input}, output);
}

StateSpace plant_model(const Plant& plant, const std::vector<std::size_t>& inputs,
                       std::size_t output) {
  const LinearBlock lin = plant.linear_model();
  std::vector<Eigen::Index> u(inputs.begin(), inputs.end());
  const auto y = static_cast<Eigen::Index>(output);
  return StateSpace{lin.A, lin.B(Eigen::all, u), lin.C.row(y), lin.D(y, u), 0.0};
}

}  // namespace cosim
