// The nonlinear blocks and the rotor's Coulomb friction, against closed forms: the times
// of their events (located by CVODE's root finding) and the traces between them.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "tests/allocation_count.hpp"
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

namespace {

// |y - exact(t)| <= 1e-9 |exact(t)| at the log points of the run at times in [from, to]
// (the absolute 1e-9 where exact(t) is below 1); returns how many points were checked.
template <typename Exact>
std::size_t check_relative(const test::ModeRun& run, double from_s, double to_s, Exact exact) {
  std::size_t checked = 0;
  for (std::size_t i = 0; i < run.trace.t_s.size(); ++i) {
    const double t = run.trace.t_s[i];
    if (t < from_s || t > to_s) continue;
    INFO("t = " << t);
    CHECK(std::abs(run.trace.y[i] - exact(t)) <= 1e-9 * std::max(1.0, std::abs(exact(t))));
    ++checked;
  }
  return checked;
}

void check_mode_changes(const test::ModeRun& run,
                        const std::vector<std::pair<double, std::string>>& want) {
  REQUIRE(run.modes.changes.size() == want.size());
  for (std::size_t k = 0; k < want.size(); ++k) {
    INFO("change " << k);
    CHECK(run.modes.changes[k].what == want[k].second);
    CHECK(std::abs(run.modes.changes[k].t_s - want[k].first) <= 1e-9);
  }
}

}  // namespace

TEST_CASE("A rate limiter ramps a step at its rising rate and then lags it by Td") {
  // u = U = 1 from y0 = 0: (u - y) / Td = 1 / 0.02 is above rising = 1.5, so y = rising t
  // until U - y = rising Td, at t1 = (U - rising Td) / rising; then (u - y) / Td is below
  // rising and y' = (U - y) / Td gives y = U - rising Td e^(-(t - t1) / Td).
  const double U = 1.0, rising = 1.5, Td = 0.02;
  const double t1 = (U - rising * Td) / rising;
  const test::ModeRun run =
      test::run_with_modes(open_loop(1.0, "    r: {type: rate_limiter, rising: 1.5, Td: 0.02}\n",
                                     "[]", "    v: r.u\n", "r.y", "{type: step, value: 1.0}"));
  check_mode_changes(run, {{0.0, "rising-limited"}, {t1, "linear"}});
  const auto exact = [&](double t) {
    return t <= t1 ? rising * t : U - rising * Td * std::exp(-(t - t1) / Td);
  };
  CHECK(check_relative(run, 0.0, 1.0, exact) == run.trace.t_s.size());
  CHECK_FALSE(run.stats.solver->exact);
}

TEST_CASE("A rate limiter ramps a falling step at its own falling rate") {
  // From y0 = 2 to u = 0 with falling = -0.7 (not -rising): y = y0 + falling t until
  // u - y = falling Td, at t1 = (y0 + falling Td) / -falling; then y = -falling Td
  // e^(-(t - t1) / Td).
  const double y0 = 2.0, falling = -0.7, Td = 0.05;
  const double t1 = (y0 + falling * Td) / -falling;
  const test::ModeRun run = test::run_with_modes(
      open_loop(3.0, "    r: {type: rate_limiter, rising: 3.0, falling: -0.7, Td: 0.05, y0: 2.0}\n",
                "[]", "    v: r.u\n", "r.y", "{type: step, value: 0.0}"));
  check_mode_changes(run, {{0.0, "falling-limited"}, {t1, "linear"}});
  std::vector<double> expected;
  for (const double t : run.trace.t_s) {
    expected.push_back(t <= t1 ? y0 + falling * t : -falling * Td * std::exp(-(t - t1) / Td));
  }
  test::check_same_trace(run.trace.y, expected);
}

