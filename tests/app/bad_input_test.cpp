// Bad scenario files, one test per error class: each file is the valid tiny scenario
// with one edit, and the error must name the file, the line of the edit and the key
// path, so a user can go straight to the mistake.
#include <catch2/catch.hpp>
#include <utility>
#include <vector>

#include "cosim/assembly/scenario.hpp"
#include "cosim/assembly/scenario_run.hpp"
#include "cosim/core/error.hpp"
#include "tests/app/scenario_text.hpp"
#include "tests/temp_dir.hpp"

using namespace cosim;
using namespace cosim::test;

namespace {

struct BadInput {
  std::vector<std::pair<std::string, std::string>> edits;  // line -> replacement
  std::string blamed_line;  // a fragment of the line the message must name
  std::string key;          // the key path the message must name ("" when there is none)
  std::string reason;       // a fragment of the explanation
};

// Loads and builds (what `cosim validate` does) the edited scenario and checks the message.
void check_rejected(const BadInput& bad) {
  std::string text = kTinyScenario;
  for (const auto& [line, replacement] : bad.edits) text = replace_line(text, line, replacement);
  const TempDir dir;
  const auto file = dir.write("bad.yaml", text);
  std::string message;
  try {
    const ScenarioRun run(load_scenario(file));
  } catch (const InputError& e) {
    message = e.what();
  }
  INFO("scenario:\n" << text);
  INFO("message: " << message);
  REQUIRE_FALSE(message.empty());
  CHECK(message.find(file.string() + ":" + std::to_string(line_of(text, bad.blamed_line)) + ":") !=
        std::string::npos);
  CHECK(message.find(bad.key) != std::string::npos);
  CHECK(message.find(bad.reason) != std::string::npos);
}

}  // namespace

TEST_CASE("malformed YAML names the file and the line", "[bad_input]") {
  // A flow list closed by a brace is a syntax error at that line, whatever the keys say.
  check_rejected({{{"  K: [1.0, 1.0, 0.1]", "  K: [1.0, 1.0, 0.1}"}},
                  "K: [1.0, 1.0, 0.1}",
                  "",
                  "not valid YAML"});
}

TEST_CASE("unknown key at the top level", "[bad_input]") {
  check_rejected({{{"log_period: 0.01", "log_period: 0.01\nlog_periods: 0.01"}},
                  "log_periods",
                  "log_periods",
                  "unknown key"});
}

TEST_CASE("unknown key in plant", "[bad_input]") {
  check_rejected({{{"  output: rotor.theta", "  output: rotor.theta\n  outputs: rotor.w"}},
                  "outputs:",
                  "plant.outputs",
                  "unknown key"});
}

TEST_CASE("unknown key in a component", "[bad_input]") {
  check_rejected({{{"      b: 1.0", "      b: 1.0\n      friction: 1.0"}},
                  "friction",
                  "plant.components.rotor.friction",
                  "unknown key"});
}

TEST_CASE("unknown key in controller", "[bad_input]") {
  check_rejected(
      {{{"  kr: 1.0", "  kr: 1.0\n  ki: 2.0"}}, "ki: 2.0", "controller.ki", "unknown key"});
}

TEST_CASE("unknown key in a signal", "[bad_input]") {
  check_rejected(
      {{{"setpoint: {type: step, value: 1.0}", "setpoint: {type: step, value: 1.0, delay: 2.0}"}},
       "delay: 2.0",
       "setpoint.delay",
       "unknown key"});
}

TEST_CASE("unknown key in a spec", "[bad_input]") {
  check_rejected({{{"  - {metric: overshoot_pct, max: 100.0}",
                    "  - {metric: overshoot_pct, max: 100.0, maximum: 3}"}},
                  "maximum: 3",
                  "specs.0.maximum",
                  "unknown key"});
}

TEST_CASE("a string where a number is expected", "[bad_input]") {
  check_rejected({{{"  period: 0.1", "  period: fast"}},
                  "period: fast",
                  "controller.period",
                  "expected a finite number"});
}

TEST_CASE("a missing required key names the mapping that lacks it", "[bad_input]") {
  // yaml-cpp marks a block mapping at its first key: the document at "name: tiny".
  check_rejected({{{"duration: 1.0", ""}}, "name: tiny", "duration", "missing (required)"});
}

TEST_CASE("a zero or negative period, duration or log_period", "[bad_input]") {
  const std::vector<std::pair<std::string, std::string>> keys{
      {"  period: 0.1", "controller.period"},
      {"duration: 1.0", "duration"},
      {"log_period: 0.01", "log_period"}};
  for (const auto& [line, key] : keys) {
    const std::string indent = line.substr(0, line.find_first_not_of(' '));
    const std::string name = line.substr(indent.size(), line.find(':') - indent.size());
    for (const std::string value : {"0", "-0.5"}) {
      DYNAMIC_SECTION(key << " = " << value) {
        check_rejected({{{line, indent + name + ": " + value}},
                        indent + name + ": " + value,
                        key,
                        "must be > 0"});
      }
    }
  }
}

