// What the engine's hybrid loop costs over CVODE itself. Seed case 1's antenna
// state-feedback loop (T = 0.1 s, K = [171.6021, 15.1769, 0.1630], kr = 171.6021) runs
// for 10^5 controller ticks (10^4 with --quick) through these routes in one process:
//   (a) the exact discrete recursion x(k+1) = Ad x(k) + Bd u(k), Ad and Bd from expm:
//       the floor, the loop without any integrator;
//   (b) a minimal loop calling CVODE directly on a plain right-hand side A x + B v, with
//       the engine's solver settings and its pattern (stop time before every CVode call,
//       CVodeReInit exactly when the held value changed): what CVODE alone costs;
//   (c) the engine's Simulator on the assembled plant with the StateFeedback controller,
//       without observers, then again with a MemoryLog to show what logging costs;
//   (b100), (c100): (b) and (c) logging 100 points per tick (every 1 ms, the log period
//       state_feedback.yaml ships with): direct CVODE the usual way, CVode to each log
//       point in CV_NORMAL mode with the tick as stop time; the engine from its dense
//       output;
//   (a1), (d1): the exact path (solver.method exact, what auto picks for this linear
//       loop) against the exact recursion (a) keeping a row per tick with the columns
//       (b)'s log keeps, as a program would:
//       what the engine's loop costs over the floor when neither integrates. (c) is the
//       engine on CVODE (solver.method cvode).
// It prints microseconds per sample (medians of wall and CPU time over the repetitions),
// each ratio on its own line as `ratio NAME VALUE` (engine / direct CVODE: target at most
// 1.3 at any log period; exact path / exact recursion: at most 3), and CVODE's step and
// rhs counts. It exits with 1 when the routes
// disagree on the final theta, or when logging changed the engine's integration, so that
// nobody benchmarks a broken loop.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <unsupported/Eigen/MatrixFunctions>
#include <vector>

#include "bench/bench_support.hpp"
#include "bench/direct_cvode.hpp"
#include "bench/route_timing.hpp"
#include "cosim/controllers/state_feedback.hpp"
#include "cosim/engine/memory_log.hpp"
#include "cosim/engine/simulator.hpp"
#include "cosim/models/antenna_plant.hpp"

