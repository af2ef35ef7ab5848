// What moves a continuous plant's state from event to event for the simulator: CVODE
// (CvodeIntegrator) for any plant, or the exact matrix exponential (ExactLinearStepper)
// for a linear time-invariant plant whose inputs are constant between events. The
// simulator's event logic is the same for both.
#pragma once

#include <span>

#include "cosim/engine/ode_system.hpp"

namespace cosim {

struct IntegratorStats {
  long steps = 0;          // CVODE's internal steps; the exact path's intervals
  long rhs_evals = 0;      // right-hand side evaluations (the exact path: its forcing, per restart)
  long lin_rhs_evals = 0;  // CVODE's, for difference-quotient Jacobians: 0 when analytic
  long reinits = 0;
  long crossings = 0;  // zero crossings located (events inside the plant; CVODE only)
};

class PlantStepper {
 public:
  virtual ~PlantStepper() = default;
  // Moves the state to exactly t_stop_s (> the current time); on the way, every time
  // output asks for (before t_stop_s) gets the state there, without changing the path.
  // It stops early, at time(), where one of the system's crossing functions crosses zero
  // (Advance::crossing; crossed() says which); the caller reinitializes there.
  enum class Advance { reached, crossing };
  virtual Advance advance_to(double t_stop_s, DenseOutput* output) = 0;
  // After Advance::crossing: per crossing function, +1 rose through zero, -1 fell, 0 not.
  virtual std::span<const int> crossed() const = 0;
  virtual double time() const = 0;
  // The right-hand side jumped at the current time (a held input or a signal changed).
  virtual void reinitialize() = 0;
  // The same, and the state itself jumped to x (an impulse input).
  virtual void reinitialize(std::span<const double> x) = 0;
  virtual std::span<const double> state() const = 0;
  virtual IntegratorStats stats() const = 0;
};

}  // namespace cosim
