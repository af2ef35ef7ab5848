// A named sensor's anti-aliasing filter: scenarios/generic/two_zone_temperature.yaml with
// zone 2's heater reading T2 through a sensor `zone2` whose first-order low-pass (cutoff
// 0.2 Hz) also filters a step noise signal n(t). Every log point against the lifted model
// written here: the zones and the filter, df/dt = wc (T2 + n - f) with wc = 2 pi 0.2 rad/s,
// by Eigen's expm over each 0.5 s tick, heater 2's PI acting on f; and the lifted poles
// against that recursion's monodromy, so the analysis sees the filter too.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>
#include <vector>

#include "cosim/analysis/multirate_poles.hpp"
#include "cosim/core/error.hpp"
#include "tests/scenarios/finished_run.hpp"
#include "tests/scenarios/trace_column.hpp"
#include "tests/scenarios/tustin_pi.hpp"
#include "tests/scenarios/two_zones.hpp"

using namespace cosim;
using test::column;
using test::TustinPi;

namespace {

const std::string kZones = COSIM_SOURCE_DIR "/scenarios/generic/two_zone_temperature.yaml";
constexpr double h = 0.5;                            // s, heater 1's period; heater 2's is 2 h
constexpr double kCutoff_hz = 0.2;                   // the filter's
constexpr double kNoise = 0.4, kNoiseFrom_s = 30.0;  // K: the noise signal's step
const std::vector<std::string> kFiltered{
    "sensors={zone2: {output: rooms.T2, anti_aliasing: {cutoff_hz: 0.2}, "
    "noise: {signal: {type: step, value: 0.4, time: 30.0}}}}",
    "controllers.0.feedback=zone2"};

// The zones and the filter over one tick h under held heat flows and noise: expm of
// [[A, B], [0, 0]] h on the state [T1, T2, f] and the inputs [q1, q2, n].
struct FilteredStep {
  Eigen::Matrix3d Ad, Bd;
};
FilteredStep filtered_step() {
  const double wc = 2.0 * std::numbers::pi * kCutoff_hz;
  Eigen::Matrix<double, 6, 6> M = Eigen::Matrix<double, 6, 6>::Zero();
  M.block<3, 3>(0, 0) << -0.15, 0.05, 0.0, 0.025, -0.075, 0.0, 0.0, wc, -wc;
  M.block<3, 3>(0, 3) << 0.1, 0.0, 0.0, 0.0, 0.05, 0.0, 0.0, 0.0, wc;
  const Eigen::Matrix<double, 6, 6> E = (M * h).exp();
  return {E.block<3, 3>(0, 0), E.block<3, 3>(0, 3)};
}

}  // namespace

TEST_CASE("a controller reads its named sensor through the sensor's anti-aliasing filter",
          "[scenarios][sensors]") {
  const test::FinishedRun r = test::run_to_end(kZones, kFiltered);
  const MemoryLog& log = r.trace;
  const auto [Ad, Bd] = filtered_step();

  TustinPi heater1(3.0, 0.45, h), heater2(6.0, 0.45, 2.0 * h);
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  const std::span<const double> T1 = column(log, "rooms.T1"), f = column(log, "zone2_filter.x1");
  const std::span<const double> reading = column(log, "y_meas.heater2");
  const std::span<const double> q1 = column(log, "u.heater1"), q2 = column(log, "u.heater2");
  REQUIRE(log.t_s.size() == 241);  // a row at every heater 1 tick
  for (std::size_t n = 0; n < log.t_s.size(); ++n) {
    const double t = static_cast<double>(n) * h;
    INFO("t = " << t << " s");
    if (n % 2 == 0) heater2.update((t >= 60.0 ? 3.0 : 0.0) - x(2));
    heater1.update(5.0 - x(0));
    CHECK(T1[n] == Approx(x(0)).margin(1e-9));
    CHECK(f[n] == Approx(x(2)).margin(1e-9));
    if (n % 2 == 0) CHECK(reading[n] == Approx(x(2)).margin(1e-9));
    CHECK(q1[n] == Approx(heater1.u).margin(1e-9));
    CHECK(q2[n] == Approx(heater2.u).margin(1e-9));
    // The noise is constant over each tick: it steps at a tick, 30 s.
    x = Ad * x + Bd * Eigen::Vector3d(heater1.u, heater2.u, t >= kNoiseFrom_s ? kNoise : 0.0);
  }
  // Zone 2 settles where the filtered reading is its set-point: the noise's offset below it.
  CHECK(x(1) == Approx(3.0 - kNoise).margin(1e-3));
}

TEST_CASE("the lifted poles of a loop through a filtered sensor include the filter",
          "[scenarios][sensors]") {
  // The autonomous loop over one common period: [T1, T2, f, heater1's u and e, heater2's].
  const auto [Ad, Bd] = filtered_step();
  const auto period = [&](const Eigen::VectorXd& s) {
    Eigen::Vector3d x = s.head<3>();
    TustinPi heater1(3.0, 0.45, h), heater2(6.0, 0.45, 2.0 * h);
    heater1.u = s(3), heater1.e = s(4), heater2.u = s(5), heater2.e = s(6);
    for (int n = 0; n < 2; ++n) {
      if (n == 0) heater2.update(-x(2));
      heater1.update(-x(0));
      x = Ad * x + Bd * Eigen::Vector3d(heater1.u, heater2.u, 0.0);
    }
    Eigen::VectorXd next(7);
    next << x, heater1.u, heater1.e, heater2.u, heater2.e;
    return next;
  };
  Eigen::MatrixXd monodromy(7, 7);
  for (Eigen::Index i = 0; i < 7; ++i) monodromy.col(i) = period(Eigen::VectorXd::Unit(7, i));
  const ScenarioRun run(load_scenario(kZones, kFiltered));
  const MultirateLoopPoles lifted = multirate_loop_poles(run.linear_loop());
  REQUIRE(lifted.refusal.empty());
  test::check_poles_of_monodromy(lifted.poles->poles, monodromy);
}

TEST_CASE("a named sensor's filter errors name the file, the line and the key",
          "[scenarios][sensors]") {
  const auto fails = [](const std::string& sensor) {
    return test::run_to_end(kZones,
                            {"sensors={zone2: " + sensor + "}", "controllers.0.feedback=zone2"});
  };
  CHECK_THROWS_WITH(fails("{output: rooms.T2, anti_aliasing: {cutoff_hz: -1}}"),
                    Catch::Contains("two_zone_temperature.yaml") &&
                        Catch::Contains("sensors.zone2.anti_aliasing.cutoff_hz"));
  CHECK_THROWS_WITH(fails("{output: rooms.T2, anti_aliasing: {cutoff: 1}}"),
                    Catch::Contains("sensors.zone2.anti_aliasing") && Catch::Contains("cutoff"));
  CHECK_THROWS_WITH(fails("{output: rooms.T3, anti_aliasing: {cutoff_hz: 1}}"),
                    Catch::Contains("sensors.zone2.output: 'rooms.T3' is not a plant output"));
}
