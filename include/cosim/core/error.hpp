// Exceptions of cosim. Every error the engine raises derives from cosim::Error, so the
// command line can turn any of them into one line on stderr and an exit code by class:
// InputError (bad scenario or usage: exit 2), SimulationError (the run failed: exit 3).
#pragma once

#include <optional>
#include <stdexcept>
#include <string>

namespace cosim {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Bad input: a malformed scenario, an unknown key, an impossible design request.
class InputError : public Error {
 public:
  using Error::Error;
};

// The simulation itself failed: an integrator error, a non-finite state.
class SimulationError : public Error {
 public:
  // time_s: the simulated time the run had reached when it failed, when known.
  explicit SimulationError(const std::string& what, std::optional<double> time_s = std::nullopt)
      : Error(what), time_s_(time_s) {}
  std::optional<double> time_s() const { return time_s_; }

 private:
  std::optional<double> time_s_;
};

}  // namespace cosim
