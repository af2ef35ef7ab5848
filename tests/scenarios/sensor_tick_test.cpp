// A named sensor with ticks of its own: scenarios/generic/two_zone_temperature.yaml with
// zone 2's heater (1 s) reading T2 through a sensor `zone2` that ticks every 0.75 s, so that
// at most of its ticks the heater reads the value the sensor took before. Every log point
// against the recursion written here on the 0.25 s grid all ticks fall on: the zones by
// Eigen's expm over 0.25 s, heater 1 every 2 steps, heater 2 every 4, the sensor every 3
// (and first, at a common instant), each PI a Tustin difference equation.
#include <catch2/catch.hpp>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>
#include <vector>

#include "cosim/analysis/multirate_poles.hpp"
#include "cosim/core/error.hpp"
#include "tests/scenarios/finished_run.hpp"
#include "tests/scenarios/trace_column.hpp"
#include "tests/scenarios/tustin_pi.hpp"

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
  Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
  M.block<2, 2>(0, 0) << -0.15, 0.05, 0.025, -0.075;
  M.block<2, 2>(0, 2) << 0.1, 0.0, 0.0, 0.05;
  const Eigen::Matrix4d E = (M * kStep_s).exp();
  const Eigen::Matrix2d Ad = E.block<2, 2>(0, 0), Bd = E.block<2, 2>(0, 2);

  TustinPi heater1(3.0, 0.45, 0.5), heater2(6.0, 0.45, 1.0);
  Eigen::Vector2d x = Eigen::Vector2d::Zero();
  double reading = 0.0;
  const std::span<const double> T1 = column(log, "rooms.T1"), T2 = column(log, "rooms.T2");
  const std::span<const double> heard = column(log, "y_meas.heater2");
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

TEST_CASE("the analysis refuses a loop that reads its sensor between the sensor's ticks",
          "[scenarios][sensors]") {
  const ScenarioRun run(load_scenario(kZones, ticking_sensor("period: 0.75")));
  CHECK(multirate_loop_poles(run.linear_loop()).refusal ==
        "the controller 'heater2' reads the sensor 'zone2' between the sensor's ticks");
  // One controller alone is lifted then too: its sampled model would read the wrong value.
  const ScenarioRun alone(load_scenario(
      COSIM_SOURCE_DIR "/scenarios/generic/pid_second_order.yaml",
      {"sensors={probe: {output: plant.y, period: 0.003}}", "controller.feedback=probe"}));
  CHECK(alone.linear_loop().lifted());
  CHECK(multirate_loop_poles(alone.linear_loop()).refusal ==
        "the controller reads the sensor 'probe' between the sensor's ticks");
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
