// What the engine's hybrid loop costs over CVODE itself on seed case 3's DC motor speed
// loop (scenarios/dc_motor/digital_tustin.yaml: R = 10 ohm, L = 8 mH, k = 0.05 N m/A,
// J = 3.5e-7 kg m^2, b = 1e-4 N m s/rad; the seed controller
// C(s) = 1.363 (s^2 + 400 s + 1.04e6) / (s (s + 2700)) by Tustin at T = 1e-4 s; rtol 1e-9,
// atol 1e-12). The set-point is a 10 rad/s sine at 50 Hz, so that the loop is in a
// transient throughout and the held voltage changes at every tick. 10^5 ticks (10^4 with
// --quick) through these routes in one process, interleaved:
//   (b) CVODE called directly on x' = A x + B v, x = [i (A), theta (rad), w (rad/s)]
//       (bench/direct_cvode.hpp), with the same controller object the engine runs;
//   (c) the engine's Simulator on the assembled dc_motor + rotor plant (solver.method
//       cvode), with a MemoryLog a row per tick;
//   (b10), (c10): both logging 10 points per tick (every 1e-5 s, the log period
//       digital_tustin.yaml ships with): direct CVODE to each log point in CV_NORMAL mode
//       with the tick as stop time, the engine from its dense output;
//   (b100), (c100): 100 points per tick (every 1e-6 s).
// It prints microseconds per sample (medians of wall and CPU time), CVODE's step and rhs
// counts, and `ratio dc_motor_engine_logN/direct_cvode_logN VALUE` (target: at most 1.3 at
// any log period). It exits with 1 when the routes disagree on the final speed by more than
// 1e-6 relative, or when logging changed the engine's integration.
#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cstdio>
#include <memory>
#include <numbers>
#include <vector>

#include "bench/bench_support.hpp"
#include "bench/direct_cvode.hpp"
#include "bench/route_timing.hpp"
#include "cosim/controllers/transfer_function_controller.hpp"
#include "cosim/engine/memory_log.hpp"
#include "cosim/engine/simulator.hpp"
#include "cosim/lti/discretize.hpp"
#include "cosim/models/dc_motor.hpp"
#include "cosim/models/rotor.hpp"

namespace {

using cosim::bench::Route;
using cosim::bench::RouteResult;
using cosim::bench::Timing;

constexpr double kR_ohm = 10.0, kL_H = 8.0e-3, kK_Nm_per_A = 0.05;
constexpr double kJ_kg_m2 = 3.5e-7, kB_Nm_s = 1.0e-4;
constexpr cosim::SimTime kPeriod = 100'000;  // T = 1e-4 s, in ns
constexpr double kRtol = 1e-9;
constexpr double kAtol = 1e-12;
constexpr double kAgreement = 1e-6;  // relative, on the final speed
constexpr int kSpeed = 2;            // w's index in [i, theta, w]

double tick_s(long k) { return cosim::simtime_to_seconds(k * kPeriod); }

cosim::SignalPtr make_set_point() {
  return cosim::sine_signal(10.0, 2.0 * std::numbers::pi * 50.0);  // rad/s
}

// The seed controller by Tustin, C(z), for both routes.
cosim::TransferFunction controller_of_z() {
  const cosim::TransferFunction c_of_s = cosim::make_transfer_function(
      Eigen::Vector3d(1.363, 545.2, 1417520.0), Eigen::Vector3d(1.0, 2700.0, 0.0));
  return cosim::c2d(c_of_s, cosim::simtime_to_seconds(kPeriod),
                    cosim::DiscretizationMethod::tustin);
}

// (b) L di/dt = v - R i - k w, dtheta/dt = w, J dw/dt = k i - b w.
RouteResult run_direct_cvode(const cosim::Signal& set_point, long samples,
                             int log_points_per_tick) {
  cosim::bench::LinearPlant<3> plant;
  plant.A << -kR_ohm / kL_H, 0.0, -kK_Nm_per_A / kL_H,  //
      0.0, 0.0, 1.0,                                    //
      kK_Nm_per_A / kJ_kg_m2, 0.0, -kB_Nm_s / kJ_kg_m2;
  plant.B << 1.0 / kL_H, 0.0, 0.0;
  cosim::TransferFunctionController controller(controller_of_z());
  const auto control = [&](double r_rad_s, const double* x) {
    const std::array<double, 1> w{x[kSpeed]};
    return controller.update(r_rad_s, w);
  };
  return cosim::bench::run_direct_cvode(plant, kRtol, kAtol, tick_s, samples, log_points_per_tick,
                                        kSpeed, set_point, control);
}

// (c) The engine, a row per log point (log_points_per_tick >= 1; 0: no log).
RouteResult run_engine(const cosim::SignalPtr& set_point, long samples, int log_points_per_tick) {
  cosim::Plant plant;
  plant.add(std::make_unique<cosim::DcMotor>("motor",
                                             cosim::DcMotorParameters{kR_ohm, kL_H, kK_Nm_per_A}));
  plant.add(
      std::make_unique<cosim::Rotor>("rotor", cosim::RotorParameters{kJ_kg_m2, kB_Nm_s, 0.0, 0.0}));
  plant.connect("motor.torque", "rotor.torque");
  plant.connect("rotor.w", "motor.w");
  plant.connect_input("v", "motor.v");
  plant.connect_input("tau_load", "rotor.tau_load");
  plant.finalize();

  cosim::SimulationOptions options;
  options.duration = (samples - 1) * kPeriod;
  options.log_period = kPeriod / std::max(1, log_points_per_tick);
  options.integrator.rtol = kRtol;
  options.integrator.atol = kAtol;
  options.integrator.solver = cosim::IntegratorOptions::Solver::cvode;
  cosim::Simulator sim(plant, std::vector<double>(plant.state_count(), 0.0), options);
  sim.set_reference(set_point);
  const std::size_t w = *plant.find_output("rotor.w");
  sim.set_output(w, nullptr);
  const std::size_t v = *plant.find_input("v");
  sim.set_command_input(v);
  cosim::ControlTask task{cosim::PeriodicTask(kPeriod, 0),
                          0,
                          std::make_unique<cosim::TransferFunctionController>(controller_of_z()),
                          {},
                          v};
  task.samplers.emplace_back(cosim::Sampler::Source::output, w);
  sim.add_control_task(std::move(task));
  cosim::MemoryLog log;
  if (log_points_per_tick > 0) sim.add_observer(log);

  const cosim::RunStats stats = sim.run();
  RouteResult result;
  result.work = {stats.integrator.steps, stats.integrator.rhs_evals, stats.integrator.reinits};
  result.ticks = stats.controller_ticks;
  if (log_points_per_tick > 0) {
    result.final_value = log.states[*plant.find_state("rotor.w")].back();
  }
  return result;
}

bool agrees(double value, double reference) {
  return std::abs(value - reference) <= kAgreement * std::abs(reference);
}

}  // namespace

