// Progress of a long command on a terminal: one line, rewritten in place as work items
// finish ("compare variants: 3/12 done, 4.2 s elapsed, about 12.6 s left"). Written
// only when the stream is a terminal: a log file or a pipe gets nothing.
#pragma once

#include <chrono>
#include <cstddef>
#include <mutex>
#include <ostream>
#include <string>

namespace cosim {

// The line for `done` of `total` items after elapsed_s, with ", N failed" when some
// failed; the estimate assumes the items left take as long on average as the ones done.
std::string progress_text(const std::string& what, std::size_t done, std::size_t total,
                          double elapsed_s, std::size_t failed = 0);

class Progress {
 public:
  // terminal: where the line goes, or nullptr for none.
  Progress(std::string what, std::size_t total, std::ostream* terminal);
  // Thread-safe: called by whichever worker finished an item. The last one ends the line.
  void item_done(bool failed = false);

 private:
  std::string what_;
  std::size_t total_;
  std::ostream* terminal_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::mutex mutex_;
  std::size_t done_ = 0;
  std::size_t failed_ = 0;
};

// &std::cerr when stderr is a terminal, else nullptr.
std::ostream* stderr_if_terminal();

}  // namespace cosim
