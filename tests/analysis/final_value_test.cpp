// The final value the step metrics measure against (analysis/final_value): the linear
// loop's steady state, checked against closed forms, and the last logged y where the loop
// is not linear or does not settle. With the steady state, a settling time no longer
// depends on how long the run lasts.
#include "cosim/analysis/final_value.hpp"

#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "cosim/analysis/run_metrics.hpp"
#include "cosim/assembly/scenario.hpp"
#include "cosim/assembly/scenario_run.hpp"
#include "cosim/engine/step_metrics.hpp"
#include "tests/temp_dir.hpp"

using namespace cosim;
using cosim::test::TempDir;

namespace {

const std::string kScenarios = COSIM_SOURCE_DIR "/scenarios/";

RunEvaluation evaluated(const std::filesystem::path& file,
                        const std::vector<std::string>& overrides = {}) {
  ScenarioRun run(load_scenario(file, overrides));
  run.run();
  return evaluate_run(run);
}

// DC motor and rotor in open loop from the armature voltage, with a load torque: at rest
// k i = b w + tau and R i = v - k w, so w = (k v / R - tau) / (b + k^2 / R). The rotor angle
// integrates w without bearing on it.
const std::string kMotorOpenLoop = R"(name: motor_open_loop
duration: 0.2
log_period: 1.0e-4
plant:
  components:
    motor: {type: dc_motor, R: 10.0, L: 8.0e-3, k: 0.05}
    rotor: {type: rotor, J: 3.5e-7, b: 1.0e-4}
  connections:
    - motor.torque -> rotor.torque
    - rotor.w -> motor.w
  inputs:
    v: motor.v
    tau_load: rotor.tau_load
  output: rotor.w
setpoint: {type: step, value: 10.0}
disturbances:
  inputs:
    tau_load: {type: step, value: 1.0e-3, time: 0.01}
)";

}  // namespace

TEST_CASE("with integral action the steady state is the set-point, whatever the run's length",
          "[final_value]") {
  // pid_second_order.yaml settles into 2 % by about 0.55 s; cut at 0.7 s its last logged y
  // is still 0.3 % off 1, and the metrics measured against it move.
  const std::string file = kScenarios + "generic/pid_second_order.yaml";
  const RunEvaluation long_run = evaluated(file);
  const RunEvaluation short_run = evaluated(file, {"duration=0.7"});
  REQUIRE(long_run.final_value.exact);
  REQUIRE(short_run.final_value.exact);
  CHECK(long_run.final_value.value == Approx(1.0).epsilon(1e-12));
  CHECK(short_run.final_value.value == Approx(1.0).epsilon(1e-12));
  const StepMetrics& a = long_run.metrics.step;
  const StepMetrics& b = short_run.metrics.step;
  CHECK(b.settling_time_2 == Approx(a.settling_time_2).epsilon(1e-12));
  CHECK(b.settling_time_5 == Approx(a.settling_time_5).epsilon(1e-12));
  CHECK(b.rise_time == Approx(a.rise_time).epsilon(1e-12));

  ScenarioRun cut(load_scenario(file, {"duration=0.7"}));
  MemoryLog log;
  cut.run({&log});
  const StepMetrics against_last = compute_step_metrics(log.t_s, log.r, log.y, log.u);
  CHECK(against_last.settling_time_2 != Approx(a.settling_time_2).epsilon(1e-3));
}

TEST_CASE("limits that act only in the transient leave the steady state to the linear loop",
          "[final_value]") {
  // pid_limited.yaml's command sits at the +-100 V limits in its transient (max |u| = 100);
  // after it the run is its linear loop, whose integral action ends at the set-point.
  const std::string file = kScenarios + "antenna/pid_limited.yaml";
  const RunEvaluation long_run = evaluated(file, {"duration=20.0"});
  const RunEvaluation short_run = evaluated(file, {"duration=6.0"});
  REQUIRE(long_run.final_value.exact);
  REQUIRE(short_run.final_value.exact);
  CHECK(long_run.final_value.value == Approx(1.0).epsilon(1e-12));
  CHECK(short_run.metrics.step.settling_time_5 ==
        Approx(long_run.metrics.step.settling_time_5).epsilon(1e-12));
  CHECK(short_run.metrics.step.max_abs_u == Approx(100.0).epsilon(1e-12));
}

