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
//       loop) against the exact recursion (a) keeping a row per tick as a program would:
//       what the engine's loop costs over the floor when neither integrates. (c) is the
//       engine on CVODE (solver.method cvode).
// It prints microseconds per sample (medians of wall and CPU time over the repetitions),
// each ratio on its own line as `ratio NAME VALUE` (engine / direct CVODE: target at most
// 1.3 at any log period; exact path / exact recursion: at most 3), and CVODE's step and
// rhs counts. It exits with 1 when the routes
// disagree on the final theta, or when logging changed the engine's integration, so that
// nobody benchmarks a broken loop.
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <functional>
#include <limits>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <unsupported/Eigen/MatrixFunctions>
#include <vector>

#include "bench/bench_support.hpp"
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

struct SolverWork {
  long steps = 0;
  long rhs_evals = 0;
  long reinits = 0;
  bool operator==(const SolverWork&) const = default;
};

struct RouteResult {
  double final_theta_rad = std::numeric_limits<double>::quiet_NaN();
  SolverWork work;
  long ticks = 0;
};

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

// Log rows as a program would keep them: time and the three states.
struct DirectLog {
  std::vector<double> t_s, theta_rad, w_rad_s, u_V;
  void record(double t, const double* x) {
    t_s.push_back(t);
    theta_rad.push_back(x[0]);
    w_rad_s.push_back(x[1]);
    u_V.push_back(x[2]);
  }
};

// with_log: a row per tick.
RouteResult run_exact(const ExactModel& model, const cosim::Signal& set_point, long samples,
                      bool with_log) {
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  DirectLog log;
  RouteResult result;
  for (long k = 0;; ++k) {
    const double t_s = tick_s(k);
    const double u_V = command_V(x.data(), set_point.value(t_s));
    ++result.ticks;
    if (with_log) log.record(t_s, x.data());
    if (k + 1 == samples) break;
    x = model.Ad * x + model.Bd * u_V;
  }
  result.final_theta_rad = x[0];
  return result;
}

// (b) CVODE called directly.
void check(int flag, const char* call) {
  if (flag < 0)
    throw std::runtime_error(std::string(call) + " failed: flag " + std::to_string(flag));
}

template <class Pointer>
Pointer require(Pointer p, const char* call) {
  if (p == nullptr) throw std::runtime_error(std::string(call) + " returned null");
  return p;
}

// dx/dt = A x + B v; user_data points at the held voltage v, V.
int antenna_rhs(sunrealtype, N_Vector x, N_Vector dxdt, void* user_data) {
  const double v_V = *static_cast<const double*>(user_data);
  const double* xs = N_VGetArrayPointer(x);
  double* dx = N_VGetArrayPointer(dxdt);
  for (int i = 0; i < kStates; ++i) {
    double sum = kB[i] * v_V;
    for (int j = 0; j < kStates; ++j) sum += kA[i][j] * xs[j];
    dx[i] = sum;
  }
  return 0;
}

// J = A, as the engine gives CVODE a linear plant's Jacobian.
int antenna_jacobian(sunrealtype, N_Vector, N_Vector, SUNMatrix J, void*, N_Vector, N_Vector,
                     N_Vector) {
  for (int i = 0; i < kStates; ++i) {
    for (int j = 0; j < kStates; ++j) SM_ELEMENT_D(J, i, j) = kA[i][j];
  }
  return 0;
}

struct SundialsDeleter {
  void operator()(SUNContext context) const { SUNContext_Free(&context); }
  void operator()(N_Vector vector) const { N_VDestroy(vector); }
  void operator()(SUNMatrix matrix) const { SUNMatDestroy(matrix); }
  void operator()(SUNLinearSolver solver) const { SUNLinSolFree(solver); }
  void operator()(void* cvode_mem) const { CVodeFree(&cvode_mem); }
};
template <class Handle>
using Owned = std::unique_ptr<std::remove_pointer_t<Handle>, SundialsDeleter>;

