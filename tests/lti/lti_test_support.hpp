// Small helpers for the lti tests: building transfer functions from literals, comparing
// coefficient vectors, and running a discrete state-space model sample by sample (the
// recursion x[k+1] = A x[k] + B u[k] is the definition, not code under test).
#pragma once

#include <initializer_list>
#include <limits>
#include <vector>

#include <Eigen/Dense>

#include "cosim/lti/state_space.hpp"
#include "cosim/lti/transfer_function.hpp"

namespace cosim::test {

inline Eigen::VectorXd vec(std::initializer_list<double> v) {
  return Eigen::VectorXd::Map(v.begin(), static_cast<Eigen::Index>(v.size()));
}

inline TransferFunction tf(std::initializer_list<double> num, std::initializer_list<double> den,
                           double period_s = 0.0) {
  return make_transfer_function(vec(num), vec(den), period_s);
}

// max_i |a_i - b_i| / max_i |b_i|; infinity when the lengths differ.
inline double coefficient_error(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  if (a.size() != b.size()) return std::numeric_limits<double>::infinity();
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

// Output samples y[0..u.size()-1] of a SISO discrete model from rest.
inline std::vector<double> simulate(const StateSpace& ss, const std::vector<double>& u) {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(ss.states());
  std::vector<double> y;
  for (const double uk : u) {
    y.push_back((ss.C * x)(0) + ss.D(0, 0) * uk);
    x = ss.A * x + ss.B.col(0) * uk;
  }
  return y;
}

}  // namespace cosim::test
