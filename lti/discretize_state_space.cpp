// c2d and d2c of state-space models.
#include <string>

#include <unsupported/Eigen/MatrixFunctions>

#include "cosim/core/error.hpp"
#include "cosim/lti/discretize.hpp"
#include "cosim/lti/discretize_request.hpp"

namespace cosim {
namespace {

using Eigen::MatrixXd;

// X M^-1, as (M^T \ X^T)^T.
MatrixXd right_divide(const MatrixXd& X, const MatrixXd& M) {
  return Eigen::PartialPivLU<MatrixXd>(M.transpose()).solve(X.transpose()).transpose();
}

StateSpace zoh(const StateSpace& ss, double T) {
  // exp([[A, B], [0, 0]] T) = [[Ad, Bd], [0, I]].
  const Eigen::Index n = ss.states();
  const Eigen::Index m = ss.inputs();
  MatrixXd M = MatrixXd::Zero(n + m, n + m);
  M.topLeftCorner(n, n) = ss.A * T;
  M.topRightCorner(n, m) = ss.B * T;
  const MatrixXd E = M.exp();
  return StateSpace{E.topLeftCorner(n, n), E.topRightCorner(n, m), ss.C, ss.D, T};
}

StateSpace foh(const StateSpace& ss, double T) {
  // exp([[A T, B T, 0], [0, 0, I], [0, 0, 0]]) = [[Phi, G2, G3], ...]: G2 is the zoh input
  // matrix, G3 the state at T driven by the ramp u = t/T from rest. With the state
  // xi = x - G3 u the triangle hold is an ordinary model: Ad = Phi, Bd = G2 - G3 + Phi G3,
  // Cd = C, Dd = D + C G3 (as scipy's and Octave's 'foh').
  const Eigen::Index n = ss.states();
  const Eigen::Index m = ss.inputs();
  MatrixXd M = MatrixXd::Zero(n + 2 * m, n + 2 * m);
  M.topLeftCorner(n, n) = ss.A * T;
  M.block(0, n, n, m) = ss.B * T;
  M.block(n, n + m, m, m).setIdentity();
  const MatrixXd E = M.exp();
  const MatrixXd phi = E.topLeftCorner(n, n);
  const MatrixXd g2 = E.block(0, n, n, m);
  const MatrixXd g3 = E.block(0, n + m, n, m);
  return StateSpace{phi, g2 - g3 + phi * g3, ss.C, ss.D + ss.C * g3, T};
}

StateSpace impulse_invariant(const StateSpace& ss, double T) {
  if (!ss.D.isZero(0.0)) {
    throw InputError(
        "c2d (impulse): the system has a direct feedthrough D != 0, whose impulse "
        "response is a Dirac pulse that sampling cannot represent");
  }
  // h_d[0] = Dd = T C B, h_d[k] = Cd Ad^(k-1) Bd = T C e^(A k T) B: h_d[k] = T h(kT).
  const MatrixXd ad = (ss.A * T).exp();
  const MatrixXd bd = ad * ss.B * T;
  return StateSpace{ad, bd, ss.C, ss.C * ss.B * T, T};
}

// s = (z - 1) / (h (alpha z + 1 - alpha)): alpha 0 forward Euler, 1 backward Euler, 1/2 Tustin
// with h = T (or the prewarped 2/k). State coordinates as scipy's cont2discrete 'gbt'.
StateSpace generalized_bilinear(const StateSpace& ss, double h, double alpha, double T) {
  const Eigen::Index n = ss.states();
  const MatrixXd I = MatrixXd::Identity(n, n);
  const MatrixXd M = I - alpha * h * ss.A;
  const Eigen::PartialPivLU<MatrixXd> lu(M);
  const MatrixXd ad = lu.solve(I + (1.0 - alpha) * h * ss.A);
  const MatrixXd bd = lu.solve(h * ss.B);
  const MatrixXd cd = right_divide(ss.C, M);
  return StateSpace{ad, bd, cd, ss.D + alpha * ss.C * bd, T};
}

void require_invertible(const MatrixXd& M, const std::string& why) {
  if (!Eigen::FullPivLU<MatrixXd>(M).isInvertible()) throw InputError(why);
}

}  // namespace

StateSpace c2d(const StateSpace& ss, double period_s, DiscretizationMethod method,
               double prewarp_rad_s) {
  validate(ss);
  detail::check_c2d_request(ss.is_discrete(), period_s, method, prewarp_rad_s);
  const double T = period_s;
  const MatrixXd I = MatrixXd::Identity(ss.states(), ss.states());
  switch (method) {
    case DiscretizationMethod::zoh:
      return zoh(ss, T);
    case DiscretizationMethod::foh:
      return foh(ss, T);
    case DiscretizationMethod::impulse:
      return impulse_invariant(ss, T);
    case DiscretizationMethod::tustin:
    case DiscretizationMethod::tustin_prewarp: {
      const double k = detail::bilinear_constant(T, method, prewarp_rad_s);
      require_invertible(I - ss.A / k, "c2d (" + std::string(to_string(method)) +
                                           "): A has an eigenvalue at s = " + std::to_string(k) +
                                           ", which the bilinear map sends to z = infinity");
      return generalized_bilinear(ss, 2.0 / k, 0.5, T);
    }
    case DiscretizationMethod::forward_euler:
      return generalized_bilinear(ss, T, 0.0, T);
    case DiscretizationMethod::backward_euler:
      require_invertible(I - T * ss.A,
                         "c2d (backward_euler): A has an eigenvalue at s = 1/T, "
                         "which backward Euler sends to z = infinity");
      return generalized_bilinear(ss, T, 1.0, T);
    case DiscretizationMethod::matched:
      if (ss.inputs() != 1 || ss.outputs() != 1) {
        throw InputError(
            "c2d (matched): pole-zero matching needs a single-input single-output "
            "system, this one has " +
            std::to_string(ss.inputs()) + " inputs and " + std::to_string(ss.outputs()) +
            " outputs");
      }
      return to_state_space(c2d(to_transfer_function(ss), T, method));
  }
  throw InputError("c2d: invalid DiscretizationMethod value");
}

StateSpace d2c(const StateSpace& ss, DiscretizationMethod method) {
  validate(ss);
  detail::check_d2c_request(ss.is_discrete(), method);
  const double T = ss.period_s;
  const Eigen::Index n = ss.states();
  const Eigen::Index m = ss.inputs();
  const MatrixXd I = MatrixXd::Identity(n, n);
  if (method == DiscretizationMethod::zoh) {
    // log([[Ad, Bd], [0, I]]) / T = [[A, B], [0, 0]]. The real logarithm exists when no
    // eigenvalue of Ad is real and <= 0.
    if (n > 0) {
      const Eigen::VectorXcd eig = Eigen::EigenSolver<MatrixXd>(ss.A, false).eigenvalues();
      for (const auto lambda : eig) {
        if (lambda.imag() == 0.0 && lambda.real() <= 0.0) {
          throw InputError("d2c (zoh): Ad has the eigenvalue " + std::to_string(lambda.real()) +
                           " on the closed negative real axis, so no real continuous system "
                           "samples to it under zero-order hold");
        }
      }
    }
    MatrixXd M = MatrixXd::Identity(n + m, n + m);
    M.topLeftCorner(n, n) = ss.A;
    M.topRightCorner(n, m) = ss.B;
    const MatrixXd L = M.log() / T;
    return StateSpace{L.topLeftCorner(n, n), L.topRightCorner(n, m), ss.C, ss.D, 0.0};
  }
  // Inverse of the Tustin state coordinates above: with a = T/2, A = (Ad + I)^-1 (Ad - I)/a,
  // (I - a A)^-1 = (Ad + I)/2, so B = (2/T)(Ad + I)^-1 Bd, C = 2 Cd (Ad + I)^-1,
  // D = Dd - C Bd / 2 (c2d added alpha C Bd with alpha = 1/2).
  const Eigen::FullPivLU<MatrixXd> lu(ss.A + I);
  if (!lu.isInvertible()) {
    throw InputError(
        "d2c (tustin): Ad has an eigenvalue at z = -1, which the inverse bilinear "
        "map sends to s = infinity");
  }
  const MatrixXd a = lu.solve(ss.A - I) * (2.0 / T);
  const MatrixXd b = lu.solve(ss.B) * (2.0 / T);
  const MatrixXd c = 2.0 * right_divide(ss.C, ss.A + I);
  return StateSpace{a, b, c, ss.D - 0.5 * c * ss.B, 0.0};
}

}  // namespace cosim