// BDF with the dense solver and the analytic Jacobian A, as the engine sets it up.
class DirectCvode {
 public:
  // held_voltage_V is read by the right-hand side; it must outlive this object.
  explicit DirectCvode(double& held_voltage_V) {
    SUNContext context = nullptr;
    check(SUNContext_Create(nullptr, &context), "SUNContext_Create");
    context_.reset(context);
    state_.reset(require(N_VNew_Serial(kStates, context), "N_VNew_Serial"));
    N_VConst(0.0, state_.get());
    cvode_.reset(require(CVodeCreate(CV_BDF, context), "CVodeCreate"));
    void* mem = cvode_.get();
    check(CVodeInit(mem, &antenna_rhs, 0.0, state_.get()), "CVodeInit");
    check(CVodeSetUserData(mem, &held_voltage_V), "CVodeSetUserData");
    check(CVodeSStolerances(mem, kRtol, kAtol), "CVodeSStolerances");
    matrix_.reset(require(SUNDenseMatrix(kStates, kStates, context), "SUNDenseMatrix"));
    solver_.reset(
        require(SUNLinSol_Dense(state_.get(), matrix_.get(), context), "SUNLinSol_Dense"));
    check(CVodeSetLinearSolver(mem, solver_.get(), matrix_.get()), "CVodeSetLinearSolver");
    check(CVodeSetJacFn(mem, &antenna_jacobian), "CVodeSetJacFn");
  }

  double* state() { return N_VGetArrayPointer(state_.get()); }

  void advance_to(double t_stop_s) { advance_to(t_stop_s, t_stop_s); }

  // The state at t_out_s <= t_stop_s, by CVODE's interpolation when it stepped past it.
  void advance_to(double t_out_s, double t_stop_s) {
    check(CVodeSetStopTime(cvode_.get(), t_stop_s), "CVodeSetStopTime");
    sunrealtype t_reached_s = 0.0;
    check(CVode(cvode_.get(), t_out_s, state_.get(), &t_reached_s, CV_NORMAL), "CVode");
  }

  // CVodeReInit zeroes CVODE's counters: keep what was done so far.
  void reinitialize(double t_s) {
    before_reinit_ = work();
    ++before_reinit_.reinits;
    check(CVodeReInit(cvode_.get(), t_s, state_.get()), "CVodeReInit");
  }

  SolverWork work() const {
    long steps = 0;
    long rhs_evals = 0;
    check(CVodeGetNumSteps(cvode_.get(), &steps), "CVodeGetNumSteps");
    check(CVodeGetNumRhsEvals(cvode_.get(), &rhs_evals), "CVodeGetNumRhsEvals");
    return {before_reinit_.steps + steps, before_reinit_.rhs_evals + rhs_evals,
            before_reinit_.reinits};
  }

 private:
  // Declared in creation order, so destroyed in the reverse.
  Owned<SUNContext> context_;
  Owned<N_Vector> state_;
  Owned<void*> cvode_;
  Owned<SUNMatrix> matrix_;
  Owned<SUNLinearSolver> solver_;
  SolverWork before_reinit_;
};

// log_points_per_tick 0: no log; n: a row at every tick and n - 1 in between.
RouteResult run_direct_cvode(const cosim::Signal& set_point, long samples,
                             int log_points_per_tick) {
  double held_V = 0.0;
  DirectCvode cvode(held_V);
  const double* x = cvode.state();
  DirectLog log;
  RouteResult result;
  for (long k = 0;; ++k) {
    const double t_s = tick_s(k);
    const double u_V = command_V(x, set_point.value(t_s));
    ++result.ticks;
    if (log_points_per_tick > 0) log.record(t_s, x);
    if (k + 1 == samples) break;
    if (u_V != held_V) {
      held_V = u_V;
      if (k > 0) cvode.reinitialize(t_s);  // a solver that has not stepped has no history
    }
    for (int j = 1; j < log_points_per_tick; ++j) {
      const double t_log_s =
          cosim::simtime_to_seconds(k * kPeriod + j * (kPeriod / log_points_per_tick));
      cvode.advance_to(t_log_s, tick_s(k + 1));
      log.record(t_log_s, x);
    }
    cvode.advance_to(tick_s(k + 1));
  }
  result.final_theta_rad = x[0];
  result.work = cvode.work();
  return result;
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
  if (with_log) result.final_theta_rad = log.states[seed_order[0]].back();
  return result;
}

