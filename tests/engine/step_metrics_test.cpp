#include "cosim/engine/step_metrics.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <numbers>
#include <vector>

#include "cosim/core/error.hpp"

using namespace cosim;

namespace {

// A log on the uniform grid t_k = k h, k = 0..n, with r, y, u given as functions of t.
struct Log {
  std::vector<double> t, r, y, u;
  StepMetrics metrics() const { return compute_step_metrics(t, r, y, u); }
};

Log sample(
    double horizon_s, double h_s, const std::function<double(double)>& y_of_t,
    const std::function<double(double)>& u_of_t = [](double) { return 0.0; },
    double reference = 1.0) {
  Log log;
  const auto n = static_cast<std::size_t>(std::llround(horizon_s / h_s));
  for (std::size_t k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) * h_s;
    log.t.push_back(t);
    log.r.push_back(reference);
    log.y.push_back(y_of_t(t));
    log.u.push_back(u_of_t(t));
  }
  return log;
}

constexpr double kTau = 0.5;  // s
constexpr double kH = 1e-3;   // s, grid spacing of the sampled closed forms
// Linear interpolation of a smooth y misplaces a level crossing by at most
// (h^2 / 8) max|y''| / |y'|; for 1 - exp(-t/tau) that is h^2 / (8 tau) = 2.5e-7 s here.
// A rise time is a difference of two crossings; 1e-6 s covers both with margin.
constexpr double kCrossingTol = 1e-6;  // s

double first_order(double t) { return 1.0 - std::exp(-t / kTau); }

// Unit step response of wn^2 / (s^2 + 2 zeta wn s + wn^2), 0 < zeta < 1.
constexpr double kZeta = 0.3;
constexpr double kWn = 2.0;  // rad/s
const double kWd = kWn * std::sqrt(1.0 - kZeta * kZeta);
double second_order(double t) {
  return 1.0 - std::exp(-kZeta * kWn * t) *
                   (std::cos(kWd * t) + kZeta / std::sqrt(1.0 - kZeta * kZeta) * std::sin(kWd * t));
}
const double kPeakTime = std::numbers::pi / kWd;
const double kOvershootFraction =
    std::exp(-kZeta * std::numbers::pi / std::sqrt(1.0 - kZeta * kZeta));
// The peak is a log point: within one grid spacing of the true peak time, and below the
// true peak by at most max|y''| h^2 / 8 <= wn^2 h^2 / 8 / sqrt(1 - zeta^2) ~ 5e-7, i.e.
// 5e-5 percentage points of overshoot; 1e-4 leaves margin.
constexpr double kOvershootTolPct = 1e-4;

}  // namespace

TEST_CASE("first-order step: rise tau ln 9, settling tau ln 20 and tau ln 50, no overshoot",
          "[step_metrics]") {
  // 30 tau: y.back() differs from 1 by exp(-30) ~ 1e-13, far below the tolerances.
  const StepMetrics m = sample(30 * kTau, kH, first_order).metrics();
  CHECK(m.rise_time == Approx(kTau * std::log(9.0)).margin(kCrossingTol));
  CHECK(m.settling_time_5 == Approx(kTau * std::log(20.0)).margin(kCrossingTol));
  CHECK(m.settling_time_2 == Approx(kTau * std::log(50.0)).margin(kCrossingTol));
  CHECK(m.overshoot_pct == Approx(0.0).margin(1e-9));
  CHECK(m.peak == Approx(1.0).margin(1e-12));
}

TEST_CASE("first-order step: IAE is tau (1 - exp(-T/tau)), error r - y at the end",
          "[step_metrics]") {
  const double horizon = 2 * kTau;
  const Log log = sample(horizon, kH, first_order, [&](double t) {
    return -5.0 * std::sin(std::numbers::pi * t / horizon);  // |u| peaks at 5 mid-run
  });
  const StepMetrics m = log.metrics();
  // Trapezoid error ~ h^2 / 12 |f'(T) - f'(0)| <= h^2 / (12 tau) ~ 1.7e-7 for f = exp(-t/tau).
  CHECK(m.iae == Approx(kTau * (1.0 - std::exp(-horizon / kTau))).margin(1e-6));
  CHECK(m.steady_state_error == Approx(std::exp(-horizon / kTau)).margin(1e-14));
  CHECK(m.max_abs_u == Approx(5.0).margin(1e-12));  // t = T/2 is a grid point
}

TEST_CASE("underdamped second-order step: overshoot and peak time from zeta and wn",
          "[step_metrics]") {
  // 60 s: exp(-zeta wn 60) ~ 2e-16, so y.back() is the final value 1.
  const StepMetrics m = sample(60.0, kH, second_order).metrics();
  CHECK(m.overshoot_pct == Approx(100.0 * kOvershootFraction).margin(kOvershootTolPct));
  CHECK(m.peak == Approx(1.0 + kOvershootFraction).margin(kOvershootTolPct / 100.0));
  CHECK(m.peak_time == Approx(kPeakTime).margin(kH));
}

