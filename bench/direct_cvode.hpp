// The baseline of the loop benchmarks (bench/antenna_loop_bench.cpp,
// bench/dc_motor_loop_bench.cpp): CVODE called directly on a plain linear right-hand side
// dx/dt = A x + B v, with the engine's solver settings (BDF, the dense solver, the analytic
// Jacobian J = A) and its pattern (a stop time before every CVode call, CVodeReInit exactly
// when the held input changed). What CVODE alone costs for the loop the engine runs.
#pragma once

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <Eigen/Dense>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace cosim::bench {

// What CVODE did, summed over its re-initializations.
struct SolverWork {
  long steps = 0;
  long rhs_evals = 0;
  long reinits = 0;
  bool operator==(const SolverWork&) const = default;
};

inline void check(int flag, const char* call) {
  if (flag < 0)
    throw std::runtime_error(std::string(call) + " failed: flag " + std::to_string(flag));
}

template <class Pointer>
Pointer require(Pointer p, const char* call) {
  if (p == nullptr) throw std::runtime_error(std::string(call) + " returned null");
  return p;
}

// x' = A x + B v, v held; N states, fixed at compile time as a hand-written loop would be.
template <int N>
struct LinearPlant {
  Eigen::Matrix<double, N, N> A;
  Eigen::Matrix<double, N, 1> B;
  double held_input = 0.0;
};

template <int N>
int linear_rhs(sunrealtype, N_Vector x, N_Vector dxdt, void* user_data) {
  const auto& plant = *static_cast<const LinearPlant<N>*>(user_data);
  Eigen::Map<Eigen::Matrix<double, N, 1>>(N_VGetArrayPointer(dxdt)).noalias() =
      plant.A * Eigen::Map<const Eigen::Matrix<double, N, 1>>(N_VGetArrayPointer(x)) +
      plant.B * plant.held_input;
  return 0;
}

template <int N>
int linear_jacobian(sunrealtype, N_Vector, N_Vector, SUNMatrix J, void* user_data, N_Vector,
                    N_Vector, N_Vector) {
  const auto& plant = *static_cast<const LinearPlant<N>*>(user_data);
  for (int i = 0; i < N; ++i) {
    for (int j = 0; j < N; ++j) SM_ELEMENT_D(J, i, j) = plant.A(i, j);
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

template <int N>
class DirectCvode {
 public:
  // plant is read by the right-hand side (its held_input is the loop's command); it must
  // outlive this object. The state starts at 0.
  DirectCvode(LinearPlant<N>& plant, double rtol, double atol) {
    constexpr sunindextype n = N;
    SUNContext context = nullptr;
    check(SUNContext_Create(nullptr, &context), "SUNContext_Create");
    context_.reset(context);
    state_.reset(require(N_VNew_Serial(n, context), "N_VNew_Serial"));
    N_VConst(0.0, state_.get());
    cvode_.reset(require(CVodeCreate(CV_BDF, context), "CVodeCreate"));
    void* mem = cvode_.get();
    check(CVodeInit(mem, &linear_rhs<N>, 0.0, state_.get()), "CVodeInit");
    check(CVodeSetUserData(mem, &plant), "CVodeSetUserData");
    check(CVodeSStolerances(mem, rtol, atol), "CVodeSStolerances");
    matrix_.reset(require(SUNDenseMatrix(n, n, context), "SUNDenseMatrix"));
    solver_.reset(
        require(SUNLinSol_Dense(state_.get(), matrix_.get(), context), "SUNLinSol_Dense"));
    check(CVodeSetLinearSolver(mem, solver_.get(), matrix_.get()), "CVodeSetLinearSolver");
    check(CVodeSetJacFn(mem, &linear_jacobian<N>), "CVodeSetJacFn");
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

}  // namespace cosim::bench
