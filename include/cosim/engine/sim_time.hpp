// Simulation time as an integer count of nanoseconds. Periodic ticks are computed as
// offset + k * period, never accumulated, so multi-rate tasks cannot drift, miss or
// double a sample. Conversions from seconds round to the nearest nanosecond.
#pragma once

#include <cstdint>

#include "cosim/engine/tick_jitter.hpp"

namespace cosim {

inline constexpr SimTime kNanosecondsPerSecond = 1'000'000'000;

// Rounds to the nearest nanosecond; throws InputError when |seconds| is not finite or
// does not fit (about 292 years).
SimTime seconds_to_simtime(double seconds);

inline constexpr double simtime_to_seconds(SimTime t) {
  return static_cast<double>(t) / static_cast<double>(kNanosecondsPerSecond);
}

// A task that fires at offset + k * period (+ its jitter's lateness), k = 0, 1, 2, ...
class PeriodicTask {
 public:
  // period > 0, offset >= 0 and jitter.max_late < period, so that ticks stay in order
  // (throws InputError otherwise).
  PeriodicTask(SimTime period, SimTime offset, TickJitter jitter = {});

  SimTime period() const { return period_; }
  SimTime offset() const { return offset_; }
  const TickJitter& jitter() const { return jitter_; }
  SimTime tick(std::int64_t k) const {
    return offset_ + k * period_ + (jitter_.active() ? jitter_.lateness(k) : 0);
  }
  // The index of the first tick at or after t.
  std::int64_t first_tick_at_or_after(SimTime t) const;

 private:
  SimTime period_;
  SimTime offset_;
  TickJitter jitter_;
};

}  // namespace cosim
