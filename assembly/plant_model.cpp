#include "cosim/assembly/plant_model.hpp"

namespace cosim {

StateSpace siso_plant_model(const Plant& plant, std::size_t input, std::size_t output) {
  const LinearBlock lin = plant.linear_model();
  const auto u = static_cast<Eigen::Index>(input);
  const auto y = static_cast<Eigen::Index>(output);
  return StateSpace{lin.A, lin.B.col(u), lin.C.row(y), lin.D.block(y, u, 1, 1), 0.0};
}

}  // namespace cosim
