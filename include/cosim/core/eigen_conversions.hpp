// Conversions between Eigen vectors and std::vector<double>: scenario parameters and JSON
// hold std::vector, the linear-system math holds Eigen.
#pragma once

#include <Eigen/Dense>
#include <vector>

namespace cosim {

inline std::vector<double> to_vector(const Eigen::VectorXd& v) {
  return {v.data(), v.data() + v.size()};
}

inline Eigen::VectorXd to_eigen(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

}  // namespace cosim
