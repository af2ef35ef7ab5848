// scenarios/generic/two_zone_temperature.yaml: two controllers driving two plant inputs,
// each on its own set-point, at two rates. Every log point (each 0.5 s tick) against the
// lifted discrete model written here: the two zones by Eigen's expm of [[A, B], [0, 0]]
// over 0.5 s, the two Tustin PI laws as difference equations, heater 2 every other tick
// (it runs first at a common tick: it is listed first). And the wiring errors of several
// plant inputs and set-points.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>
#include <vector>

#include "cosim/analysis/multirate_poles.hpp"
#include "cosim/analysis/stability.hpp"
#include "cosim/core/error.hpp"
#include "tests/scenarios/finished_run.hpp"
#include "tests/scenarios/trace_column.hpp"
#include "tests/scenarios/tustin_pi.hpp"

using namespace cosim;
using test::column;
using test::TustinPi;

namespace {

const std::string kZones = COSIM_SOURCE_DIR "/scenarios/generic/two_zone_temperature.yaml";
constexpr double h = 0.5;          // s, heater 1's period; heater 2's is 2 h
constexpr double kStep2_s = 60.0;  // zone 2's set-point steps from 0 to 3 K here

}  // namespace

TEST_CASE("two heaters on two set-points follow the lifted discrete model of both loops",
          "[scenarios][mimo]") {
  const test::FinishedRun r = test::run_to_end(kZones);
  const MemoryLog& log = r.trace;
  Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
  M.block<2, 2>(0, 0) << -0.15, 0.05, 0.025, -0.075;
  M.block<2, 2>(0, 2) << 0.1, 0.0, 0.0, 0.05;
  const Eigen::Matrix4d E = (M * h).exp();
  const Eigen::Matrix2d Ad = E.block<2, 2>(0, 0), Bd = E.block<2, 2>(0, 2);

  TustinPi heater1(3.0, 0.45, h), heater2(6.0, 0.45, 2.0 * h);
  Eigen::Vector2d x = Eigen::Vector2d::Zero(), q = Eigen::Vector2d::Zero();
  const std::span<const double> T1 = column(log, "rooms.T1"), T2 = column(log, "rooms.T2");
  const std::span<const double> q1 = column(log, "u.heater1"), q2 = column(log, "u.heater2");
  const std::span<const double> r2 = column(log, "r.zone2");
  REQUIRE(log.t_s.size() == 241);  // a row at every heater 1 tick
  for (std::size_t n = 0; n < log.t_s.size(); ++n) {
    const double t = static_cast<double>(n) * h;
    INFO("t = " << t << " s");
    const double zone2_setpoint = t >= kStep2_s ? 3.0 : 0.0;
    if (n % 2 == 0) q(1) = heater2.update(zone2_setpoint - x(1));
    q(0) = heater1.update(5.0 - x(0));
    CHECK(log.t_s[n] == Approx(t).margin(1e-12));
    CHECK(T1[n] == Approx(x(0)).margin(1e-9));
    CHECK(T2[n] == Approx(x(1)).margin(1e-9));
    CHECK(q1[n] == Approx(q(0)).margin(1e-9));
    CHECK(q2[n] == Approx(q(1)).margin(1e-9));
    CHECK(r2[n] == zone2_setpoint);
    CHECK(log.r[n] == 5.0);
    x = Ad * x + Bd * q;
  }
  // Both zones settle on their set-points.
  CHECK(x(0) == Approx(5.0).margin(1e-3));
  CHECK(x(1) == Approx(3.0).margin(1e-3));
}

TEST_CASE("several plant inputs' loops are not lifted, and say so", "[scenarios][mimo]") {
  const ScenarioRun run(load_scenario(kZones));
  CHECK(multirate_loop_poles(run.linear_loop()).refusal ==
        "the controller 'heater2' drives a plant input of its own: loops over several plant "
        "inputs are not lifted yet");
  const test::FinishedRun r = test::run_to_end(kZones);
  CHECK_THAT(run_stability(*r.run).verdict(), Catch::Contains("no linear model: the controller "
                                                              "'heater2' drives a plant input"));
}

TEST_CASE("several plant inputs' and set-points' wiring errors name the file, line and key",
          "[scenarios][mimo]") {
  const auto fails = [](const std::vector<std::string>& overrides) {
    return test::run_to_end(kZones, overrides);
  };
  CHECK_THROWS_WITH(fails({"controllers.0.command=q1"}),
                    Catch::Contains("two_zone_temperature.yaml") &&
                        Catch::Contains("controllers.1.command: the plant input 'q1' is driven by "
                                        "controllers.0 ('heater2') already"));
  CHECK_THROWS_WITH(fails({"controllers.0.reference=zone3"}),
                    Catch::Contains("controllers.0.reference: 'zone3' is not a set-point") &&
                        Catch::Contains("known: setpoint, zone2)"));
  CHECK_THROWS_WITH(fails({"controllers.0.name=zone2"}),
                    Catch::Contains("controllers.0.name: 'zone2' names a set-point"));
  CHECK_THROWS_WITH(fails({"setpoints={setpoint: 1.0}"}),
                    Catch::Contains("setpoints.setpoint") &&
                        Catch::Contains("'setpoint' names the scenario's set-point"));
  CHECK_THROWS_WITH(fails({"setpoints={}"}),
                    Catch::Contains("setpoints: expected a mapping of named set-points"));
  CHECK_THROWS_WITH(
      fails({"controllers=[{name: heater1, type: pid, period: 0.5, Kp: 3.0, reference: zone2}]"}),
      Catch::Contains("setpoints: named set-points are the references of several controllers"));
  const Scenario unread = load_scenario(kZones, {"controllers.0.reference=setpoint"});
  REQUIRE(unread.warnings.size() == 1);
  CHECK_THAT(unread.warnings[0],
             Catch::Contains("setpoints.zone2: no controller's reference names it"));
}
