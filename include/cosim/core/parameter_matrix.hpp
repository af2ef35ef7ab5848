// Matrices and polynomial coefficients as a scenario writes them, read through a
// ParameterMap so that a wrong shape names the file, the line and the key.
#pragma once

#include <string_view>

#include <Eigen/Dense>

#include "cosim/core/parameter_map.hpp"

namespace cosim {

// What a plain list of numbers is where a matrix is expected: a row (C, D) or a column (B).
enum class PlainList { row, column };

// A matrix as a list of rows ([[1, 0], [0, 1]]); a number is 1 x 1; a plain list of
// numbers is one row or one column as `plain` says. Entries must be finite; rows and columns
// at most Limit::model_order.
Eigen::MatrixXd parameter_matrix(ParameterMap& m, std::string_view key, PlainList plain);

// Polynomial coefficients in descending powers: a list of at least one finite number, of a
// degree (the coefficients less one) at most Limit::model_order.
Eigen::VectorXd parameter_coefficients(ParameterMap& m, std::string_view key);

}  // namespace cosim
