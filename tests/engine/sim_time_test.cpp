#include "cosim/engine/sim_time.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "cosim/core/error.hpp"

using namespace cosim;

TEST_CASE("seconds convert to the nearest nanosecond", "[sim_time]") {
  CHECK(seconds_to_simtime(0.1) == 100'000'000);
  CHECK(seconds_to_simtime(1e-4) == 100'000);
  CHECK(seconds_to_simtime(2.5e-10) == 0);  // rounds half away from zero: 0.25 ns -> 0
  CHECK(seconds_to_simtime(-0.3) == -300'000'000);
  CHECK(simtime_to_seconds(1'500'000'000) == 1.5);
  CHECK_THROWS_AS(seconds_to_simtime(1e300), InputError);
  CHECK_THROWS_AS(seconds_to_simtime(std::nan("")), InputError);
}

TEST_CASE("periodic ticks are offset + k * period, never accumulated", "[sim_time]") {
  const PeriodicTask task(seconds_to_simtime(1e-4), seconds_to_simtime(2e-5));
  CHECK(task.tick(0) == 20'000);
  CHECK(task.tick(1'000'000) == 20'000 + 100'000LL * 1'000'000);
  CHECK(task.first_tick_at_or_after(0) == 0);
  CHECK(task.first_tick_at_or_after(20'000) == 0);
  CHECK(task.first_tick_at_or_after(20'001) == 1);
  CHECK(task.first_tick_at_or_after(120'000) == 1);
  CHECK(task.first_tick_at_or_after(120'001) == 2);
  CHECK_THROWS_AS(PeriodicTask(0, 0), InputError);
  CHECK_THROWS_AS(PeriodicTask(-5, 0), InputError);
  CHECK_THROWS_AS(PeriodicTask(5, -1), InputError);
}
