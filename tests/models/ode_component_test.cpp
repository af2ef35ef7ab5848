// The `ode` component against numbers from outside it: the DC motor's matrix exponential
// and the built-in dc_motor + rotor, the closed-form step response of 100/(s^2+4s+100),
// the pendulum's energy, and Jacobians derived by hand (the cart-pole's small-angle model,
// the dc_motor component's own). Its errors name the file, the line, the key and the column.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "cosim/analysis/operating_point.hpp"
#include "cosim/assembly/scenario.hpp"
#include "cosim/assembly/scenario_run.hpp"
#include "cosim/models/dc_motor.hpp"
#include "tests/allocation_count.hpp"
#include "tests/models/plant_scenarios.hpp"
#include "tests/temp_dir.hpp"

using namespace cosim;
using namespace cosim::test;

namespace {

// The motor's two equations as one ode: L di/dt = v - R i - k w, J dw/dt = k i - b w.
const std::string kMotorOde =
    "    motor:\n      type: ode\n      states: {i: 0, w: 0}\n      inputs: [v]\n"
    "      parameters: {R: 10.0, L: 8.0e-3, k: 0.05, J: 3.5e-7, b: 1.0e-4}\n"
    "      derivatives: {i: (v - R * i - k * w) / L, w: (k * i - b * w) / J}\n"
    "      outputs: {w: w, torque: k * i}\n";

// The frictionless pendulum, theta from hanging down [rad], omega [rad/s], torque u [N m]
// on a point mass m [kg] at l [m]: theta'' = -(g / l) sin(theta) + u / (m l^2).
std::string pendulum(double theta0_rad) {
  return "    p:\n      type: ode\n      states: {theta: " + number(theta0_rad) +
         ", omega: 0}\n      inputs: [u]\n"
         "      parameters: {g: 9.81, l: 0.5, m: 0.2}\n"
         "      derivatives:\n        theta: omega\n"
         "        omega: -g / l * sin(theta) + u / (m * l^2)\n"
         "      outputs: {theta: theta}\n";
}

// Cart of mass M [kg] at x [m], point mass m [kg] on a massless rod of length l [m], theta
// from upright [rad], force F [N] on the cart. From the Lagrangian,
//   x'' = (F + m sin(th) (l w^2 - g cos(th))) / (M + m sin(th)^2),
//   th'' = (g sin(th) - cos(th) x'') / l.
constexpr double M = 1.0, m = 0.1, l = 0.5, g = 9.81;

std::string cart_pole() {
  return "name: cartpole\nduration: 0.1\nlog_period: 0.01\n"
         "plant:\n  components:\n"
         "    cart:\n      type: ode\n      states: {x: 0, v: 0, th: 0.2, w: 0}\n"
         "      inputs: [F]\n      parameters: {M: 1.0, m: 0.1, l: 0.5, g: 9.81}\n"
         "      derivatives:\n        x: v\n"
         "        v: (F + m * sin(th) * (l * w^2 - g * cos(th))) / (M + m * sin(th)^2)\n"
         "        th: w\n"
         "        w: (g * sin(th) - cos(th) * (F + m * sin(th) * (l * w^2 - g * cos(th))) / "
         "(M + m * sin(th)^2)) / l\n"
         "      outputs: {x: x, th: th}\n"
         "  inputs:\n    F: cart.F\n  output: cart.x\nsetpoint: {type: step, value: 0.0}\n";
}

// |A - E| <= tol max(1, max|E|), entry by entry.
void check_close(const Eigen::MatrixXd& actual, const Eigen::MatrixXd& expected, double tol) {
  REQUIRE(actual.rows() == expected.rows());
  REQUIRE(actual.cols() == expected.cols());
  const double scale = std::max(1.0, expected.cwiseAbs().maxCoeff());
  INFO("actual\n" << actual << "\nexpected\n" << expected);
  CHECK((actual - expected).cwiseAbs().maxCoeff() <= tol * scale);
}

// The same for each matrix of a linear model.
void check_close(const LinearBlock& actual, const LinearBlock& expected, double tol) {
  check_close(actual.A, expected.A, tol);
  check_close(actual.B, expected.B, tol);
  check_close(actual.C, expected.C, tol);
  check_close(actual.D, expected.D, tol);
}

}  // namespace