TEST_CASE("without integral action the steady state is Kp G(0) / (1 + Kp G(0))", "[final_value]") {
  // G(0) = 1: with Kp = 3 alone, y ends at 3 / 4 of the step. The loop rings (|z| = 0.988
  // per 0.01 s tick): after 20 s the run's end is there too.
  const RunEvaluation e =
      evaluated(kScenarios + "generic/pid_second_order.yaml",
                {"controller.Kp=3.0", "controller.Ki=0.0", "controller.Kd=0.0", "duration=20"});
  REQUIRE(e.final_value.exact);
  CHECK(e.final_value.value == Approx(0.75).epsilon(1e-12));
  CHECK(e.metrics.step.steady_state_error == Approx(0.25).epsilon(1e-6));
}

TEST_CASE("a state feedback's steady state holds K x = kr r", "[final_value]") {
  // u = -K x + kr r on the antenna: at rest only the angle is not 0, so theta = kr r / K_theta,
  // which the design's kr makes the set-point.
  const RunEvaluation e = evaluated(kScenarios + "antenna/state_feedback.yaml");
  REQUIRE(e.final_value.exact);
  CHECK(e.final_value.value == Approx(1.0).epsilon(1e-9));
}

TEST_CASE("in open loop the steady state takes the disturbances' end values", "[final_value]") {
  const TempDir dir;
  const RunEvaluation e = evaluated(dir.write("open.yaml", kMotorOpenLoop));
  REQUIRE(e.final_value.exact);
  const double k = 0.05, R = 10.0, b = 1.0e-4, v = 10.0, tau = 1.0e-3;
  CHECK(e.final_value.value == Approx((k * v / R - tau) / (b + k * k / R)).epsilon(1e-10));
}

TEST_CASE("a discrete loop's steady state is T(1) r", "[final_value]") {
  const RunEvaluation e = evaluated(kScenarios + "discrete/deadbeat_second_order.yaml");
  REQUIRE(e.final_value.exact);
  CHECK(e.final_value.value == Approx(1.0).epsilon(1e-12));
}

TEST_CASE("where the loop is not linear or does not settle, the last logged y, with the reason",
          "[final_value]") {
  struct Case {
    std::string file;
    std::vector<std::string> overrides;
    std::string reason;
  };
  for (const Case& c : std::vector<Case>{
           // 20 rad is beyond what +-100 V reach in 6 s: the limits act to the end.
           {"antenna/pid_limited.yaml",
            {"setpoint.value=20.0", "duration=6.0"},
            "not linear over the last quarter of the run (converter 'converter': voltage "
            "limits ignored; the controller's output limits)"},
           {"antenna/open_loop_step.yaml", {}, "does not settle in open loop"},
           {"dc_motor/load_disturbance.yaml", {}, "the input 'tau_load' does not end constant"},
           // G(0) = 1 needs u = 1 at rest.
           {"generic/pid_second_order.yaml",
            {"controller.u_max=0.5"},
            "steady state is outside the controller's limits"},
       }) {
    CAPTURE(c.file);
    ScenarioRun run(load_scenario(kScenarios + c.file, c.overrides));
    MemoryLog trace;
    run.run({&trace});
    const RunEvaluation e = evaluate_run(run);
    CHECK_FALSE(e.final_value.exact);
    CHECK_THAT(e.final_value.reason, Catch::Contains(c.reason));
    CHECK(e.final_value.value == trace.y.back());
  }
}
