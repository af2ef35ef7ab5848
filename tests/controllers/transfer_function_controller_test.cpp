// The DF2T controller against difference equations worked by hand. The inputs are
// small binary fractions, so every product is exact; the 1e-12 margin only absorbs
// the order in which DF2T adds the same terms.
#include "cosim/controllers/transfer_function_controller.hpp"

#include <catch2/catch.hpp>

#include <vector>
#include "tests/controllers/controller_test_support.hpp"

#include "cosim/core/eigen_conversions.hpp"
#include "cosim/core/error.hpp"

using namespace cosim;

namespace {

// C(z) at a period of 1 s (the controller does not read it).
TransferFunction c_of_z(std::vector<double> num, std::vector<double> den) {
  return make_transfer_function(to_eigen(num), to_eigen(den), 1.0);
}

using test::check_equal;
using test::respond;

}  // namespace

TEST_CASE("C(z) = (2z - 1)/(z - 0.5) is u(k) = 0.5 u(k-1) + 2 e(k) - e(k-1)", "[tf]") {
  TransferFunctionController c(c_of_z({2.0, -1.0}, {1.0, -0.5}));
  // u0 = 2; u1 = 1 + 4 - 1 = 4; u2 = 2 + 0 - 2 = 0; u3 = 0 - 2 - 0 = -2; u4 = -1 + 6 + 1 = 6
  check_equal(respond(c, {1.0, 2.0, 0.0, -1.0, 3.0}), {2.0, 4.0, 0.0, -2.0, 6.0});
}

TEST_CASE("on a step error C(z) = (2z - 1)/(z - 0.5) holds its DC gain C(1) = 2", "[tf]") {
  TransferFunctionController c(c_of_z({2.0, -1.0}, {1.0, -0.5}));
  check_equal(respond(c, {1.0, 1.0, 1.0, 1.0}), {2.0, 2.0, 2.0, 2.0});
}

TEST_CASE("the error is r - y", "[tf]") {
  TransferFunctionController c(c_of_z({3.0}, {1.0}));
  const double y = 0.25;
  CHECK(c.update(1.0, {&y, 1}) == Approx(3.0 * 0.75).margin(1e-12));
}

TEST_CASE("a pure gain, with den normalised by its leading coefficient", "[tf]") {
  TransferFunctionController c(c_of_z({6.0}, {2.0}));
  check_equal(respond(c, {1.0, -2.0, 0.5}), {3.0, -6.0, 1.5});
}

TEST_CASE("a strictly proper C(z) = 1/(z - 0.5) delays by one sample", "[tf]") {
  TransferFunctionController c(c_of_z({1.0}, {1.0, -0.5}));
  // u(k) = 0.5 u(k-1) + e(k-1): 0; 1; 0.5 + 2 = 2.5; 1.25 + 0 = 1.25
  check_equal(respond(c, {1.0, 2.0, 0.0, -1.0}), {0.0, 1.0, 2.5, 1.25});
}

TEST_CASE("a second-order C(z) uses its whole delay line", "[tf]") {
  // C(z) = (z^2 + 0.5 z + 0.25)/(z^2 - 0.5 z + 0.125):
  // u(k) = 0.5 u(k-1) - 0.125 u(k-2) + e(k) + 0.5 e(k-1) + 0.25 e(k-2), step error:
  // u0 = 1; u1 = 0.5 + 1.5 = 2; u2 = 1 - 0.125 + 1.75 = 2.625; u3 = 1.3125 - 0.25 + 1.75
  TransferFunctionController c(c_of_z({1.0, 0.5, 0.25}, {1.0, -0.5, 0.125}));
  check_equal(respond(c, {1.0, 1.0, 1.0, 1.0}), {1.0, 2.0, 2.625, 2.8125});
}

TEST_CASE("leading zeros in num and den do not change C(z)", "[tf]") {
  TransferFunctionController c(c_of_z({0.0, 0.0, 2.0, -1.0}, {0.0, 1.0, -0.5}));
  check_equal(respond(c, {1.0, 2.0, 0.0, -1.0, 3.0}), {2.0, 4.0, 0.0, -2.0, 6.0});
}

TEST_CASE("an improper C(z) is rejected with the degrees", "[tf]") {
  CHECK_THROWS_WITH(TransferFunctionController(c_of_z({1.0, 0.0, 0.0}, {1.0, 0.5})),
                    Catch::Contains("C(z) is improper (deg num 2 > deg den 1)"));
  CHECK_THROWS_AS(TransferFunctionController(c_of_z({1.0, 0.0}, {0.0, 2.0})), InputError);
}
