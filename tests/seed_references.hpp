// Access to tests/data/seed-references.json (numbers computed with scipy and Octave, see
// tests/data/README.md), read once, and its vectors and matrices as Eigen objects, so every
// test compares against the same independent values.
#pragma once

#include <fstream>
#include <string>

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

namespace cosim::test {

inline const nlohmann::json& seed_references() {
  static const nlohmann::json data = [] {
    std::ifstream in(std::string(COSIM_TEST_DATA_DIR) + "/seed-references.json");
    return nlohmann::json::parse(in);
  }();
  return data;
}

inline Eigen::VectorXd json_vector(const nlohmann::json& j) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(j.size()));
  for (Eigen::Index i = 0; i < v.size(); ++i)
    v[i] = j.at(static_cast<std::size_t>(i)).get<double>();
  return v;
}

inline Eigen::MatrixXd json_matrix(const nlohmann::json& j) {
  const auto rows = static_cast<Eigen::Index>(j.size());
  const auto cols = static_cast<Eigen::Index>(j.at(0).size());
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index r = 0; r < rows; ++r) m.row(r) = json_vector(j.at(static_cast<std::size_t>(r)));
  return m;
}

// The antenna plant x = [theta, w, u] of the seed case, continuous.
inline Eigen::MatrixXd antenna_A() {
  return json_matrix(seed_references()["antenna"]["plant"]["A"]);
}
inline Eigen::MatrixXd antenna_B() {
  return json_vector(seed_references()["antenna"]["plant"]["B"]);
}
inline Eigen::MatrixXd antenna_C() {
  return json_vector(seed_references()["antenna"]["plant"]["C"]).transpose();
}

// Largest entry-wise difference relative to the largest entry of the expectation.
inline double relative_error(const Eigen::MatrixXd& actual, const Eigen::MatrixXd& expected) {
  return (actual - expected).cwiseAbs().maxCoeff() / expected.cwiseAbs().maxCoeff();
}

}  // namespace cosim::test
