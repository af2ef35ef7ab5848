// Shared helpers of the controller tests: drive a controller with an error sequence and
// compare sequences sample by sample.
#pragma once

#include <catch2/catch.hpp>
#include <vector>

#include "cosim/engine/discrete_controller.hpp"

namespace cosim::test {

// Feeds the errors e(k) (as r = e, y = 0) and returns u(k).
inline std::vector<double> respond(DiscreteController& c, const std::vector<double>& errors) {
  std::vector<double> u;
  for (const double e : errors) {
    const double y = 0.0;
    u.push_back(c.update(e, {&y, 1}));
  }
  return u;
}

// 1e-12: hand recursions with the same few operations, rounded differently.
inline void check_equal(const std::vector<double>& got, const std::vector<double>& expected) {
  REQUIRE(got.size() == expected.size());
  for (std::size_t k = 0; k < got.size(); ++k) {
    INFO("k = " << k);
    CHECK(got[k] == Approx(expected[k]).margin(1e-12));
  }
}

}  // namespace cosim::test