TEST_CASE("A rate limiter passes a ramp slower than its limit with the lag of Td") {
  // u = c t, c = 0.5 below rising = 1: y' = (c t - y) / Td from y = 0 gives
  // y = c (t - Td) + c Td e^(-t / Td), so (u - y) / Td = c (1 - e^(-t / Td)) stays below the
  // limit (no mode change) and y trails u by c Td.
  const double c = 0.5, Td = 0.1;
  const test::ModeRun run =
      test::run_with_modes(open_loop(2.0, "    r: {type: rate_limiter, rising: 1.0, Td: 0.1}\n",
                                     "[]", "    v: r.u\n", "r.y", "{type: ramp, slope: 0.5}"));
  CHECK(run.modes.changes.empty());
  const auto exact = [&](double t) { return c * (t - Td) + c * Td * std::exp(-t / Td); };
  CHECK(check_relative(run, 0.0, 2.0, exact) == run.trace.t_s.size());
  CHECK(std::abs(run.trace.t_s.back() * c - run.trace.y.back() - c * Td) <= 1e-9);
}

TEST_CASE("A rate limiter without Td and falling takes Td = 1 ms and falling = -rising") {
  // u = 0.5, then -0.5 from t = 1, rising = 1: up at 1 until 0.5 - y = 1e-3, at
  // t1 = 0.499; at t = 1, y = 0.5 - 1e-3 e^(-501) and u - y = -1 / Td is below -1: down at
  // -1 until y = -0.5 + 1e-3, at t2 = 1 + (1 - 1e-3 - 1e-3 e^(-501)) = 1.999.
  const test::ModeRun run = test::run_with_modes(
      open_loop(2.5, "    r: {type: rate_limiter, rising: 1.0}\n", "[]", "    v: r.u\n", "r.y",
                "{type: step, value: 0.5}",
                "disturbances:\n  inputs:\n    v: {type: step, value: -1.0, time: 1.0}\n"));
  check_mode_changes(
      run,
      {{0.0, "rising-limited"}, {0.499, "linear"}, {1.0, "falling-limited"}, {1.999, "linear"}});
  const auto exact = [](double t) {
    return t <= 0.499   ? t
           : t <= 1.0   ? 0.5 - 1e-3 * std::exp(-(t - 0.499) / 1e-3)
           : t <= 1.999 ? 0.5 - (t - 1.0)
                        : -0.5 + 1e-3 * std::exp(-(t - 1.999) / 1e-3);
  };
  CHECK(check_relative(run, 0.0, 2.5, exact) == run.trace.t_s.size());
}

TEST_CASE("A backlash on a ramp engages at the closed-form time and then lags by Td") {
  // u = c t from y0 = 0: y holds in the gap until u - y = width / 2, at t_e = width / (2c).
  // Then with s = t - t_e, y' = (u - y - width / 2) / Td = (c s - y) / Td from y = 0: the
  // lag on a ramp, y = c s - c Td (1 - e^(-s / Td)).
  const double c = 0.7, width = 0.4, Td = 0.05;
  const double t_e = width / (2.0 * c);
  const test::ModeRun run =
      test::run_with_modes(open_loop(1.0, "    b: {type: backlash, width: 0.4, Td: 0.05}\n", "[]",
                                     "    v: b.u\n", "b.y", "{type: ramp, slope: 0.7}"));
  check_mode_changes(run, {{t_e, "pushed up"}});
  const auto exact = [&](double t) {
    const double s = std::max(0.0, t - t_e);
    return c * s - c * Td * (1.0 - std::exp(-s / Td));
  };
  CHECK(check_relative(run, 0.0, 1.0, exact) == run.trace.t_s.size());
}

namespace {

// u = c t up to t_r, then c t_r - c (t - t_r): a ramp and, from t_r, one of slope -2c on
// the same input.
test::ModeRun backlash_on_triangle(const std::string& block, double c, double t_r,
                                   double duration_s) {
  return test::run_with_modes(
      open_loop(duration_s, "    b: " + block + "\n", "[]", "    v: b.u\n", "b.y",
                "{type: ramp, slope: " + test::number(c) + "}",
                "disturbances:\n  inputs:\n    v: {type: ramp, slope: " + test::number(-2.0 * c) +
                    ", start: " + test::number(t_r) + "}\n"));
}

}  // namespace

