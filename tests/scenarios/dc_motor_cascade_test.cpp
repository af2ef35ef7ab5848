// scenarios/dc_motor/cascade.yaml, three controllers at three rates wired by name, against
// the lifted discrete-time model of the whole loop worked out here: the motor over each
// 50 us current-loop period by Eigen's matrix exponential of [[A, B], [0, 0]] h, the three
// Tustin PI laws written out as difference equations, the position loop ticking every 100
// periods and the speed loop every 10, each outer loop's new output read by the inner one
// at the same instant.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>
#include <vector>

#include "cosim/analysis/loop_analysis.hpp"
#include "cosim/analysis/loop_gain.hpp"
#include "cosim/analysis/loop_poles.hpp"
#include "cosim/analysis/multirate_poles.hpp"
#include "cosim/analysis/operating_point.hpp"
#include "cosim/core/error.hpp"
#include "tests/scenarios/finished_run.hpp"
#include "tests/scenarios/tustin_pi.hpp"

using namespace cosim;
using test::TustinPi;

namespace {

const std::string kCascade = COSIM_SOURCE_DIR "/scenarios/dc_motor/cascade.yaml";
// Without the encoder's noise and the current sensor's noise and quantization, the loop is
// linear with piecewise-constant inputs.
const std::vector<std::string> kNoiseless{
    "disturbances.sensor_noise.std=0", "sensors.shunt.noise.std=0", "sensors.shunt.quantization=0"};

// The scenario's numbers: motor, rotor, gains, periods, load.
constexpr double R = 10.0, L = 8.0e-3, k = 0.05, J = 3.5e-7, b = 1.0e-4;
constexpr double h = 5.0e-5;         // current loop period [s]
constexpr int speed_every = 10;      // 2 kHz
constexpr int position_every = 100;  // 200 Hz
constexpr double load_Nm = 2.0e-3;   // from 0.25 s, 5000 current periods in
constexpr long load_from = 5000;
constexpr double position_gain = 30.0;

// The motor over one current-loop period: x(k+1) = Ad x(k) + Bd [v(k); tau_load(k)].
struct MotorStep {
  Eigen::Matrix3d Ad;
  Eigen::Matrix<double, 3, 2> Bd;
};

MotorStep motor_step() {
  Eigen::Matrix<double, 5, 5> M = Eigen::Matrix<double, 5, 5>::Zero();
  M.block<3, 3>(0, 0) << -R / L, 0.0, -k / L, 0.0, 0.0, 1.0, k / J, 0.0, -b / J;
  M.block<3, 2>(0, 3) << 1.0 / L, 0.0, 0.0, 0.0, 0.0, -1.0 / J;  // inputs v, tau_load
  const Eigen::Matrix<double, 5, 5> E = (M * h).exp();
  return {E.block<3, 3>(0, 0), E.block<3, 2>(0, 3)};
}

TustinPi speed_pi() { return {4.2e-3, 1.2, speed_every * h}; }
TustinPi current_pi() { return {50.0, 62500.0, h}; }

struct LiftedRun {
  std::vector<Eigen::Vector3d> x;  // [i, theta, w] at each current-loop tick
  std::vector<double> speed_reference, current_reference, voltage;  // held from each tick on
};

LiftedRun lifted_run(long ticks) {
  const auto [Ad, Bd] = motor_step();
  TustinPi speed = speed_pi(), current = current_pi();
  LiftedRun run;
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  double w_ref = 0.0, i_ref = 0.0;
  for (long n = 0; n <= ticks; ++n) {
    run.x.push_back(x);
    if (n % position_every == 0) w_ref = position_gain * (1.0 - x(1));
    if (n % speed_every == 0) i_ref = speed.update(w_ref - x(2));
    const double v = current.update(i_ref - x(0));
    run.speed_reference.push_back(w_ref);
    run.current_reference.push_back(i_ref);
    run.voltage.push_back(v);
    x = Ad * x + Bd * Eigen::Vector2d(v, n >= load_from ? load_Nm : 0.0);
  }
  return run;
}

// The autonomous loop (set-point 0, no load) over one position period, 5 ms, as a matrix
// on the state [i, theta, w, speed PI's u and e, current PI's u and e] just before a
// position tick: column c is where the recursion takes the c-th unit state. (The loop's
// holds are written at the position tick before anything reads them: no state.)
Eigen::MatrixXd lifted_monodromy() {
  const auto [Ad, Bd] = motor_step();
  Eigen::MatrixXd M(7, 7);
  for (Eigen::Index c = 0; c < 7; ++c) {
    const Eigen::VectorXd start = Eigen::VectorXd::Unit(7, c);
    Eigen::Vector3d x = start.head<3>();
    TustinPi speed = speed_pi(), current = current_pi();
    speed.u = start(3);
    speed.e = start(4);
    current.u = start(5);
    current.e = start(6);
    double w_ref = 0.0, i_ref = 0.0;
    for (int n = 0; n < position_every; ++n) {
      if (n % position_every == 0) w_ref = position_gain * (0.0 - x(1));
      if (n % speed_every == 0) i_ref = speed.update(w_ref - x(2));
      x = Ad * x + Bd.col(0) * current.update(i_ref - x(0));
    }
    M.col(c) << x, speed.u, speed.e, current.u, current.e;
  }
  return M;
}

// Pairs each of `poles` with the nearest unpaired one of `reference` (within tol), and
// returns the reference's poles left unpaired.
Roots pair_poles(const Roots& poles, Roots reference, double tol) {
  for (const std::complex<double>& p : poles) {
    const auto nearest = std::min_element(
        reference.begin(), reference.end(),
        [&](const auto& m, const auto& n) { return std::abs(m - p) < std::abs(n - p); });
    REQUIRE(nearest != reference.end());
    INFO("pole " << p << ", nearest " << *nearest);
    CHECK(std::abs(*nearest - p) <= tol);
    reference.erase(nearest);
  }
  return reference;
}

std::size_t column(const MemoryLog& log, const std::string& name) {
  for (std::size_t i = 0; i < log.state_names.size(); ++i) {
    if (log.state_names[i] == name) return i;
  }
  FAIL("no column " << name);
  return 0;
}

}  // namespace

