// The statistics of a sweep (analysis/sweep_statistics) against closed forms and values
// computed by hand or by numpy/scipy: the Wilson interval at 0 and n successes (where it
// has a closed form) and at 8 of 10, numpy.percentile's linear interpolation, Spearman's
// rho of rankings without and with ties, and the extremes and worst runs of a table of rows.
#include "cosim/analysis/sweep_statistics.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

using namespace cosim;

TEST_CASE("the Wilson interval has its closed forms at no and at every success", "[sweep]") {
  // At 0 of n the interval is [0, z^2 / (n + z^2)]; at n of n, [n / (n + z^2), 1].
  const double z2 = kZ95 * kZ95;
  for (const std::size_t n : {1u, 10u, 250u}) {
    const double nn = static_cast<double>(n);
    const Interval none = wilson_interval(0, n);
    CHECK(none.low == Approx(0.0).margin(1e-15));
    CHECK(none.high == Approx(z2 / (nn + z2)).epsilon(1e-13));
    const Interval all = wilson_interval(n, n);
    CHECK(all.low == Approx(nn / (nn + z2)).epsilon(1e-13));
    CHECK(all.high == Approx(1.0).epsilon(1e-15));
  }
}

TEST_CASE("the Wilson interval of 8 of 10 and of 50 of 100", "[sweep]") {
  // Hand computation from the score formula with z = 1.959963984540054:
  // 8/10: centre 0.716740, half-width 0.226578; 50/100: centre 0.5, half 0.096168.
  const Interval a = wilson_interval(8, 10);
  CHECK(a.low == Approx(0.4901624).epsilon(1e-6));
  CHECK(a.high == Approx(0.9433178).epsilon(1e-6));
  const Interval b = wilson_interval(50, 100);
  CHECK(b.low == Approx(0.4038315).epsilon(1e-6));
  CHECK(b.high == Approx(0.5961685).epsilon(1e-6));
}

TEST_CASE("percentiles interpolate linearly between order statistics, as numpy does", "[sweep]") {
  // numpy.percentile([15, 20, 35, 40, 50], [5, 50, 95]) = [16, 35, 48]
  const std::vector<double> v{50, 15, 40, 20, 35};
  CHECK(percentile(v, 5.0) == Approx(16.0));
  CHECK(percentile(v, 50.0) == Approx(35.0));
  CHECK(percentile(v, 95.0) == Approx(48.0));
  // numpy.percentile([1, 2, 3, 4], [5, 50, 95]) = [1.15, 2.5, 3.85]; one value is itself.
  CHECK(percentile({4, 3, 2, 1}, 5.0) == Approx(1.15));
  CHECK(percentile({4, 3, 2, 1}, 50.0) == Approx(2.5));
  CHECK(percentile({4, 3, 2, 1}, 95.0) == Approx(3.85));
  CHECK(percentile({7.0}, 95.0) == 7.0);
  CHECK(percentile(v, 0.0) == 15.0);
  CHECK(percentile(v, 100.0) == 50.0);
}

TEST_CASE("Spearman's rho of known rankings", "[sweep]") {
  // No ties: 1 - 6 sum d^2 / (n (n^2 - 1)) with d = (1, -1, 1, -1, 0): 1 - 24/120 = 0.8.
  CHECK(spearman({1, 2, 3, 4, 5}, {20, 10, 40, 30, 50}) == Approx(0.8));
  // Reversed: -1; any monotone map of a side leaves rho unchanged.
  CHECK(spearman({1, 2, 3, 4}, {9, 4, 1, 0}) == Approx(-1.0));
  CHECK(spearman({1, 2, 3, 4}, {1, 8, 27, 64}) == Approx(1.0));
  // Ties share their mean rank: scipy.stats.spearmanr([1,2,3,4], [1,2,2,3]) = 3 / sqrt(10).
  CHECK(average_ranks({1, 2, 2, 3}) == std::vector<double>{1.0, 2.5, 2.5, 4.0});
  CHECK(spearman({1, 2, 3, 4}, {1, 2, 2, 3}) == Approx(3.0 / std::sqrt(10.0)));
  // A constant side has no correlation; nor do two pairs.
  CHECK(std::isnan(spearman({1, 2, 3}, {5, 5, 5})));
  CHECK(std::isnan(spearman({1, 2}, {1, 2})));
}

TEST_CASE("a sweep's statistics read the rows by run index", "[sweep]") {
  SweepColumns columns;
  columns.keys = {"plant.components.rotor.J", "controller.discretize"};
  columns.metrics = {"peak", "iae"};
  columns.specs = {SpecCheck{"peak", true, 1.2, {}, {}, {}, {}, {}, {}, {}},
                   SpecCheck{"iae", false, 0.5, {}, {}, {}, {}, {}, {}, {}}};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // Out of order on purpose; run 3 failed (no metrics), run 1 ties run 0's peak.
  std::vector<SweepRow> rows{
      {2, {"3", "zoh"}, RunStatus::spec_failed, {1.4, 0.9}, {false, true}, ""},
      {0, {"1", "tustin"}, RunStatus::ok, {1.1, 0.6}, {true, true}, ""},
      {3, {"4", "zoh"}, RunStatus::failed, {nan, nan}, {false, false}, "boom"},
      {1, {"2", "tustin"}, RunStatus::spec_failed, {1.1, 0.4}, {true, false}, ""},
  };
  const SweepStatistics s = sweep_statistics(columns, {true, false}, rows);
  CHECK(s.runs == 4);
  CHECK(s.passed == 1);
  CHECK(s.status_counts[static_cast<std::size_t>(RunStatus::failed)] == 1);
  CHECK(s.status_counts[static_cast<std::size_t>(RunStatus::spec_failed)] == 2);
  CHECK(s.wilson.low == Approx(wilson_interval(1, 4).low));
  const MetricStatistics& peak = s.metrics[0];
  CHECK(peak.defined == 3);
  CHECK(peak.min.value == 1.1);
  CHECK(peak.min.run == 0);  // the lowest index of the tie
  CHECK(peak.max.run == 2);
  CHECK(peak.p50 == Approx(1.1));
  CHECK(peak.p95 == Approx(1.1 + 0.9 * 0.3));  // position 1.9 of {1.1, 1.1, 1.4}
  // The max spec's worst is the highest peak, the min spec's the lowest iae.
  REQUIRE(s.specs[0].worst);
  CHECK(s.specs[0].worst->run == 2);
  CHECK(s.specs[0].passed == 2);
  REQUIRE(s.specs[1].worst);
  CHECK(s.specs[1].worst->run == 1);
  CHECK(s.specs[1].worst->value == 0.4);
  // Only the numeric key has a sensitivity: J = 1, 2, 3 against peak 1.1, 1.1, 1.4 has
  // ranks (1, 2, 3) and (1.5, 1.5, 3): rho = 0.866 = sqrt(3) / 2.
  REQUIRE(s.sensitivity.size() == 2);
  CHECK(s.sensitivity[0].key == "plant.components.rotor.J");
  CHECK(s.sensitivity[0].metric == "peak");
  CHECK(s.sensitivity[0].pairs == 3);
  CHECK(s.sensitivity[0].spearman == Approx(std::sqrt(3.0) / 2.0));
}