TEST_CASE("a negative step gives the same times and overshoot in its own direction",
          "[step_metrics]") {
  // 3 -> 1 along a first-order response.
  const StepMetrics first =
      sample(30 * kTau, kH, [](double t) { return 3.0 - 2.0 * first_order(t); }).metrics();
  CHECK(first.rise_time == Approx(kTau * std::log(9.0)).margin(kCrossingTol));
  CHECK(first.settling_time_5 == Approx(kTau * std::log(20.0)).margin(kCrossingTol));
  CHECK(first.settling_time_2 == Approx(kTau * std::log(50.0)).margin(kCrossingTol));
  CHECK(first.overshoot_pct == Approx(0.0).margin(1e-9));

  // 1 -> -1 along an underdamped response: the peak is the lowest point.
  const StepMetrics second =
      sample(60.0, kH, [](double t) { return 1.0 - 2.0 * second_order(t); }).metrics();
  CHECK(second.overshoot_pct == Approx(100.0 * kOvershootFraction).margin(kOvershootTolPct));
  CHECK(second.peak == Approx(-1.0 - 2.0 * kOvershootFraction).margin(kOvershootTolPct / 50.0));
  CHECK(second.peak_time == Approx(kPeakTime).margin(kH));
}

TEST_CASE("the peak is taken towards the set-point, also when the run diverges away from it",
          "[step_metrics]") {
  // y = t (2 - t): up to 1 at t = 1, then down to -8 at t = 4, with r = 1. The step
  // y_final - y0 points down, the set-point up: the peak limit must see the swing up.
  const StepMetrics m = sample(4.0, kH, [](double t) { return t * (2.0 - t); }).metrics();
  CHECK(m.peak == Approx(1.0).margin(1e-12));
  CHECK(m.peak_time == Approx(1.0).margin(1e-12));
}

TEST_CASE("a run that never settles: a ramp settles only as it reaches its last point",
          "[step_metrics]") {
  // y = t on [0, 10]: y_final = 10, so the bands are reached at 9.5 s and 9.8 s. The log
  // is linear, so interpolation is exact up to rounding.
  const StepMetrics m = sample(10.0, 0.01, [](double t) { return t; }).metrics();
  CHECK(m.rise_time == Approx(9.0 - 1.0).margin(1e-9));
  CHECK(m.settling_time_5 == Approx(9.5).margin(1e-9));
  CHECK(m.settling_time_2 == Approx(9.8).margin(1e-9));
  CHECK(m.overshoot_pct == 0.0);
  CHECK(m.peak == Approx(10.0));
  CHECK(m.peak_time == Approx(10.0));
}

TEST_CASE("a zero step has no rise, settling or overshoot; its peak is the largest excursion",
          "[step_metrics]") {
  const std::vector<double> t{0.0, 1.0, 2.0, 3.0}, r{0.0, 0.0, 0.0, 0.0};
  const std::vector<double> y{0.0, 2.0, -3.0, 0.0}, u{1.0, -4.0, 2.0, 0.0};
  const StepMetrics m = compute_step_metrics(t, r, y, u);
  CHECK(std::isnan(m.rise_time));
  CHECK(std::isnan(m.settling_time_5));
  CHECK(std::isnan(m.settling_time_2));
  CHECK(std::isnan(m.overshoot_pct));
  CHECK(m.peak == -3.0);
  CHECK(m.peak_time == 2.0);
  CHECK(m.iae == 0.5 * (0.0 + 2.0) + 0.5 * (2.0 + 3.0) + 0.5 * (3.0 + 0.0));
  CHECK(m.max_abs_u == 4.0);
  CHECK(m.steady_state_error == 0.0);
}

TEST_CASE("step metrics reject mismatched, too short, unordered or non-finite logs",
          "[step_metrics]") {
  const std::vector<double> two{0.0, 1.0}, three{0.0, 1.0, 2.0}, one{0.0};
  CHECK_THROWS_AS(compute_step_metrics(three, two, two, two), InputError);
  CHECK_THROWS_AS(compute_step_metrics(two, two, two, three), InputError);
  CHECK_THROWS_AS(compute_step_metrics(one, one, one, one), InputError);
  const std::vector<double> repeated{0.0, 1.0, 1.0}, decreasing{0.0, 2.0, 1.0};
  CHECK_THROWS_AS(compute_step_metrics(repeated, three, three, three), InputError);
  CHECK_THROWS_AS(compute_step_metrics(decreasing, three, three, three), InputError);
  const std::vector<double> with_nan{0.0, std::numeric_limits<double>::quiet_NaN(), 2.0};
  CHECK_THROWS_AS(compute_step_metrics(three, three, with_nan, three), InputError);
  CHECK_THROWS_AS(compute_step_metrics(with_nan, three, three, three), InputError);
}
