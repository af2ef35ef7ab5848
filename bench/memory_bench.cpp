// Peak memory of `cosim run` against the length of the run. The DC motor Tustin loop
// (scenarios/dc_motor/digital_tustin.yaml, T = 1e-4 s) runs for 10^5, 10^6 and 10^7
// controller samples (10^3, 10^4, 10^5 with --quick) in two ways:
//   trace_off: log.trace: false, so no trace.csv: the metrics alone, from the run's
//              temporary point file;
//   trace_on:  trace.csv streamed with a row per sample (log_period = T; both ways have
//              that log period, and the log_rows limit raised to the samples).
// Each run is the real command in a child process (fork + exec of the cosim binary, its
// output to /dev/null, its files in a temporary folder removed at the end), and its peak
// resident set is the child's ru_maxrss from wait4. It prints the MB figures and each
// ratio on its own line as `ratio NAME VALUE`: the peak at the longest run over the
// shortest, per way (target: 1, flat in run length), and trace_on over trace_off at the
// longest. It exits with 1 when a run fails or when the longest trace_off run peaks at
// 50 MB or more (the target). `--cosim PATH` measures another build's binary.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace {

constexpr double kPeriod_s = 1e-4;     // the scenario's controller period
constexpr double kTargetPeak_MB = 50;  // issue 13, at 10^7 samples with no trace

// The peak resident set of one `cosim run`, in MB (ru_maxrss is in KiB on Linux); a
// negative value when it could not run or did not exit with 0 or 1 (a failed spec).
double peak_rss_mb(const std::string& cosim, const std::vector<std::string>& args) {
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(cosim.c_str()));
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  std::fflush(stdout);  // the child's freopen would flush the parent's buffered lines again
  const pid_t pid = ::fork();
  if (pid < 0) return -1.0;
  if (pid == 0) {
    if (std::freopen("/dev/null", "w", stdout) == nullptr) std::_Exit(127);
    ::execv(cosim.c_str(), argv.data());
    std::_Exit(127);
  }
  int status = 0;
  rusage usage{};
  if (::wait4(pid, &status, 0, &usage) != pid) return -1.0;
  if (!WIFEXITED(status) || WEXITSTATUS(status) > 1) return -1.0;
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  std::string cosim = COSIM_BINARY;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg(argv[i]);
    if (arg == "--quick") {
      quick = true;
    } else if (arg == "--cosim" && i + 1 < argc) {
      cosim = argv[++i];
    } else {
      std::fprintf(stderr, "usage: %s [--quick] [--cosim PATH]\n", argv[0]);
      return 2;
    }
  }
  const std::vector<long> lengths = quick ? std::vector<long>{1'000, 10'000, 100'000}
                                          : std::vector<long>{100'000, 1'000'000, 10'000'000};
  // In the temporary folder ($TMPDIR, else /tmp).
  std::string folder_template =
      (std::filesystem::temp_directory_path() / "cosim_bench_memory_XXXXXX").string();
  if (::mkdtemp(folder_template.data()) == nullptr) {
    std::perror("mkdtemp");
    return 1;
  }
  const std::filesystem::path folder = folder_template;
  const std::string scenario = COSIM_SOURCE_DIR "/scenarios/dc_motor/digital_tustin.yaml";
  std::printf("cosim run %s, T = 1e-4 s, peak RSS (MB) of the process\n", scenario.c_str());
  std::printf("%12s %12s %12s\n", "samples", "trace_off", "trace_on");
  struct Peaks {
    double trace_off, trace_on;
  };
  std::vector<Peaks> peaks;
  bool failed = false;
  for (const long samples : lengths) {
    // The run ends at the last tick: samples - 1 periods.
    const std::string duration = "duration=" + number(static_cast<double>(samples - 1) * kPeriod_s);
    // A log point per sample, trace.csv's rows when it is written: the log_rows limit
    // (10^6 by default) raised to the run's samples.
    const std::vector<std::string> common{"run",     scenario,
                                          "--out",   (folder / "run").string(),
                                          "--set",   duration,
                                          "--set",   "log_period=" + number(kPeriod_s),
                                          "--limit", "log_rows=" + std::to_string(samples)};
    std::vector<std::string> off = common, on = common;
    off.insert(off.end(), {"--set", "log.trace=false"});
    const Peaks p{peak_rss_mb(cosim, off), peak_rss_mb(cosim, on)};
    std::printf("%12ld %12.1f %12.1f\n", samples, p.trace_off, p.trace_on);
    std::fflush(stdout);
    failed |= p.trace_off < 0 || p.trace_on < 0;
    peaks.push_back(p);
  }
  std::filesystem::remove_all(folder);
  if (failed) {
    std::fprintf(stderr, "a run failed (%s)\n", cosim.c_str());
    return 1;
  }
  const Peaks& shortest = peaks.front();
  const Peaks& longest = peaks.back();
  const std::string last = quick ? "1e5" : "1e7", first = quick ? "1e3" : "1e5";
  std::printf("ratio rss_trace_off_%s/rss_trace_off_%s %.3f\n", last.c_str(), first.c_str(),
              longest.trace_off / shortest.trace_off);
  std::printf("ratio rss_trace_on_%s/rss_trace_on_%s %.3f\n", last.c_str(), first.c_str(),
              longest.trace_on / shortest.trace_on);
  std::printf("ratio rss_trace_on_%s/rss_trace_off_%s %.3f\n", last.c_str(), last.c_str(),
              longest.trace_on / longest.trace_off);
  if (!quick && !(longest.trace_off < kTargetPeak_MB)) {
    std::fprintf(stderr,
                 "peak RSS %.1f MB at 10^7 samples without a trace: the target is < %g MB\n",
                 longest.trace_off, kTargetPeak_MB);
    return 1;
  }
  return 0;
}
