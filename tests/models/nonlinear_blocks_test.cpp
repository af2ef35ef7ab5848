// The nonlinear blocks and the rotor's Coulomb friction, against closed forms: the times
// of their events (located by CVODE's root finding) and the traces between them.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "tests/models/mode_runs.hpp"
#include "tests/models/plant_scenarios.hpp"

using namespace cosim;

namespace {

// An open-loop run: the set-point drives plant input `v`, tight tolerances.
std::string open_loop(double duration_s, const std::string& components,
                      const std::string& connections, const std::string& inputs,
                      const std::string& output, const std::string& setpoint,
                      const std::string& disturbances = "") {
  return "name: blocks\nduration: " + test::number(duration_s) +
         "\nlog_period: 0.01\nsolver: {rtol: 1.0e-12, atol: 1.0e-14}\nplant:\n  components:\n" +
         components + "  connections: " + connections + "\n  inputs:\n" + inputs +
         "  output: " + output + "\nsetpoint: " + setpoint + "\n" + disturbances;
}

}  // namespace

TEST_CASE("A relay around a first-order lag switches at the closed-form times of its limit cycle") {
  // p' = (u - p) / tau, u = +-1 from a relay on e = r - p = -p with hysteresis +-h: p
  // runs between -h and +h, each half period tau ln((1 + h) / (1 - h)); from p = 0 under
  // the relay's initial -1, p first reaches -h at tau ln(1 / (1 - h)).
  const double tau = 0.5, h = 0.1;
  const std::string components =
      "    lag:\n      type: ode\n      states: {p: 0.0}\n      inputs: [u, r]\n"
      "      parameters: {tau: 0.5}\n      derivatives: {p: (u - p) / tau}\n"
      "      outputs: {e: r - p}\n"
      "    relay: {type: relay, on_point: 0.1, off_point: -0.1}\n";
  const test::ModeRun run =
      test::run_with_modes(open_loop(1.0, components, "[lag.e -> relay.u, relay.y -> lag.u]",
                                     "    r: lag.r\n", "lag.e", "{type: step, value: 0.0}"));
  const double first_s = tau * std::log(1.0 / (1.0 - h));
  const double half_period_s = tau * std::log((1.0 + h) / (1.0 - h));
  const auto expected_count = static_cast<std::size_t>((1.0 - first_s) / half_period_s) + 1;
  REQUIRE(run.modes.changes.size() == expected_count);
  for (std::size_t k = 0; k < run.modes.changes.size(); ++k) {
    INFO("switch " << k);
    const test::ModeChangeRecord& change = run.modes.changes[k];
    CHECK(change.component == "relay");
    CHECK(change.what == std::string(k % 2 == 0 ? "on" : "off"));
    CHECK(std::abs(change.t_s - (first_s + static_cast<double>(k) * half_period_s)) <= 1e-9);
  }
  CHECK(run.stats.mode_changes == static_cast<long>(expected_count));
  CHECK(run.stats.integrator.crossings >= static_cast<long>(expected_count));
}

TEST_CASE(
    "A saturation on a ramp reaches its limit at the closed-form time and the lag behind it "
    "follows exactly") {
  // x' = (sat(t) - x) / tau with sat's upper limit 0.3: x = t - tau + tau e^(-t/tau) up to
  // t = 0.3, then x = 0.3 + (x(0.3) - 0.3) e^(-(t - 0.3)/tau).
  const double tau = 0.2, limit = 0.3;
  const std::string components =
      "    limit: {type: saturation, lower: -0.3, upper: 0.3}\n"
      "    lag:\n      type: ode\n      states: {x: 0.0}\n      inputs: [u]\n"
      "      parameters: {tau: 0.2}\n      derivatives: {x: (u - x) / tau}\n"
      "      outputs: {x: x}\n";
  const test::ModeRun run =
      test::run_with_modes(open_loop(1.0, components, "[limit.y -> lag.u]", "    v: limit.u\n",
                                     "lag.x", "{type: ramp, slope: 1.0}"));
  REQUIRE(run.modes.changes.size() == 1);
  CHECK(run.modes.changes[0].what == std::string("above upper"));
  CHECK(std::abs(run.modes.changes[0].t_s - limit) <= 1e-9);
  const double x_at_limit = limit - tau + tau * std::exp(-limit / tau);
  const auto exact = [&](double t) {
    return t <= limit ? t - tau + tau * std::exp(-t / tau)
                      : limit + (x_at_limit - limit) * std::exp(-(t - limit) / tau);
  };
  std::vector<double> expected;
  for (const double t : run.trace.t_s) expected.push_back(exact(t));
  test::check_same_trace(run.trace.y, expected);
}

