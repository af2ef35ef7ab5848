// The linear plant components (transfer_function, zpk, state_space) against numbers from
// outside them: the seed's DC motor built from dc_motor + rotor, the matrix exponential
// of the motor's equations written here, closed forms of small systems, and polynomials
// expanded by hand.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "tests/models/plant_scenarios.hpp"

using namespace cosim;
using namespace cosim::test;

namespace {

// The two poles of Gv by the quadratic formula (a complex pair for the seed's motor).
std::pair<double, double> motor_pole_re_im() {
  const double discriminant = a1 * a1 - 4.0 * a2 * a0;
  REQUIRE(discriminant < 0.0);
  return {-a1 / (2.0 * a2), std::sqrt(-discriminant) / (2.0 * a2)};
}

// Gv as each linear type, written from the motor's parameters.
struct LinearMotor {
  const char* type;
  std::string component;  // the lines of plant.components
  const char* input;
  const char* output;
};

std::vector<LinearMotor> linear_motors() {
  const auto [re, im] = motor_pole_re_im();
  return {
      {"transfer_function",
       "    g: {type: transfer_function, num: [" + number(k) + "], den: [" + number(a2) + ", " +
           number(a1) + ", " + number(a0) + "]}\n",
       "g.u", "g.y"},
      {"zpk",
       "    g: {type: zpk, poles: [\"" + number(re) + "+" + number(im) + "j\", \"" + number(re) +
           "-" + number(im) + "j\"], gain: " + number(k / a2) + "}\n",
       "g.u", "g.y"},
      {"state_space",
       "    g:\n      type: state_space\n      A: [[" + number(-R / L) + ", " + number(-k / L) +
           "], [" + number(k / J) + ", " + number(-b / J) + "]]\n      B: [" + number(1.0 / L) +
           ", 0]\n      C: [0, 1]\n      states: [i, w]\n      inputs: [v]\n      outputs: [w]\n",
       "g.v", "g.w"},
  };
}

}  // namespace

TEST_CASE("transfer_function, zpk and state_space of Gv run as the motor built from its parts",
          "[models][linear]") {
  const MemoryLog parts = run_text(open_loop(kMotorFromParts, "motor.v", "rotor.w", kMotorWires,
                                             "    tau_load: rotor.tau_load\n"));  // no load
  REQUIRE(parts.t_s.size() == 101);
  const std::vector<double> exact = exact_speed(parts.t_s);
  check_same_trace(parts.y, exact);
  for (const LinearMotor& motor : linear_motors()) {
    SECTION(motor.type) {
      const MemoryLog linear = run_text(open_loop(motor.component, motor.input, motor.output));
      check_same_trace(linear.y, parts.y);
      check_same_trace(linear.y, exact);
    }
  }
}

TEST_CASE("a transfer function with feedthrough: (s + 3) / (s + 1) from rest is 3 - 2 exp(-t)",
          "[models][linear]") {
  const std::string text =
      open_loop("    g: {type: transfer_function, num: [1, 3], den: [1, 1]}\n", "g.u", "g.y");
  const auto g = built(text, "g");
  CHECK(g->has_direct_feedthrough());
  CHECK(g->state_names() == std::vector<std::string>{"x1"});
  CHECK(g->parameters() == nlohmann::json({{"num", {1.0, 3.0}}, {"den", {1.0, 1.0}}}));
  const MemoryLog log = run_text(text);
  std::vector<double> exact;
  for (const double t : log.t_s) exact.push_back(3.0 - 2.0 * std::exp(-t));
  check_same_trace(log.y, exact);
  CHECK_FALSE(
      built(open_loop(linear_motors()[0].component, "g.u", "g.y"), "g")->has_direct_feedthrough());
}

