#include "cosim/engine/cvode_integrator.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "cosim/core/error.hpp"
#include "cosim/core/text.hpp"

namespace cosim {

namespace {

std::string flag_name(int flag) {
  char* name = CVodeGetReturnFlagName(flag);  // malloc'ed by SUNDIALS
  std::string out = name != nullptr ? name : std::to_string(flag);
  std::free(name);
  return out;
}

struct ContextDeleter {
  void operator()(SUNContext ctx) const { SUNContext_Free(&ctx); }
};
struct VectorDeleter {
  void operator()(N_Vector v) const { N_VDestroy(v); }
};
struct MatrixDeleter {
  void operator()(SUNMatrix m) const { SUNMatDestroy(m); }
};
struct LinearSolverDeleter {
  void operator()(SUNLinearSolver ls) const { SUNLinSolFree(ls); }
};
struct NonlinearSolverDeleter {
  void operator()(SUNNonlinearSolver nls) const { SUNNonlinSolFree(nls); }
};
struct CvodeDeleter {
  void operator()(void* mem) const { CVodeFree(&mem); }
};

}  // namespace

struct CvodeIntegrator::Sundials {
  OdeSystem* system = nullptr;
  std::size_t size = 0;
  const Eigen::MatrixXd* jacobian = nullptr;  // df/dx when constant (OdeSystem)
  std::string last_error;                     // CVODE's own message for the last failure
  std::unique_ptr<std::remove_pointer_t<SUNContext>, ContextDeleter> context;
  std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorDeleter> state;
  std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorDeleter> interpolated;  // dense output
  long max_steps_per_advance = 0;
  std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatrixDeleter> matrix;
  std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, LinearSolverDeleter> linear_solver;
  std::unique_ptr<std::remove_pointer_t<SUNNonlinearSolver>, NonlinearSolverDeleter> fixed_point;
  std::unique_ptr<void, CvodeDeleter> cvode;
  std::size_t crossing_count = 0;
  std::vector<int> crossed;  // CVodeGetRootInfo's, after a crossing
  long crossings_located = 0;

  void check(int flag, const char* call, double t_s) const {
    if (flag >= 0) return;
    std::string message =
        std::string(call) + " failed at t = " + time_text(t_s) + " s: " + flag_name(flag);
    if (!last_error.empty()) message += " (" + last_error + ")";
    throw SimulationError(message, t_s);
  }

  // Exceptions must not cross into C: a callback reports a failure as CVODE documents it
  // (-1), keeping what went wrong for the error message.
  template <typename Call>
  int guarded(const char* what, Call call) {
    try {
      call();
      return 0;
    } catch (const std::exception& e) {
      last_error = std::string(what) + " threw: " + e.what();
      return -1;
    } catch (...) {
      last_error = std::string(what) + " threw an unknown exception";
      return -1;
    }
  }

  static int rhs(sunrealtype t, N_Vector x, N_Vector dxdt, void* user_data) {
    auto* self = static_cast<Sundials*>(user_data);
    return self->guarded("right-hand side", [&] {
      self->system->rhs(t, std::span<const double>(N_VGetArrayPointer(x), self->size),
                        std::span<double>(N_VGetArrayPointer(dxdt), self->size));
    });
  }

  static int crossings(sunrealtype t, N_Vector x, sunrealtype* g, void* user_data) {
    auto* self = static_cast<Sundials*>(user_data);
    return self->guarded("crossing functions", [&] {
      self->system->crossings(t, std::span<const double>(N_VGetArrayPointer(x), self->size),
                              std::span<double>(g, self->crossing_count));
    });
  }

  // J = df/dx, the system's constant matrix (column-major both).
  static int dense_jacobian(sunrealtype, N_Vector, N_Vector, SUNMatrix J, void* user_data, N_Vector,
                            N_Vector, N_Vector) {
    const Eigen::MatrixXd& A = *static_cast<Sundials*>(user_data)->jacobian;
    std::copy(A.data(), A.data() + A.size(), SUNDenseMatrix_Data(J));
    return 0;
  }

