// State-space conversions and structure against hand-worked forms and the seed antenna plant.
#include "cosim/lti/state_space.hpp"

#include <catch2/catch.hpp>

#include "cosim/core/error.hpp"
#include "tests/seed_references.hpp"

using cosim::StateSpace;
using cosim::TransferFunction;
using cosim::test::seed_references;

TEST_CASE("antenna plant state space gives 2/(s(s+10)(s+12.24))", "[lti][ss]") {
  const StateSpace plant{cosim::test::antenna_A(), cosim::test::antenna_B(),
                         cosim::test::antenna_C(), Eigen::MatrixXd::Zero(1, 1)};
  const TransferFunction h = cosim::to_transfer_function(plant);
  // (s+10)(s+12.24) = s^2 + 22.24 s + 122.4 (by hand; the json's tf_num/tf_den agree).
  const auto& ref = seed_references()["antenna"]["plant"];
  REQUIRE(h.num.size() == 1);
  REQUIRE(h.den.size() == 4);
  // Eigenvalues of this triangular A are exact, so the coefficients agree to rounding.
  CHECK(cosim::test::relative_error(h.num, cosim::test::json_vector(ref["tf_num"])) < 1e-13);
  CHECK(cosim::test::relative_error(h.den, cosim::test::json_vector(ref["tf_den"])) < 1e-13);
  CHECK(h.den[3] == 0.0);  // the integrator is an exact zero, so dc_gain sees it
  CHECK(cosim::dc_gain(h) == std::numeric_limits<double>::infinity());
  CHECK_THROWS_WITH(cosim::dc_gain(plant), Catch::Contains("eigenvalue at s = 0"));
}

TEST_CASE("controllable canonical form of a second-order system", "[lti][ss]") {
  // (2 s^2 + 3 s + 4)/(s^2 + 5 s + 6): D = 2, C = [3 - 2*5, 4 - 2*6] = [-7, -8],
  // A = [[-5, -6], [1, 0]], B = [1, 0]'.
  const TransferFunction h =
      cosim::make_transfer_function(Eigen::Vector3d(2.0, 3.0, 4.0), Eigen::Vector3d(1.0, 5.0, 6.0));
  const StateSpace ss = cosim::to_state_space(h);
  CHECK(ss.A == (Eigen::Matrix2d() << -5.0, -6.0, 1.0, 0.0).finished());
  CHECK(ss.B == Eigen::Vector2d(1.0, 0.0));
  CHECK(ss.C == Eigen::RowVector2d(-7.0, -8.0));
  CHECK(ss.D(0, 0) == 2.0);
  // And back: the same coefficients to eigenvalue rounding (poles -2, -3 exact-ish).
  const TransferFunction back = cosim::to_transfer_function(ss);
  CHECK(cosim::test::relative_error(back.num, h.num) < 1e-12);
  CHECK(cosim::test::relative_error(back.den, h.den) < 1e-12);
  // dc gain 4/6 both ways.
  CHECK(cosim::dc_gain(ss)(0, 0) == Approx(4.0 / 6.0).epsilon(1e-14));
  CHECK_THROWS_WITH(cosim::to_state_space(cosim::make_transfer_function(
                        Eigen::Vector3d(1.0, 0.0, 0.0), Eigen::Vector2d(1.0, 1.0))),
                    Catch::Contains("improper"));
}

TEST_CASE("dc_gain of a model without states is its feedthrough D", "[lti][ss]") {
  // A pure gain y = 2 u, and an input that reaches the output not at all (D = 0): the
  // minimal realization of such a channel has no state left.
  const StateSpace gain{Eigen::MatrixXd(0, 0), Eigen::MatrixXd(0, 1), Eigen::MatrixXd(1, 0),
                        Eigen::MatrixXd::Constant(1, 1, 2.0)};
  CHECK(cosim::dc_gain(gain)(0, 0) == 2.0);
  StateSpace none = gain;
  none.D(0, 0) = 0.0;
  CHECK(cosim::dc_gain(none)(0, 0) == 0.0);
  none.period_s = 0.1;  // discrete: the same
  CHECK(cosim::dc_gain(none)(0, 0) == 0.0);
}

TEST_CASE("controllability and observability ranks", "[lti][ss]") {
  // Decoupled modes: B drives only the first, C sees only the second.
  const Eigen::Matrix2d A = (Eigen::Matrix2d() << -1.0, 0.0, 0.0, -2.0).finished();
  const Eigen::Vector2d B(1.0, 0.0);
  const Eigen::RowVector2d C(0.0, 1.0);
  // [B, A B] = [[1, -1], [0, 0]]: rank 1.
  CHECK(cosim::controllability_matrix(A, B) ==
        (Eigen::Matrix2d() << 1.0, -1.0, 0.0, 0.0).finished());
  CHECK(cosim::numerical_rank(cosim::controllability_matrix(A, B)) == 1);
  CHECK_FALSE(cosim::is_controllable(A, B));
  // [C; C A] = [[0, 1], [0, -2]]: rank 1.
  CHECK(cosim::observability_matrix(A, C) == (Eigen::Matrix2d() << 0.0, 1.0, 0.0, -2.0).finished());
  CHECK_FALSE(cosim::is_observable(A, C));
  // The antenna plant is controllable from v and observable from theta.
  CHECK(cosim::is_controllable(cosim::test::antenna_A(), cosim::test::antenna_B()));
  CHECK(cosim::is_observable(cosim::test::antenna_A(), cosim::test::antenna_C()));
}

TEST_CASE("state-space validation reports the dimensions", "[lti][ss]") {
  const StateSpace bad{Eigen::MatrixXd::Zero(2, 2), Eigen::MatrixXd::Zero(3, 1),
                       Eigen::MatrixXd::Zero(1, 2), Eigen::MatrixXd::Zero(1, 1)};
  CHECK_THROWS_WITH(cosim::validate(bad), Catch::Contains("B 3x1"));
}
