// Bad scenario files, one test per error class: each file is the valid tiny scenario
// with one edit, and the error must name the file, the line of the edit and the key
// path, so a user can go straight to the mistake.
#include <catch2/catch.hpp>
#include <tuple>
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
  check_rejected({{{"  type: state_feedback", "  type: transfer_function"},
                   {"  states: [rotor.theta, rotor.w, converter.u]", "  num: [1.0, 0.0, 0.0]"},
                   {"  K: [1.0, 1.0, 0.1]", "  den: [1.0, 0.5]"},
                   {"  kr: 1.0", ""}},
                  "num: [1.0, 0.0, 0.0]",
                  "controller.num",
                  "improper: degree 2 above the denominator's 1 (its output would depend on "
                  "future errors)"});
}

TEST_CASE("an improper C(s) is refused at num under every discretization and analog",
          "[bad_input]") {
  // Under Tustin it was accepted (a pole at |z| = 0.9999999999999974 called stable); with
  // none it was refused without file, line or key.
  for (const char* method : {"tustin", "zoh", "none"}) {
    DYNAMIC_SECTION(method) {
      check_rejected(
          {{{"  type: state_feedback", std::string("  type: continuous\n  discretize: ") + method},
            {"  states: [rotor.theta, rotor.w, converter.u]", "  num: [1, 0, 0]"},
            {"  K: [1.0, 1.0, 0.1]", "  den: [1, 1]"},
            {"  kr: 1.0", ""}},
           "num: [1, 0, 0]",
           "controller.num",
           "improper: degree 2 above the denominator's 1 (a controller C(s) must be "
           "proper)"});
    }
  }
  check_rejected({{{"  type: state_feedback", "  type: continuous\n  discretize: tustin"},
                   {"  states: [rotor.theta, rotor.w, converter.u]", "  zeros: [-1, -2]"},
                   {"  K: [1.0, 1.0, 0.1]", "  poles: [-3]"},
                   {"  kr: 1.0", "  gain: 1"}},
                  "zeros: [-1, -2]",
                  "controller.zeros",
                  "improper: 2 zeros and 1 poles"});
}

TEST_CASE("a key written twice anywhere is refused at its second line", "[bad_input]") {
  // A second `v:` in plant.inputs rewired the command while validate said the file was fine.
  check_rejected({{{"    v: converter.v", "    v: converter.v\n    v: rotor.tau_load"}},
                  "v: rotor.tau_load",
                  "",
                  "key 'v' is written twice in the same mapping"});
  check_rejected({{{"  period: 0.1", "  period: 0.1\n  period: 0.2"}},
                  "period: 0.2",
                  "",
                  "key 'period' is written twice in the same mapping"});
  // Two components of one name are the same: a key written twice.
  check_rejected({{{"    converter: {type: converter, tau: 0.1}",
                    "    converter: {type: converter, tau: 0.1}\n"
                    "    converter: {type: converter, tau: 0.2}"}},
                  "tau: 0.2",
                  "",
                  "key 'converter' is written twice in the same mapping"});
}

TEST_CASE("a component input driven twice is refused at its second driver", "[bad_input]") {
  // By a connection and by plant.inputs: the two were added.
  check_rejected({{{"    tau_load: rotor.tau_load", "    tau_load: rotor.torque"}},
                  "tau_load: rotor.torque",
                  "plant.inputs.tau_load",
                  "'rotor.torque' is driven already, by the connection 'converter.u -> "
                  "rotor.torque' at "});
  // By two connections.
  check_rejected(
      {{{"    - converter.u -> rotor.torque",
         "    - converter.u -> rotor.torque\n    - rotor.w -> rotor.torque"}},
       "rotor.w -> rotor.torque",
       "plant.connections",
       "'rotor.torque' is driven already, by the connection 'converter.u -> rotor.torque'"});
}

TEST_CASE("a component input that nothing drives is refused at its component", "[bad_input]") {
  // It read 0: a loop the file does not describe (a motor without its back-emf).
  check_rejected(
      {{{"    tau_load: rotor.tau_load", ""}, {"    tau_load: {type: constant, value: 0.0}", ""}},
       "type: rotor",
       "plant.components.rotor",
       "input 'tau_load' is not driven"});
}

TEST_CASE("a state listed twice in a state feedback is refused", "[bad_input]") {
  check_rejected({{{"  states: [rotor.theta, rotor.w, converter.u]",
                    "  states: [rotor.theta, rotor.theta, rotor.theta]"}},
                  "states: [rotor.theta, rotor.theta",
                  "controller.states",
                  "'rotor.theta' is listed twice"});
}

TEST_CASE("kr auto is refused when the DC gain from r to y is zero, with the threshold",
          "[bad_input]") {
  // The speed under a loop that holds the angle has no DC gain from r; kr = 7.6e14 gave a
  // y peaking at 2.7e15 with exit 0.
  check_rejected({{{"  output: rotor.theta", "  output: rotor.w"},
                   {"  K: [1.0, 1.0, 0.1]", "  poles: [0.35, 0.45, 0.65]"},
                   {"  kr: 1.0", "  kr: auto"}},
                  "type: state_feedback",
                  "controller",
                  "zero to within 1e-9 of its terms' size"});
}

