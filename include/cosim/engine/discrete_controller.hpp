// A controller that runs at its own sample ticks: it reads the set-point and the sampled
// measurements and returns the command that the zero-order hold applies until the
// next tick. Implementations keep their own discrete state.
#pragma once

#include <nlohmann/json.hpp>
#include <span>

namespace cosim {

class DiscreteController {
 public:
  virtual ~DiscreteController() = default;
  // How many measurements update() expects, in the order the scenario lists them.
  virtual std::size_t measurement_count() const = 0;
  // One tick: set-point r and the measurements sampled at this tick.
  virtual double update(double reference, std::span<const double> measurements) = 0;
  // The design as computed or given (gains, coefficients), for summaries.
  virtual nlohmann::json describe() const = 0;
};

}  // namespace cosim
