#include "cosim/engine/sim_time.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "cosim/core/error.hpp"
#include "cosim/core/text.hpp"

namespace cosim {

SimTime seconds_to_simtime(double seconds) {
  const double ns = std::round(seconds * static_cast<double>(kNanosecondsPerSecond));
  // 2^63 is exactly representable; anything at or beyond it does not fit.
  constexpr double limit = 9.223372036854775808e18;
  if (!std::isfinite(ns) || ns >= limit || ns < -limit) {
    throw InputError("time " + time_text(seconds) + " s is not representable in nanoseconds");
  }
  return static_cast<SimTime>(ns);
}

PeriodicTask::PeriodicTask(SimTime period, SimTime offset, TickJitter jitter)
    : period_(period), offset_(offset), jitter_(jitter) {
  if (period <= 0) throw InputError("a periodic task needs a period > 0");
  if (offset < 0) throw InputError("a periodic task needs an offset >= 0");
  if (jitter.max_late < 0 || jitter.max_late >= period) {
    throw InputError("a periodic task's jitter must be >= 0 and below its period");
  }
}

std::int64_t PeriodicTask::first_tick_at_or_after(SimTime t) const {
  if (t <= offset_) return 0;
  const SimTime since = t - offset_;
  std::int64_t k = since / period_ + (since % period_ != 0 ? 1 : 0);
  // A late tick k - 1 may still be at or after t (lateness is below one period).
  if (k > 0 && tick(k - 1) >= t) --k;
  return k;
}

}  // namespace cosim
