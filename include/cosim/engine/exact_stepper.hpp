// The exact path for a linear time-invariant plant whose inputs are constant between
// events: over an interval h, x(t + h) = Ad(h) x(t) + Gamma(h) g with Ad = exp(A h),
// Gamma = integral_0^h exp(A s) ds and g = B u + c the constant forcing, both read off the
// matrix exponential of [[A, I], [0, 0]] h (the zoh discretization with B = I). g is
// asked of the system at each (re)start; an input that changes between two restarts would
// make the path wrong, so the simulator uses this stepper only when every input is
// piecewise constant between the events where it restarts.
//
// Ad and Gamma are cached per interval in nanoseconds: a run has few distinct intervals
// (the controller period, the offsets of log points from events, the log period). Log
// points between events are chained from the event's state in their own vector, so the
// state at the next event does not depend on them. After the cache holds every interval
// a run uses, advancing allocates nothing; a miss computes a matrix exponential.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "cosim/engine/plant_stepper.hpp"
#include "cosim/engine/sim_time.hpp"

namespace cosim {

// dx/dt = A x + g(t), g constant between restarts: what the exact path advances.
class ForcedLinearSystem {
 public:
  virtual ~ForcedLinearSystem() = default;
  virtual std::size_t size() const = 0;
  // g at t_s (the right-hand side at x = 0); allocates nothing.
  virtual void forcing(double t_s, std::span<double> g) = 0;
};

class ExactLinearStepper final : public PlantStepper {
 public:
  // g(t) must be constant between reinitializations.
  ExactLinearStepper(ForcedLinearSystem& system, Eigen::MatrixXd A, double t0_s,
                     std::span<const double> x0);

  // A plant with crossing functions is never linear, so this path never stops at one.
  Advance advance_to(double t_stop_s, DenseOutput* output) override;
  std::span<const int> crossed() const override { return {}; }
  double time() const override { return simtime_to_seconds(t_); }
  void reinitialize() override;
  void reinitialize(std::span<const double> x) override;
  std::span<const double> state() const override { return {x_.data(), size()}; }
  IntegratorStats stats() const override { return stats_; }

 private:
  struct Transition {
    SimTime interval;       // ns
    Eigen::MatrixXd Ad;     // exp(A h)
    Eigen::MatrixXd Gamma;  // integral_0^h exp(A s) ds
  };
  // Enough for the intervals of a multi-rate run; beyond it, the oldest is replaced.
  static constexpr std::size_t kCachedIntervals = 16;

  std::size_t size() const { return static_cast<std::size_t>(x_.size()); }
  void evaluate_forcing();
  const Transition& transition(SimTime interval);
  // to = Ad(interval) from + Gamma(interval) g; interval >= 0.
  void step(SimTime interval, const Eigen::VectorXd& from, Eigen::VectorXd& to);

  ForcedLinearSystem* system_;
  Eigen::MatrixXd A_;
  SimTime t_;                // ns
  Eigen::VectorXd x_;        // the state at t_
  Eigen::VectorXd forcing_;  // g = B u over the current interval
  Eigen::VectorXd at_log_;   // the state at the last log point
  Eigen::VectorXd scratch_;  // the next state, swapped in
  std::vector<Transition> cache_;
  std::size_t oldest_ = 0;  // the entry a miss replaces once the cache is full
  IntegratorStats stats_;
};

}  // namespace cosim
