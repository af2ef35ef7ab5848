// How long a controller's computation takes beyond its fixed computation delay, and what
// its task does when a computation outlasts the next release (docs/timing.md "Execution
// time and overruns"). Job k, released at the task's tick k, computes for delay + a draw of
// `extra` (a pure function of (seed, k), as the release jitter, from a stream of its own);
// its command reaches the hold when it finishes. A job still computing at the next release
// overruns it: under `skip` the releases that come while it computes are dropped, and the
// next job is the first release after it finishes; under `delay` the next job starts when
// it finishes, late, and samples then.
#pragma once

#include <cstdint>

#include "cosim/engine/tick_jitter.hpp"

namespace cosim {

enum class OverrunPolicy { skip, delay };
const char* overrun_policy_name(OverrunPolicy policy);

struct ExecutionSpread {
  TickJitter extra;  // the computation beyond the delay: [0, extra.max_late] ns
  OverrunPolicy overrun = OverrunPolicy::skip;

  bool active() const { return extra.active(); }
  // How much longer than the delay job k computes, ns; 0 when inactive (inline: it is
  // called at every tick).
  SimTime of_job(std::int64_t k) const { return active() ? extra.draw(k, "execution_time") : 0; }
};

// What a task's computations did over a run.
struct TaskOverruns {
  long jobs = 0;         // computations run (the task's controller ticks)
  long overruns = 0;     // jobs still computing at the task's next release
  long skipped = 0;      // releases dropped behind an overrun (skip)
  long late_starts = 0;  // jobs started after their release, behind an overrun (delay)
};

}  // namespace cosim
