// The simulation options most engine tests need: a run of duration_s, logged every
// log_period_s, the integrator at its defaults.
#pragma once

#include "cosim/engine/simulator.hpp"

namespace cosim::test {

inline SimulationOptions run_options(double duration_s, double log_period_s) {
  SimulationOptions o;
  o.duration = seconds_to_simtime(duration_s);
  o.log_period = seconds_to_simtime(log_period_s);
  return o;
}

}  // namespace cosim::test