TEST_CASE("the cascade's three loops at three rates follow the lifted discrete model to 1e-9",
          "[scenarios][cascade]") {
  const test::FinishedRun r = test::run_to_end(kCascade, kNoiseless);
  const MemoryLog& log = r.trace;
  const LiftedRun lifted = lifted_run(std::lround(0.4 / h));
  const std::size_t i = column(log, "motor.i"), w = column(log, "rotor.w");
  const std::size_t u_position = column(log, "u.position"), u_speed = column(log, "u.speed");
  const std::size_t u_current = column(log, "u.current");
  // The observers see the log points (every 1e-4 s) and the ticks: every current-loop tick.
  REQUIRE(log.t_s.size() == lifted.x.size());
  for (std::size_t n = 0; n < log.t_s.size(); ++n) {
    REQUIRE(log.t_s[n] == Approx(static_cast<double>(n) * h).margin(1e-12));
    const Eigen::Vector3d& x = lifted.x[n];
    CHECK(log.y[n] == Approx(x(1)).epsilon(1e-9).margin(1e-12));
    CHECK(log.states[i][n] == Approx(x(0)).epsilon(1e-9).margin(1e-12));
    CHECK(log.states[w][n] == Approx(x(2)).epsilon(1e-9).margin(1e-9));
    // A log point at a tick shows the holds written there.
    CHECK(log.states[u_position][n] ==
          Approx(lifted.speed_reference[n]).epsilon(1e-9).margin(1e-9));
    CHECK(log.states[u_speed][n] ==
          Approx(lifted.current_reference[n]).epsilon(1e-9).margin(1e-12));
    CHECK(log.states[u_current][n] == Approx(lifted.voltage[n]).epsilon(1e-9).margin(1e-9));
    CHECK(log.u[n] == log.states[u_current][n]);  // the plant's command is the current loop's
  }
  CHECK(r.stats.controller_ticks == 81 + 801 + 8001);
}

TEST_CASE("the shipped cascade meets its specs with the encoder's noise, and says how it is wired",
          "[scenarios][cascade]") {
  const test::FinishedRun r = test::run_to_end(kCascade);
  for (const SpecVerdict& v : r.verdicts) {
    INFO(v.spec.metric << " = " << v.value);
    CHECK(v.pass);
  }
  const nlohmann::json loops = controller_report(*r.run).at("loops");
  REQUIRE(loops.size() == 3);
  CHECK(loops[0].at("name") == "position");
  CHECK(loops[0].at("reference") == "setpoint");
  CHECK(!loops[0].contains("command"));
  CHECK(loops[1].at("reference") == "position");
  CHECK(loops[1].at("feedback") == "rotor.w");
  CHECK(loops[2].at("reference") == "speed");
  CHECK(loops[2].at("command") == "v");
  CHECK(loops[2].at("period") == 5.0e-5);
  // The position loop (the first controller) reads the encoder through the sensor: its
  // reading differs from the angle by the noise, std 1e-4 rad.
  const MemoryLog& log = r.trace;
  double sum_squares = 0.0;
  std::size_t n = 0;
  for (std::size_t j = 0; j < log.t_s.size(); ++j) {
    if (std::abs(std::remainder(log.t_s[j], 5.0e-3)) > 1e-9) continue;  // position ticks only
    sum_squares += (log.y_meas[j] - log.y[j]) * (log.y_meas[j] - log.y[j]);
    ++n;
  }
  CHECK(std::sqrt(sum_squares / static_cast<double>(n)) == Approx(1.0e-4).epsilon(0.2));
}

