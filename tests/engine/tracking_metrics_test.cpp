#include "cosim/engine/tracking_metrics.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <vector>

using namespace cosim;

TEST_CASE("phase lag and amplitude ratio of a known sinusoidal response", "[tracking]") {
  // r = sin(w t); y = 0.8 sin(w t - 30 deg) + 0.2 + a decaying transient that has died
  // out in the second half (e^-3t at t = 5 s is 3e-7).
  const double w = 2.0;
  std::vector<double> t, r, y;
  for (int i = 0; i <= 10000; ++i) {
    const double ti = i * 1e-3;
    t.push_back(ti);
    r.push_back(std::sin(w * ti));
    y.push_back(0.8 * std::sin(w * ti - std::numbers::pi / 6) + 0.2 + std::exp(-3 * ti));
  }
  const TrackingMetrics m = compute_tracking_metrics(t, r, y, w);
  // The fit is exact for exact sinusoids; 1e-5 covers the transient's remnant.
  CHECK(m.phase_lag_deg == Approx(30.0).margin(1e-5));
  CHECK(m.amplitude_ratio == Approx(0.8).margin(1e-6));
}

TEST_CASE("a lead shows as a negative lag; no sinusoid gives NaN", "[tracking]") {
  std::vector<double> t, r, y;
  for (int i = 0; i <= 4000; ++i) {
    const double ti = i * 1e-3;
    t.push_back(ti);
    r.push_back(std::sin(5 * ti));
    y.push_back(std::sin(5 * ti + 0.5));
  }
  CHECK(compute_tracking_metrics(t, r, y, 5.0).phase_lag_deg ==
        Approx(-0.5 * 180 / std::numbers::pi).margin(1e-6));
  CHECK(std::isnan(compute_tracking_metrics(t, r, y, std::nullopt).phase_lag_deg));
}
