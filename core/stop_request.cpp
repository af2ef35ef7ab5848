#include "cosim/core/stop_request.hpp"

#include <atomic>
#include <csignal>

#include "cosim/core/text.hpp"

namespace cosim {
namespace {

std::atomic<int> pending_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "a signal handler may store only lock-free");

std::string interrupted_text(int signal_number, std::optional<double> time_s) {
  std::string text = "interrupted by " + signal_name(signal_number);
  if (time_s) text += " at t = " + time_text(*time_s) + " s";
  return text;
}

}  // namespace

void request_stop(int signal_number) noexcept {
  int none = 0;
  pending_signal.compare_exchange_strong(none, signal_number, std::memory_order_relaxed);
}

int stop_requested() noexcept { return pending_signal.load(std::memory_order_relaxed); }

void clear_stop_request() noexcept { pending_signal.store(0, std::memory_order_relaxed); }

std::string signal_name(int signal_number) {
  switch (signal_number) {
    case SIGINT:
      return "SIGINT";
    case SIGTERM:
      return "SIGTERM";
    case SIGHUP:
      return "SIGHUP";
    default:
      return "signal " + std::to_string(signal_number);
  }
}

Interrupted::Interrupted(int signal_number, std::optional<double> time_s)
    : Error(interrupted_text(signal_number, time_s)),
      signal_number_(signal_number),
      time_s_(time_s) {}

}  // namespace cosim