int main(int argc, char** argv) {
  const std::optional<bool> quick = cosim::bench::quick_option(argc, argv);
  if (!quick) return 2;
  const long samples = *quick ? 10'000 : 100'000;
  const int repetitions = *quick ? 3 : 5;
  constexpr std::array<int, 3> kLogPointsPerTick{1, 10, 100};
  static const char* const kDirectNames[] = {"(b) direct CVODE", "(b10) direct CVODE, log",
                                             "(b100) direct CVODE, log"};
  static const char* const kEngineNames[] = {"(c) engine + MemoryLog", "(c10) engine, log",
                                             "(c100) engine, log"};
  static const char* const kRatioNames[] = {"dc_motor_engine/direct_cvode",
                                            "dc_motor_engine_log10/direct_cvode_log10",
                                            "dc_motor_engine_log100/direct_cvode_log100"};
  try {
    const cosim::SignalPtr set_point = make_set_point();
    std::vector<Route> routes;
    for (std::size_t i = 0; i < kLogPointsPerTick.size(); ++i) {
      const int n = kLogPointsPerTick[i];
      routes.push_back(
          {kDirectNames[i], [&, n] { return run_direct_cvode(*set_point, samples, n); }});
      routes.push_back({kEngineNames[i], [&, n] { return run_engine(set_point, samples, n); }});
    }
    const std::vector<Timing> timings = cosim::bench::time_routes(routes, repetitions);

    std::printf("DC motor speed loop: %ld ticks of T = %g s, medians of %d runs\n", samples,
                cosim::simtime_to_seconds(kPeriod), repetitions);
    cosim::bench::print_routes(routes, timings, samples);
    for (std::size_t i = 0; i < kLogPointsPerTick.size(); ++i) {
      cosim::bench::print_ratio(kRatioNames[i], timings[2 * i + 1], timings[2 * i]);
    }

    const double w_direct = timings[0].result.final_value;
    bool ok = true;
    for (const Timing& t : timings) {
      ok = ok && t.result.ticks == samples && agrees(t.result.final_value, w_direct);
    }
    // Log points are not integrator stops: the engine does the same work at any log period.
    const bool same_engine_work = timings[1].result.work == timings[3].result.work &&
                                  timings[1].result.work == timings[5].result.work;
    std::printf(
        "sanity: final speed (rad/s) direct CVODE %.10f, engine %.10f; every route ran %ld "
        "ticks and agrees to %.0e relative: %s; the engine did the same work at every log "
        "period: %s\n",
        w_direct, timings[1].result.final_value, samples, kAgreement, ok ? "yes" : "NO",
        same_engine_work ? "yes" : "NO");
    return ok && same_engine_work ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "benchmark failed: %s\n", e.what());
    return 1;
  }
}
