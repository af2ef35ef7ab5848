// The real `cosim` executable (COSIM_EXE, defined by the runners that depend on it) run
// through the shell, for the tests of its exit status and output.
#pragma once

#include <filesystem>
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

// The same with `cwd` as the working folder (and `shell`, such as "ulimit -v 500000", run
// before it in the same shell), for the tests of what a command leaves there.
CommandOutcome run_cosim_in(const TempDir& dir, const std::filesystem::path& cwd,
                            const std::string& args, const std::string& shell = "");

}  // namespace cosim::test
