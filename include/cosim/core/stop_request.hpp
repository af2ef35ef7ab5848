// A request to stop the runs in progress early: Ctrl-C or a termination signal, delivered
// to the command line's handler, which only records it (an atomic store is all a signal
// handler may do). The simulator polls it at every event and log point and stops by
// throwing Interrupted, so that every temporary file is removed on the way out and the
// command can keep what finished.
#pragma once

#include <optional>
#include <string>

#include "cosim/core/error.hpp"

namespace cosim {

// Async-signal-safe. signal_number > 0; the first request is kept.
void request_stop(int signal_number) noexcept;
// The signal of the pending request, 0 when there is none.
int stop_requested() noexcept;
// Forgets the request (for a test that raises one).
void clear_stop_request() noexcept;

// "SIGINT", "SIGTERM", "SIGHUP", or "signal N".
std::string signal_name(int signal_number);

// A run stopped by a stop request: not a failure of the simulation (exit 128 + signal).
class Interrupted : public Error {
 public:
  Interrupted(int signal_number, std::optional<double> time_s);
  int signal_number() const { return signal_number_; }
  std::optional<double> time_s() const { return time_s_; }  // where the run stopped

 private:
  int signal_number_;
  std::optional<double> time_s_;
};

// Throws Interrupted at time_s when a stop was requested. Cheap: one relaxed atomic load,
// and inline, as the simulator calls it at every event and log point.
inline void throw_if_stop_requested(std::optional<double> time_s) {
  if (const int signal_number = stop_requested()) throw Interrupted(signal_number, time_s);
}

}  // namespace cosim
