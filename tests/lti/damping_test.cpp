// Natural frequency and damping against the second-order factor
// s^2 + 2 zeta wn s + wn^2 worked by hand: wn = 5, zeta = 0.6 gives s = -3 +- 4j.
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>

#include "cosim/core/error.hpp"
#include "cosim/lti/damping.hpp"

using namespace cosim;

TEST_CASE("pole damping of an s-plane pair, a real pole, an unstable pole, the origin",
          "[lti][damping]") {
  const std::vector<PoleDamping> d =
      pole_damping({{-3.0, 4.0}, {-3.0, -4.0}, {-2.0, 0.0}, {0.5, 0.0}, {0.0, 0.0}});
  REQUIRE(d.size() == 5);
  for (int i = 0; i < 2; ++i) {
    CHECK(d[i].natural_frequency_rad_s == Approx(5.0).epsilon(1e-15));
    CHECK(d[i].damping == Approx(0.6).epsilon(1e-15));
  }
  CHECK(d[1].pole == std::complex<double>(-3.0, -4.0));
  CHECK(d[2].natural_frequency_rad_s == 2.0);
  CHECK(d[2].damping == 1.0);
  CHECK(d[3].damping == -1.0);  // unstable: negative damping
  CHECK(d[4].natural_frequency_rad_s == 0.0);
  CHECK(d[4].damping == -1.0);  // MATLAB damp's convention at s = 0
}

TEST_CASE("pole damping of z-plane poles maps them by s = ln(z) / T", "[lti][damping]") {
  const double T = 0.1;
  const std::complex<double> z = std::exp(std::complex<double>(-3.0, 4.0) * T);
  const std::vector<PoleDamping> d = pole_damping({z, std::conj(z)}, T);
  for (const PoleDamping& p : d) {
    CHECK(p.natural_frequency_rad_s == Approx(5.0).epsilon(1e-12));
    CHECK(p.damping == Approx(0.6).epsilon(1e-12));
  }
  CHECK(d[0].pole == z);
  CHECK_THROWS_AS(pole_damping({0.0}, T), InputError);
  CHECK_THROWS_AS(pole_damping({-1.0}, -1.0), InputError);
}