  static void error_handler(int, const char* module, const char* function, char* msg,
                            void* user_data) {
    auto* self = static_cast<Sundials*>(user_data);
    self->last_error = std::string(module) + "::" + function + ": " + msg;
  }
};

CvodeIntegrator::CvodeIntegrator(OdeSystem& system, const IntegratorOptions& options, double t0_s,
                                 std::span<const double> x0)
    : s_(std::make_unique<Sundials>()), t_s_(t0_s) {
  if (!(options.rtol > 0.0)) throw InputError("solver.rtol must be > 0");
  if (!(options.atol > 0.0)) throw InputError("solver.atol must be > 0");
  if (!(options.max_step_s >= 0.0)) throw InputError("solver.max_step must be >= 0");
  if (system.size() == 0) throw InputError("the plant has no continuous state to integrate");
  if (x0.size() != system.size()) throw Error("integrator: initial state has the wrong size");

  Sundials& s = *s_;
  s.system = &system;
  s.size = system.size();
  SUNContext ctx = nullptr;
  s.check(SUNContext_Create(nullptr, &ctx), "SUNContext_Create", t0_s);
  s.context.reset(ctx);
  const auto n = static_cast<sunindextype>(s.size);
  s.state.reset(N_VNew_Serial(n, ctx));
  s.interpolated.reset(N_VNew_Serial(n, ctx));
  if (!s.state || !s.interpolated) throw SimulationError("N_VNew_Serial failed");
  s.max_steps_per_advance = options.max_steps_per_advance;
  std::copy(x0.begin(), x0.end(), N_VGetArrayPointer(s.state.get()));

  const int lmm = options.method == IntegratorOptions::Method::bdf ? CV_BDF : CV_ADAMS;
  s.cvode.reset(CVodeCreate(lmm, ctx));
  if (!s.cvode) throw SimulationError("CVodeCreate failed");
  void* mem = s.cvode.get();
  s.check(CVodeSetErrHandlerFn(mem, &Sundials::error_handler, &s), "CVodeSetErrHandlerFn", t0_s);
  s.check(CVodeInit(mem, &Sundials::rhs, t0_s, s.state.get()), "CVodeInit", t0_s);
  s.check(CVodeSetUserData(mem, &s), "CVodeSetUserData", t0_s);
  s.check(CVodeSStolerances(mem, options.rtol, options.atol), "CVodeSStolerances", t0_s);
  if (options.max_step_s > 0.0) {
    s.check(CVodeSetMaxStep(mem, options.max_step_s), "CVodeSetMaxStep", t0_s);
  }
  s.crossing_count = system.crossing_count();
  if (s.crossing_count > 0) {
    s.crossed.assign(s.crossing_count, 0);
    s.check(CVodeRootInit(mem, static_cast<int>(s.crossing_count), &Sundials::crossings),
            "CVodeRootInit", t0_s);
  }
  if (options.method == IntegratorOptions::Method::bdf) {
    s.matrix.reset(SUNDenseMatrix(n, n, ctx));
    s.linear_solver.reset(SUNLinSol_Dense(s.state.get(), s.matrix.get(), ctx));
    if (!s.matrix || !s.linear_solver) throw SimulationError("dense linear solver creation failed");
    s.check(CVodeSetLinearSolver(mem, s.linear_solver.get(), s.matrix.get()),
            "CVodeSetLinearSolver", t0_s);
    s.jacobian = system.constant_jacobian();
    if (s.jacobian != nullptr) {
      const auto rows = static_cast<Eigen::Index>(s.size);
      if (s.jacobian->rows() != rows || s.jacobian->cols() != rows) {
        throw Error("integrator: the system's Jacobian has the wrong size");
      }
      s.check(CVodeSetJacFn(mem, &Sundials::dense_jacobian), "CVodeSetJacFn", t0_s);
    }
  } else {
    s.fixed_point.reset(SUNNonlinSol_FixedPoint(s.state.get(), 0, ctx));
    if (!s.fixed_point) throw SimulationError("fixed-point solver creation failed");
    s.check(CVodeSetNonlinearSolver(mem, s.fixed_point.get()), "CVodeSetNonlinearSolver", t0_s);
  }
}

CvodeIntegrator::~CvodeIntegrator() = default;

CvodeIntegrator::Advance CvodeIntegrator::advance_to(double t_stop_s, DenseOutput* output) {
  if (!(t_stop_s > t_s_)) {
    throw Error("integrator: advance_to(" + time_text(t_stop_s) +
                ") is not after the current time " + time_text(t_s_));
  }
  Sundials& s = *s_;
  s.last_error.clear();
  void* mem = s.cvode.get();
  s.check(CVodeSetStopTime(mem, t_stop_s), "CVodeSetStopTime", t_s_);
  // One step per call, tout = t_stop_s: CVODE's first step size after a (re)start is
  // estimated from tout, so it is the event's, whatever the log points in between.
  sunrealtype t_reached = t_s_;
  // The step limit counts from the last time reached that anyone asked for (an event or
  // a log point), as CVODE's own does from tout to tout.
  for (long steps = 0; t_reached < t_stop_s; ++steps) {
    if (steps == s.max_steps_per_advance) {
      throw SimulationError("CVode failed at t = " + time_text(t_reached) + " s: more than " +
                                std::to_string(s.max_steps_per_advance) +
                                " steps without reaching the next log point or event",
                            t_reached);
    }
    const int flag = CVode(mem, t_stop_s, s.state.get(), &t_reached, CV_ONE_STEP);
    s.check(flag, "CVode", t_reached);
    // At a crossing, t_reached is the crossing and the step went past it: log points up
    // to the crossing only, for the path beyond it changes with the mode.
    while (output != nullptr && output->next_output_s() <= t_reached) {
      const double t_out_s = output->next_output_s();
      s.check(CVodeGetDky(mem, t_out_s, 0, s.interpolated.get()), "CVodeGetDky", t_out_s);
      output->output(t_out_s, {N_VGetArrayPointer(s.interpolated.get()), s.size});
      steps = 0;
    }
    if (flag == CV_ROOT_RETURN) {
      s.check(CVodeGetRootInfo(mem, s.crossed.data()), "CVodeGetRootInfo", t_reached);
      ++s.crossings_located;
      t_s_ = t_reached;
      return Advance::crossing;
    }
  }
  t_s_ = t_stop_s;  // CV_TSTOP_RETURN: the solver stopped on t_stop_s
  return Advance::reached;
}

std::span<const int> CvodeIntegrator::crossed() const { return s_->crossed; }

void CvodeIntegrator::reinitialize() {
  Sundials& s = *s_;
  const IntegratorStats so_far = stats();
  s.check(CVodeReInit(s.cvode.get(), t_s_, s.state.get()), "CVodeReInit", t_s_);
  before_reinit_ = so_far;
  ++before_reinit_.reinits;
}

void CvodeIntegrator::reinitialize(std::span<const double> x) {
  std::copy(x.begin(), x.end(), N_VGetArrayPointer(s_->state.get()));
  reinitialize();
}

std::span<const double> CvodeIntegrator::state() const {
  return {N_VGetArrayPointer(s_->state.get()), s_->size};
}

IntegratorStats CvodeIntegrator::stats() const {
  long steps = 0;
  long rhs_evals = 0;
  s_->check(CVodeGetNumSteps(s_->cvode.get(), &steps), "CVodeGetNumSteps", t_s_);
  s_->check(CVodeGetNumRhsEvals(s_->cvode.get(), &rhs_evals), "CVodeGetNumRhsEvals", t_s_);
  long lin_rhs_evals = 0;  // Adams-Moulton with functional iteration has no linear solver
  if (s_->linear_solver) {
    s_->check(CVodeGetNumLinRhsEvals(s_->cvode.get(), &lin_rhs_evals), "CVodeGetNumLinRhsEvals",
              t_s_);
  }
  return {before_reinit_.steps + steps, before_reinit_.rhs_evals + rhs_evals,
          before_reinit_.lin_rhs_evals + lin_rhs_evals, before_reinit_.reinits,
          s_->crossings_located};
}

}  // namespace cosim
