// The rotor's hard end stops against closed forms: a ball dropped onto a stop (impact
// times, apex heights, the rest that ends the bounces), a plastic stop that the rotor
// rests on and leaves, with and without Coulomb friction, and the stops' input errors.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "tests/models/mode_runs.hpp"
#include "tests/models/plant_scenarios.hpp"

using namespace cosim;

namespace {

// An open-loop rotor (J = 1 kg m^2, b = 0) from theta = 1 rad at rest: the set-point drives
// `torque`, a constant load of `load_Nm` from t = 0 pulls theta down like gravity.
std::string dropped_rotor(const std::string& rotor_keys, double load_Nm, double duration_s,
                          const std::string& torque = "0.0") {
  return "name: drop\nduration: " + test::number(duration_s) +
         "\nlog_period: 0.0078125\nsolver: {rtol: 1.0e-12, atol: 1.0e-14}\nplant:\n"
         "  components:\n    rotor: {type: rotor, J: 1.0, b: 0.0, " +
         rotor_keys +
         "}\n  connections: []\n  inputs:\n    torque: rotor.torque\n"
         "    tau_load: rotor.tau_load\n  output: rotor.theta\n"
         "  initial_state: {rotor.theta: 1.0}\nsetpoint: " +
         torque +
         "\ndisturbances:\n  inputs:\n    tau_load: {type: step, value: " + test::number(load_Nm) +
         "}\n";
}

// The first log point at or after t_s.
std::size_t row_at(const MemoryLog& trace, double t_s) {
  std::size_t i = 0;
  while (i + 1 < trace.t_s.size() && trace.t_s[i] < t_s - 1e-12) ++i;
  return i;
}

}  // namespace

TEST_CASE("A ball dropped onto a stop bounces at the closed-form times and comes to rest") {
  // theta'' = -a (a = load / J = 2 rad/s^2) from rest at h = 1 rad above theta_min = 0:
  // the first impact at t1 = sqrt(2 h / a) = 1 s with speed v1 = a t1 = 2 rad/s. Impact k
  // leaves at v_k = e^k v1 (e = 0.5), a flight of 2 v_k / a up to the apex e^(2k) h at
  // t_k + v_k / a, so t_(k+1) = t_k + 2 e^k v1 / a, accumulating at t1 + 2 e v1 / (a (1 - e))
  // = 3 s. The rest rule ends it at the first impact whose rebound e^k v1 is not above
  // rest_speed = 0.01 rad/s: e^7 v1 = 0.0156 bounces, e^8 v1 = 0.0078 rests, at t_8.
  const double a = 2.0, h = 1.0, e = 0.5, rest_speed = 0.01;
  const test::ModeRun run = test::run_with_modes(
      dropped_rotor("theta_min: 0.0, restitution: 0.5, rest_speed: 0.01", a, 4.0));
  std::vector<double> impacts_s{std::sqrt(2.0 * h / a)};
  std::vector<double> rebounds{};  // rad/s, after each bounce
  const double v1 = a * impacts_s[0];
  for (double v = e * v1; v > rest_speed; v *= e) {
    rebounds.push_back(v);
    impacts_s.push_back(impacts_s.back() + 2.0 * v / a);
  }
  REQUIRE(rebounds.size() == 7);
  CHECK(impacts_s.back() < 1.0 + 2.0 * e * v1 / (a * (1.0 - e)));

  REQUIRE(run.modes.changes.size() == impacts_s.size());
  for (std::size_t k = 0; k < impacts_s.size(); ++k) {
    INFO("impact " << k + 1);
    CHECK(run.modes.changes[k].component == "rotor");
    CHECK(run.modes.changes[k].what ==
          std::string(k + 1 < impacts_s.size() ? "bounced off theta_min" : "resting at theta_min"));
    CHECK(std::abs(run.modes.changes[k].t_s - impacts_s[k]) <= 1e-9);
  }
  CHECK(run.stats.mode_changes == static_cast<long>(impacts_s.size()));
  CHECK(run.stats.integrator.crossings == static_cast<long>(impacts_s.size()));

  // The apexes fall on log points (multiples of 1/128 s): e^(2k) h at t_k + v_k / a.
  for (std::size_t k = 0; k < rebounds.size(); ++k) {
    const double apex_s = impacts_s[k] + rebounds[k] / a;
    const std::size_t i = row_at(run.trace, apex_s);
    INFO("apex " << k + 1 << " at t = " << apex_s);
    REQUIRE(std::abs(run.trace.t_s[i] - apex_s) <= 1e-12);
    CHECK(std::abs(run.trace.y[i] - std::pow(e, 2.0 * static_cast<double>(k + 1)) * h) <= 1e-9);
  }
  // Between impacts the parabolas, after the last one theta on the stop.
  for (std::size_t i = 0; i < run.trace.t_s.size(); ++i) {
    const double t = run.trace.t_s[i];
    double theta = h - 0.5 * a * t * t;
    for (std::size_t k = 0; k < impacts_s.size() && t >= impacts_s[k]; ++k) {
      const double since_s = t - impacts_s[k];
      theta = k < rebounds.size() ? rebounds[k] * since_s - 0.5 * a * since_s * since_s : 0.0;
    }
    INFO("t = " << t);
    CHECK(std::abs(run.trace.y[i] - theta) <= 1e-9);
  }
  CHECK(run.trace.y.back() == 0.0);
}