TEST_CASE("A backlash on a reversing ramp lets go and takes up again at closed-form times") {
  // Pushed up from t_e = width / (2c) (the ramp case above): d = u - y - width / 2 =
  // c Td (1 - e^(-s / Td)), s = t - t_e. From t_r, u' = -c: d' = -c - d / Td, so with
  // tau = t - t_r, d = -c Td + (d_r + c Td) e^(-tau / Td) and
  // y = y_r - c tau + (d_r + c Td)(1 - e^(-tau / Td)). d = 0 (y lets go) at
  // tau_d = Td ln((d_r + c Td) / (c Td)), where y_d = y_r - c tau_d + d_r; y holds while
  // u - y_d falls by width at rate c, so it is taken up (pushed down) at
  // t_u = t_r + tau_d + width / c, then y = y_d - c s' + c Td (1 - e^(-s' / Td)), s' = t - t_u.
  const double c = 1.0, width = 0.25, Td = 0.02, t_r = 0.6;
  const double t_e = width / (2.0 * c);
  const auto pushed_up = [&](double t) {
    const double s = t - t_e;
    return c * s - c * Td * (1.0 - std::exp(-s / Td));
  };
  const double y_r = pushed_up(t_r);
  const double d_r = c * t_r - y_r - width / 2.0;
  const double tau_d = Td * std::log((d_r + c * Td) / (c * Td));
  const double t_d = t_r + tau_d;
  const double y_d = y_r - c * tau_d + d_r;
  const double t_u = t_d + width / c;
  const test::ModeRun run =
      backlash_on_triangle("{type: backlash, width: 0.25, Td: 0.02}", c, t_r, 1.2);
  check_mode_changes(run, {{t_e, "pushed up"}, {t_d, "in the gap"}, {t_u, "pushed down"}});
  const auto exact = [&](double t) {
    if (t <= t_e) return 0.0;
    if (t <= t_r) return pushed_up(t);
    if (t <= t_d) {
      const double tau = t - t_r;
      return y_r - c * tau + (d_r + c * Td) * (1.0 - std::exp(-tau / Td));
    }
    if (t <= t_u) return y_d;
    const double s = t - t_u;
    return y_d - c * s + c * Td * (1.0 - std::exp(-s / Td));
  };
  CHECK(check_relative(run, 0.0, 1.2, exact) == run.trace.t_s.size());
}

TEST_CASE("A backlash of zero width is a lag that turns from pushed up to pushed down") {
  // width 0: y' = (u - y) / Td always. From y0 = -0.01 under u = c t,
  // y = c (t - Td) + (y0 + c Td) e^(-t / Td); from t_r (u' = -c) d = u - y obeys
  // d' = -c - d / Td, d = -c Td + (d_r + c Td) e^(-tau / Td), which reaches 0 at
  // tau_0 = Td ln((d_r + c Td) / (c Td)): both corners (at 0) crossed at once, down.
  const double c = 1.0, Td = 0.02, t_r = 0.6, y0 = -0.01;
  const double y_r = c * (t_r - Td) + (y0 + c * Td) * std::exp(-t_r / Td);
  const double d_r = c * t_r - y_r;
  const double t_0 = t_r + Td * std::log((d_r + c * Td) / (c * Td));
  const test::ModeRun run =
      backlash_on_triangle("{type: backlash, width: 0.0, Td: 0.02, y0: -0.01}", c, t_r, 1.0);
  check_mode_changes(run, {{0.0, "pushed up"}, {t_0, "pushed down"}});
  const auto exact = [&](double t) {
    if (t <= t_r) return c * (t - Td) + (y0 + c * Td) * std::exp(-t / Td);
    const double tau = t - t_r;
    return y_r - c * tau + (d_r + c * Td) * (1.0 - std::exp(-tau / Td));
  };
  CHECK(check_relative(run, 0.0, 1.0, exact) == run.trace.t_s.size());
}

