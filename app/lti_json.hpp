// The lti types as JSON, in the one form every analysis writes (docs/analyze.md):
// vectors as arrays, matrices as arrays of rows (a column vector included), roots as
// {"re": [...], "im": [...]}, a transfer function as {num, den, period, zeros, poles, gain}.
#pragma once

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include "cosim/lti/polynomial.hpp"
#include "cosim/lti/state_space.hpp"
#include "cosim/lti/transfer_function.hpp"

namespace cosim {

nlohmann::json vector_json(const Eigen::VectorXd& v);
nlohmann::json matrix_json(const Eigen::MatrixXd& m);
nlohmann::json roots_json(const Roots& roots);
// num and den in descending powers; period 0 for s, T for z; gain of the zero-pole form.
nlohmann::json transfer_function_json(const TransferFunction& tf);
// A, B, C, D and the (SISO) model's transfer_function, of its minimal realization.
nlohmann::json state_space_json(const StateSpace& ss);

}  // namespace cosim
