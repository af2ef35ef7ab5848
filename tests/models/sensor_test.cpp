#include "cosim/models/sensor.hpp"

#include <catch2/catch.hpp>
#include <cmath>

using namespace cosim;

TEST_CASE("the sensor adds its noise signal and quantizes", "[models][sensor]") {
  Sensor sensor(SensorParameters{sine_signal(0.5, 2.0), 0.0, 0, 0.25});
  // 1.0 + 0.5 sin(2 * 0.3) = 1.2823 -> nearest multiple of 0.25 is 1.25
  CHECK(sensor.measure(0.3, 1.0) == 1.25);
  CHECK(sensor.measure(0.0, 0.1) == 0.0);
}

TEST_CASE("Gaussian sensor noise is reproducible from its seed and has its std",
          "[models][sensor]") {
  Sensor a(SensorParameters{nullptr, 0.1, 42, 0.0});
  Sensor b(SensorParameters{nullptr, 0.1, 42, 0.0});
  Sensor c(SensorParameters{nullptr, 0.1, 43, 0.0});
  double sum = 0.0, sum_sq = 0.0;
  bool differs_from_other_seed = false;
  constexpr int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double ya = a.measure(0.0, 1.0);
    CHECK(ya == b.measure(0.0, 1.0));
    differs_from_other_seed |= ya != c.measure(0.0, 1.0);
    sum += ya - 1.0;
    sum_sq += (ya - 1.0) * (ya - 1.0);
  }
  CHECK(differs_from_other_seed);
  // Sample mean and std of 20000 draws: standard errors 0.1/sqrt(n) = 7e-4 and about
  // 0.1/sqrt(2n) = 5e-4; 5 standard errors as the margin.
  CHECK(std::abs(sum / n) < 3.5e-3);
  CHECK(std::sqrt(sum_sq / n) == Approx(0.1).margin(2.5e-3));
}

TEST_CASE("a task's measurement path starts from the first draw, task 0's from the seed",
          "[models][sensor]") {
  Sensor sensor(SensorParameters{nullptr, 0.1, 42, 0.0});
  sensor.measure(0.0, 1.0);  // a path does not continue the sensor's own stream
  const auto first = sensor.path_for_task(0);
  const auto second = sensor.path_for_task(1);
  Sensor fresh(SensorParameters{nullptr, 0.1, 42, 0.0});
  bool paths_differ = false;
  for (int i = 0; i < 100; ++i) {
    const double y = first->measure(0.0, 1.0);
    CHECK(y == fresh.measure(0.0, 1.0));
    paths_differ |= y != second->measure(0.0, 1.0);
  }
  CHECK(paths_differ);
}