TEST_CASE("zpk with a complex pair is the transfer function of its expanded polynomials",
          "[models][linear]") {
  // 2 (s + 3) / ((s + 1 - 2j)(s + 1 + 2j)(s + 4)) = (2 s + 6) / (s^3 + 6 s^2 + 13 s + 20),
  // expanded by hand: (s^2 + 2 s + 5)(s + 4).
  const std::string zpk =
      open_loop("    g: {type: zpk, zeros: [-3], poles: [\"-1+2j\", -4, \"-1-2j\"], gain: 2}\n",
                "g.u", "g.y");
  const std::string tf = open_loop(
      "    g: {type: transfer_function, num: [2, 6], den: [1, 6, 13, 20]}\n", "g.u", "g.y");
  const LinearBlock a = built(zpk, "g")->linearization();
  const LinearBlock e = built(tf, "g")->linearization();
  CHECK(a.A.isApprox(e.A, 1e-12));
  CHECK(a.B == e.B);
  CHECK(a.C.isApprox(e.C, 1e-12));
  CHECK(a.D == e.D);
  check_same_trace(run_text(zpk).y, run_text(tf).y);
  CHECK(built(zpk, "g")->parameters().at("poles") == nlohmann::json({"-1+2j", "-4", "-1-2j"}));
  // Without zeros: 5 / (s^2 + 2 s + 5).
  const std::string no_zeros =
      open_loop("    g: {type: zpk, poles: [\"-1-2j\", \"-1+2j\"], gain: 5}\n", "g.u", "g.y");
  const LinearBlock n = built(no_zeros, "g")->linearization();
  CHECK(n.A.isApprox((Eigen::MatrixXd(2, 2) << -2, -5, 1, 0).finished(), 1e-12));
  CHECK(n.C.isApprox((Eigen::MatrixXd(1, 2) << 0, 5).finished(), 1e-12));
}

TEST_CASE("a state_space with two named inputs and outputs drives a rotor", "[models][linear]") {
  // Two lags of 0.1 s and 0.05 s; `load` also takes half of `drive` directly. With drive = 1
  // and brake = 0, the rotor (J = 1, b = 1) sees torque 1 - exp(-10 t) and load 0.5, so
  // w' + w = 0.5 - exp(-10 t): w = 0.5 + exp(-10 t) / 9 - (11 / 18) exp(-t).
  const std::string text =
      "name: mimo\nduration: 3.0\nlog_period: 0.05\nsolver: {rtol: 1.0e-12, atol: 1.0e-14}\n"
      "plant:\n  components:\n"
      "    mix:\n      type: state_space\n      A: [[-10, 0], [0, -20]]\n"
      "      B: [[10, 0], [0, 20]]\n      C: [[1, 0], [0, 1]]\n      D: [[0, 0], [0.5, 0]]\n"
      "      states: [a, b]\n      inputs: [drive, brake]\n      outputs: [torque, load]\n"
      "    rotor: {type: rotor, J: 1.0, b: 1.0}\n"
      "  connections: [mix.torque -> rotor.torque, mix.load -> rotor.tau_load]\n"
      "  inputs:\n    drive: mix.drive\n    brake: mix.brake\n  output: rotor.w\n"
      "setpoint: {type: step, value: 1.0}\n";
  const auto mix = built(text, "mix");
  CHECK(mix->input_names() == std::vector<std::string>{"drive", "brake"});
  CHECK(mix->output_names() == std::vector<std::string>{"torque", "load"});
  CHECK(mix->has_direct_feedthrough());
  const MemoryLog log = run_text(text);
  CHECK(log.state_names == std::vector<std::string>{"mix.a", "mix.b", "rotor.theta", "rotor.w"});
  std::vector<double> exact;
  for (const double t : log.t_s) {
    exact.push_back(0.5 + std::exp(-10.0 * t) / 9.0 - 11.0 / 18.0 * std::exp(-t));
  }
  check_same_trace(log.y, exact);
  // Without names: u1, u2 and y1, y2; one input and one output are u and y.
  const auto plain =
      built(open_loop("    g: {type: state_space, A: [[-1, 0], [0, -2]], B: [[1, 0], [0, 1]], "
                      "C: [[1, 0], [0, 1]]}\n",
                      "g.u1", "g.y1"),
            "g");
  CHECK(plain->input_names() == std::vector<std::string>{"u1", "u2"});
  CHECK(plain->output_names() == std::vector<std::string>{"y1", "y2"});
  CHECK(plain->state_names() == std::vector<std::string>{"x1", "x2"});
  CHECK_FALSE(plain->has_direct_feedthrough());
}