namespace {

// The plant in the seed's state order [theta (rad), w (rad/s), u (V)], input v (V).
constexpr int kStates = 3;
constexpr double kA[kStates][kStates] = {{0.0, 1.0, 0.0}, {0.0, -12.24, 0.2}, {0.0, 0.0, -10.0}};
constexpr double kB[kStates] = {0.0, 0.0, 10.0};
constexpr double kK[kStates] = {171.6021, 15.1769, 0.1630};
constexpr double kKr = 171.6021;

constexpr cosim::SimTime kPeriod = 100'000'000;  // T = 0.1 s, in ns
constexpr double kRtol = 1e-8;
constexpr double kAtol = 1e-10;
constexpr double kAgreement = 1e-6;  // relative, on the final theta

// The set-point, rad: a cosine of period 4 s. It moves at every tick, so the held
// command jumps (and CVODE restarts) at every tick, as in the real loop in a transient;
// 10^4 and 10^5 ticks both end at the same phase, with theta well away from 0 (0.545 rad).
cosim::SignalPtr make_set_point() {
  return cosim::sine_signal(1.0, 2.0 * std::numbers::pi / 4.0, std::numbers::pi / 2.0);
}

// The time of tick k, s, computed as the engine computes it.
double tick_s(long k) { return cosim::simtime_to_seconds(k * kPeriod); }

// u = -K x + kr r, V; x in the seed's order.
double command_V(const double* x, double r_rad) {
  return -(kK[0] * x[0] + kK[1] * x[1] + kK[2] * x[2]) + kKr * r_rad;
}

using cosim::bench::Route;
using cosim::bench::RouteResult;
using cosim::bench::Timing;

// (a) The exact recursion.
struct ExactModel {
  Eigen::Matrix3d Ad;
  Eigen::Vector3d Bd;
};

// Ad, Bd from expm([[A, B], [0, 0]] T).
ExactModel discretize() {
  Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
  for (int i = 0; i < kStates; ++i) {
    for (int j = 0; j < kStates; ++j) M(i, j) = kA[i][j];
    M(i, kStates) = kB[i];
  }
  const Eigen::Matrix4d E = (M * cosim::simtime_to_seconds(kPeriod)).exp();
  return {E.topLeftCorner<3, 3>(), E.topRightCorner<3, 1>()};
}

// with_log: a row per tick.
RouteResult run_exact(const ExactModel& model, const cosim::Signal& set_point, long samples,
                      bool with_log) {
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  cosim::bench::ProgramLog<kStates> log;
  RouteResult result;
  for (long k = 0;; ++k) {
    const double t_s = tick_s(k);
    const double r_rad = set_point.value(t_s);
    const double u_V = command_V(x.data(), r_rad);
    ++result.ticks;
    if (with_log) log.record(t_s, r_rad, u_V, x.data());
    if (k + 1 == samples) break;
    x = model.Ad * x + model.Bd * u_V;
  }
  result.final_value = x[0];
  return result;
}

// (b) CVODE called directly; log_points_per_tick as for cosim::bench::run_direct_cvode.
RouteResult run_direct_cvode(const cosim::Signal& set_point, long samples,
                             int log_points_per_tick) {
  cosim::bench::LinearPlant<kStates> plant;
  for (int i = 0; i < kStates; ++i) {
    for (int j = 0; j < kStates; ++j) plant.A(i, j) = kA[i][j];
    plant.B(i) = kB[i];
  }
  return cosim::bench::run_direct_cvode(
      plant, kRtol, kAtol, tick_s, samples, log_points_per_tick, 0, set_point,
      [](double r_rad, const double* x) { return command_V(x, r_rad); });
}

// (c) The engine. With a log, the final theta is its last row; without one the run
// reports only its work, which must equal the logged run's (the same trajectory).
// log_points_per_tick as for run_direct_cvode; solver: CVODE or the exact path.
RouteResult run_engine(const cosim::SignalPtr& set_point, long samples, int log_points_per_tick,
                       cosim::IntegratorOptions::Solver solver) {
  const bool with_log = log_points_per_tick > 0;
  cosim::Plant plant;
  cosim::assemble_antenna_plant(plant);
  const std::vector<std::size_t> seed_order = {*plant.find_state("rotor.theta"),
                                               *plant.find_state("rotor.w"),
                                               *plant.find_state("converter.u")};
  cosim::SimulationOptions options;
  options.duration = (samples - 1) * kPeriod;
  options.log_period = kPeriod / std::max(1, log_points_per_tick);
  options.integrator.rtol = kRtol;
  options.integrator.atol = kAtol;
  options.integrator.solver = solver;
  cosim::Simulator sim(plant, std::vector<double>(plant.state_count(), 0.0), options);
  sim.set_reference(set_point);
  sim.set_output(*plant.find_output("rotor.theta"), nullptr);
  const std::size_t v = *plant.find_input("v");
  sim.set_command_input(v);
  cosim::ControlTask task{
      cosim::PeriodicTask(kPeriod, 0),
      0,
      std::make_unique<cosim::StateFeedback>(Eigen::RowVector3d(kK[0], kK[1], kK[2]), kKr),
      {},
      v};
  for (const std::size_t s : seed_order) {
    task.samplers.emplace_back(cosim::Sampler::Source::state, s);
  }
  sim.add_control_task(std::move(task));
  cosim::MemoryLog log;
  if (with_log) sim.add_observer(log);

  const cosim::RunStats stats = sim.run();
  RouteResult result;
  result.work = {stats.integrator.steps, stats.integrator.rhs_evals, stats.integrator.reinits};
  result.ticks = stats.controller_ticks;
  if (with_log) result.final_value = log.states[seed_order[0]].back();
  return result;
}

bool agrees(double value, double reference) {
  return std::abs(value - reference) <= kAgreement * std::abs(reference);
}

}  // namespace

