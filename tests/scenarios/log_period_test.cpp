// Logging never changes the run (docs/timing.md): log points between events are read off
// CVODE's interpolating polynomial, so what the controllers sample, what they command and
// the state at every tick are the same to the last bit whatever the log period.
#include <catch2/catch.hpp>
#include <cstddef>
#include <string>
#include <vector>

#include "cosim/assembly/scenario.hpp"
#include "cosim/assembly/scenario_run.hpp"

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
  fine.run();
  coarse.run();
  const MemoryLog& f = fine.trace();
  const MemoryLog& c = coarse.trace();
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
