#include "tests/cosim_command.hpp"

#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <cstdlib>

namespace cosim::test {

CommandOutcome run_cosim(const TempDir& dir, const std::string& args) {
  return run_cosim_in(dir, std::filesystem::current_path(), args);
}

CommandOutcome run_cosim_in(const TempDir& dir, const std::filesystem::path& cwd,
                            const std::string& args, const std::string& shell) {
  const auto out = dir.path() / "stdout.txt";
  const auto err = dir.path() / "stderr.txt";
  const std::string command = "cd '" + cwd.string() + "' && " +
                              (shell.empty() ? "" : shell + "; ") + "'" + COSIM_EXE + "' " + args +
                              " > '" + out.string() + "' 2> '" + err.string() + "'";
  const int status = std::system(command.c_str());
  REQUIRE(WIFEXITED(status));
  return {WEXITSTATUS(status), read_text(err), read_text(out)};
}

}  // namespace cosim::test