TEST_CASE("unknown component type", "[bad_input]") {
  check_rejected({{{"    converter: {type: converter, tau: 0.1}",
                    "    converter: {type: buck_converter, tau: 0.1}"}},
                  "buck_converter",
                  "plant.components.converter.type",
                  "unknown component type"});
}

TEST_CASE("unknown controller type", "[bad_input]") {
  check_rejected({{{"  type: state_feedback", "  type: fuzzy"}},
                  "type: fuzzy",
                  "controller.type",
                  "unknown controller type"});
}

TEST_CASE("unknown signal type", "[bad_input]") {
  check_rejected({{{"setpoint: {type: step, value: 1.0}", "setpoint: {type: square, value: 1.0}"}},
                  "type: square",
                  "setpoint.type",
                  "unknown signal type"});
}

TEST_CASE("unknown metric", "[bad_input]") {
  check_rejected({{{"  - {metric: overshoot_pct, max: 100.0}", "  - {metric: overshoot, max: 1}"}},
                  "metric: overshoot,",
                  "specs.0.metric",
                  "unknown metric"});
}

TEST_CASE("bad connection string", "[bad_input]") {
  check_rejected({{{"    - converter.u -> rotor.torque", "    - converter.u => rotor.torque"}},
                  "=>",
                  "plant.connections",
                  "expected 'component.output -> component.input'"});
}

TEST_CASE("unknown state in controller.states", "[bad_input]") {
  check_rejected({{{"  states: [rotor.theta, rotor.w, converter.u]",
                    "  states: [rotor.theta, rotor.omega, converter.u]"}},
                  "rotor.omega",
                  "controller.states",
                  "'rotor.omega' is not a plant state"});
}

TEST_CASE("K length differs from the number of states", "[bad_input]") {
  check_rejected({{{"  K: [1.0, 1.0, 0.1]", "  K: [1.0, 1.0]"}},
                  "K: [1.0, 1.0]",
                  "controller.K",
                  "has 2 gains for 3 states"});
}

TEST_CASE("improper transfer function controller", "[bad_input]") {
  // The error is about num and den together, so it names the controller mapping, which
  // yaml-cpp marks at its first key.
  check_rejected({{{"  type: state_feedback", "  type: transfer_function"},
                   {"  states: [rotor.theta, rotor.w, converter.u]", "  num: [1.0, 0.0, 0.0]"},
                   {"  K: [1.0, 1.0, 0.1]", "  den: [1.0, 0.5]"},
                   {"  kr: 1.0", ""}},
                  "type: transfer_function",
                  "controller",
                  "improper (deg num 2 > deg den 1)"});
}

TEST_CASE("unknown plant input in disturbances", "[bad_input]") {
  check_rejected({{{"    tau_load: {type: constant, value: 0.0}",
                    "    torque_load: {type: constant, value: 0.0}"}},
                  "torque_load",
                  "disturbances.inputs.torque_load",
                  "is not one of plant.inputs"});
}

TEST_CASE("an algebraic loop", "[bad_input]") {
  // With L = 0 the motor's torque depends on its speed input at once: feeding the torque
  // back to that input is a loop without a state in it.
  check_rejected({{{"    converter: {type: converter, tau: 0.1}",
                    "    converter: {type: converter, tau: 0.1}\n"
                    "    motor: {type: dc_motor, R: 0.3, L: 0.0, k: 1.2}"},
                   {"    - converter.u -> rotor.torque",
                    "    - converter.u -> motor.v\n"
                    "    - motor.torque -> motor.w\n"
                    "    - motor.torque -> rotor.torque"}},
                  "motor.torque -> motor.w",
                  "plant.connections",
                  "algebraic loop"});
}

TEST_CASE("a plant name that the analog baseline needs for itself", "[bad_input]") {
  const std::string file = COSIM_SOURCE_DIR "/scenarios/dc_motor/analog_baseline.yaml";
  // The baseline drives its controller with a plant input named r.
  CHECK_THROWS_WITH(ScenarioRun(load_scenario(file, {"plant.inputs.r=rotor.tau_load"})),
                    Catch::Contains("analog_baseline.yaml: plant.inputs.r:") &&
                        Catch::Contains("the analog baseline's set-point"));
  // Discretized, the controller is not part of the plant: the name is free again.
  CHECK_NOTHROW(ScenarioRun(
      load_scenario(file, {"plant.inputs.r=rotor.tau_load", "controller.discretize=tustin"})));
}