TEST_CASE("the DC motor as an ode runs as the matrix exponential and as dc_motor + rotor",
          "[models][ode]") {
  const MemoryLog parts = run_text(open_loop(kMotorFromParts, "motor.v", "rotor.w", kMotorWires,
                                             "    tau_load: rotor.tau_load\n"));  // no load
  const MemoryLog ode = run_text(open_loop(kMotorOde, "motor.v", "motor.w"));
  REQUIRE(ode.t_s.size() == 101);
  check_same_trace(ode.y, exact_speed(ode.t_s));
  check_same_trace(ode.y, parts.y);
}

TEST_CASE("100/(s^2+4s+100) as an ode steps as its closed form", "[models][ode]") {
  // y'' + 4 y' + 100 y = 100 u; for u = 1 from rest, with wd = sqrt(96) rad/s,
  // y = 1 - exp(-2 t) (cos(wd t) + (2 / wd) sin(wd t)).
  const std::string text =
      "name: second_order\nduration: 3.0\nlog_period: 0.01\n"
      "solver: {rtol: 1.0e-12, atol: 1.0e-14}\n"
      "plant:\n  components:\n"
      "    g:\n      type: ode\n      states: {y: 0, dy: 0}\n      inputs: [u]\n"
      "      derivatives: {y: dy, dy: 100 * (u - y) - 4 * dy}\n      outputs: {y: y}\n"
      "  inputs:\n    u: g.u\n  output: g.y\nsetpoint: {type: step, value: 1.0}\n";
  const MemoryLog log = run_text(text);
  const double wd = std::sqrt(96.0);
  std::vector<double> exact;
  for (const double t : log.t_s) {
    exact.push_back(1.0 - std::exp(-2.0 * t) * (std::cos(wd * t) + 2.0 / wd * std::sin(wd * t)));
  }
  check_same_trace(log.y, exact);
}

TEST_CASE("the frictionless pendulum conserves its energy to the integrator's tolerance",
          "[models][ode]") {
  // E / m = l^2 omega^2 / 2 + g l (1 - cos theta), from 2 rad (a large swing: sin is not
  // theta there), over about 6 periods; CVODE at rtol 1e-10 keeps it to far below 1e-6.
  // g and l as in pendulum().
  const std::string text =
      "name: pendulum\nduration: 10.0\nlog_period: 0.01\n"
      "solver: {rtol: 1.0e-10, atol: 1.0e-12}\n"
      "plant:\n  components:\n" +
      pendulum(2.0) + "  inputs:\n    u: p.u\n  output: p.theta\n" +
      "setpoint: {type: step, value: 0.0}\n";
  const MemoryLog log = run_text(text);
  REQUIRE(log.state_names == std::vector<std::string>{"p.theta", "p.omega"});
  const auto energy = [&](std::size_t i) {
    const double theta = log.states[0][i], omega = log.states[1][i];
    return 0.5 * l * l * omega * omega + g * l * (1.0 - std::cos(theta));
  };
  const double E0 = g * l * (1.0 - std::cos(2.0));
  CHECK(energy(0) == Approx(E0).epsilon(1e-15));
  double worst = 0.0;
  bool swings = false;
  for (std::size_t i = 0; i < log.t_s.size(); ++i) {
    worst = std::max(worst, std::abs(energy(i) - E0));
    swings = swings || log.states[0][i] < -1.9;
  }
  CHECK(swings);
  CHECK(worst <= 1e-6 * E0);
}

TEST_CASE("an ode parameter set by --set changes the run", "[models][ode]") {
  // The pendulum from 0.01 rad: small swings, period 2 pi sqrt(l / g). With g = 9.81 it is
  // 1.4185 s; --set g = 1.62 (the Moon) makes it 3.4907 s. The first pass through zero, a
  // quarter period in, tells them apart.
  const std::string text =
      "name: pendulum\nduration: 1.0\nlog_period: 0.001\n"
      "solver: {rtol: 1.0e-10, atol: 1.0e-12}\n"
      "plant:\n  components:\n" +
      pendulum(0.01) + "  inputs:\n    u: p.u\n  output: p.theta\n" +
      "setpoint: {type: step, value: 0.0}\n";
  const auto first_zero_s = [](const MemoryLog& log) {
    for (std::size_t i = 1; i < log.y.size(); ++i) {
      if (log.y[i] <= 0.0) return log.t_s[i];
    }
    return -1.0;
  };
  const double pi = std::acos(-1.0);
  const double earth_s = 0.5 * pi * std::sqrt(0.5 / 9.81);
  const double moon_s = 0.5 * pi * std::sqrt(0.5 / 1.62);
  CHECK(first_zero_s(run_text(text)) == Approx(earth_s).margin(2e-3));
  const MemoryLog moon = run_text(text, {"plant.components.p.parameters.g=1.62"});
  CHECK(first_zero_s(moon) == Approx(moon_s).margin(2e-3));
  // cos(t / sqrt(l / g)) at 1 s, the small-angle solution (sin theta = theta to 2e-5).
  CHECK(moon.y.back() == Approx(0.01 * std::cos(1.0 / std::sqrt(0.5 / 1.62))).epsilon(1e-3));
}

