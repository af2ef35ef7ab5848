// The sweep's random numbers (core/counter_random, core/normal_distribution): Philox4x32-10
// against Random123's published known-answer vectors, FNV-1a against its reference values,
// the normal quantile against tabulated quantiles and against std::erfc, and the uniform
// draws' range and moments over many counters.
#include <catch2/catch.hpp>
#include <cmath>

#include "cosim/core/counter_random.hpp"
#include "cosim/core/normal_distribution.hpp"

using namespace cosim;

TEST_CASE("Philox4x32-10 gives Random123's known answers", "[sweep]") {
  CHECK(philox4x32_10({0, 0, 0, 0}, {0, 0}) ==
        PhiloxCounter{0x6627e8d5, 0xe169c58d, 0xbc57ac4c, 0x9b00dbd8});
  CHECK(philox4x32_10({0xffffffff, 0xffffffff, 0xffffffff, 0xffffffff}, {0xffffffff, 0xffffffff}) ==
        PhiloxCounter{0x408f276d, 0x41c83b0e, 0xa20bc7c6, 0x6d5451fd});
  CHECK(philox4x32_10({0x243f6a88, 0x85a308d3, 0x13198a2e, 0x03707344}, {0xa4093822, 0x299f31d0}) ==
        PhiloxCounter{0xd16cfe09, 0x94fdcceb, 0x5001e420, 0x24126ea1});
}

TEST_CASE("FNV-1a 64 gives the reference hashes", "[sweep]") {
  // The FNV reference test vectors: "" is the offset basis, "a" and "foobar".
  CHECK(fnv1a_64("") == 0xcbf29ce484222325ull);
  CHECK(fnv1a_64("a") == 0xaf63dc4c8601ec8cull);
  CHECK(fnv1a_64("foobar") == 0x85944171f73967e8ull);
}

TEST_CASE("the normal quantile matches tabulated values and inverts erfc", "[sweep]") {
  CHECK(normal_quantile(0.5) == Approx(0.0).margin(1e-15));
  CHECK(normal_quantile(0.975) == Approx(1.959963984540054).epsilon(1e-14));
  CHECK(normal_quantile(0.001) == Approx(-3.090232306167813).epsilon(1e-14));
  CHECK(normal_quantile(1e-10) == Approx(-6.361340902404056).epsilon(1e-13));
  CHECK(normal_quantile(0.9) == Approx(1.2815515655446008).epsilon(1e-14));
  for (const double p : {1e-300, 1e-12, 0.01, 0.02425, 0.3, 0.7, 0.97575, 0.99}) {
    INFO("p = " << p);
    CHECK(normal_cdf(normal_quantile(p)) == Approx(p).epsilon(1e-13));
  }
}

TEST_CASE("counter draws are in (0, 1), uniform, and differ by index, seed and name", "[sweep]") {
  constexpr int n = 20000;
  double sum = 0.0, sum2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const double u = counter_uniform(7, static_cast<std::uint64_t>(i), "plant.R");
    REQUIRE(u > 0.0);
    REQUIRE(u < 1.0);
    sum += u;
    sum2 += u * u;
  }
  // Mean 1/2 and variance 1/12, within 4 standard errors (sd of the mean: 0.29 / sqrt(n)).
  CHECK(sum / n == Approx(0.5).margin(4 * 0.2887 / std::sqrt(n)));
  CHECK(sum2 / n - (sum / n) * (sum / n) == Approx(1.0 / 12.0).margin(0.003));
  CHECK(counter_uniform(7, 3, "plant.R") == counter_uniform(7, 3, "plant.R"));
  CHECK(counter_uniform(7, 3, "plant.R") != counter_uniform(8, 3, "plant.R"));
  CHECK(counter_uniform(7, 3, "plant.R") != counter_uniform(7, 4, "plant.R"));
  CHECK(counter_uniform(7, 3, "plant.R") != counter_uniform(7, 3, "plant.L"));
}
