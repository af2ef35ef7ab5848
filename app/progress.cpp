#include "app/progress.hpp"

#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <utility>

namespace cosim {

std::string progress_text(const std::string& what, std::size_t done, std::size_t total,
                          double elapsed_s, std::size_t failed) {
  char times[96];
  const double left_s =
      done > 0 ? elapsed_s / static_cast<double>(done) * static_cast<double>(total - done) : 0.0;
  std::snprintf(times, sizeof times, "%.1f s elapsed, about %.1f s left", elapsed_s, left_s);
  const std::string failures = failed > 0 ? ", " + std::to_string(failed) + " failed" : "";
  return what + ": " + std::to_string(done) + "/" + std::to_string(total) + " done" + failures +
         ", " + times;
}

Progress::Progress(std::string what, std::size_t total, std::ostream* terminal)
    : what_(std::move(what)), total_(total), terminal_(terminal) {}

void Progress::item_done(bool failed) {
  if (!terminal_) return;
  const std::lock_guard<std::mutex> lock(mutex_);
  ++done_;
  if (failed) ++failed_;
  const double elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  // "\r" returns to the line's start and "\033[K" clears what a longer line left there.
  *terminal_ << "\r" << progress_text(what_, done_, total_, elapsed_s, failed_) << "\033[K"
             << (done_ == total_ ? "\n" : "") << std::flush;
}

std::ostream* stderr_if_terminal() { return ::isatty(STDERR_FILENO) != 0 ? &std::cerr : nullptr; }

}  // namespace cosim