TEST_CASE("A quantizer and a dead zone on a ramp change at the closed-form times") {
  // The block named b between the ramp u = t and an integrator x' = b.y.
  const auto on_ramp = [](const std::string& block) {
    const std::string components =
        "    b: " + block +
        "\n    lag:\n      type: ode\n      states: {x: 0.0}\n      inputs: [u]\n"
        "      derivatives: {x: u}\n      outputs: {x: x}\n";
    return test::run_with_modes(open_loop(1.0, components, "[b.y -> lag.u]", "    v: b.u\n",
                                          "lag.x", "{type: ramp, slope: 1.0}"));
  };
  SECTION("quantizer: a level at each half step (k + 1/2) q") {
    const test::ModeRun run = on_ramp("{type: quantizer, step: 0.25}");
    // u = t crosses 0.125, 0.375, 0.625, 0.875 in 1 s.
    REQUIRE(run.modes.changes.size() == 4);
    for (std::size_t k = 0; k < 4; ++k) {
      CHECK(std::abs(run.modes.changes[k].t_s - (0.125 + 0.25 * static_cast<double>(k))) <= 1e-9);
    }
    // x = integral of the staircase: 0.25 (t - 0.125) + 0.25 (t - 0.375) + ... at t = 1.
    CHECK(run.trace.y.back() == Approx(0.25 * (0.875 + 0.625 + 0.375 + 0.125)).epsilon(1e-10));
  }
  SECTION("dead zone: zero output until the ramp leaves the zone") {
    const test::ModeRun run = on_ramp("{type: dead_zone, lower: -0.4, upper: 0.4}");
    REQUIRE(run.modes.changes.size() == 1);
    CHECK(std::abs(run.modes.changes[0].t_s - 0.4) <= 1e-9);
    // x = (t - 0.4)^2 / 2 from t = 0.4.
    CHECK(run.trace.y.back() == Approx(0.5 * 0.6 * 0.6).epsilon(1e-10));
  }
}

TEST_CASE("A rotor with Coulomb friction stops at the closed-form time and then sticks") {
  // Torque T from rest: J w' = T - Fc - b w, so w = (T - Fc)/b (1 - e^(-b t/J)); a load
  // torque T from t1 leaves J w' = -Fc - b w, which comes to rest at
  // t1 + (J / b) ln(1 + b w(t1) / Fc); the net torque 0 is within the static friction.
  const double J = 0.01, b = 0.1, Fc = 0.5, T = 1.0, t1 = 0.5;
  const std::string components =
      "    rotor: {type: rotor, J: 0.01, b: 0.1, coulomb: 0.5, static: 0.8}\n";
  const std::string inputs = "    torque: rotor.torque\n    tau_load: rotor.tau_load\n";
  const test::ModeRun run = test::run_with_modes(
      open_loop(1.0, components, "[]", inputs, "rotor.w", "{type: step, value: 1.0}",
                "disturbances:\n  inputs:\n    tau_load: {type: step, value: 1.0, time: 0.5}\n"));
  const double w1 = (T - Fc) / b * (1.0 - std::exp(-b * t1 / J));
  const double t_stop = t1 + J / b * std::log(1.0 + b * w1 / Fc);
  REQUIRE(run.modes.changes.size() == 2);
  CHECK(run.modes.changes[0].t_s == 0.0);
  CHECK(run.modes.changes[0].what == std::string("slipping forward"));
  CHECK(run.modes.changes[1].what == std::string("stuck"));
  CHECK(std::abs(run.modes.changes[1].t_s - t_stop) <= 1e-9);
  for (std::size_t i = 0; i < run.trace.t_s.size(); ++i) {
    const double t = run.trace.t_s[i];
    const double w = t <= t1       ? (T - Fc) / b * (1.0 - std::exp(-b * t / J))
                     : t <= t_stop ? (w1 + Fc / b) * std::exp(-b * (t - t1) / J) - Fc / b
                                   : 0.0;
    INFO("t = " << t);
    CHECK(std::abs(run.trace.y[i] - w) <= 1e-9 * (T - Fc) / b);
  }
}

TEST_CASE("A rotor driven below its static friction does not move") {
  const std::string components =
      "    rotor: {type: rotor, J: 0.01, b: 0.1, coulomb: 0.5, static: 0.8}\n";
  const test::ModeRun run = test::run_with_modes(
      open_loop(1.0, components, "[]", "    torque: rotor.torque\n    tau_load: rotor.tau_load\n",
                "rotor.w", "{type: step, value: 0.7}"));
  REQUIRE(run.modes.changes.size() == 1);
  CHECK(run.modes.changes[0].what == std::string("stuck"));
  for (const double w : run.trace.y) CHECK(w == 0.0);
}

TEST_CASE("Nonlinear blocks refuse thresholds in the wrong order") {
  const auto scenario = [](const std::string& block) {
    return open_loop(1.0, "    b: " + block + "\n", "[]", "    v: b.u\n", "b.y", "1.0");
  };
  CHECK_THAT(test::error_of(scenario("{type: saturation, lower: 1.0, upper: -1.0}")),
             Catch::Contains("saturation 'b': lower must be below upper"));
  CHECK_THAT(test::error_of(scenario("{type: dead_zone, lower: 0.0, upper: 0.0}")),
             Catch::Contains("dead zone 'b': lower must be below upper"));
  CHECK_THAT(test::error_of(scenario("{type: relay, on_point: -0.1, off_point: 0.1}")),
             Catch::Contains("relay 'b': off_point must be below on_point"));
  CHECK_THAT(test::error_of(scenario("{type: quantizer, step: 0.0}")), Catch::Contains("step"));
}