TEST_CASE("noise std and solver tolerances outside their ranges are refused", "[bad_input]") {
  // std 1e308 wrote inf into trace.csv with exit 0.
  check_rejected({{{"    tau_load: {type: constant, value: 0.0}",
                    "    tau_load: {type: constant, value: 0.0}\n  sensor_noise: {std: 1.0e308}"}},
                  "sensor_noise: {std: 1.0e308}",
                  "disturbances.sensor_noise.std",
                  "must be in [0, 1e+09] (got 1e+308)"});
  // rtol 1 and 1e6 were accepted; 1e-16 failed inside CVODE (exit 3).
  for (const auto& [key, value, range] :
       {std::tuple{"rtol", "1", "[1e-14, 0.1]"}, std::tuple{"rtol", "1.0e6", "[1e-14, 0.1]"},
        std::tuple{"rtol", "1.0e-16", "[1e-14, 0.1]"},
        std::tuple{"atol", "1.0e-120", "[1e-100, 1e+06]"},
        std::tuple{"atol", "1.0e7", "[1e-100, 1e+06]"}}) {
    DYNAMIC_SECTION(key << " = " << value) {
      const std::string line = std::string("  ") + key + ": " + value;
      check_rejected({{{"  method: bdf", "  method: bdf\n" + line}},
                      line,
                      std::string("solver.") + key,
                      std::string("must be in ") + range});
    }
  }
  check_rejected({{{"  method: bdf", "  method: rk4"}},
                  "method: rk4",
                  "solver.method",
                  "unknown method 'rk4' (known: auto, exact, cvode, bdf, adams)"});
}

TEST_CASE("text that is not UTF-8 is refused at its line when the file is read", "[bad_input]") {
  // A name with a byte 0xff passed validate, simulated and then died writing JSON (exit 3).
  check_rejected({{{"name: tiny", "name: ti\xffny"}}, "name: ti", "", "not valid UTF-8"});
  check_rejected({{{"    rotor:", "    rot\xc3r:"}}, "rot\xc3r:", "", "not valid UTF-8"});
}

TEST_CASE("an unterminated quote is a YAML error at its line", "[bad_input]") {
  // yaml-cpp read the rest of the file into the name and blamed duration: missing.
  check_rejected({{{"name: tiny", "name: \"tiny"}},
                  "name: \"tiny",
                  "",
                  "not valid YAML: the quote \" opened here is never closed"});
  check_rejected({{{"  output: rotor.theta", "  output: 'rotor.theta"}},
                  "output: 'rotor",
                  "",
                  "not valid YAML: the quote ' opened here is never closed"});
}

TEST_CASE("a duration or a period the engine's clock cannot hold is refused at its key, %.9g",
          "[bad_input]") {
  // 1e-12 said "duration must be > 0" (no file, no line); 1e300 was echoed with 300 digits.
  check_rejected({{{"duration: 1.0", "duration: 1.0e-12"}},
                  "duration: 1.0e-12",
                  "duration",
                  "1e-12 s is below 1 ns, the engine's time step"});
  check_rejected({{{"duration: 1.0", "duration: 1.0e300"}},
                  "duration: 1.0e300",
                  "duration",
                  "1e+300 s is beyond the engine's clock"});
  check_rejected({{{"  period: 0.1", "  period: 1.0e300"}},
                  "period: 1.0e300",
                  "controller.period",
                  "1e+300 s is beyond the engine's clock"});
  check_rejected({{{"  period: 0.1", "  period: 0.1\n  offset: 1.0e300"}},
                  "offset: 1.0e300",
                  "controller.offset",
                  "1e+300 s is beyond the engine's clock"});
}

TEST_CASE("a key written without a value is absent when optional, and named when required",
          "[bad_input]") {
  // `delay: ~` said "missing (required)" for an optional key.
  const TempDir dir;
  const auto file = dir.write(
      "null.yaml", replace_line(kTinyScenario, "  period: 0.1", "  period: 0.1\n  delay: ~"));
  CHECK(ScenarioRun(load_scenario(file)).scenario().controller->delay_s == 0.0);
  check_rejected(
      {{{"duration: 1.0", "duration: ~"}}, "duration: ~", "duration", "has no value (required)"});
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
  // The baseline drives its controller with a plant input named r: the load input renamed.
  const std::string load = "    tau_load: rotor.tau_load      # load torque tau_r [N m]";
  const TempDir dir;
  const std::string text =
      replace_line(read_text(COSIM_SOURCE_DIR "/scenarios/dc_motor/analog_baseline.yaml"), load,
                   "    r: rotor.tau_load");
  const auto file = dir.write("baseline.yaml", text);
  CHECK_THROWS_WITH(ScenarioRun(load_scenario(file)),
                    Catch::StartsWith(file.string() + ":" +
                                      std::to_string(line_of(text, "    r: rotor.tau_load")) +
                                      ": plant.inputs.r:") &&
                        Catch::Contains("the analog baseline's set-point"));
  // Discretized, the controller is not part of the plant: the name is free again.
  CHECK_NOTHROW(ScenarioRun(load_scenario(file, {"controller.discretize=tustin"})));
}
