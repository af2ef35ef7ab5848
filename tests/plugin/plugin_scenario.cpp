#include "tests/plugin/plugin_scenario.hpp"

#include <catch2/catch.hpp>
#include <iomanip>
#include <sstream>

namespace cosim::test {

namespace {

// 17 significant digits: the text reads back as the same double.
std::string exact(double v) {
  std::ostringstream text;
  text << std::setprecision(17) << v;
  return text.str();
}

}  // namespace

std::string builtin_converter() { return "{type: converter, tau: 0.2}"; }

std::string plugin_converter(const std::string& library, const std::string& symbol) {
  return "{type: plugin, library: '" + library + "', symbol: " + symbol + ", tau: 0.2}";
}

std::string builtin_pi() {
  // The coefficients pi_controller computes, C(z) = (b0 z + b1) / (z - 1).
  return "  type: transfer_function\n  period: " + exact(kPeriod) + "\n  num: [" +
         exact(kKp + kKi * kPeriod) + ", " + exact(-kKp) + "]\n  den: [1, -1]\n";
}

std::string plugin_pi(const std::string& library, const std::string& symbol,
                      const std::string& extra) {
  return "  type: plugin\n  period: " + exact(kPeriod) + "\n  library: '" + library +
         "'\n  symbol: " + symbol + "\n  Kp: " + exact(kKp) + "\n  Ki: " + exact(kKi) + "\n" +
         extra;
}

std::string speed_loop(const std::string& converter, const std::string& controller) {
  return "name: speed_loop\n"
         "duration: 3.0\n"
         "log_period: 0.01\n"
         "plant:\n"
         "  components:\n"
         "    converter: " +
         converter +
         "\n"
         "    rotor: {type: rotor, J: 1.0, b: 2.0}\n"
         "  connections:\n"
         "    - converter.u -> rotor.torque\n"
         "  inputs:\n"
         "    v: converter.v\n"
         "    tau_load: rotor.tau_load\n"
         "  output: rotor.w\n"
         "controller:\n" +
         controller +
         "setpoint: {type: step, value: 1.0}\n"
         "disturbances:\n"
         "  inputs:\n"
         "    tau_load: {type: step, value: 0.5, time: 1.5}\n";
}

std::string test_plugin() { return COSIM_TEST_PLUGIN; }

void require_same_trace(const MemoryLog& a, const MemoryLog& b) {
  REQUIRE(a.t_s.size() > 50);  // a whole run, not a few rows
  CHECK(a.state_names == b.state_names);
  CHECK(a.t_s == b.t_s);
  CHECK(a.r == b.r);
  CHECK(a.y == b.y);
  CHECK(a.y_meas == b.y_meas);
  CHECK(a.u == b.u);
  CHECK(a.states == b.states);
}

}  // namespace cosim::test
