// Seed case 1, the antenna elevation scenarios, against numbers from outside the engine:
// the closed form of the open-loop step response, and the seed references computed with
// scipy and Octave (tests/data/seed-references.json).
#include <catch2/catch.hpp>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cosim/assembly/scenario.hpp"
#include "cosim/assembly/scenario_run.hpp"
#include "cosim/engine/step_metrics.hpp"
#include "tests/seed_references.hpp"

using namespace cosim;

namespace {

const std::string kScenarios = COSIM_SOURCE_DIR "/scenarios/antenna/";

const nlohmann::json& pole_placement_reference() {
  return test::seed_references().at("antenna").at("pole_placement");
}

// The reference's full-precision gains, as --set overrides of the rounded ones in the file.
std::vector<std::string> full_precision_gains() {
  const auto& ref = pole_placement_reference();
  std::vector<std::string> overrides;
  for (std::size_t i = 0; i < 3; ++i) {
    overrides.push_back("controller.K." + std::to_string(i) + "=" +
                        nlohmann::json(ref.at("K").at(i).get<double>()).dump());
  }
  overrides.push_back("controller.kr=" + nlohmann::json(ref.at("kr").get<double>()).dump());
  return overrides;
}

// The index of the log point at time t_s (log points fall on multiples of the period).
std::size_t row_at(const MemoryLog& log, double t_s) {
  for (std::size_t i = 0; i < log.t_s.size(); ++i) {
    if (std::abs(log.t_s[i] - t_s) < 1e-9) return i;
  }
  FAIL("no log point at t = " << t_s);
  return 0;
}

StepMetrics metrics_of(const MemoryLog& log) {
  return compute_step_metrics(log.t_s, log.r, log.y, log.u);
}

}  // namespace

TEST_CASE("antenna open loop: theta(t) of 2/(s^2 (s+10)(s+12.24))", "[scenarios][antenna]") {
  ScenarioRun run(load_scenario(kScenarios + "open_loop_step.yaml"));
  MemoryLog log;
  run.run({&log});
  REQUIRE(log.t_s.size() > 100);
  const double a = 10.0, b = 12.24, ab = a * b;
  for (std::size_t i = 0; i < log.t_s.size(); ++i) {
    const double t = log.t_s[i];
    // Partial fractions of 2 / (s^2 (s + a) (s + b)), the 1 V step through P(s).
    const double theta =
        2.0 * (t / ab - (a + b) / (ab * ab) + std::exp(-a * t) / (a * a * (b - a)) +
               std::exp(-b * t) / (b * b * (a - b)));
    INFO("t = " << t);
    // 1e-6 absolute: the scenario's rtol 1e-8 and atol 1e-10 keep CVODE's global error
    // orders of magnitude below it on a response of size 0.05.
    CHECK(log.y[i] == Approx(theta).margin(1e-6).epsilon(0.0));
  }
}

TEST_CASE("antenna state feedback with the exact gains matches the sampled reference",
          "[scenarios][antenna]") {
  ScenarioRun run(load_scenario(kScenarios + "state_feedback.yaml", full_precision_gains()));
  MemoryLog log;
  run.run({&log});
  const auto& ref = pole_placement_reference();
  const auto y_ref = ref.at("y_samples_k0_20").get<std::vector<double>>();
  const auto u_ref = ref.at("u_samples_k0_10").get<std::vector<double>>();
  // 1e-6 relative: the reference is the exact ZOH recursion; the engine integrates the
  // plant between samples with rtol 1e-8, far tighter. The margin covers y(0) = 0.
  for (std::size_t k = 0; k < y_ref.size(); ++k) {
    INFO("k = " << k);
    CHECK(log.y[row_at(log, 0.1 * static_cast<double>(k))] ==
          Approx(y_ref[k]).epsilon(1e-6).margin(1e-12));
  }
  // The trace's u at a tick is the command held from that tick on: u(k).
  for (std::size_t k = 0; k < u_ref.size(); ++k) {
    INFO("k = " << k);
    CHECK(log.u[row_at(log, 0.1 * static_cast<double>(k))] == Approx(u_ref[k]).epsilon(1e-6));
  }
}

TEST_CASE("antenna state feedback with the exact gains: continuous step metrics",
          "[scenarios][antenna]") {
  ScenarioRun run(load_scenario(kScenarios + "state_feedback.yaml", full_precision_gains()));
  MemoryLog trace;
  run.run({&trace});
  const StepMetrics m = metrics_of(trace);
  const auto& ref = pole_placement_reference().at("hybrid_continuous_metrics");
  // The engine interpolates linearly between log points 1 ms apart; the chord's error in
  // a crossing time is at most h^2/8 |y''| / |y'|, about 1e-6 s where the crossings
  // happen (|y''| < 1, |y'| > 0.1). 1e-4 s, a tenth of the log period, leaves room for
  // the reference's own grid and still tells the log period's 1 ms apart.
  const double tolerance_s = 1e-4;
  CHECK(m.rise_time == Approx(ref.at("rise_time_10_90").get<double>()).margin(tolerance_s));
  CHECK(m.settling_time_5 ==
        Approx(ref.at("settling_time_5pct").get<double>()).margin(tolerance_s));
  CHECK(m.settling_time_2 ==
        Approx(ref.at("settling_time_2pct").get<double>()).margin(tolerance_s));
}

TEST_CASE("antenna state feedback with the seed's rounded gains settles (5%) near 0.99 s",
          "[scenarios][antenna]") {
  ScenarioRun run(load_scenario(kScenarios + "state_feedback.yaml"));
  MemoryLog trace;
  run.run({&trace});
  // The seed's spec: 5% settling time near 1 s; its design gives 0.99 s. 1% because the
  // file's gains are rounded to 4 decimals.
  CHECK(metrics_of(trace).settling_time_5 == Approx(0.99).epsilon(0.01));
}
