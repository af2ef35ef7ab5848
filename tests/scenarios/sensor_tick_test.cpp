// A named sensor with ticks of its own: scenarios/generic/two_zone_temperature.yaml with
// zone 2's heater (1 s) reading T2 through a sensor `zone2` that ticks every 0.75 s, so that
// at most of its ticks the heater reads the value the sensor took before. Every log point
// against the recursion written here on the 0.25 s grid all ticks fall on: the zones by
// Eigen's expm over 0.25 s, heater 1 every 2 steps, heater 2 every 4, the sensor every 3
// (and first, at a common instant), each PI a Tustin difference equation, the sensor's own
// column its reading from its last tick; and the lifted
// poles, over the 3 s all three periods repeat in, against that recursion's monodromy.
#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "cosim/analysis/cascade_loop_gains.hpp"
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
constexpr double kStep_s = 0.25;  // the grid: heater 1 every 2 steps, heater 2 every 4
std::vector<std::string> ticking_sensor(const std::string& timing) {
  return {"sensors={zone2: {output: rooms.T2, " + timing + "}}", "controllers.0.feedback=zone2"};
}

}  // namespace

TEST_CASE("a controller reads the value its sensor took at the sensor's last tick",
          "[scenarios][sensors]") {
  const test::FinishedRun r = test::run_to_end(kZones, ticking_sensor("period: 0.75"));
  const MemoryLog& log = r.trace;
  const auto [Ad, Bd] = test::zones_over(kStep_s);

  TustinPi heater1(3.0, 0.45, 0.5), heater2(6.0, 0.45, 1.0);
  Eigen::Vector2d x = Eigen::Vector2d::Zero();
  double reading = 0.0;
  const std::span<const double> T1 = column(log, "rooms.T1"), T2 = column(log, "rooms.T2");
  const std::span<const double> heard = column(log, "y_meas.heater2");
  const std::span<const double> sensed = column(log, "sensor.zone2");
  const std::span<const double> q1 = column(log, "u.heater1"), q2 = column(log, "u.heater2");
  REQUIRE(log.t_s.size() == 241);  // a row at every heater 1 tick
  std::size_t row = 0;
  for (int k = 0; k <= 480; ++k) {
    const double t = k * kStep_s;
    if (k % 3 == 0) reading = x(1);
    if (k % 4 == 0) heater2.update((t >= 60.0 ? 3.0 : 0.0) - reading);
    if (k % 2 == 0) {
      heater1.update(5.0 - x(0));
      INFO("t = " << t << " s");
      CHECK(log.t_s[row] == Approx(t).margin(1e-12));
      CHECK(T1[row] == Approx(x(0)).margin(1e-9));
      CHECK(T2[row] == Approx(x(1)).margin(1e-9));
      CHECK(q1[row] == Approx(heater1.u).margin(1e-9));
      CHECK(q2[row] == Approx(heater2.u).margin(1e-9));
      if (k % 4 == 0) CHECK(heard[row] == Approx(reading).margin(1e-9));
      CHECK(sensed[row] == Approx(reading).margin(1e-9));  // the sensor's own column
      ++row;
    }
    x = Ad * x + Bd * Eigen::Vector2d(heater1.u, heater2.u);
  }
  CHECK(row == log.t_s.size());
}

TEST_CASE("a sensor ticking at its readers' ticks changes nothing they read",
          "[scenarios][sensors]") {
  // Every 0.5 s from 0: each of heater 2's ticks is one of the sensor's.
  const test::FinishedRun ticking = test::run_to_end(kZones, ticking_sensor("period: 0.5"));
  const test::FinishedRun sampled = test::run_to_end(kZones, {"controllers.0.feedback=rooms.T2"});
  REQUIRE(ticking.trace.t_s.size() == sampled.trace.t_s.size());
  const std::span<const double> a = column(ticking.trace, "u.heater2");
  const std::span<const double> b = column(sampled.trace, "u.heater2");
  for (std::size_t n = 0; n < a.size(); ++n) CHECK(a[n] == b[n]);
  const ScenarioRun on_ticks(load_scenario(kZones, ticking_sensor("period: 0.5")));
  CHECK(multirate_loop_poles(on_ticks.linear_loop()).refusal.empty());
}

