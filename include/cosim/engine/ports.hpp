// The sample-and-hold ports between the continuous plant and the discrete controllers.
// Hold is a controller's hold (on a plant input, or on another controller's reference):
// zero-order, first-order or triangle (lti/sample_hold.hpp), it changes only at event
// times, and reports whether it changed so the integrator is re-initialised only then.
// Sampler reads one plant signal at a tick; the measured output goes through a
// Measurement (the sensor model) exactly once per sensor tick.
#pragma once

#include <cstddef>
#include <memory>
#include <span>

#include "cosim/lti/sample_hold.hpp"

namespace cosim {

class Hold {
 public:
  // period_s: the controller's period T, the ramps' length (unused by the zero-order hold).
  explicit Hold(HoldKind kind = HoldKind::zero_order, double period_s = 0.0)
      : kind_(kind), period_s_(period_s) {}
  // u(t) from the last write on: a + b (t - t_write).
  double value_at(double t_s) const { return start_value_ + slope_ * (t_s - start_s_); }
  double slope() const { return slope_; }  // b [units of u / s]
  // Writes the command computed at a tick; true when u changed from t on (a jump or a kink
  // of the right-hand side).
  bool write(double t_s, double command) {
    double start = command, slope = 0.0;
    if (kind_ != HoldKind::zero_order) slope = (command - last_command_) / period_s_;
    if (kind_ == HoldKind::triangle) start = last_command_;
    last_command_ = command;
    const bool changed = start != value_at(t_s) || slope != slope_;
    start_value_ = start;
    slope_ = slope;
    start_s_ = t_s;
    return changed;
  }

 private:
  HoldKind kind_;
  double period_s_;
  double last_command_ = 0.0;  // c_{k-1}
  double start_value_ = 0.0, slope_ = 0.0, start_s_ = 0.0;
};

// A sensor model between the true output and what a controller sees.
class Measurement {
 public:
  virtual ~Measurement() = default;
  virtual double measure(double t_s, double true_value) = 0;
  // The measurement path of control task `task`, from its first reading: the same model
  // with a stream of its own, so that what one task reads never depends on when another
  // one reads. Task 0's path draws as this one would, so a single loop reads as before.
  virtual std::unique_ptr<Measurement> path_for_task(std::size_t task) const = 0;
};

class Sampler {
 public:
  enum class Source {
    state,            // a plant state, read exactly
    output,           // a plant output, read exactly
    measured_output,  // the scenario's output through the sensor, as sampled at this tick
  };
  Sampler(Source source, std::size_t index) : source_(source), index_(index) {}
  Source source() const { return source_; }
  std::size_t index() const { return index_; }  // of the state or output read
  double sample(std::span<const double> x, std::span<const double> outputs,
                double measured_output) const {
    switch (source_) {
      case Source::state:
        return x[index_];
      case Source::output:
        return outputs[index_];
      case Source::measured_output:
        break;
    }
    return measured_output;
  }

 private:
  Source source_;
  std::size_t index_;
};

}  // namespace cosim
