// The trace's columns beyond the states: each controller's reading of its feedback in a
// cascade (y_meas.NAME) and the plant outputs log.outputs names. Checked on
// scenarios/dc_motor/cascade.yaml against what the columns must equal by construction: the
// exact reading is the state at the controller's ticks, the sensed one what the command was
// computed from (the current loop made proportional: v = Kp (i_ref - reading)), the
// motor's torque k i.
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
const std::string kDiscrete = COSIM_SOURCE_DIR "/scenarios/discrete/free_and_forced.yaml";
constexpr double kCurrentGain = 50.0;                             // V/A, the current loop's Kp
constexpr double kTorqueConstant = 0.05;                          // N m/A, the motor's k
constexpr double kSpeedPeriod = 5.0e-4, kCurrentPeriod = 5.0e-5;  // s

bool on_tick(double t_s, double period_s) {
  return std::abs(std::remainder(t_s, period_s)) < 1e-12;
}

}  // namespace

TEST_CASE("a cascade's trace has what each controller read at its last tick",
          "[scenarios][trace]") {
  const test::FinishedRun r = test::run_to_end(kCascade, {"controllers.2.Ki=0", "specs=[]"});
  const MemoryLog& log = r.trace;
  const std::span<const double> w = column(log, "rotor.w");
  const std::span<const double> i_ref = column(log, "u.speed"), v = column(log, "u.current");
  const std::span<const double> position = column(log, "y_meas.position");
  const std::span<const double> speed = column(log, "y_meas.speed");
  const std::span<const double> current = column(log, "y_meas.current");
  std::size_t speed_ticks = 0, current_ticks = 0;
  double last_speed = 0.0;
  for (std::size_t n = 0; n < log.t_s.size(); ++n) {
    INFO("t = " << log.t_s[n]);
    // The position loop reads plant.output through the scenario's sensor: the trace's y_meas.
    CHECK(position[n] == log.y_meas[n]);
    if (on_tick(log.t_s[n], kSpeedPeriod)) {
      CHECK(speed[n] == w[n]);  // read exactly, at the tick
      last_speed = speed[n];
      ++speed_ticks;
    } else {
      CHECK(speed[n] == last_speed);  // held until the next tick
    }
    if (on_tick(log.t_s[n], kCurrentPeriod)) {
      // The shunt's reading with its noise: what the proportional command came from.
      CHECK(current[n] == Approx(i_ref[n] - v[n] / kCurrentGain).margin(1e-12));
      ++current_ticks;
    }
  }
  CHECK(speed_ticks == 801);
  CHECK(current_ticks == 8001);
  // The shunt's noise (std 2e-3 A) is in the current loop's reading, not in the state.
  const std::span<const double> i = column(log, "motor.i");
  double sum_squares = 0.0;
  for (std::size_t n = 0; n < log.t_s.size(); ++n) sum_squares += std::pow(current[n] - i[n], 2);
  CHECK(std::sqrt(sum_squares / static_cast<double>(log.t_s.size())) ==
        Approx(2.0e-3).epsilon(0.05));
}

TEST_CASE("log.outputs writes plant outputs that are not states as columns of the trace",
          "[scenarios][trace]") {
  const test::FinishedRun r = test::run_to_end(kCascade, {"log={outputs: [motor.torque]}"});
  const std::span<const double> torque = column(r.trace, "motor.torque");
  const std::span<const double> i = column(r.trace, "motor.i");
  REQUIRE(r.trace.state_names.back() == "motor.torque");
  for (std::size_t n = 0; n < r.trace.t_s.size(); ++n) {
    INFO("t = " << r.trace.t_s[n]);
    CHECK(torque[n] == Approx(kTorqueConstant * i[n]).margin(1e-15));
  }
}

TEST_CASE("log.outputs' errors name the file, the key and the reason", "[scenarios][trace]") {
  const auto fails = [](const std::string& file, const std::string& outputs) {
    return test::run_to_end(file, {"log={outputs: " + outputs + "}"});
  };
  CHECK_THROWS_WITH(fails(kCascade, "[motor.tork]"),
                    Catch::Contains("log.outputs") &&
                        Catch::Contains("'motor.tork' is not a plant output (outputs: "));
  CHECK_THROWS_WITH(fails(kCascade, "[motor.i]"),
                    Catch::Contains("log.outputs") && Catch::Contains("is a state"));
  CHECK_THROWS_WITH(fails(kCascade, "[motor.torque, motor.torque]"),
                    Catch::Contains("'motor.torque' is named twice"));
  CHECK_THROWS_WITH(fails(kCascade, "motor.torque"),
                    Catch::Contains("log.outputs") && Catch::Contains("expected a list"));
  CHECK_THROWS_WITH(fails(kDiscrete, "[y]"), Catch::Contains("log.outputs") &&
                                                 Catch::Contains("does not apply to a discrete"));
}
