// Logging never changes the run (docs/timing.md): log points between events are read off
// CVODE's interpolating polynomial, so what the controllers sample, what they command and
// the state at every tick are the same to the last bit whatever the log period.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "cosim/analysis/run_metrics.hpp"
#include "cosim/assembly/scenario.hpp"
#include "cosim/assembly/scenario_run.hpp"
#include "cosim/engine/sim_time.hpp"

using namespace cosim;

namespace {

// The trace's rows at the controller's ticks (every row of the coarse run is one).
std::vector<std::size_t> rows_at(const MemoryLog& fine, const MemoryLog& ticks) {
  std::vector<std::size_t> rows;
  std::size_t i = 0;
  for (const double t : ticks.t_s) {
    while (i < fine.t_s.size() && fine.t_s[i] < t) ++i;
    REQUIRE(i < fine.t_s.size());
    REQUIRE(fine.t_s[i] == t);
    rows.push_back(i);
  }
  return rows;
}

void check_same_ticks(const std::string& file, const std::string& fine_log,
                      const std::string& tick_log) {
  ScenarioRun fine(
      load_scenario(COSIM_SOURCE_DIR "/scenarios/" + file, {"log_period=" + fine_log}));
  ScenarioRun coarse(
      load_scenario(COSIM_SOURCE_DIR "/scenarios/" + file, {"log_period=" + tick_log}));
  MemoryLog f, c;
  fine.run({&f});
  coarse.run({&c});
  REQUIRE(f.t_s.size() > 5 * c.t_s.size());  // the fine run has log points in between
  const std::vector<std::size_t> rows = rows_at(f, c);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    INFO(file << ": tick at t = " << c.t_s[k] << " s");
    const std::size_t i = rows[k];
    CHECK(f.y[i] == c.y[k]);
    CHECK(f.y_meas[i] == c.y_meas[k]);
    CHECK(f.u[i] == c.u[k]);
    for (std::size_t s = 0; s < c.states.size(); ++s) CHECK(f.states[s][i] == c.states[s][k]);
  }
}

}  // namespace

TEST_CASE("the log period does not change the run at the controller's ticks", "[scenarios]") {
  // Antenna state feedback at T = 0.1 s, logged every 1 ms (as shipped) and only at ticks.
  check_same_ticks("antenna/state_feedback.yaml", "0.001", "0.1");
  // DC motor Tustin loop at T = 1e-4 s, logged every 10 us (as shipped) and at ticks.
  check_same_ticks("dc_motor/digital_tustin.yaml", "1.0e-5", "1.0e-4");
  // With sensor noise: the noise is drawn at the ticks only, so its sequence is the same.
  check_same_ticks("dc_motor/sensor_noise_gaussian.yaml", "1.0e-5", "1.0e-4");
}

namespace {

struct LoggedRun {
  MemoryLog all;                         // every output point: what the metrics see
  MemoryLog rows{/*logged_only=*/true};  // the trace's rows
  RunEvaluation evaluation;
};

// Antenna state feedback (T = 0.1 s, 5 s) logged every 30 ms, so that most ticks fall
// between log points.
LoggedRun run_state_feedback(bool ticks) {
  std::vector<std::string> overrides{"log_period=0.03"};
  if (ticks) overrides.push_back("log.ticks=true");
  ScenarioRun run(
      load_scenario(COSIM_SOURCE_DIR "/scenarios/antenna/state_feedback.yaml", overrides));
  LoggedRun r;
  run.run({&r.all, &r.rows});
  r.evaluation = evaluate_run(run);
  return r;
}

bool on_grid(double t_s, std::int64_t period_ns) {
  return seconds_to_simtime(t_s) % period_ns == 0;
}

}  // namespace

TEST_CASE("the trace has rows at the log points and at the ticks only when asked", "[scenarios]") {
  const LoggedRun plain = run_state_feedback(false);
  const LoggedRun ticks = run_state_feedback(true);
  // Log points 0, 0.03, ..., 4.98 and the end 5; the ticks 0, 0.1, ..., 5 add the 33 of
  // them that are neither a multiple of 0.03 s nor the end.
  REQUIRE(plain.rows.t_s.size() == 168);
  REQUIRE(ticks.rows.t_s.size() == 168 + 33);
  for (std::size_t k = 0; k + 1 < plain.rows.t_s.size(); ++k) {
    CHECK(on_grid(plain.rows.t_s[k], 30'000'000));
  }
  CHECK(plain.rows.t_s.back() == 5.0);
  // The rows at the log points are the same to the last bit with and without the ticks.
  std::size_t j = 0;
  for (std::size_t k = 0; k < ticks.rows.t_s.size(); ++k) {
    const double t = ticks.rows.t_s[k];
    if (!on_grid(t, 30'000'000) && t != 5.0) {
      CHECK(on_grid(t, 100'000'000));  // a tick's row
      continue;
    }
    INFO("log point at t = " << t << " s");
    REQUIRE(j < plain.rows.t_s.size());
    CHECK(plain.rows.t_s[j] == t);
    CHECK(plain.rows.y[j] == ticks.rows.y[k]);
    CHECK(plain.rows.u[j] == ticks.rows.u[k]);
    for (std::size_t s = 0; s < plain.rows.states.size(); ++s)
      CHECK(plain.rows.states[s][j] == ticks.rows.states[s][k]);
    ++j;
  }
  CHECK(j == plain.rows.t_s.size());
  // The observers see every tick either way, and the metrics are computed on them.
  CHECK(plain.all.t_s == ticks.all.t_s);
  CHECK(plain.all.t_s.size() == ticks.rows.t_s.size());
  const RunMetrics& a = plain.evaluation.metrics;
  const RunMetrics& b = ticks.evaluation.metrics;
  for (const std::string& name : spec_metric_names()) {
    INFO(name);
    const double va = metric_value(a, name), vb = metric_value(b, name);
    CHECK(((va == vb) || (std::isnan(va) && std::isnan(vb))));
  }
}
