// Exceptions of cosim. Every error the engine raises derives from cosim::Error, so the
// command line can turn any of them into one line on stderr and an exit code by class:
// InputError (bad scenario or usage: exit 2), SimulationError (the run failed: exit 3).
#pragma once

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
  using Error::Error;
};

}  // namespace cosim
