// A discrete plant as the Simulator runs it (docs/timing.md, "Discrete plants"): a task
// that fires at the plant's sample ticks k T, k = 0 .. samples - 1. At tick k the plant
// moves to sample k with the input and output it had at tick k - 1, gives y(k) for its
// input at the tick, and takes u(k) once the holds are written there; between ticks it
// holds its state and y(k). It has one input and one output: the Simulator's plant
// input 0 and plant output 0.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "cosim/engine/discrete_plant.hpp"
#include "cosim/engine/signal.hpp"
#include "cosim/engine/signal_samples.hpp"
#include "cosim/engine/sim_time.hpp"

namespace cosim {

class DiscretePlantTask {
 public:
  // period_s: the nominal period (impulses must fall on its multiples), > 0; the ticks
  // are at k times the period in nanoseconds. samples >= 1 (throws InputError otherwise).
  DiscretePlantTask(DiscretePlant& plant, double period_s, std::int64_t samples);

  SimTime period() const { return ticks_.period(); }
  SimTime last_tick() const { return ticks_.tick(samples_ - 1); }
  SimTime next_tick() const { return ticks_.tick(sample_ + 1); }
  bool has_direct_feedthrough() const { return plant_.has_direct_feedthrough(); }

  // When t is the next tick: moves the plant to that sample (from the one before, with
  // the input it took there) and returns its index k; else nullopt.
  std::optional<std::int64_t> tick(SimTime t);
  // y(k) for the plant's input u at the tick. Throws SimulationError when not finite.
  void evaluate(double u);
  // u(k), the input once the holds at the tick are written: the plant moves with it at
  // the next tick. Throws SimulationError when not finite.
  void take_input(double u);

  std::span<const double> outputs() const { return {&y_, 1}; }
  std::span<const double> state() const { return plant_.state(); }
  // The trace's state columns: k, then the plant's states.
  std::vector<std::string> column_names() const;
  std::span<const double> columns();

  // A signal's impulses as Kronecker deltas, their area per sample; throws InputError
  // for an impulse between two samples.
  std::vector<SampleImpulse> impulses(const Signal& signal) const;

 private:
  DiscretePlant& plant_;
  double period_s_;
  std::int64_t samples_;
  PeriodicTask ticks_;
  std::int64_t sample_ = -1;  // the current sample k; -1 before the first tick
  double u_ = 0.0;            // u(k), taken at the tick
  double y_ = 0.0;            // y(k), held until the next tick
  std::vector<double> columns_;
};

}  // namespace cosim
