// What a plant written as expressions (`type: ode`, muparser) costs against the same plant
// as compiled components. The seed's DC motor speed loop (scenarios/dc_motor/
// digital_tustin.yaml: the seed controller by Tustin at T = 1e-4 s, rtol 1e-9, atol 1e-12)
// runs for 10^5 controller ticks (10^4 with --quick), its set-point a 10 rad/s sine at
// 50 Hz so that the loop is in a transient throughout, through two routes in one process,
// the same scenario but for plant.components:
//   (a) compiled: dc_motor + rotor, the built-in components;
//   (b) ode: one `ode` component with the same three states (i, theta, w) and equations.
// It prints microseconds per tick (medians of wall and CPU time over the repetitions,
// interleaved), CVODE's step and rhs counts, and `ratio ode/compiled VALUE` (target: at
// most 2). It exits with 1 when the two routes disagree on the final speed by more than
// 1e-6 relative or did not do the same CVODE work, so that nobody benchmarks a broken loop.
#include <unistd.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "bench/bench_support.hpp"
#include "cosim/assembly/scenario.hpp"
#include "cosim/assembly/scenario_run.hpp"

namespace {

constexpr double kPeriod_s = 1.0e-4;
constexpr double kAgreement = 1e-6;  // relative, on the final speed

const char* const kCompiled =
    "    motor: {type: dc_motor, R: 10.0, L: 8.0e-3, k: 0.05}\n"
    "    rotor: {type: rotor, J: 3.5e-7, b: 1.0e-4}\n"
    "  connections: [motor.torque -> rotor.torque, rotor.w -> motor.w]\n"
    "  inputs: {v: motor.v, tau_load: rotor.tau_load}\n  output: rotor.w\n";  // no load
const char* const kOde =
    "    motor:\n      type: ode\n      states: {i: 0, theta: 0, w: 0}\n      inputs: [v]\n"
    "      parameters: {R: 10.0, L: 8.0e-3, k: 0.05, J: 3.5e-7, b: 1.0e-4}\n"
    "      derivatives:\n        i: (v - R * i - k * w) / L\n        theta: w\n"
    "        w: (k * i - b * w) / J\n"
    "      outputs: {w: w}\n"
    "  inputs: {v: motor.v}\n  output: motor.w\n";

std::string scenario(const char* components, long ticks) {
  char duration[64];
  std::snprintf(duration, sizeof duration, "%.17g", static_cast<double>(ticks - 1) * kPeriod_s);
  return std::string("name: ode_bench\nduration: ") + duration +
         "\nlog_period: 1.0e-4\nsolver: {method: cvode, rtol: 1.0e-9, atol: 1.0e-12}\n"
         "plant:\n  components:\n" +
         components +
         "controller:\n  type: continuous\n  period: 1.0e-4\n"
         "  num: [1.363, 545.2, 1417520.0]\n  den: [1.0, 2700.0, 0.0]\n  discretize: tustin\n"
         "setpoint:\n  type: sine\n  amplitude: 10.0\n  frequency_hz: 50.0\n";
}

struct Result {
  double final_w_rad_per_s = 0.0;
  long steps = 0, rhs_evals = 0;
};

Result run(const std::filesystem::path& file) {
  cosim::ScenarioRun run(cosim::load_scenario(file));
  const cosim::RunStats stats = run.run();
  return {run.points().last().y, stats.integrator.steps, stats.integrator.rhs_evals};
}

struct Timing {
  std::vector<double> wall_s, cpu_s;
  Result result;
};

}  // namespace

int main(int argc, char** argv) {
  const std::optional<bool> quick_run = cosim::bench::quick_option(argc, argv);
  if (!quick_run) return 2;
  const bool quick = *quick_run;
  const long ticks = quick ? 10'000 : 100'000;
  const int repetitions = quick ? 3 : 5;
  try {
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("cosim_ode_bench_" + std::to_string(getpid()));
    std::filesystem::create_directories(dir);
    const char* const names[] = {"(a) compiled", "(b) ode"};
    std::vector<std::filesystem::path> files;
    for (const char* components : {kCompiled, kOde}) {
      files.push_back(dir / ("route" + std::to_string(files.size()) + ".yaml"));
      std::ofstream(files.back()) << scenario(components, ticks);
    }
    std::vector<Timing> timings(files.size());
    for (int rep = 0; rep < repetitions; ++rep) {  // interleaved
      for (std::size_t i = 0; i < files.size(); ++i) {
        const double cpu_start = cosim::bench::process_cpu_s();
        const auto start = std::chrono::steady_clock::now();
        timings[i].result = run(files[i]);
        const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
        timings[i].wall_s.push_back(elapsed.count());
        timings[i].cpu_s.push_back(cosim::bench::process_cpu_s() - cpu_start);
      }
    }
    std::filesystem::remove_all(dir);

    std::printf("DC motor speed loop: %ld ticks of T = %g s, medians of %d runs\n", ticks,
                kPeriod_s, repetitions);
    std::printf("%-14s %10s %10s %12s %12s\n", "route", "us/tick", "cpu us", "CVODE steps",
                "rhs evals");
    const auto per_tick_us = [&](double s) { return s * 1e6 / static_cast<double>(ticks); };
    for (std::size_t i = 0; i < files.size(); ++i) {
      std::printf("%-14s %10.3f %10.3f %12ld %12ld\n", names[i],
                  per_tick_us(cosim::bench::median(timings[i].wall_s)),
                  per_tick_us(cosim::bench::median(timings[i].cpu_s)), timings[i].result.steps,
                  timings[i].result.rhs_evals);
    }
    const Timing& compiled = timings[0];
    const Timing& ode = timings[1];
    std::printf(
        "ratio ode/compiled %.3f (cpu %.3f)\n",
        cosim::bench::median(ode.wall_s) / cosim::bench::median(compiled.wall_s),
        cosim::bench::median(ode.cpu_s) / cosim::bench::median(compiled.cpu_s));  // target <= 2
    const double w_a = compiled.result.final_w_rad_per_s, w_b = ode.result.final_w_rad_per_s;
    const bool agree = std::abs(w_b - w_a) <= kAgreement * std::max(1.0, std::abs(w_a));
    // The same integration, so that the ratio is the plants' cost alone (both on CVODE:
    // under solver.method auto the compiled linear plant would take the exact path).
    const bool same_work = compiled.result.steps == ode.result.steps &&
                           compiled.result.rhs_evals == ode.result.rhs_evals;
    std::printf(
        "sanity: final w (rad/s) compiled %.10f, ode %.10f; agree to %.0e: %s; the same CVODE "
        "work: %s\n",
        w_a, w_b, kAgreement, agree ? "PASS" : "FAIL", same_work ? "yes" : "NO");
    return agree && same_work ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "benchmark failed: %s\n", e.what());
    return 1;
  }
}
