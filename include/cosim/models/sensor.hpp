// The measurement path between a plant output and a sampler: adds a deterministic
// noise signal n(t) and seeded Gaussian noise, then quantizes to a step. It runs only at
// sensor ticks, so a run draws exactly one random number per tick and the same seed
// gives the same measurements on any machine built with the same standard library.
// Each control task reads through a path of its own (path_for_task): task 0's generator
// is seeded with the seed itself, task i > 0's with counter_bits(seed, i, ...), so the
// tasks' noise streams are independent and none depends on another's ticks.
// An optional anti-aliasing filter in front of it is continuous, so it is not part of
// this class but a state of the plant (anti_aliasing_filter(), wired by the scenario).
#pragma once

#include <cstdint>
#include <random>

#include "cosim/engine/component.hpp"
#include "cosim/engine/ports.hpp"
#include "cosim/engine/signal.hpp"

namespace cosim {

struct SensorParameters {
  SignalPtr noise_signal;          // added to the true output; null for none
  double noise_std = 0.0;          // standard deviation of the Gaussian noise, >= 0
  std::uint64_t noise_seed = 0;    // seed of the generator
  double quantization_step = 0.0;  // > 0: round to a multiple of it; 0: none
};

// The first-order low-pass 1 / (s / wc + 1), wc = 2 pi cutoff_hz, as a linear block
// (state: the filtered value); throws InputError unless cutoff_hz > 0 and finite.
LinearBlock anti_aliasing_filter(double cutoff_hz);

class Sensor final : public Measurement {
 public:
  explicit Sensor(SensorParameters p);  // throws InputError for negative std or step
  double measure(double t_s, double true_value) override;
  std::unique_ptr<Measurement> path_for_task(std::size_t task) const override;

 private:
  SensorParameters p_;
  std::mt19937_64 generator_;
  std::normal_distribution<double> gaussian_;
};

}  // namespace cosim