int main(int argc, char** argv) {
  const std::optional<bool> quick_run = cosim::bench::quick_option(argc, argv);
  if (!quick_run) return 2;
  const bool quick = *quick_run;
  const long samples = quick ? 10'000 : 100'000;
  const int repetitions = quick ? 3 : 5;
  constexpr int kFineLog = 100;  // log points per tick: every 1 ms, as state_feedback.yaml

  try {
    const cosim::SignalPtr set_point = make_set_point();
    const ExactModel model = discretize();
    using Solver = cosim::IntegratorOptions::Solver;
    const std::vector<Route> routes{
        {"(a) exact recursion", [&] { return run_exact(model, *set_point, samples, false); }},
        {"(b) direct CVODE", [&] { return run_direct_cvode(*set_point, samples, 0); }},
        {"(c) engine", [&] { return run_engine(set_point, samples, 0, Solver::cvode); }},
        {"(c) engine + MemoryLog",
         [&] { return run_engine(set_point, samples, 1, Solver::cvode); }},
        {"(b100) direct CVODE, log",
         [&] { return run_direct_cvode(*set_point, samples, kFineLog); }},
        {"(c100) engine, log",
         [&] { return run_engine(set_point, samples, kFineLog, Solver::cvode); }},
        {"(a1) exact recursion, log", [&] { return run_exact(model, *set_point, samples, true); }},
        {"(d1) engine exact, log",
         [&] { return run_engine(set_point, samples, 1, Solver::exact); }},
    };
    const std::vector<Timing> timings = time_routes(routes, repetitions);
    const Timing& exact = timings[0];
    const Timing& direct = timings[1];
    const Timing& engine = timings[2];
    const Timing& logged = timings[3];
    const Timing& direct_fine = timings[4];
    const Timing& engine_fine = timings[5];
    const Timing& exact_logged = timings[6];
    const Timing& exact_path = timings[7];
    std::printf("antenna state-feedback loop: %ld ticks of T = %.1f s, medians of %d runs\n",
                samples, cosim::simtime_to_seconds(kPeriod), repetitions);
    cosim::bench::print_routes(routes, timings, samples);
    const auto ratio = cosim::bench::print_ratio;
    ratio("engine/direct_cvode", engine, direct);                          // target <= 1.3
    ratio("engine_log100/direct_cvode_log100", engine_fine, direct_fine);  // target <= 1.3
    ratio("engine_log100/engine_log_per_tick", engine_fine, logged);
    ratio("direct_cvode/exact_recursion", direct, exact);
    ratio("exact_path_vs_recursion", exact_path, exact_logged);  // target <= 3
    ratio("cvode_vs_exact_path", logged, exact_path);

    const double theta_exact = exact.result.final_value;
    const double theta_direct = direct.result.final_value;
    const double theta_engine = logged.result.final_value;
    const bool ticks_ok = std::all_of(timings.begin(), timings.end(),
                                      [&](const Timing& t) { return t.result.ticks == samples; });
    // Log points are not integrator stops: the engine does the same work at any log period.
    const bool same_engine_work =
        engine.result.work == logged.result.work && engine.result.work == engine_fine.result.work;
    const bool ok = ticks_ok && same_engine_work && agrees(theta_direct, theta_exact) &&
                    agrees(theta_engine, theta_exact) &&
                    agrees(engine_fine.result.final_value, theta_exact) &&
                    agrees(exact_path.result.final_value, theta_exact);
    std::printf(
        "sanity: final theta (rad) exact %.10f, direct CVODE %.10f, engine %.10f, engine exact "
        "path %.10f\n",
        theta_exact, theta_direct, theta_engine, exact_path.result.final_value);
    std::printf(
        "sanity: every route ran %ld ticks: %s; the engine did the same work without a log, "
        "with a row per tick and with 100 per tick: %s; final theta agrees to %.0e relative: "
        "%s\n",
        samples, ticks_ok ? "yes" : "NO", same_engine_work ? "yes" : "NO", kAgreement,
        ok ? "PASS" : "FAIL");
    return ok ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "benchmark failed: %s\n", e.what());
    return 1;
  }
}