TEST_CASE("a linear model that is not one is refused at its key", "[models][linear]") {
  struct Case {
    std::string component;  // one line of plant.components
    std::string key;        // the key the message names, also the line's needle
    std::string reason;
  };
  const std::vector<Case> cases = {
      {"    g: {type: transfer_function,\n        num: [1, 0, 0],\n        den: [1, 1]}\n", "num",
       "improper: degree 2 above the denominator's 1"},
      {"    g: {type: transfer_function,\n        num: [1],\n        den: [0, 0]}\n", "den",
       "is the zero polynomial"},
      {"    g: {type: transfer_function,\n        num: [1],\n        den: []}\n", "den",
       "needs at least one coefficient"},
      {"    g: {type: transfer_function,\n        num: [1, .nan],\n        den: [1, 1]}\n", "num",
       "expected a finite number"},
      {"    g: {type: transfer_function,\n        num: [1],\n        den: [1, .inf]}\n", "den",
       "expected a finite number"},
      {"    g: {type: zpk,\n        poles: [-1, \"-1+2j\"],\n        gain: 1}\n", "poles",
       "-1+2j has no conjugate -1-2j"},
      {"    g: {type: zpk,\n        zeros: [-1, -2],\n        poles: [-3],\n        gain: 1}\n",
       "zeros", "improper: 2 zeros and 1 poles"},
      // (s + 1) / ((s + 1)(s + 2)) = (s + 1) / (s^2 + 3 s + 2): the root -1 is shared.
      {"    g: {type: transfer_function,\n        num: [1, 1],\n        den: [1, 3, 2]}\n", "num",
       "not minimal: -1 is both a zero and a pole"},
      {"    g: {type: zpk,\n        zeros: [\"-1+2j\", \"-1-2j\"],\n        poles: [\"-1-2j\", "
       "\"-1+2j\", -5],\n        gain: 1}\n",
       "zeros", "not minimal: -1+2j, -1-2j are both a zero and a pole"},
      {"    g: {type: state_space,\n        A: [[1, 2]],\n        B: [1], C: [1]}\n", "A",
       "must be square (states x states), got 1 x 2"},
      {"    g: {type: state_space, A: [[1, 0], [0, 1]],\n        B: [1, 2, 3],\n        C: [1, "
       "0]}\n",
       "B", "needs 2 rows (one per state), got 3 x 1"},
      {"    g: {type: state_space, A: [[1, 0], [0, 1]], B: [1, 2],\n        C: [1, 0, 0]}\n", "C",
       "needs 2 columns (one per state), got 1 x 3"},
      {"    g: {type: state_space, A: [[1, 0], [0, 1]], B: [1, 2], C: [1, 0],\n        D: [1, "
       "2]}\n",
       "D", "must be 1 x 1 (outputs x inputs), got 1 x 2"},
      {"    g: {type: state_space, A: [[1, 0], [0, 1]], B: [1, 2], C: [1, 0],\n        states: "
       "[p]}\n",
       "states", "needs 2 names (one per state), got 1"},
      {"    g: {type: state_space, A: [[1, 0], [0, 1]], B: [1, 2], C: [1, 0],\n        states: [p, "
       "p]}\n",
       "states", "'p' is named twice"},
      // x2' = -2 x2 with no input in it; then x2 in no output.
      {"    g: {type: state_space,\n        A: [[-1, 0], [0, -2]],\n        B: [1, 0], C: [1, "
       "1]}\n",
       "A", "not minimal: 1 of 2 states uncontrollable (the inputs do not move them)"},
      {"    g: {type: state_space,\n        A: [[-1, 0], [0, -2]],\n        B: [1, 1], C: [1, "
       "0]}\n",
       "A", "not minimal: 1 of 2 states unobservable (the outputs do not see them)"},
  };
  for (const Case& c : cases) {
    const std::string text = open_loop(c.component, "g.u", "g.y");
    INFO(c.component);
    CHECK_THAT(error_of(text), Catch::Contains(location_of(text, "  " + c.key + ":") +
                                               "plant.components.g." + c.key + ": " + c.reason));
  }
}
