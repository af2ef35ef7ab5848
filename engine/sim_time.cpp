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

PeriodicTask::PeriodicTask(SimTime period, SimTime offset) : period_(period), offset_(offset) {
  if (period <= 0) throw InputError("a periodic task needs a period > 0");
  if (offset < 0) throw InputError("a periodic task needs an offset >= 0");
}

std::int64_t PeriodicTask::first_tick_at_or_after(SimTime t) const {
  if (t <= offset_) return 0;
  const SimTime since = t - offset_;
  return since / period_ + (since % period_ != 0 ? 1 : 0);
}

}  // namespace cosim
