// A state feedback's gains as the summaries write them, into `d`: with one command K a
// list and kr a number, with several K by rows and kr a list, as the scenario gives them.
#pragma once

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include "cosim/core/eigen_conversions.hpp"

namespace cosim {

inline void write_gains(nlohmann::json& d, const Eigen::MatrixXd& K, const Eigen::VectorXd& kr) {
  if (K.rows() == 1) {
    d["K"] = to_vector(K.row(0).transpose());
    d["kr"] = kr[0];
    return;
  }
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index i = 0; i < K.rows(); ++i) rows.push_back(to_vector(K.row(i).transpose()));
  d["K"] = std::move(rows);
  d["kr"] = to_vector(kr);
}

}  // namespace cosim
