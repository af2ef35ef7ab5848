// Release jitter of a periodic task (docs/timing.md "Sampling jitter"): tick k of a task
// happens late by a draw from the task's distribution, never early, as an interrupt or a
// scheduler releases a control task late. The draw is a pure function of (seed, k)
// (core/counter_random.hpp), so a task's tick times depend on nothing else: not on other
// tasks, the log period, or the number of workers of a sweep.
#pragma once

#include <cstdint>
#include <string_view>

namespace cosim {

using SimTime = std::int64_t;  // ns (sim_time.hpp)

struct TickJitter {
  enum class Distribution {
    none,     // every tick on time
    uniform,  // late by U[0, max_late]
    normal,   // late by N(mean, std^2) truncated to [0, max_late]
  };
  Distribution distribution = Distribution::none;
  SimTime max_late = 0;  // ns, >= 0
  double mean_ns = 0.0;  // normal only
  double std_ns = 0.0;   // normal only, > 0
  std::uint64_t seed = 0;

  bool active() const { return distribution != Distribution::none && max_late > 0; }
  // How late tick k is, ns, in [0, max_late]; 0 without jitter.
  SimTime lateness(std::int64_t k) const { return draw(k, "tick_jitter"); }
  // Draw k of the distribution from the named stream of the seed (another stream, other
  // draws: an execution time's are not its task's jitter), ns in [0, max_late].
  SimTime draw(std::int64_t k, std::string_view stream) const;
};

}  // namespace cosim