TEST_CASE("An elastic upper stop reflects the rotor at the closed-form times") {
  // A load of -2 N m pushes theta up (theta'' = 2) from 1 rad to theta_max = 2 rad: impact
  // at t = 1 s at 2 rad/s, and with restitution 1 every flight back lasts 2 v / a = 2 s,
  // its apex at theta = 2 - v^2 / (2 a) = 1 rad, above theta_min = 0.
  const test::ModeRun run = test::run_with_modes(
      dropped_rotor("theta_min: 0.0, theta_max: 2.0, restitution: 1.0", -2.0, 8.0));
  REQUIRE(run.modes.changes.size() == 4);
  for (std::size_t k = 0; k < 4; ++k) {
    INFO("impact " << k + 1);
    CHECK(run.modes.changes[k].what == std::string("bounced off theta_max"));
    CHECK(std::abs(run.modes.changes[k].t_s - (1.0 + 2.0 * static_cast<double>(k))) <= 1e-9);
  }
  for (std::size_t i = 0; i < run.trace.t_s.size(); ++i) {
    const double t = run.trace.t_s[i];
    const double since_s = t <= 1.0 ? 0.0 : std::fmod(t - 1.0, 2.0);
    const double theta = t <= 1.0 ? 1.0 + t * t : 2.0 - 2.0 * since_s + since_s * since_s;
    INFO("t = " << t);
    CHECK(std::abs(run.trace.y[i] - theta) <= 1e-9);
  }
}

TEST_CASE("A rotor on a plastic stop rests there until the net torque pulls it away") {
  // From h = 1 rad under a = 2 rad/s^2 it lands at t1 = 1 s and rests (restitution 0). The
  // torque ramps from t = 1.5 s (t - 1.5 N m), so the net torque t - 1.5 - 2 pulls away
  // from t = 3.5 s, a crossing; from there theta'' = t - 3.5, theta = (t - 3.5)^3 / 6.
  const test::ModeRun run = test::run_with_modes(
      dropped_rotor("theta_min: 0.0", 2.0, 4.5, "{type: ramp, slope: 1.0, start: 1.5}"));
  REQUIRE(run.modes.changes.size() == 2);
  CHECK(run.modes.changes[0].what == std::string("resting at theta_min"));
  CHECK(std::abs(run.modes.changes[0].t_s - 1.0) <= 1e-9);
  CHECK(run.modes.changes[1].what == std::string("left theta_min"));
  CHECK(std::abs(run.modes.changes[1].t_s - 3.5) <= 1e-9);
  for (std::size_t i = 0; i < run.trace.t_s.size(); ++i) {
    const double t = run.trace.t_s[i];
    const double theta = t <= 1.0 ? 1.0 - t * t : t <= 3.5 ? 0.0 : std::pow(t - 3.5, 3.0) / 6.0;
    INFO("t = " << t);
    CHECK(std::abs(run.trace.y[i] - theta) <= 1e-9);
  }
}

TEST_CASE("A rotor with Coulomb friction leaves a stop only beyond its static friction") {
  // Slipping backward under the load 2.5 N m against coulomb 0.5 N m: theta'' = -2, the
  // same landing at t = 1 s. On the stop it leaves once the net torque t - 1.5 - 2.5 passes
  // static = 1 N m, at t = 5 s; then theta'' = (t - 4) - coulomb = (t - 5) + 0.5, so
  // theta = 0.25 (t - 5)^2 + (t - 5)^3 / 6.
  const test::ModeRun run =
      test::run_with_modes(dropped_rotor("coulomb: 0.5, static: 1.0, theta_min: 0.0", 2.5, 5.5,
                                         "{type: ramp, slope: 1.0, start: 1.5}"));
  REQUIRE(run.modes.changes.size() == 3);
  CHECK(run.modes.changes[0].what == std::string("slipping backward"));
  CHECK(run.modes.changes[0].t_s == 0.0);
  CHECK(run.modes.changes[1].what == std::string("resting at theta_min"));
  CHECK(std::abs(run.modes.changes[1].t_s - 1.0) <= 1e-9);
  CHECK(run.modes.changes[2].what == std::string("left theta_min"));
  CHECK(std::abs(run.modes.changes[2].t_s - 5.0) <= 1e-9);
  for (std::size_t i = 0; i < run.trace.t_s.size(); ++i) {
    const double t = run.trace.t_s[i];
    const double theta = t <= 1.0   ? 1.0 - t * t
                         : t <= 5.0 ? 0.0
                                    : 0.25 * (t - 5.0) * (t - 5.0) + std::pow(t - 5.0, 3.0) / 6.0;
    INFO("t = " << t);
    CHECK(std::abs(run.trace.y[i] - theta) <= 1e-9);
  }
}

TEST_CASE("A rotor refuses end stops that make no sense") {
  const auto scenario = [](const std::string& keys) { return dropped_rotor(keys, 2.0, 1.0); };
  CHECK_THAT(test::error_of(scenario("theta_min: 1.0, theta_max: 1.0")),
             Catch::Contains("rotor 'rotor': theta_min must be below theta_max"));
  CHECK_THAT(test::error_of(scenario("theta_min: 0.0, restitution: 1.5")),
             Catch::Contains("rotor 'rotor': restitution must be in [0, 1]"));
  CHECK_THAT(test::error_of(scenario("theta_max: 2.0, rest_speed: 0.0")),
             Catch::Contains("rotor 'rotor': rest_speed must be > 0"));
  const std::string no_stop = scenario("restitution: 0.5");
  CHECK_THAT(test::error_of(no_stop),
             Catch::Contains(test::location_of(no_stop, "restitution") +
                             "plant.components.rotor.restitution: needs an end stop "
                             "(theta_min or theta_max)"));
  // The initial state is the scenario's plant.initial_state, theta = 1 rad here.
  CHECK_THROWS_WITH(test::run_with_modes(scenario("theta_max: 0.5")),
                    Catch::Contains("rotor 'rotor': plant.initial_state theta = 1 rad is "
                                    "outside the stops [-inf, 0.5] rad"));
}