struct Route {
  const char* name;
  std::function<RouteResult()> run;
};

struct Timing {
  std::vector<double> wall_s, cpu_s;  // one per repetition
  RouteResult result;

  double wall() const { return cosim::bench::median(wall_s); }
  double cpu() const { return cosim::bench::median(cpu_s); }
};

// Runs every route `repetitions` times, interleaved so that a slow spell of the machine
// hits them alike, and keeps each one's wall and CPU time per repetition.
std::vector<Timing> time_routes(const std::vector<Route>& routes, int repetitions) {
  std::vector<Timing> timings(routes.size());
  for (int rep = 0; rep < repetitions; ++rep) {
    for (std::size_t i = 0; i < routes.size(); ++i) {
      const double cpu_start = cosim::bench::process_cpu_s();
      const auto start = std::chrono::steady_clock::now();
      timings[i].result = routes[i].run();
      const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
      timings[i].wall_s.push_back(elapsed.count());
      timings[i].cpu_s.push_back(cosim::bench::process_cpu_s() - cpu_start);
    }
  }
  return timings;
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
    const auto us_per_sample = [&](double s) { return s * 1e6 / static_cast<double>(samples); };

    std::printf("antenna state-feedback loop: %ld ticks of T = %.1f s, medians of %d runs\n",
                samples, cosim::simtime_to_seconds(kPeriod), repetitions);
    std::printf("%-26s %10s %10s %12s %12s %10s\n", "route", "us/sample", "cpu us", "CVODE steps",
                "rhs evals", "reinits");
    for (std::size_t i = 0; i < routes.size(); ++i) {
      const SolverWork& work = timings[i].result.work;
      std::printf("%-26s %10.3f %10.3f %12ld %12ld %10ld\n", routes[i].name,
                  us_per_sample(timings[i].wall()), us_per_sample(timings[i].cpu()), work.steps,
                  work.rhs_evals, work.reinits);
    }
    const auto ratio = [](const char* name, const Timing& a, const Timing& b) {
      std::printf("ratio %s %.3f (cpu %.3f)\n", name, a.wall() / b.wall(), a.cpu() / b.cpu());
    };
    ratio("engine/direct_cvode", engine, direct);                          // target <= 1.3
    ratio("engine_log100/direct_cvode_log100", engine_fine, direct_fine);  // target <= 1.3
    ratio("engine_log100/engine_log_per_tick", engine_fine, logged);
    ratio("direct_cvode/exact_recursion", direct, exact);
    ratio("exact_path_vs_recursion", exact_path, exact_logged);  // target <= 3
    ratio("cvode_vs_exact_path", logged, exact_path);

    const double theta_exact = exact.result.final_theta_rad;
    const double theta_direct = direct.result.final_theta_rad;
    const double theta_engine = logged.result.final_theta_rad;
    const bool ticks_ok = std::all_of(timings.begin(), timings.end(),
                                      [&](const Timing& t) { return t.result.ticks == samples; });
    // Log points are not integrator stops: the engine does the same work at any log period.
    const bool same_engine_work =
        engine.result.work == logged.result.work && engine.result.work == engine_fine.result.work;
    const bool ok = ticks_ok && same_engine_work && agrees(theta_direct, theta_exact) &&
                    agrees(theta_engine, theta_exact) &&
                    agrees(engine_fine.result.final_theta_rad, theta_exact) &&
                    agrees(exact_path.result.final_theta_rad, theta_exact);
    std::printf(
        "sanity: final theta (rad) exact %.10f, direct CVODE %.10f, engine %.10f, engine exact "
        "path %.10f\n",
        theta_exact, theta_direct, theta_engine, exact_path.result.final_theta_rad);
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
