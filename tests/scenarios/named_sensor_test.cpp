// The sensors: section: a controller whose feedback names a sensor reads that plant output
// through it (noise, then quantization), on a path of its own. Checked on
// scenarios/dc_motor/cascade.yaml with the current loop made proportional (Ki = 0), so that
// each of its commands gives back the reading it was computed from:
// v = Kp (i_ref - reading), reading = i_ref - v / Kp.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "cosim/core/error.hpp"
#include "tests/scenarios/finished_run.hpp"
#include "tests/scenarios/trace_column.hpp"

using namespace cosim;
using test::column;

namespace {

const std::string kCascade = COSIM_SOURCE_DIR "/scenarios/dc_motor/cascade.yaml";
constexpr double kCurrentGain = 50.0;                                // V/A, the current loop's Kp
constexpr double kCurrentPeriod = 5.0e-5, kPositionPeriod = 5.0e-3;  // s

// The cascade with a current sensor `shunt` read by the current loop, which is made P.
test::FinishedRun run_with_shunt(const std::string& shunt, std::vector<std::string> overrides) {
  overrides.insert(overrides.end(),
                   {"sensors={shunt: " + shunt + "}", "controllers.2.feedback=shunt",
                    "controllers.2.Ki=0", "specs=[]"});
  return test::run_to_end(kCascade, overrides);
}

// What the current loop read at each of its ticks, from its command.
std::vector<double> current_readings(const MemoryLog& log) {
  const std::span<const double> i_ref = column(log, "u.speed"), v = column(log, "u.current");
  std::vector<double> readings;
  for (std::size_t n = 0; n < log.t_s.size(); ++n) {
    if (std::abs(std::remainder(log.t_s[n], kCurrentPeriod)) > 1e-12) continue;
    readings.push_back(i_ref[n] - v[n] / kCurrentGain);
  }
  return readings;
}

}  // namespace

TEST_CASE("a controller reads its sensor's quantized value of the output it names",
          "[scenarios][sensors]") {
  const double step = 1.0e-3;  // A
  const test::FinishedRun r = run_with_shunt("{output: motor.i, quantization: 1.0e-3}",
                                             {"disturbances.sensor_noise.std=0"});
  const std::span<const double> i = column(r.trace, "motor.i");
  const std::vector<double> readings = current_readings(r.trace);
  REQUIRE(readings.size() == 8001);
  std::size_t n = 0;
  for (std::size_t k = 0; k < r.trace.t_s.size(); ++k) {
    if (std::abs(std::remainder(r.trace.t_s[k], kCurrentPeriod)) > 1e-12) continue;
    INFO("t = " << r.trace.t_s[k]);
    CHECK(readings[n++] == Approx(step * std::round(i[k] / step)).margin(1e-12));
  }
}

TEST_CASE("a sensor's noise is its own: its draws change nothing another controller reads",
          "[scenarios][sensors]") {
  const double noise_std = 2.0e-3;  // A
  const test::FinishedRun noisy =
      run_with_shunt("{output: motor.i, noise: {std: 2.0e-3, seed: 11}}", {});
  const test::FinishedRun quiet = run_with_shunt("{output: motor.i}", {});
  // The current loop's reading errors: the noise, mean 0 and spread noise_std.
  const std::span<const double> i = column(noisy.trace, "motor.i");
  const std::vector<double> readings = current_readings(noisy.trace);
  double sum = 0.0, sum_squares = 0.0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < noisy.trace.t_s.size(); ++k) {
    if (std::abs(std::remainder(noisy.trace.t_s[k], kCurrentPeriod)) > 1e-12) continue;
    const double error = readings[n++] - i[k];
    sum += error;
    sum_squares += error * error;
  }
  const double mean = sum / static_cast<double>(n);
  const double spread = std::sqrt(sum_squares / static_cast<double>(n) - mean * mean);
  CHECK(std::abs(mean) < 4.0 * noise_std / std::sqrt(static_cast<double>(n)));
  CHECK(spread == Approx(noise_std).epsilon(0.05));
  // The position loop reads the encoder through y's sensor: the same draws, whatever the
  // current sensor draws (the trajectories differ, the encoder's noise does not).
  REQUIRE(noisy.trace.t_s.size() == quiet.trace.t_s.size());
  std::size_t position_ticks = 0;
  for (std::size_t k = 0; k < noisy.trace.t_s.size(); ++k) {
    if (std::abs(std::remainder(noisy.trace.t_s[k], kPositionPeriod)) > 1e-12) continue;
    const double a = noisy.trace.y_meas[k] - noisy.trace.y[k];
    const double b = quiet.trace.y_meas[k] - quiet.trace.y[k];
    CHECK(a == Approx(b).margin(1e-14));
    ++position_ticks;
  }
  CHECK(position_ticks == 81);
}

TEST_CASE("the sensors section's errors name the file, the line and the key",
          "[scenarios][sensors]") {
  const auto fails = [](const std::vector<std::string>& overrides) {
    return test::run_to_end(kCascade, overrides);
  };
  CHECK_THROWS_WITH(
      fails({"sensors={shunt: {output: motor.current}}", "controllers.2.feedback=shunt"}),
      Catch::Contains("sensors.shunt.output") &&
          Catch::Contains("'motor.current' is not a plant output (outputs: "));
  CHECK_THROWS_WITH(fails({"sensors={}", "controllers.2.feedback=shnut"}),
                    Catch::Contains("controllers.2.feedback") &&
                        Catch::Contains("'shnut' is not a sensor or a plant output (outputs: "));
  CHECK_THROWS_WITH(fails({"sensors={shunt: {output: motor.i}}", "controllers.2.feedback=shnut"}),
                    Catch::Contains("(sensors: shunt; outputs: "));
  CHECK_THROWS_WITH(fails({"sensors={shunt: {output: motor.i, gain: 2}}"}),
                    Catch::Contains("sensors.shunt") && Catch::Contains("gain"));
  CHECK_THROWS_WITH(fails({"sensors={shunt: {output: motor.i, noise: {std: -1}}}"}),
                    Catch::Contains("sensors.shunt.noise.std") && Catch::Contains("must be in"));
  const Scenario unread = load_scenario(kCascade, {"controllers.2.feedback=motor.i"});
  REQUIRE(unread.warnings.size() == 1);
  CHECK_THAT(unread.warnings[0],
             Catch::Contains("sensors.shunt: no controller's feedback names it"));
}
