// A loop broken at a command as a scenario test's own recursion gives it, and the check of a
// lifted loop gain against it: over one period of the broken loop, s' = F s + G u on the
// states the period moves (u the command written at the break), the controller feeding back
// c s at its next tick; L(z) = C(z) c (zI - F)^-1 G.
#pragma once

#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <complex>
#include <initializer_list>
#include <vector>

#include "cosim/lti/transfer_function.hpp"

namespace cosim::test {

struct BrokenLoop {
  Eigen::MatrixXd F;
  Eigen::VectorXd G;
};

// F and G from `period`, the recursion over one period on its whole state of `size`: F on
// the states `kept` (the others at 0), G from the state `command` at 1 (the command as
// written at the break).
template <class Period>
BrokenLoop broken_loop(Period period, Eigen::Index size, const std::vector<Eigen::Index>& kept,
                       Eigen::Index command) {
  const auto n = static_cast<Eigen::Index>(kept.size());
  BrokenLoop P{Eigen::MatrixXd(n, n), Eigen::VectorXd(n)};
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::VectorXd next =
        period(Eigen::VectorXd::Unit(size, kept[static_cast<std::size_t>(i)]));
    P.F.col(i) = next(kept);
  }
  const Eigen::VectorXd next = period(Eigen::VectorXd::Unit(size, command));
  P.G = next(kept);
  return P;
}

// L against C(z) c (zI - F)^-1 G at each frequency w [rad/s] (z = exp(j w T)), to 1e-9
// relative; law(z) is C(z).
template <class Law>
void check_loop_gain(const TransferFunction& L, const BrokenLoop& P, const Eigen::RowVectorXd& c,
                     Law law, double T, std::initializer_list<double> frequencies) {
  const auto n = P.F.rows();
  for (const double w : frequencies) {
    const std::complex<double> z = std::polar(1.0, w * T);
    const Eigen::VectorXcd s =
        (z * Eigen::MatrixXcd::Identity(n, n) - P.F.cast<std::complex<double>>())
            .partialPivLu()
            .solve(P.G.cast<std::complex<double>>());
    const std::complex<double> expected = law(z) * (c.cast<std::complex<double>>() * s)(0);
    INFO("w = " << w << " rad/s");
    CHECK(std::abs(evaluate(L, z) - expected) < 1e-9 * std::abs(expected));
  }
}

}  // namespace cosim::test
