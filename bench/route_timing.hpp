// What the loop benchmarks (bench/antenna_loop_bench.cpp, bench/dc_motor_loop_bench.cpp)
// share beyond CVODE: routes run interleaved with wall and CPU time per repetition, the
// table of microseconds per sample and CVODE's work, and the `ratio NAME VALUE` lines.
#pragma once

#include <array>
#include <chrono>
#include <cstdio>
#include <functional>
#include <limits>
#include <vector>

#include "bench/bench_support.hpp"
#include "bench/direct_cvode.hpp"
#include "cosim/engine/signal.hpp"

namespace cosim::bench {

struct RouteResult {
  double final_value = std::numeric_limits<double>::quiet_NaN();  // the loop's checked state
  SolverWork work;
  long ticks = 0;
};

struct Route {
  const char* name;
  std::function<RouteResult()> run;
};

struct Timing {
  std::vector<double> wall_s, cpu_s;  // one per repetition
  RouteResult result;

  double wall() const { return median(wall_s); }
  double cpu() const { return median(cpu_s); }
};

// Runs every route `repetitions` times, interleaved so that a slow spell of the machine
// hits them alike, and keeps each one's wall and CPU time per repetition.
inline std::vector<Timing> time_routes(const std::vector<Route>& routes, int repetitions) {
  std::vector<Timing> timings(routes.size());
  for (int rep = 0; rep < repetitions; ++rep) {
    for (std::size_t i = 0; i < routes.size(); ++i) {
      const double cpu_start = process_cpu_s();
      const auto start = std::chrono::steady_clock::now();
      timings[i].result = routes[i].run();
      const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
      timings[i].wall_s.push_back(elapsed.count());
      timings[i].cpu_s.push_back(process_cpu_s() - cpu_start);
    }
  }
  return timings;
}

// Microseconds per sample (wall and CPU medians) and CVODE's work, a line per route.
inline void print_routes(const std::vector<Route>& routes, const std::vector<Timing>& timings,
                         long samples) {
  const auto us_per_sample = [&](double s) { return s * 1e6 / static_cast<double>(samples); };
  std::printf("%-30s %10s %10s %12s %12s %10s\n", "route", "us/sample", "cpu us", "CVODE steps",
              "rhs evals", "reinits");
  for (std::size_t i = 0; i < routes.size(); ++i) {
    const SolverWork& work = timings[i].result.work;
    std::printf("%-30s %10.3f %10.3f %12ld %12ld %10ld\n", routes[i].name,
                us_per_sample(timings[i].wall()), us_per_sample(timings[i].cpu()), work.steps,
                work.rhs_evals, work.reinits);
  }
}

inline void print_ratio(const char* name, const Timing& a, const Timing& b) {
  std::printf("ratio %s %.3f (cpu %.3f)\n", name, a.wall() / b.wall(), a.cpu() / b.cpu());
}

// The rows a program keeps of the loop, with the columns the engine's log has (t, r, u
// and the states; the loop's output is one of them), as a program would keep them.
template <int N>
struct ProgramLog {
  std::vector<double> t_s, r, u;
  std::array<std::vector<double>, N> x;
  void record(double t, double r_value, double u_value, const double* state) {
    t_s.push_back(t);
    r.push_back(r_value);
    u.push_back(u_value);
    for (int i = 0; i < N; ++i) x[static_cast<std::size_t>(i)].push_back(state[i]);
  }
};

// CVODE called directly on plant under a loop sampled every period_s for `samples` ticks
// (0 to samples - 1): control(r, x) gives the command held from a tick on, r the set-point
// there. log_points_per_tick 0: no log; n: a row at every tick and n - 1 in between, by
// CVODE's interpolation (CV_NORMAL with the next tick as stop time), in a ProgramLog.
// final_value is state `checked` at the last tick.
template <int N, class Control>
RouteResult run_direct_cvode(LinearPlant<N> plant, double rtol, double atol,
                             const std::function<double(long)>& tick_s, long samples,
                             int log_points_per_tick, int checked, const Signal& reference,
                             Control control) {
  DirectCvode<N> cvode(plant, rtol, atol);
  const double* x = cvode.state();
  ProgramLog<N> log;
  const auto record = [&](double t_s, double u) { log.record(t_s, reference.value(t_s), u, x); };
  RouteResult result;
  for (long k = 0;; ++k) {
    const double t_s = tick_s(k);
    const double u = control(reference.value(t_s), x);
    ++result.ticks;
    if (log_points_per_tick > 0) record(t_s, u);
    if (k + 1 == samples) break;
    if (u != plant.held_input) {
      plant.held_input = u;
      if (k > 0) cvode.reinitialize(t_s);  // a solver that has not stepped has no history
    }
    const double t_next_s = tick_s(k + 1);
    for (int j = 1; j < log_points_per_tick; ++j) {
      const double t_log_s = t_s + (t_next_s - t_s) * j / log_points_per_tick;
      cvode.advance_to(t_log_s, t_next_s);
      record(t_log_s, u);
    }
    cvode.advance_to(t_next_s);
  }
  result.final_value = x[checked];
  result.work = cvode.work();
  return result;
}

}  // namespace cosim::bench