TEST_CASE("the cascade's equilibrium: each loop at rest on the one outside it",
          "[scenarios][cascade][analyze]") {
  // The load's mean over the run, 2 mN m from 0.25 s of 0.4 s. At rest w = 0, k i = tau and
  // v = R i. The current PI holds i at the speed loop's output Kp_s (w_ref - w) + its
  // integral; with the speed PI that holds w at w_ref, theta rests at r = 1. With the speed
  // loop proportional (Ki = 0), w_ref = tau / (k Kp_s) and the position loop's P rests
  // w_ref / Kp_p off the set-point.
  const double tau = load_Nm * 0.15 / 0.4, speed_gain = 4.2e-3;
  for (const bool proportional : {false, true}) {
    INFO((proportional ? "speed P" : "speed PI"));
    const ScenarioRun run(
        load_scenario(kCascade, proportional ? std::vector<std::string>{"controllers.1.Ki=0"}
                                             : std::vector<std::string>{}));
    const OperatingPoint op = operating_point(run);
    REQUIRE(op.state);
    const auto at = [&](const std::string& name) {
      const auto it = std::find(op.state_names.begin(), op.state_names.end(), name);
      REQUIRE(it != op.state_names.end());
      return (*op.state)[it - op.state_names.begin()];
    };
    const double theta = proportional ? 1.0 - tau / (k * speed_gain * position_gain) : 1.0;
    CHECK(at("rotor.theta") == Approx(theta).epsilon(1e-12));
    CHECK(at("rotor.w") == Approx(0.0).margin(1e-12));
    CHECK(at("motor.i") == Approx(tau / k).epsilon(1e-12));
    CHECK(op.inputs[0].value == Approx(R * tau / k).epsilon(1e-12));
    CHECK(op.inputs[1].value == Approx(tau).epsilon(1e-12));
    CHECK(op.inputs[0].source == "holds motor.i at the output of the controller 'speed'");
  }
}

TEST_CASE("a controllers list's wiring errors name the file, the line and the key",
          "[scenarios][cascade]") {
  const auto fails = [](const std::vector<std::string>& overrides) {
    return test::run_to_end(kCascade, overrides);
  };
  CHECK_THROWS_WITH(fails({"controllers.1.reference=current"}),
                    Catch::Contains("cascade.yaml") &&
                        Catch::Contains("controllers.1.reference: 'current' is not a set-point "
                                        "or a controller listed before this one") &&
                        Catch::Contains("known: setpoint, position"));
  CHECK_THROWS_WITH(fails({"controllers.1.command=v"}),
                    Catch::Contains("controllers.2.command: the plant input 'v' is driven by "
                                    "controllers.1 ('speed') already"));
  CHECK_THROWS_WITH(
      fails({"controllers.2.feedback=motor.q"}),
      Catch::Contains("controllers.2.feedback: 'motor.q' is not a sensor or a plant output"));
  CHECK_THROWS_WITH(fails({"controllers.1.name=position"}),
                    Catch::Contains("controllers.1.name: 'position' names a controller already"));
  CHECK_THROWS_WITH(
      fails({"controllers.0.name=setpoint"}),
      Catch::Contains("controllers.0.name: 'setpoint' names the scenario's set-point"));
  CHECK_THROWS_WITH(fails({"controllers.0.name=u.position"}),
                    Catch::Contains("a controller's name is letters, digits and '_'"));
  CHECK_THROWS_WITH(
      fails({"controllers.0={name: position, type: continuous, period: 0.005, num: [30], "
             "den: [1], discretize: none}"}),
      Catch::Contains("controllers.0: an analog controller (discretize: none) runs "
                      "inside the plant"));
  CHECK_THROWS_WITH(fails({"controller={type: pid, period: 0.001, Kp: 1}"}),
                    Catch::Contains("give controller (one) or controllers (a list), not both"));
  CHECK_THROWS_WITH(fails({"specs.0={metric: phase_margin_min, min: 45}"}),
                    Catch::Contains("specs.0.metric: phase_margin_min reads a loop gain, and a "
                                    "cascade has one per loop: name the controller whose loop "
                                    "it is with loop"));
}

