// Types added to the registries from outside the built-in set, as a program using cosim as
// a library adds its own: a scenario names them by type and runs them.
#include <catch2/catch.hpp>
#include <cmath>

#include "cosim/assembly/registries.hpp"
#include "cosim/assembly/scenario.hpp"
#include "cosim/assembly/scenario_run.hpp"
#include "cosim/core/error.hpp"
#include "cosim/models/lti_component.hpp"
#include "tests/temp_dir.hpp"

using namespace cosim;

namespace {

// tau dx/dt = gain u - x, y = x1: a component type the project does not have, built from
// the public linear block (input u, output y, state x1).
std::unique_ptr<Component> make_lag(ComponentContext& c) {
  const double tau_s = c.parameters.positive_number("tau");
  const double gain = c.parameters.number_or("gain", 1.0);
  return std::make_unique<LtiComponent>(
      c.name, LinearBlock{Eigen::MatrixXd::Constant(1, 1, -1.0 / tau_s),
                          Eigen::MatrixXd::Constant(1, 1, gain / tau_s),
                          Eigen::MatrixXd::Ones(1, 1), Eigen::MatrixXd::Zero(1, 1)});
}

const std::string kLagScenario = R"(name: lag
duration: 2.0
log_period: 0.5
plant:
  components:
    lag: {type: lag, tau: 0.5, gain: 2}
  inputs:
    u: lag.u
  output: lag.y
setpoint: {type: step, value: 1.0}
)";

}  // namespace

TEST_CASE("a component type registered by the program runs from a scenario", "[registry]") {
  const test::TempDir dir;
  Registries registries = builtin_registries();
  registries.components.add("lag", make_lag);
  ScenarioRun run(load_scenario(dir.write("lag.yaml", kLagScenario)), registries);
  MemoryLog log;
  run.run({&log});
  REQUIRE(log.t_s.size() == 5);
  for (std::size_t i = 0; i < log.t_s.size(); ++i) {
    // Open loop: y = 2 (1 - exp(-t / 0.5)); 1e-6 absolute: CVODE at rtol 1e-8.
    CHECK(log.y[i] == Approx(2.0 * (1.0 - std::exp(-log.t_s[i] / 0.5))).margin(1e-6));
  }
}

TEST_CASE("an unregistered type names the types there are", "[registry]") {
  const test::TempDir dir;
  const Scenario s = load_scenario(dir.write("lag.yaml", kLagScenario));
  CHECK_THROWS_WITH(ScenarioRun(s, builtin_registries()),
                    Catch::Contains("lag.yaml:6: plant.components.lag.type: unknown component "
                                    "type 'lag' (known: backlash, converter, dc_motor, "
                                    "dead_zone, ode, plugin, quantizer, rate_limiter, relay, "
                                    "rotor, saturation, state_space, transfer_function, zpk)"));
  Registries registries = builtin_registries();
  registries.components.add("lag", make_lag);
  CHECK_THROWS_AS(registries.components.add("lag", make_lag), Error);
  // A key the factory does not read is refused like any unknown key.
  const Scenario extra = load_scenario(dir.write(
      "extra.yaml",
      std::string(kLagScenario).replace(kLagScenario.find("gain: 2"), 7, "gain: 2, colour: red")));
  CHECK_THROWS_WITH(ScenarioRun(extra, registries),
                    Catch::Contains("plant.components.lag.colour: unknown key"));
}