TEST_CASE("an ode's linear model is its Jacobian: the cart-pole at upright, by hand",
          "[models][ode][linearization]") {
  // cart_pole() at rest upright: x'' = (F - m g th) / M, th'' = ((M + m) g th - F) / (M l).
  const std::string text = cart_pole();
  Eigen::MatrixXd A(4, 4), B(4, 1), C(2, 4);
  A << 0, 1, 0, 0,          //
      0, 0, -m * g / M, 0,  //
      0, 0, 0, 1,           //
      0, 0, (M + m) * g / (M * l), 0;
  B << 0, 1.0 / M, 0, -1.0 / (M * l);
  C << 1, 0, 0, 0, 0, 0, 1, 0;
  check_close(built(text, "cart")->linearization(), {A, B, C, Eigen::MatrixXd::Zero(2, 1)}, 1e-6);

  // What `cosim analyze` reads: the plant's model over its states, every input, the output.
  const test::TempDir dir;
  const ScenarioRun run(load_scenario(dir.write("cartpole.yaml", text)));
  const OperatingPoint op = operating_point(run);
  REQUIRE(op.model.states() == 4);
  check_close(op.model.A, A, 1e-6);
  check_close(op.model.B, B, 1e-6);
  CHECK_THAT(run.plant().linearization_notes().at(0),
             Catch::Contains("component 'cart': an ode, linearized by central differences at "
                             "x = 0, v = 0, th = 0, w = 0, F = 0"));
}

TEST_CASE("an ode's right-hand side evaluates its equations and allocates nothing",
          "[models][ode]") {
  const auto cart = built(cart_pole(), "cart");
  CHECK(cart->initial_state() == std::vector<double>{0.0, 0.0, 0.2, 0.0});
  std::vector<double> x{0.1, 0.2, 0.3, 0.4}, u{1.5}, dxdt(4), y(2);
  const long before = test::allocation_count();
  double worst = 0.0;
  for (int i = 0; i < 1000; ++i) {
    x[2] = 0.001 * i;
    u[0] = 2.0 - 0.002 * i;
    cart->derivatives(0.0, x, u, dxdt);
    cart->outputs(0.0, x, u, y);
    const double th = x[2], w = x[3], F = u[0];
    const double a = (F + m * std::sin(th) * (l * w * w - g * std::cos(th))) /
                     (M + m * std::sin(th) * std::sin(th));
    worst = std::max({worst, std::abs(dxdt[0] - x[1]), std::abs(dxdt[1] - a), std::abs(dxdt[2] - w),
                      std::abs(dxdt[3] - (g * std::sin(th) - std::cos(th) * a) / l),
                      std::abs(y[0] - x[0]), std::abs(y[1] - th)});
  }
  CHECK(test::allocation_count() == before);
  CHECK(worst <= 1e-13);
}

TEST_CASE("an ode's linear model at an operating point off zero: the pendulum at 0.3 rad",
          "[models][ode][linearization]") {
  // theta'' = -(g / l) sin(theta) + u / (m l^2): at theta = 0.3, d/dtheta is -(g / l) cos 0.3;
  // the output theta^3 + u there has the slope 3 (0.3)^2 = 0.27 in theta, feedthrough 1.
  // A state at 100 checks the step's scaling: d(z^3)/dz = 3e4 there.
  const std::string text = open_loop(
      "    p:\n      type: ode\n      states: {theta: 0, omega: 0, z: 100}\n      inputs: [u]\n"
      "      parameters: {g: 9.81, l: 0.5, m: 0.2}\n"
      "      derivatives: {theta: omega, omega: -g / l * sin(theta) + u / (m * l^2), z: -z^3}\n"
      "      outputs: {y: theta^3 + u}\n"
      "      operating_point: {theta: 0.3, z: 100}\n",
      "p.u", "p.y");
  const auto p = built(text, "p");
  CHECK(p->has_direct_feedthrough());
  CHECK(p->initial_state() == std::vector<double>{0.0, 0.0, 100.0});
  LinearBlock exact;
  exact.A = Eigen::MatrixXd::Zero(3, 3);
  exact.A(0, 1) = 1.0;
  exact.A(1, 0) = -9.81 / 0.5 * std::cos(0.3);
  exact.A(2, 2) = -3.0e4;
  exact.B = (Eigen::MatrixXd(3, 1) << 0, 1.0 / (0.2 * 0.25), 0).finished();
  exact.C = (Eigen::MatrixXd(1, 3) << 0.27, 0, 0).finished();
  exact.D = Eigen::MatrixXd::Constant(1, 1, 1.0);
  check_close(p->linearization(), exact, 1e-9);
}