TEST_CASE("an outer loop's design from the plant model is refused; its gains are not",
          "[scenarios][cascade]") {
  // A deadbeat position loop would be designed on the motor from v to theta, which is not
  // what it drives (the speed loop's set-point).
  CHECK_THROWS_WITH(
      test::run_to_end(kCascade, {"controllers.0={name: position, type: deadbeat, period: 0.005, "
                                  "closed_loop: {num: [1], den: [1, 0]}}"}),
      Catch::Contains("controllers.0: a 'deadbeat' design needs the plant it acts on: an outer "
                      "loop of a cascade acts on the closed inner loops"));
}

TEST_CASE("an outer controller whose output no later one reads is a warning",
          "[scenarios][cascade]") {
  const Scenario s = load_scenario(kCascade, {"controllers.1.reference=setpoint"});
  REQUIRE(s.warnings.size() == 1);
  CHECK_THAT(s.warnings[0], Catch::Contains("cascade.yaml:") &&
                                Catch::Contains("controllers.0 ('position'): no later controller "
                                                "takes its output as reference"));
  CHECK(s.outer_controllers.size() == 2);
  CHECK(s.controller->name == "current");
}

TEST_CASE(
    "the cascade's closed-loop poles, lifted to the 5 ms common period, are the "
    "eigenvalues of the lifted recursion's monodromy matrix to 1e-9",
    "[scenarios][cascade][multirate]") {
  const ScenarioRun run(load_scenario(kCascade));
  const std::optional<LoopPoles> lifted = loop_poles(run);
  REQUIRE(lifted);
  CHECK(lifted->discrete);
  CHECK(lifted->period_s == 5.0e-3);
  // The motor's three states and one per PI law (the position P has none).
  REQUIRE(lifted->poles.size() == 5);
  const Eigen::VectorXcd eig = lifted_monodromy().eigenvalues();
  // The recursion's PI laws keep both u(k-1) and e(k-1), one more state each than C(z)
  // needs: the two left over are poles at z = 0.
  for (const std::complex<double>& p :
       pair_poles(lifted->poles, Roots(eig.data(), eig.data() + eig.size()), 1e-9)) {
    CHECK(std::abs(p) <= 1e-9);
  }
  CHECK(lifted->stable());
  CHECK(lifted->largest_magnitude() == Approx(0.842172).epsilon(1e-6));
  CHECK_THAT(lifted->verdict(), Catch::StartsWith("closed loop stable (largest |z| = 0.84217"));
  CHECK(!loop_gain(run));  // no one loop's gain: no margins
  // The run's verdict now has both witnesses.
  const test::FinishedRun r = test::run_to_end(kCascade);
  const RunEvaluation e = evaluate_run(*r.run);
  CHECK(e.stability.loop);
  CHECK(e.stability.verdict() == lifted->verdict());
}

TEST_CASE("one controller's lifted poles are its loop's poles", "[scenarios][cascade][multirate]") {
  for (const char* file :
       {"/scenarios/dc_motor/digital_tustin.yaml", "/scenarios/generic/pid_second_order.yaml",
        "/scenarios/antenna/lead_discretization.yaml"}) {
    INFO(file);
    const ScenarioRun run(load_scenario(std::string(COSIM_SOURCE_DIR) + file));
    const std::optional<LoopPoles> single = loop_poles(run);
    const MultirateLoopPoles lifted = multirate_loop_poles(run.linear_loop());
    REQUIRE(single);
    REQUIRE(lifted.poles);
    CHECK(lifted.poles->period_s == single->period_s);
    CHECK(lifted.poles->poles.size() == single->poles.size());
    CHECK(pair_poles(lifted.poles->poles, single->poles, 1e-9).empty());
  }
}

TEST_CASE("the cascade's lifted poles say why they are not there",
          "[scenarios][cascade][multirate]") {
  const auto refusal = [](const std::string& assignment) {
    const ScenarioRun run(load_scenario(kCascade, {assignment}));
    const std::string why = multirate_loop_poles(run.linear_loop()).refusal;
    CHECK(loop_poles(run).has_value() == why.empty());
    return why;
  };
  // Offsets and delays are lifted (tests/scenarios/lifted_timing_test.cpp).
  CHECK(refusal("controllers.1.offset=1.0e-4").empty());
  CHECK(refusal("controllers.2.delay=1.0e-5").empty());
  CHECK(refusal("controllers.0.jitter={max: 1.0e-4}") ==
        "the controller 'position' has tick jitter");
  CHECK(refusal("controllers.1.hold=foh") == "the controller 'speed' has a foh hold");
  // 49999 ns against 0.5 and 5 ms: a common period of 5e6 current-loop ticks.
  CHECK_THAT(refusal("controllers.2.period=4.9999e-5"),
             Catch::Contains("common period spans more than 100000 ticks"));
}

