// Types added to the registries from outside the built-in set, as a program using cosim as
// a library adds its own: a scenario names them by type and runs them.
#include <catch2/catch.hpp>
#include <cmath>

#include "cosim/assembly/registries.hpp"
#include "cosim/assembly/scenario.hpp"
#include "cosim/assembly/scenario_run.hpp"
#include "cosim/core/error.hpp"
#include "tests/app/temp_dir.hpp"

using namespace cosim;

namespace {

// tau dx/dt = gain u - x, y = x: a component the project does not have.
class Lag final : public Component {
 public:
  Lag(std::string name, double tau_s, double gain)
      : Component(std::move(name)), tau_s_(tau_s), gain_(gain) {}
  std::vector<std::string> state_names() const override { return {"x"}; }
  std::vector<std::string> input_names() const override { return {"u"}; }
  std::vector<std::string> output_names() const override { return {"y"}; }
  bool has_direct_feedthrough() const override { return false; }
  void outputs(double, std::span<const double> x, std::span<const double>,
               std::span<double> y) const override {
    y[0] = x[0];
  }
  void derivatives(double, std::span<const double> x, std::span<const double> u,
                   std::span<double> dxdt) const override {
    dxdt[0] = (gain_ * u[0] - x[0]) / tau_s_;
  }
  LinearBlock linearization() const override {
    return {Eigen::MatrixXd::Constant(1, 1, -1.0 / tau_s_),
            Eigen::MatrixXd::Constant(1, 1, gain_ / tau_s_), Eigen::MatrixXd::Ones(1, 1),
            Eigen::MatrixXd::Zero(1, 1)};
  }
  nlohmann::json parameters() const override { return {{"tau", tau_s_}, {"gain", gain_}}; }

 private:
  double tau_s_, gain_;
};

std::unique_ptr<Component> make_lag(ComponentContext& c) {
  return std::make_unique<Lag>(c.name, c.parameters.positive_number("tau"),
                               c.parameters.number_or("gain", 1.0));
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
  run.run();
  const MemoryLog& log = run.trace();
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
                                    "type 'lag' (known: converter, dc_motor, plugin, rotor)"));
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
