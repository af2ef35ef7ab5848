// Realization checks: the seed's hand realization of W = 1/(4 z^2 - 3) (docs/seed-cases.md case 2),
// the controllable canonical form of to_state_space, and a wrong realization that must fail.
#include "cosim/lti/realization.hpp"

#include <catch2/catch.hpp>

#include "tests/lti/lti_test_support.hpp"

using cosim::StateSpace;
using cosim::TransferFunction;
using cosim::test::tf;

namespace {

// Resolvent solves of 2x2 and 3x3 models at points of radius ~3: ~1e-15 relative.
constexpr double kRounding = 1e-13;

}  // namespace

TEST_CASE("the seed's realization of W = 1/(4 z^2 - 3) gives W back", "[lti][realization]") {
  const TransferFunction w = tf({1.0}, {4.0, 0.0, -3.0}, 1.0);
  const StateSpace seed{(Eigen::Matrix2d() << 0.0, 1.0, 0.75, 0.0).finished(),
                        Eigen::Vector2d(0.0, 0.25), Eigen::RowVector2d(1.0, 0.0),
                        Eigen::MatrixXd::Zero(1, 1), 1.0};
  CHECK(cosim::realization_error(seed, w) <= kRounding);
  CHECK(cosim::realizes(seed, w));
  // B = [0, 1/2]' doubles the gain: not a realization of W.
  StateSpace wrong = seed;
  wrong.B(1, 0) = 0.5;
  CHECK(cosim::realization_error(wrong, w) > 0.5);
  CHECK_FALSE(cosim::realizes(wrong, w));
}

TEST_CASE("to_state_space is a realization, with and without feedthrough", "[lti][realization]") {
  for (const TransferFunction& g :
       {tf({4.0, -5.0}, {1.0, -2.5, 1.0}, 1.0), tf({2.0, 1.0}, {1.0, -0.5}, 1.0),
        tf({1.0, -1.0, 0.09}, {1.0, 0.0, -1.0}, 0.1), tf({3.0}, {1.0}, 1.0)}) {
    CHECK(cosim::realization_error(cosim::to_state_space(g), g) <= kRounding);
  }
  // The seed's diagonal model realizes G(z) = (4z - 5)/(z^2 - 2.5 z + 1).
  const StateSpace diagonal{Eigen::Vector2d(0.5, 2.0).asDiagonal().toDenseMatrix(),
                            Eigen::Vector2d(2.0, 1.0), Eigen::RowVector2d(1.0, 2.0),
                            Eigen::MatrixXd::Zero(1, 1), 1.0};
  CHECK(cosim::realizes(diagonal, tf({4.0, -5.0}, {1.0, -2.5, 1.0}, 1.0)));
  // A missing pole is caught: the points outnumber both degrees.
  CHECK_FALSE(cosim::realizes(diagonal, tf({2.0}, {1.0, -0.5}, 1.0)));
}
