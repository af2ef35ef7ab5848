// Simulation time as an integer count of nanoseconds. Periodic ticks are computed as
// offset + k * period, never accumulated, so multi-rate tasks cannot drift, miss or
// double a sample. Conversions from seconds round to the nearest nanosecond.
#pragma once

#include <cstdint>

namespace cosim {

using SimTime = std::int64_t;  // ns

inline constexpr SimTime kNanosecondsPerSecond = 1'000'000'000;

// Rounds to the nearest nanosecond; throws InputError when |seconds| is not finite or
// does not fit (about 292 years).
SimTime seconds_to_simtime(double seconds);

inline constexpr double simtime_to_seconds(SimTime t) {
  return static_cast<double>(t) / static_cast<double>(kNanosecondsPerSecond);
}

// A task that fires at offset + k * period, k = 0, 1, 2, ...
class PeriodicTask {
 public:
  // period > 0 and offset >= 0 (throws InputError otherwise).
  PeriodicTask(SimTime period, SimTime offset);

  SimTime period() const { return period_; }
  SimTime offset() const { return offset_; }
  SimTime tick(std::int64_t k) const { return offset_ + k * period_; }
  // The index of the first tick at or after t.
  std::int64_t first_tick_at_or_after(SimTime t) const;

 private:
  SimTime period_;
  SimTime offset_;
};

}  // namespace cosim
