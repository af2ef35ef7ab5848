#include "app/plot_command.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <vector>

#include "app/analyze_scripts.hpp"
#include "app/plot_scripts.hpp"
#include "cosim/core/error.hpp"

extern char** environ;

namespace cosim {

namespace {

// The first executable `name` in PATH's folders, as a shell would find it.
std::optional<std::filesystem::path> find_on_path(const std::string& name) {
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
  return std::nullopt;
}

const char* const kGnuplotMissing =
    "gnuplot: not found on PATH; install it to plot (Debian: gnuplot-nox)";

std::filesystem::path gnuplot_program() {
  const auto gnuplot = find_on_path("gnuplot");
  if (!gnuplot) throw InputError(kGnuplotMissing);
  return *gnuplot;
}

// The ends of a pipe, closed on every path; both close on exec, so that only the dup2
// of the spawn actions hands one to the child.
class Pipe {
 public:
  Pipe() {
    if (::pipe2(ends_, O_CLOEXEC) != 0) {
      throw Error("gnuplot: cannot make a pipe for its messages: " +
                  std::string(std::strerror(errno)));
    }
  }
  ~Pipe() {
    close_read();
    close_write();
  }
  Pipe(const Pipe&) = delete;
  Pipe& operator=(const Pipe&) = delete;
  int read_end() const { return ends_[0]; }
  int write_end() const { return ends_[1]; }
  void close_read() { close(ends_[0]); }
  void close_write() { close(ends_[1]); }

  // Everything written into the pipe until its last writer closes it.
  std::string read_all() {
    std::string text;
    char buffer[4096];
    while (true) {
      const ssize_t n = ::read(ends_[0], buffer, sizeof buffer);
      if (n > 0) {
        text.append(buffer, static_cast<std::size_t>(n));
      } else if (n == 0 || errno != EINTR) {
        return text;
      }
    }
  }

 private:
  static void close(int& fd) {
    if (fd >= 0) ::close(fd);
    fd = -1;
  }
  int ends_[2] = {-1, -1};
};

// gnuplot's messages in one line: its lines, trimmed, joined with " | ".
std::string one_line(const std::string& messages) {
  std::istringstream lines(messages);
  std::string joined_lines;
  for (std::string line; std::getline(lines, line);) {
    line.erase(0, line.find_first_not_of(" \t\r^"));
    line.erase(line.find_last_not_of(" \t\r") + 1);
    if (!line.empty()) joined_lines += (joined_lines.empty() ? "" : " | ") + line;
  }
  return joined_lines;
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

bool can_draw_figures(const std::string& what) {
  if (find_on_path("gnuplot")) return true;
  std::cerr << "cosim: warning: " << what << " skipped: " << kGnuplotMissing << "\n";
  return false;
}

void run_gnuplot(const std::filesystem::path& dir, const std::string& script) {
  const std::filesystem::path gnuplot = gnuplot_program();
  // The script names its data relative to the folder, so gnuplot runs in it; arguments
  // go to gnuplot as they are, with no shell to interpret them. Its messages (warnings
  // too) come back through a pipe instead of the terminal: they belong in the error
  // when it fails, and nowhere when it draws the figures.
  SpawnActions actions;
  Pipe messages;
  if (const int e = posix_spawn_file_actions_addchdir_np(actions.get(), dir.c_str())) {
    throw Error("gnuplot: cannot prepare to run in " + dir.string() + ": " + std::strerror(e));
  }
  if (const int e =
          posix_spawn_file_actions_adddup2(actions.get(), messages.write_end(), STDERR_FILENO)) {
    throw Error("gnuplot: cannot prepare its messages' pipe: " + std::string(std::strerror(e)));
  }
  std::string program = gnuplot.string();
  std::string argument = script;
  std::vector<char*> argv{program.data(), argument.data(), nullptr};
  pid_t pid = 0;
  if (const int e =
          posix_spawn(&pid, program.c_str(), actions.get(), nullptr, argv.data(), environ)) {
    throw Error(program + ": cannot start: " + std::strerror(e));
  }
  messages.close_write();  // the child holds the only writer: its exit ends the text
  const std::string text = messages.read_all();
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR)
      throw Error("gnuplot: cannot wait for it: " + std::string(std::strerror(errno)));
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    const std::string how = WIFEXITED(status) ? "exit status " + std::to_string(WEXITSTATUS(status))
                                              : "signal " + std::to_string(WTERMSIG(status));
    const std::string said = one_line(text);
    throw Error("gnuplot failed on " + (dir / script).string() + " (" + how + ")" +
                (said.empty() ? "" : ": " + said));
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

void plot_sweep(const std::filesystem::path& dir, std::ostream& out) {
  const std::vector<std::string> figures = write_sweep_script(dir);
  run_gnuplot(dir, "sweep.gp");
  print_figures(out, dir, "sweep.gp", figures);
}

void plot_analyze(const std::filesystem::path& dir, std::ostream& out) {
  const std::vector<std::string> figures = write_analyze_script(dir);
  run_gnuplot(dir, "analyze.gp");
  print_figures(out, dir, "analyze.gp", figures);
}

namespace {

// Draws from a folder's files, which may have been edited or cut since cosim wrote them: a
// JSON file without the keys (or the types) the figures read is refused as the bad input it
// is, naming the file. `what` names the JSON files that figure reads.
template <typename Plot>
void plot_from(const std::filesystem::path& dir, const std::string& what, Plot plot) {
  try {
    plot();
  } catch (const nlohmann::json::exception& e) {
    throw InputError((dir / what).string() + ": not as cosim writes it: " + e.what());
  }
}

}  // namespace

int plot_command(const std::filesystem::path& dir, std::ostream& out) {
  const bool compare = std::filesystem::exists(dir / "compare.csv");
  const bool response = std::filesystem::exists(dir / "trace.csv");
  const bool analysis = std::filesystem::exists(dir / "analysis.json");
  const bool sweep = std::filesystem::exists(dir / "sweep.json");
  if (!compare && !response && !analysis && !sweep) {
    throw InputError(dir.string() +
                     ": no trace.csv, compare.csv, sweep.json or analysis.json to plot");
  }
  if (response) plot_from(dir, "summary.json", [&] { plot_response(dir, out); });
  if (compare) {
    plot_from(dir, "compare.json (or a variant's summary.json)", [&] { plot_compare(dir, out); });
  }
  if (analysis) plot_from(dir, "analysis.json", [&] { plot_analyze(dir, out); });
  if (sweep) plot_from(dir, "sweep.json", [&] { plot_sweep(dir, out); });
  return 0;
}

}  // namespace cosim
