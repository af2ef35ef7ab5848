// The sample-and-hold ports between the continuous plant and the discrete controllers.
// HeldInput is a controller's zero-order hold (on a plant input, or on another
// controller's reference): it changes only at event times, and reports whether it
// changed so the integrator is re-initialised only then. Sampler
// reads one plant signal at a tick; the measured output goes through a Measurement
// (the sensor model) exactly once per sensor tick.
#pragma once

#include <cstddef>
#include <memory>
#include <span>

namespace cosim {

class HeldInput {
 public:
  explicit HeldInput(double initial_value = 0.0) : value_(initial_value) {}
  double value() const { return value_; }
  // Returns true when the held value changed (a jump of the right-hand side).
  bool hold(double value) {
    if (value == value_) return false;
    value_ = value;
    return true;
  }

 private:
  double value_;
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