TEST_CASE("the loop lifted over 3 s with the sensor's ticks has the recursion's poles",
          "[scenarios][sensors]") {
  // The autonomous loop (set-points 0) over 12 steps of the grid, the common period of
  // 1 s, 0.5 s and 0.75 s: [T1, T2, the held reading, heater1's u and e, heater2's].
  const auto [Ad, Bd] = test::zones_over(kStep_s);
  const auto period = [&](const Eigen::VectorXd& s) {
    Eigen::Vector2d x = s.head<2>();
    double reading = s(2);
    TustinPi heater1(3.0, 0.45, 0.5), heater2(6.0, 0.45, 1.0);
    heater1.u = s(3), heater1.e = s(4), heater2.u = s(5), heater2.e = s(6);
    for (int k = 0; k < 12; ++k) {
      if (k % 3 == 0) reading = x(1);
      if (k % 4 == 0) heater2.update(-reading);
      if (k % 2 == 0) heater1.update(-x(0));
      x = Ad * x + Bd * Eigen::Vector2d(heater1.u, heater2.u);
    }
    Eigen::VectorXd next(7);
    next << x, reading, heater1.u, heater1.e, heater2.u, heater2.e;
    return next;
  };
  Eigen::MatrixXd monodromy(7, 7);
  for (Eigen::Index i = 0; i < 7; ++i) monodromy.col(i) = period(Eigen::VectorXd::Unit(7, i));
  const ScenarioRun run(load_scenario(kZones, ticking_sensor("period: 0.75")));
  const MultirateLoopPoles lifted = multirate_loop_poles(run.linear_loop());
  REQUIRE(lifted.refusal.empty());
  CHECK(lifted.poles->period_s == 3.0);
  test::check_poles_of_monodromy(lifted.poles->poles, monodromy);
  // Heater 2's loop gain would change from tick to tick with the reading's age; over the 3 s
  // the reading repeats over, it is broken at each of its 3 ticks instead.
  const std::vector<CascadeLoopGain> loops = cascade_loop_gains(run.linear_loop());
  REQUIRE(loops.size() == 2);
  CHECK_FALSE(loops[0].gain.has_value());
  CHECK(loops[0].refusal ==
        "the sensor 'zone2' (every 0.75 s) that the controller 'heater2' reads does not tick in "
        "step with the controller 'heater2' (1 s): the loop would not repeat over each of its "
        "periods; its return difference over 3 s, broken at each of its ticks, follows");
  const std::vector<ReturnDifference> d = return_differences(run.linear_loop());
  REQUIRE(d.size() == 2);  // heater1 too: heater2 ticks beside it every other period
  CHECK(d[0].name == "heater2");
  CHECK(d[0].ticks == 3);
  CHECK(d[0].period_s == 3.0);
  CHECK(d[0].least_singular_value.has_value());
}

TEST_CASE("one controller reading its sensor between the sensor's ticks is analysed lifted",
          "[scenarios][sensors]") {
  const ScenarioRun alone(load_scenario(
      COSIM_SOURCE_DIR "/scenarios/generic/pid_second_order.yaml",
      {"sensors={probe: {output: plant.y, period: 0.003}}", "controller.feedback=probe"}));
  CHECK(alone.linear_loop().lifted());
  const MultirateLoopPoles lifted = multirate_loop_poles(alone.linear_loop());
  REQUIRE(lifted.refusal.empty());
  CHECK(lifted.poles->period_s == Approx(0.03).margin(1e-15));
  const std::vector<CascadeLoopGain> loops = cascade_loop_gains(alone.linear_loop());
  REQUIRE(loops.size() == 1);
  CHECK_FALSE(loops[0].gain.has_value());
}

TEST_CASE("a sensor's ticks' errors name the file, the line and the key", "[scenarios][sensors]") {
  const auto fails = [](const std::string& timing) {
    return test::run_to_end(kZones, ticking_sensor(timing));
  };
  CHECK_THROWS_WITH(fails("period: 0"), Catch::Contains("two_zone_temperature.yaml") &&
                                            Catch::Contains("sensors.zone2.period"));
  CHECK_THROWS_WITH(fails("period: 0.5, offset: 0.5"),
                    Catch::Contains("sensors.zone2.offset: must be below the period"));
  CHECK_THROWS_WITH(
      fails("offset: 0.1"),
      Catch::Contains("sensors.zone2.offset: a sensor with an offset needs a period"));
  CHECK_THROWS_WITH(fails("period: 0.5, offset: 0.2"),
                    Catch::Contains("sensors.zone2.offset: 0.2 s is after the first tick of the "
                                    "controller 'heater2' that reads it (0 s)"));
}