TEST_CASE("a spec on an inner loop reads its reference, feedback and held output",
          "[scenarios][cascade][specs]") {
  // Without the encoder's noise, the lifted model gives every output point's values.
  const test::FinishedRun r = test::run_to_end(kCascade, kNoiseless);
  const LiftedRun lifted = lifted_run(std::lround(0.4 / h));
  REQUIRE(r.trace.t_s.size() == lifted.x.size());
  // docs/metrics.md's definitions: max |u|, max |y - r| from `after` on, and the integral
  // of |r - y| by the trapezoidal rule, over the output points.
  double speed_error = 0.0, current_demand = 0.0, current_iae = 0.0;
  const auto current_error = [&](std::size_t n) {
    return std::abs(lifted.current_reference[n] - lifted.x[n](0));
  };
  for (std::size_t n = 0; n < lifted.x.size(); ++n) {
    current_demand = std::max(current_demand, std::abs(lifted.current_reference[n]));
    if (static_cast<double>(n) * h >= 0.25 - 1e-12)
      speed_error = std::max(speed_error, std::abs(lifted.x[n](2) - lifted.speed_reference[n]));
    if (n > 0) current_iae += (current_error(n - 1) + current_error(n)) * h / 2.0;
  }
  const auto metric = [&](const std::string& label) {
    const std::optional<double> value = find_metric(r.metrics, label);
    REQUIRE(value);
    return *value;
  };
  CHECK(metric("max_abs_u(loop=speed)") == Approx(current_demand).epsilon(1e-9));
  CHECK(metric("disturbance_peak(loop=speed,after=0.25)") == Approx(speed_error).epsilon(1e-7));
  CHECK(metric("iae(loop=current)") == Approx(current_iae).epsilon(1e-7));
  // The speed loop's reference, the position loop's output, changes at every position tick:
  // no step to measure an overshoot against.
  std::vector<std::string> overshoot_specs = kNoiseless;
  overshoot_specs.push_back(
      "specs=[{metric: overshoot_pct, max: 5, loop: speed}, "
      "{metric: overshoot_pct, max: 5, loop: position}]");
  const test::FinishedRun with_overshoot = test::run_to_end(kCascade, overshoot_specs);
  CHECK(std::isnan(*find_metric(with_overshoot.metrics, "overshoot_pct(loop=speed)")));
  // The outermost loop is the scenario's: the set-point against the output.
  CHECK(*find_metric(with_overshoot.metrics, "overshoot_pct(loop=position)") ==
        with_overshoot.metrics.step.overshoot_pct);
  CHECK(std::isfinite(with_overshoot.metrics.step.overshoot_pct));
}

TEST_CASE("a spec's loop must be a controller of the list", "[scenarios][cascade][specs]") {
  const auto fails = [](const std::string& file, const std::vector<std::string>& overrides) {
    return test::run_to_end(file, overrides);
  };
  CHECK_THROWS_WITH(
      fails(kCascade, {"specs.0.loop=torque"}),
      Catch::Contains("cascade.yaml") && Catch::Contains("specs.0.loop") &&
          Catch::Contains("'torque' is not a controller (controllers: position, speed, current)"));
  CHECK_THROWS_WITH(
      fails(COSIM_SOURCE_DIR "/scenarios/antenna/pole_placement.yaml", {"specs.0.loop=speed"}),
      Catch::Contains("specs.0.loop") && Catch::Contains("this scenario has one loop"));
}

TEST_CASE("a frequency-domain spec on a cascade reads the gain of the loop it names",
          "[scenarios][cascade][specs]") {
  const test::FinishedRun r = test::run_to_end(kCascade);
  const LoopAnalysis a = analyze_loop(*r.run);
  REQUIRE(a.cascade_loops.size() == 3);
  for (const CascadeLoopAnalysis& loop : a.cascade_loops) {
    INFO(loop.name);
    REQUIRE(loop.loop_gain);
    const std::optional<double> value =
        find_metric(r.metrics, "phase_margin_min(loop=" + loop.name + ")");
    REQUIRE(value);
    CHECK(*value == Approx(*loop.loop_gain->margins.phase_margin_deg).epsilon(1e-12));
  }
}
