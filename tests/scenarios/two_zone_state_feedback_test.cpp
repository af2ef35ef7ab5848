// scenarios/generic/two_zone_state_feedback.yaml: one state feedback driving both heaters
// of the two zones. Every tick against the recursion written here on the zones' exact
// discretization by Eigen's expm over 0.5 s, q = -K T + kr r written to both holds; and the
// errors of a controller with several commands, at their file, line and key.
#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "cosim/analysis/multirate_poles.hpp"
#include "cosim/core/error.hpp"
#include "tests/scenarios/finished_run.hpp"
#include "tests/scenarios/trace_column.hpp"
#include "tests/scenarios/two_zones.hpp"

using namespace cosim;
using test::column;

namespace {

const std::string kFile = COSIM_SOURCE_DIR "/scenarios/generic/two_zone_state_feedback.yaml";
const std::string kZones = COSIM_SOURCE_DIR "/scenarios/generic/two_zone_temperature.yaml";
constexpr double T = 0.5, kSetpoint = 5.0;  // s, K

}  // namespace

TEST_CASE("one state feedback drives both heaters as the exact recursion does",
          "[scenarios][mimo]") {
  const test::FinishedRun r = test::run_to_end(kFile);
  const auto [Ad, Bd] = test::zones_over(T);
  Eigen::Matrix2d K;
  K << 3.5, 0.5, 0.5, 8.5;
  const Eigen::Vector2d kr(5.0, 10.0);

  const MemoryLog& log = r.trace;
  const std::span<const double> T1 = column(log, "rooms.T1"), T2 = column(log, "rooms.T2");
  const std::span<const double> q1 = column(log, "u.q1"), q2 = column(log, "u.q2");
  REQUIRE(log.t_s.size() == 61);
  Eigen::Vector2d x = Eigen::Vector2d::Zero();
  for (std::size_t k = 0; k < log.t_s.size(); ++k) {
    INFO("t = " << log.t_s[k] << " s");
    const Eigen::Vector2d q = -K * x + kr * kSetpoint;
    CHECK(T1[k] == Approx(x(0)).margin(1e-9));
    CHECK(T2[k] == Approx(x(1)).margin(1e-9));
    CHECK(q1[k] == Approx(q(0)).margin(1e-9));
    CHECK(q2[k] == Approx(q(1)).margin(1e-9));
    CHECK(log.u[k] == Approx(q(0)).margin(1e-9));  // u: the first command's input
    x = Ad * x + Bd * q;
  }
  // Both zones at the set-point, as kr was chosen for.
  CHECK(x(0) == Approx(kSetpoint).margin(1e-4));
  CHECK(x(1) == Approx(kSetpoint).margin(1e-4));
  for (const SpecVerdict& v : r.verdicts) {
    INFO(v.spec.metric << " = " << v.value);
    CHECK(v.pass);
  }
  // The loop over two inputs is not lifted yet: the analysis says so.
  CHECK(multirate_loop_poles(r.run->linear_loop()).refusal ==
        "the controller has several commands: not lifted yet");
}

TEST_CASE("a controller's commands' errors name the file, the line and the key",
          "[scenarios][mimo]") {
  const auto fails = [](const std::vector<std::string>& overrides) {
    return test::run_to_end(kFile, overrides);
  };
  CHECK_THROWS_WITH(fails({"controller.commands=[q1]"}),
                    Catch::Contains("two_zone_state_feedback.yaml") &&
                        Catch::Contains("controller.commands: lists the plant inputs of a "
                                        "controller with several commands, two or more"));
  CHECK_THROWS_WITH(fails({"controller.commands=[q1, q1]"}),
                    Catch::Contains("controller.commands: 'q1' is listed twice"));
  CHECK_THROWS_WITH(fails({"controller.commands=[q1, q3]"}),
                    Catch::Contains("controller.commands: 'q3' is not one of plant.inputs"));
  CHECK_THROWS_WITH(fails({"controller.command=q1"}),
                    Catch::Contains("controller.commands: give command or commands, not both"));
  CHECK_THROWS_WITH(fails({"controller.K=[[3.5, 0.5]]"}),
                    Catch::Contains("controller.K: is 1 x 2: 2 commands x 2 states expected"));
  CHECK_THROWS_WITH(fails({"controller.kr=[5.0]"}),
                    Catch::Contains("controller.kr: has 1 gains for 2 commands"));
  CHECK_THROWS_WITH(fails({"controller.poles=[0.5, 0.6]"}),
                    Catch::Contains("controller.poles: with several commands, give K by rows"));
  CHECK_THROWS_WITH(
      fails(
          {"controller={type: pid, period: 0.5, commands: [q1, q2], Kp: 1.0, discretize: tustin}"}),
      Catch::Contains("controller.commands: a 'pid' controller gives 1 command, for 2 plant "
                      "inputs"));
  // In a list: a plant input driven twice, and a reference that is one of several commands.
  CHECK_THROWS_WITH(
      test::run_to_end(kZones, {"controllers.0={name: both, type: state_feedback, period: 1.0, "
                                "commands: [q2, q1], states: [rooms.T1, rooms.T2], "
                                "K: [[0, 1], [1, 0]], kr: [0, 0]}",
                                "controllers.1.reference=setpoint", "specs=[]"}),
      Catch::Contains("controllers.1.command: the plant input 'q1' is driven by controllers.0 "
                      "('both') already"));
  CHECK_THROWS_WITH(
      test::run_to_end(kZones, {"controllers=[{name: both, type: state_feedback, period: 1.0, "
                                "commands: [q2, q1], states: [rooms.T1, rooms.T2], "
                                "K: [[0, 1], [1, 0]], kr: [0, 0]}, "
                                "{name: outer, type: pid, period: 1.0, Kp: 1.0, reference: both}, "
                                "{name: last, type: pid, period: 0.5, Kp: 1.0}]",
                                "specs=[]"}),
      Catch::Contains("controllers.1.reference: 'both' gives several commands"));
}
