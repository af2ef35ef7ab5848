// The progress line: its text, and that the last item ends the line.
#include "app/progress.hpp"

#include <catch2/catch.hpp>
#include <sstream>

using namespace cosim;

TEST_CASE("the progress line counts the items done and extrapolates the time left", "[progress]") {
  // 3 items in 4.2 s: 1.4 s each, 9 left -> 12.6 s.
  CHECK(progress_text("compare variants", 3, 12, 4.2) ==
        "compare variants: 3/12 done, 4.2 s elapsed, about 12.6 s left");
  CHECK(progress_text("compare variants", 0, 5, 0.0) ==
        "compare variants: 0/5 done, 0.0 s elapsed, about 0.0 s left");
}

TEST_CASE("progress rewrites one line per item and ends it after the last", "[progress]") {
  std::ostringstream terminal;
  Progress progress("runs", 2, &terminal);
  progress.item_done();
  CHECK(terminal.str().rfind("\rruns: 1/2 done, ", 0) == 0);
  CHECK(terminal.str().find('\n') == std::string::npos);
  progress.item_done();
  CHECK(terminal.str().find("\rruns: 2/2 done, ") != std::string::npos);
  CHECK(terminal.str().back() == '\n');
}
