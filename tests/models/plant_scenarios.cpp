#include "tests/models/plant_scenarios.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>
#include <unsupported/Eigen/MatrixFunctions>

#include "cosim/assembly/component_factory.hpp"
#include "cosim/assembly/registries.hpp"
#include "cosim/assembly/scenario.hpp"
#include "cosim/assembly/scenario_run.hpp"
#include "tests/temp_dir.hpp"

namespace cosim::test {

const std::string kMotorFromParts =
    "    motor: {type: dc_motor, R: 10.0, L: 8.0e-3, k: 0.05}\n"
    "    rotor: {type: rotor, J: 3.5e-7, b: 1.0e-4}\n";
const std::string kMotorWires = "[motor.torque -> rotor.torque, rotor.w -> motor.w]";

std::string open_loop(const std::string& components, const std::string& input,
                      const std::string& output, const std::string& connections,
                      const std::string& more_inputs) {
  return "name: linear\nduration: 0.02\nlog_period: 2.0e-4\n"
         "solver: {rtol: 1.0e-13, atol: 1.0e-22}\n"
         "plant:\n  components:\n" +
         components + "  connections: " + connections + "\n  inputs:\n    v: " + input + "\n" +
         more_inputs + "  output: " + output + "\nsetpoint: {type: step, value: 1.0}\n";
}

MemoryLog run_text(const std::string& text, const std::vector<std::string>& overrides) {
  const TempDir dir;
  ScenarioRun run(load_scenario(dir.write("plant.yaml", text), overrides));
  MemoryLog trace;
  run.run({&trace});
  return trace;
}

void check_same_trace(const std::vector<double>& actual, const std::vector<double>& expected) {
  REQUIRE(actual.size() == expected.size());
  double scale = 0.0;
  for (const double v : expected) scale = std::max(scale, std::abs(v));
  REQUIRE(scale > 0.0);
  for (std::size_t i = 0; i < actual.size(); ++i) {
    INFO("log point " << i);
    CHECK(std::abs(actual[i] - expected[i]) <= 1e-9 * scale);
  }
}

std::vector<double> exact_speed(const std::vector<double>& t_s) {
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
  M.topLeftCorner<2, 2>() << -R / L, -k / L, k / J, -b / J;
  M(0, 2) = 1.0 / L;
  std::vector<double> w;
  for (const double t : t_s)
    w.push_back((Eigen::Matrix3d(M * t).exp() * Eigen::Vector3d(0, 0, 1))(1));
  return w;
}

std::string number(double v) {
  std::ostringstream out;
  out.precision(17);
  out << v;
  return out.str();
}

std::unique_ptr<Component> built(const std::string& text, const std::string& name) {
  const TempDir dir;
  Scenario s = load_scenario(dir.write("plant.yaml", text));
  for (ComponentSpec& c : s.plant.components) {
    if (c.name == name) return make_component(c, builtin_registries().components);
  }
  FAIL("no component " << name);
  return nullptr;
}

std::string error_of(const std::string& text) {
  const TempDir dir;
  try {
    ScenarioRun run(load_scenario(dir.write("plant.yaml", text)));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string location_of(const std::string& text, const std::string& needle) {
  const std::size_t at = text.find(needle);
  REQUIRE(at != std::string::npos);
  return "plant.yaml:" + std::to_string(1 + std::count(text.begin(), text.begin() + at, '\n')) +
         ": ";
}

}  // namespace cosim::test
