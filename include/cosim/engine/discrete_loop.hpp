// The run of a plant in discrete time, sample by sample, without an integrator: for
// k = 0, 1, ..., samples - 1 at t = k T (T = period_s; 1 for time in samples):
//   r(k) = the set-point signal at t plus its impulses (Kronecker deltas) at that sample;
//   open loop:  u(k) = r(k), y(k) = plant output for u(k);
//   closed loop (unity feedback): y(k) from the plant's past (it has no direct
//   feedthrough), u(k) = controller(r(k), y(k)), i.e. C(z) acting on e(k) = r(k) - y(k);
// then the observers see (t, r, y, y, u, [k, plant states]) and the plant advances with u(k).
// The trace's extra columns are the sample index k followed by the plant's states.
#pragma once

#include <cstdint>
#include <vector>

#include "cosim/engine/discrete_controller.hpp"
#include "cosim/engine/discrete_plant.hpp"
#include "cosim/engine/observer.hpp"
#include "cosim/engine/signal.hpp"
#include "cosim/engine/simulator.hpp"

namespace cosim {

// The impulses of a signal as a value per sample k = 0..samples-1 (their areas, summed).
// Throws InputError for an impulse between two sample times.
std::vector<double> impulse_samples(const Signal& signal, double period_s, std::int64_t samples);

// The samples of a signal, impulses included: u(k) = value(k T) + impulse areas at k.
std::vector<double> signal_samples(const Signal& signal, double period_s, std::int64_t samples);

class DiscreteLoop {
 public:
  // controller may be null (open loop). Throws InputError for a feedback loop around a
  // plant with direct feedthrough (y(k) would need u(k), which needs y(k)).
  DiscreteLoop(DiscretePlant& plant, DiscreteController* controller, SignalPtr reference,
               double period_s, std::int64_t samples);

  // Runs once; the observers see every sample. RunStats counts the controller's ticks.
  RunStats run(const std::vector<Observer*>& observers);

 private:
  DiscretePlant& plant_;
  DiscreteController* controller_;
  SignalPtr reference_;
  double period_s_;
  std::int64_t samples_;
  std::vector<double> impulses_;  // per sample
  std::vector<double> columns_;   // k and the states, rewritten at every sample
};

}  // namespace cosim