TEST_CASE("A rate limiter and a backlash have the lag of Td as their linear model") {
  // The lag 1 / (Td s + 1) of the state y: y' = -y / Td + u / Td, output y.
  const auto scenario = [](const std::string& block) {
    return open_loop(1.0, "    b: " + block + "\n", "[]", "    v: b.u\n", "b.y", "1.0");
  };
  for (const char* block :
       {"{type: rate_limiter, rising: 2.0, Td: 0.25}", "{type: backlash, width: 0.1, Td: 0.25}"}) {
    INFO(block);
    const std::unique_ptr<Component> b = test::built(scenario(std::string(block)), "b");
    const LinearBlock lin = b->linearization();
    REQUIRE(lin.A.size() == 1);
    CHECK(lin.A(0, 0) == -4.0);
    CHECK(lin.B(0, 0) == 4.0);
    CHECK(lin.C(0, 0) == 1.0);
    CHECK(lin.D(0, 0) == 0.0);
    CHECK_FALSE(b->linearization_note().empty());
    CHECK_FALSE(b->has_direct_feedthrough());
  }
}

TEST_CASE("Rate limiters and backlashes refuse bad keys at the key") {
  struct Case {
    std::string block, key, reason;
  };
  const std::vector<Case> cases = {
      {"{type: rate_limiter, rising: 0.0}", "rising", "must be > 0 (got 0.0)"},
      {"{type: rate_limiter, rising: 1.0, falling: 0.5}", "falling", "must be < 0 (got 0.5)"},
      {"{type: rate_limiter, rising: 1.0, Td: -1.0}", "Td", "must be > 0 (got -1.0)"},
      {"{type: backlash, width: -0.1}", "width", "must be >= 0 (got -0.1)"},
      {"{type: backlash, width: 0.1, Td: 0.0}", "Td", "must be > 0 (got 0.0)"},
  };
  for (const Case& c : cases) {
    const std::string text =
        open_loop(1.0, "    b: " + c.block + "\n", "[]", "    v: b.u\n", "b.y", "1.0");
    INFO(c.block);
    CHECK_THAT(test::error_of(text),
               Catch::Contains(test::location_of(text, "    b:") + "plant.components.b." + c.key +
                               ": " + c.reason));
  }
  const std::string missing =
      open_loop(1.0, "    b: {type: backlash}\n", "[]", "    v: b.u\n", "b.y", "1.0");
  CHECK_THAT(test::error_of(missing), Catch::Contains("width"));
}

TEST_CASE("A rate limiter's and a backlash's rates follow their equations and allocate nothing") {
  // Settled at y = 0 for each input u (no crossing flagged), y' from the definitions:
  // rate limiter (rising 2, falling -1, Td 0.25): clamp(u / 0.25, -1, 2);
  // backlash (width 0.2, Td 0.25): 0 for |u| <= 0.1, else (u -+ 0.1) / 0.25.
  struct Point {
    double u, rate_limiter, backlash;
  };
  const std::vector<Point> points = {
      {1.0, 2.0, 3.6}, {0.3, 1.2, 0.8}, {0.05, 0.2, 0.0}, {-0.5, -1.0, -1.6}, {0.0, 0.0, 0.0}};
  const auto scenario = [](const std::string& block) {
    return open_loop(1.0, "    b: " + block + "\n", "[]", "    v: b.u\n", "b.y", "1.0");
  };
  const std::unique_ptr<Component> limiter =
      test::built(scenario("{type: rate_limiter, rising: 2.0, falling: -1.0, Td: 0.25}"), "b");
  const std::unique_ptr<Component> backlash =
      test::built(scenario("{type: backlash, width: 0.2, Td: 0.25}"), "b");
  std::vector<double> x{0.0}, u{0.0}, dxdt{0.0}, y{0.0}, g{0.0, 0.0};
  const std::vector<int> none{0, 0};
  const long before = test::allocation_count();
  double worst = 0.0;
  for (int pass = 0; pass < 100; ++pass) {
    for (const Point& p : points) {
      u[0] = p.u;
      for (Component* block : {limiter.get(), backlash.get()}) {
        block->update_mode(0.0, x, u, none);
        block->derivatives(0.0, x, u, dxdt);
        block->outputs(0.0, x, u, y);
        block->crossings(0.0, x, u, g);
        const double expected = block == limiter.get() ? p.rate_limiter : p.backlash;
        worst = std::max({worst, std::abs(dxdt[0] - expected), std::abs(y[0] - x[0])});
      }
    }
  }
  CHECK(test::allocation_count() == before);
  CHECK(worst <= 1e-15);
}
