// The real `cosim` executable (COSIM_EXE, defined by the runners that depend on it) run
// through the shell, for the tests of its exit status and output.
#pragma once

#include <string>

#include "tests/temp_dir.hpp"

namespace cosim::test {

struct CommandOutcome {
  int exit_status;
  std::string stderr_text;
  std::string stdout_text;
};

// Runs `cosim ARGS` (ARGS as the shell reads them); stdout and stderr go through files in
// `dir`. Fails the test when the command does not exit normally.
CommandOutcome run_cosim(const TempDir& dir, const std::string& args);

}  // namespace cosim::test
