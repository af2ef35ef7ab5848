// A PID scenario end to end: the antenna plant (as scenarios/antenna/state_feedback.yaml)
// under a limited PID reaches its set-point; the pid_limited scenario meets its specs and
// loses them without the PID's limits (the integral winds up); bad PID keys are reported
// with file, line and key.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "app/summary.hpp"
#include "cosim/analysis/loop_poles.hpp"
#include "cosim/assembly/scenario.hpp"
#include "cosim/assembly/scenario_run.hpp"
#include "cosim/core/error.hpp"
#include "tests/app/scenario_text.hpp"
#include "tests/temp_dir.hpp"

using namespace cosim;
using namespace cosim::test;

namespace {

// Every line is unique, so the bad-key tests can name a line by its text.
const std::string kAntennaPid = R"(name: antenna_pid
duration: 5.0
log_period: 0.01
plant:
  components:
    converter: {type: converter, tau: 0.1}
    motor: {type: dc_motor, R: 0.30, L: 0.0, k: 1.20}
    rotor: {type: rotor, J: 20.0, b: 240.0}
  connections:
    - converter.u -> motor.v
    - motor.torque -> rotor.torque
    - rotor.w -> motor.w
  inputs:
    v: converter.v
    tau_load: rotor.tau_load
  output: rotor.theta
controller:
  type: pid
  period: 0.05
  Kp: 200.0
  Kd: 20.0
  Tf: 0.01
  u_min: -100.0
  u_max: 100.0
  discretize: {method: backward_euler}
setpoint: {type: step, value: 1.0}
)";

RunMetrics run(ScenarioRun& r) {
  MemoryLog log;
  r.run({&log});
  return compute_run_metrics(r.scenario(), log.t_s, log.r, log.y, log.u);
}

std::string rejection(const std::filesystem::path& file) {
  try {
    const ScenarioRun r(load_scenario(file));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("a limited PID on the antenna reaches the set-point", "[pid_scenario]") {
  const TempDir dir;
  ScenarioRun r(load_scenario(dir.write("pid.yaml", kAntennaPid)));
  const RunMetrics m = run(r);
  const nlohmann::json& c = r.controller_description();
  CHECK(c.at("type") == "pid");
  CHECK(c.at("method") == "backward_euler");
  // The plant's integrator gives a zero step error for any stabilizing PD. The linear
  // loop's slowest pole (about 0.78) shrinks an error by 0.78^20, about 7e-3, per second,
  // so after the ~1 s transient the remaining 4 s leave less than 1e-8 of |e| <= 1.
  REQUIRE(loop_poles(r));
  REQUIRE(loop_poles(r)->stable());
  CHECK(loop_poles(r)->largest_magnitude() < 0.8);
  CHECK(std::abs(m.step.steady_state_error) < 1e-6);
  // The 200 V/rad proportional kick of the 1 rad step meets the 100 V limit.
  CHECK(m.step.max_abs_u == Approx(100.0).margin(1e-12));
}

TEST_CASE("pid_limited meets its specs; without the PID's limits the integral winds up",
          "[pid_scenario]") {
  const std::string file = std::string(COSIM_SOURCE_DIR) + "/scenarios/antenna/pid_limited.yaml";
  ScenarioRun limited(load_scenario(file));
  const RunMetrics with_limits = run(limited);
  for (const SpecVerdict& v : check_specs(limited.scenario().specs, with_limits)) {
    INFO(v.spec.metric << " = " << v.value);
    CHECK(v.pass);
  }
  // The amplifier still saturates at 100 V, but the PID no longer knows it.
  ScenarioRun unlimited(load_scenario(file, {"controller.u_min=-1e9", "controller.u_max=1e9"}));
  const RunMetrics without_limits = run(unlimited);
  CHECK(without_limits.step.overshoot_pct > 2.0 * with_limits.step.overshoot_pct);
  CHECK(without_limits.step.settling_time_5 > with_limits.step.settling_time_5 + 1.0);
}

TEST_CASE("an unknown or bad PID key names the file, the line and the key", "[pid_scenario]") {
  struct Case {
    const char* replacement;  // of the line "  Tf: 0.01"
    const char* line;         // the text of the line the message names
    const char* key_and_reason;
  };
  const Case cases[] = {{"  Tf: 0.01\n  Td: 0.01", "Td: 0.01", "controller.Td: unknown key"},
                        {"  Tf: -0.01", "Tf: -0.01", "controller.Tf: must be > 0"}};
  for (const Case& c : cases) {
    const TempDir dir;
    const std::string text = replace_line(kAntennaPid, "  Tf: 0.01", c.replacement);
    const auto file = dir.write("bad.yaml", text);
    const std::string message = rejection(file);
    INFO(message);
    CHECK(message.find(file.string() + ":" + std::to_string(line_of(text, c.line)) + ": " +
                       c.key_and_reason) != std::string::npos);
  }
}

TEST_CASE("impulse invariance on a PID with Kd is refused at the controller mapping",
          "[pid_scenario]") {
  const TempDir dir;
  const std::string text =
      replace_line(kAntennaPid, "  discretize: {method: backward_euler}", "  discretize: impulse");
  const auto file = dir.write("bad.yaml", text);
  const std::string message = rejection(file);
  INFO(message);
  CHECK(message.find(file.string() + ":" + std::to_string(line_of(text, "type: pid")) + ":") !=
        std::string::npos);
  CHECK(message.find("impulse invariance cannot discretize the derivative part") !=
        std::string::npos);
}
