#include "cosim/engine/exact_stepper.hpp"

#include <algorithm>

#include "cosim/core/error.hpp"
#include "cosim/core/text.hpp"
#include "cosim/lti/discretize.hpp"

namespace cosim {

ExactLinearStepper::ExactLinearStepper(ForcedLinearSystem& system, Eigen::MatrixXd A, double t0_s,
                                       std::span<const double> x0)
    : system_(&system),
      A_(std::move(A)),
      t_(seconds_to_simtime(t0_s)),
      x_(Eigen::Map<const Eigen::VectorXd>(x0.data(), static_cast<Eigen::Index>(x0.size()))),
      forcing_(x_.size()),
      at_log_(x_.size()),
      scratch_(x_.size()),
      stats_() {
  if (system.size() != x0.size() || A_.rows() != x_.size() || A_.cols() != x_.size()) {
    throw Error("exact stepper: the state, the system and A differ in size");
  }
  cache_.reserve(kCachedIntervals);
  evaluate_forcing();
}

void ExactLinearStepper::evaluate_forcing() {
  system_->forcing(simtime_to_seconds(t_), {forcing_.data(), size()});
  ++stats_.rhs_evals;
}

const ExactLinearStepper::Transition& ExactLinearStepper::transition(SimTime interval) {
  for (const Transition& c : cache_) {
    if (c.interval == interval) return c;
  }
  const Eigen::Index n = A_.rows();
  const StateSpace d =
      c2d(StateSpace{A_, Eigen::MatrixXd::Identity(n, n), Eigen::MatrixXd::Zero(0, n),
                     Eigen::MatrixXd::Zero(0, n), 0.0},
          simtime_to_seconds(interval), DiscretizationMethod::zoh);
  if (cache_.size() < kCachedIntervals) {
    cache_.push_back({interval, d.A, d.B});
    return cache_.back();
  }
  Transition& replaced = cache_[oldest_];
  oldest_ = (oldest_ + 1) % kCachedIntervals;
  replaced = {interval, d.A, d.B};
  return replaced;
}

void ExactLinearStepper::step(SimTime interval, const Eigen::VectorXd& from, Eigen::VectorXd& to) {
  if (interval == 0) {
    to = from;
    return;
  }
  const Transition& c = transition(interval);
  // Coefficient-wise products: a plant's few states are too small for the blocked kernel.
  to.noalias() = c.Ad.lazyProduct(from) + c.Gamma.lazyProduct(forcing_);
}

PlantStepper::Advance ExactLinearStepper::advance_to(double t_stop_s, DenseOutput* output) {
  const SimTime stop = seconds_to_simtime(t_stop_s);
  if (stop <= t_) {
    throw Error("exact stepper: advance_to(" + time_text(t_stop_s) +
                ") is not after the current time " + time_text(simtime_to_seconds(t_)));
  }
  if (output != nullptr) {
    SimTime logged = t_;
    at_log_ = x_;
    while (output->next_output_s() <= t_stop_s) {
      const SimTime at = seconds_to_simtime(output->next_output_s());
      step(at - logged, at_log_, scratch_);
      at_log_.swap(scratch_);
      logged = at;
      output->output(simtime_to_seconds(at), {at_log_.data(), size()});
    }
  }
  step(stop - t_, x_, scratch_);
  x_.swap(scratch_);
  t_ = stop;
  ++stats_.steps;
  return Advance::reached;
}

void ExactLinearStepper::reinitialize() {
  evaluate_forcing();
  ++stats_.reinits;
}

void ExactLinearStepper::reinitialize(std::span<const double> x) {
  std::copy(x.begin(), x.end(), x_.data());
  reinitialize();
}

}  // namespace cosim