TEST_CASE("the DC motor's electrical side as an ode has the dc_motor component's model",
          "[models][ode][linearization]") {
  const std::string text = open_loop(
      "    motor:\n      type: ode\n      states: {i: 0}\n      inputs: [v, w]\n"
      "      parameters: {R: 10.0, L: 8.0e-3, k: 0.05}\n"
      "      derivatives: {i: (v - R * i - k * w) / L}\n      outputs: {torque: k * i, i: i}\n",
      "motor.v", "motor.i");
  const auto ode = built(text, "motor");
  CHECK_FALSE(ode->has_direct_feedthrough());
  check_close(ode->linearization(), DcMotor("m", DcMotorParameters{R, L, k}).linearization(), 1e-6);
}

TEST_CASE("a bad ode is refused with the file, the line, the key and the column",
          "[models][ode][errors]") {
  struct Case {
    std::string derivatives;  // the lines under derivatives:
    std::string key;          // the key path under the component, and the line's needle
    std::string needle;
    std::string reason;
  };
  // The column of `word` in `expression`, 1-based, counted here.
  const auto column = [](const std::string& expression, const std::string& word) {
    return std::to_string(expression.find(word) + 1);
  };
  const std::string unknown = "-g / l * sin(thta)";
  const std::string syntax = "-g / l * + * theta";
  const std::vector<Case> cases = {
      {"        theta: omega\n        omega: " + unknown + "\n", "derivatives.omega", "omega: -g",
       "'" + unknown + "': unknown name 'thta' at column " + column(unknown, "thta") +
           " (did you mean 'theta'?)"},
      {"        theta: omega\n        omega: " + syntax + "\n", "derivatives.omega", "omega: -g",
       "'" + syntax + "': syntax error at column " + column(syntax, "* theta") +
           ": Unexpected operator \"*\""},
      {"        theta: omega\n", "derivatives", "theta: omega",
       "no derivative of state 'omega'"},  // the line of the mapping's first entry
      {"        theta: omega\n        omega: 0\n        omga: 1\n", "derivatives.omga",
       "omga:", "not a state (states: theta, omega)"},
  };
  for (const Case& c : cases) {
    const std::string text = open_loop(
        "    p:\n      type: ode\n      states: {theta: 0, omega: 0}\n"
        "      parameters: {g: 9.81, l: 0.5}\n      inputs: [u]\n"
        "      derivatives:\n" +
            c.derivatives + "      outputs: {theta: theta}\n",
        "p.u", "p.theta");
    INFO(text);
    CHECK_THAT(error_of(text), Catch::Contains(location_of(text, c.needle) + "plant.components.p." +
                                               c.key + ": " + c.reason));
  }
  // Names: a parameter named as a state, the time's name, not a name.
  const auto names_error = [](const std::string& states, const std::string& parameters) {
    return error_of(open_loop("    p:\n      type: ode\n      states: " + states +
                                  "\n      parameters: " + parameters +
                                  "\n      derivatives: {a: 0}\n      outputs: {a: a}\n",
                              "p.a", "p.a"));
  };
  CHECK_THAT(names_error("{a: 0}", "{a: 1}"),
             Catch::Contains("plant.components.p.parameters: 'a' is named twice"));
  CHECK_THAT(names_error("{a: 0}", "{t: 1}"),
             Catch::Contains("plant.components.p.parameters: 't' is the time"));
  CHECK_THAT(names_error("{a: 0}", "{2b: 1}"),
             Catch::Contains("plant.components.p.parameters: '2b' is not a name"));
}
