// u = -K x + kr r worked by hand with exactly representable numbers (margin 1e-12 for
// the summation order only).
#include "cosim/controllers/state_feedback.hpp"

#include <catch2/catch.hpp>
#include <limits>
#include <vector>

#include "cosim/core/error.hpp"

using namespace cosim;

TEST_CASE("state feedback is u = -K x + kr r", "[state_feedback]") {
  Eigen::RowVectorXd K(3);
  K << 1.0, 2.0, 3.0;
  StateFeedback c(K, 4.0);
  CHECK(c.measurement_count() == 3);
  const std::vector<double> x{0.5, -1.0, 2.0};
  // -(0.5 - 2 + 6) + 4 * 1.5 = -4.5 + 6
  CHECK(c.update(1.5, x) == Approx(1.5).margin(1e-12));
  // Memoryless: the same input gives the same command.
  CHECK(c.update(1.5, x) == Approx(1.5).margin(1e-12));
  CHECK(c.update(0.0, std::vector<double>{0.0, 0.0, 0.0}) == 0.0);
}

TEST_CASE("state feedback rejects an empty or non-finite K", "[state_feedback]") {
  CHECK_THROWS_AS(StateFeedback(Eigen::RowVectorXd(0), 1.0), InputError);
  Eigen::RowVectorXd K(1);
  K << std::numeric_limits<double>::infinity();
  CHECK_THROWS_AS(StateFeedback(K, 1.0), InputError);
}
