// What a sweep costs per run over the run itself, and how it scales with workers.
// scenarios/dc_motor/sweep_tolerances.yaml with `samples` draws (default 20: 40 runs; 5
// with --quick):
//   (a) each run alone, built and then timed running and evaluated (ScenarioRun::run and
//       evaluate_run, what `cosim run` times as wall_time_s): the simulate time;
//   (b) run_sweep with 1 and with 2 workers: each run parsed, built, run, evaluated and
//       reduced to its row, as `cosim sweep` does.
// It prints the runs per second of each, `ratio overhead_per_run_pct VALUE` (the sweep's
// time per run on one worker over the simulate time, minus 100: target under 5; and the
// same in process CPU time, `overhead_per_run_cpu_pct`, steadier on a loaded machine) and
// `ratio scaling_2_workers VALUE` (runs/s on 2 workers over 1: near 2 on a quiet machine).
// Medians of the repetitions (3, or 1 with --quick). MPI ranks: bench/README.md.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <optional>
#include <string>
#include <vector>

#include "bench/bench_support.hpp"
#include "cosim/analysis/sweep.hpp"
#include "cosim/assembly/scenario_run.hpp"

using namespace cosim;

namespace {

const std::string kScenario = COSIM_SOURCE_DIR "/scenarios/dc_motor/sweep_tolerances.yaml";

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int main(int argc, char** argv) {
  const std::optional<bool> quick = bench::quick_option(argc, argv);
  if (!quick) return 2;
  const int repetitions = *quick ? 1 : 3;
  const std::vector<std::string> overrides{"sweep.samples=" + std::string(*quick ? "5" : "20"),
                                           "sweep.keep_traces=none"};
  const Scenario scenario = load_scenario(kScenario, overrides);
  const SweepPlan plan(*scenario.sweep);
  const SweepColumns columns = sweep_columns(scenario, plan);
  std::vector<std::size_t> all(plan.run_count());
  for (std::size_t k = 0; k < all.size(); ++k) all[k] = k;

  std::vector<double> alone_s, one_s, two_s, alone_cpu_s, one_cpu_s;
  for (int r = 0; r < repetitions; ++r) {
    // Interleaved, so that a slow spell of the machine hits every route alike.
    // Every run of the sweep, each built first and then timed alone.
    double alone = 0.0, alone_cpu = 0.0;
    for (const std::size_t k : all) {
      ScenarioRun run(load_scenario(kScenario, sweep_run_overrides(overrides, plan.run(k))));
      const auto start = std::chrono::steady_clock::now();
      const double start_cpu = bench::process_cpu_s();
      run.run({});
      const RunEvaluation evaluation = evaluate_run(run);
      alone += seconds_since(start);
      alone_cpu += bench::process_cpu_s() - start_cpu;
      if (evaluation.verdicts.empty()) return 1;
    }
    alone_s.push_back(alone / static_cast<double>(all.size()));
    alone_cpu_s.push_back(alone_cpu / static_cast<double>(all.size()));
    for (const unsigned threads : {1u, 2u}) {
      SweepOptions options;
      options.threads = threads;
      const auto start = std::chrono::steady_clock::now();
      const double start_cpu = bench::process_cpu_s();
      const std::vector<SweepRow> rows =
          run_sweep(kScenario, overrides, plan, columns, all, options);
      const auto n = static_cast<double>(rows.size());
      (threads == 1 ? one_s : two_s).push_back(seconds_since(start) / n);
      if (threads == 1) one_cpu_s.push_back((bench::process_cpu_s() - start_cpu) / n);
    }
  }
  const double alone = bench::median(alone_s), one = bench::median(one_s),
               two = bench::median(two_s);
  const double alone_cpu = bench::median(alone_cpu_s), one_cpu = bench::median(one_cpu_s);
  std::printf("%zu runs of %s, medians of %d\n", plan.run_count(), scenario.name.c_str(),
              repetitions);
  std::printf("(a) each run alone    %8.2f ms/run  %8.1f runs/s  cpu %8.2f ms/run\n", 1e3 * alone,
              1.0 / alone, 1e3 * alone_cpu);
  std::printf("(b) sweep, 1 worker   %8.2f ms/run  %8.1f runs/s  cpu %8.2f ms/run\n", 1e3 * one,
              1.0 / one, 1e3 * one_cpu);
  std::printf("(b) sweep, 2 workers  %8.2f ms/run  %8.1f runs/s\n", 1e3 * two, 1.0 / two);
  std::printf("ratio overhead_per_run_pct %.2f\n", 100.0 * (one / alone - 1.0));
  std::printf("ratio overhead_per_run_cpu_pct %.2f\n", 100.0 * (one_cpu / alone_cpu - 1.0));
  std::printf("ratio scaling_2_workers %.3f\n", one / two);
  return 0;
}
