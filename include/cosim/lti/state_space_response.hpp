// Free and forced evolution of a discrete state-space model x(k+1) = A x(k) + B u(k),
// y(k) = C x(k) + D u(k) (SISO output row `output`, input column 0):
//  - free response y(k) = C A^k x0 in closed form: with A diagonalizable (eigenvector matrix
//    with reciprocal condition number above 1e-8), by the eigen-decomposition
//    A = V diag(lambda) V^-1, y(k) = sum (C v_i)(V^-1 x0)_i lambda_i^k; otherwise (Jordan
//    blocks) by partial fractions of Y(z)/z = C (zI - A)^-1 x0, which gives the k^j lambda^k
//    terms of repeated eigenvalues. All modes are system modes; a zero eigenvalue gives
//    impulses (A^k x0 reaches its nilpotent part's end in finitely many steps);
//  - forced response from rest in closed form through G = C (zI - A)^-1 B + D;
//  - state and output sequences by the recursion itself.
#pragma once

#include <vector>

#include <Eigen/Dense>

#include "cosim/lti/discrete_response.hpp"
#include "cosim/lti/state_space.hpp"

namespace cosim {

ModalResponse free_response(const StateSpace& ss, const Eigen::VectorXd& x0,
                            Eigen::Index output = 0);

ModalResponse forced_response(const StateSpace& ss, const DiscreteInput& input,
                              Eigen::Index output = 0);

// x(0..N) and y(0..N-1) for u(0..N-1) from x(0) = x0 (x0 = 0: forced; u = 0: free).
struct StateTrajectory {
  std::vector<Eigen::VectorXd> states;
  std::vector<double> outputs;
};
StateTrajectory simulate(const StateSpace& ss, const Eigen::VectorXd& x0,
                         const std::vector<double>& u, Eigen::Index output = 0);

}  // namespace cosim
