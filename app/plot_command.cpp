#include "app/plot_command.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <vector>

#include "app/analyze_scripts.hpp"
#include "app/plot_scripts.hpp"
#include "cosim/core/error.hpp"

extern char** environ;

namespace cosim {

namespace {

// The first executable `name` in PATH's folders, as a shell would find it.
std::filesystem::path find_on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::istringstream folders(path ? path : "");
  for (std::string folder; std::getline(folders, folder, ':');) {
    const std::filesystem::path candidate =
        std::filesystem::path(folder.empty() ? "." : folder) / name;
    std::error_code ec;
    if (std::filesystem::is_regular_file(candidate, ec) && ::access(candidate.c_str(), X_OK) == 0) {
      return candidate;
    }
  }
  throw InputError(name + ": not found on PATH; install it to plot (Debian: gnuplot-nox)");
}

// Owns the spawn actions so that they are destroyed on every path.
class SpawnActions {
 public:
  SpawnActions() { posix_spawn_file_actions_init(&actions_); }
  ~SpawnActions() { posix_spawn_file_actions_destroy(&actions_); }
  SpawnActions(const SpawnActions&) = delete;
  SpawnActions& operator=(const SpawnActions&) = delete;
  posix_spawn_file_actions_t* get() { return &actions_; }

 private:
  posix_spawn_file_actions_t actions_;
};

void print_figures(std::ostream& out, const std::filesystem::path& dir, const std::string& script,
                   const std::vector<std::string>& figures) {
  out << "plotted    ";
  for (const std::string& figure : figures) out << " " << (dir / figure).string() << ".png/.svg";
  out << " (" << (dir / script).string() << ")\n";
}

}  // namespace

void run_gnuplot(const std::filesystem::path& dir, const std::string& script) {
  const std::filesystem::path gnuplot = find_on_path("gnuplot");
  // The script names its data relative to the folder, so gnuplot runs in it; arguments
  // go to gnuplot as they are, with no shell to interpret them.
  SpawnActions actions;
  if (const int e = posix_spawn_file_actions_addchdir_np(actions.get(), dir.c_str())) {
    throw Error("gnuplot: cannot prepare to run in " + dir.string() + ": " + std::strerror(e));
  }
  std::string program = gnuplot.string();
  std::string argument = script;
  std::vector<char*> argv{program.data(), argument.data(), nullptr};
  pid_t pid = 0;
  if (const int e =
          posix_spawn(&pid, program.c_str(), actions.get(), nullptr, argv.data(), environ)) {
    throw Error(program + ": cannot start: " + std::strerror(e));
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR)
      throw Error("gnuplot: cannot wait for it: " + std::string(std::strerror(errno)));
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    const std::string how = WIFEXITED(status) ? "exit status " + std::to_string(WEXITSTATUS(status))
                                              : "signal " + std::to_string(WTERMSIG(status));
    throw Error("gnuplot failed on " + (dir / script).string() + " (" + how + ")");
  }
}

void plot_response(const std::filesystem::path& dir, std::ostream& out) {
  const std::string script = write_response_script(dir);
  run_gnuplot(dir, script);
  print_figures(out, dir, script, {"response"});
}

void plot_compare(const std::filesystem::path& dir, std::ostream& out) {
  const std::string script = write_compare_script(dir);
  run_gnuplot(dir, script);
  print_figures(out, dir, script, {"compare", "compare_metrics"});
}

void plot_analyze(const std::filesystem::path& dir, std::ostream& out) {
  const std::string script = write_analyze_script(dir);
  run_gnuplot(dir, script);
  print_figures(out, dir, script, {"pole_zero", "bode", "root_locus"});
}

int plot_command(const std::filesystem::path& dir, std::ostream& out) {
  const bool compare = std::filesystem::exists(dir / "compare.csv");
  const bool response = std::filesystem::exists(dir / "trace.csv");
  const bool analysis = std::filesystem::exists(dir / "analysis.json");
  if (!compare && !response && !analysis) {
    throw InputError(dir.string() + ": no trace.csv, compare.csv or analysis.json to plot");
  }
  if (response) plot_response(dir, out);
  if (compare) plot_compare(dir, out);
  if (analysis) plot_analyze(dir, out);
  return 0;
}

}  // namespace cosim
