// The measurement path between a plant output and a sampler: adds a deterministic
// noise signal n(t) and seeded Gaussian noise, then quantizes to a step. It runs only at
// sensor ticks, so a run draws exactly one random number per tick and the same seed
// gives the same measurements on any machine built with the same standard library.
#pragma once

#include <cstdint>
#include <random>

#include "engine/ports.hpp"
#include "engine/signal.hpp"

namespace cosim {

struct SensorParameters {
  SignalPtr noise_signal;          // added to the true output; null for none
  double noise_std = 0.0;          // standard deviation of the Gaussian noise, >= 0
  std::uint64_t noise_seed = 0;    // seed of the generator
  double quantization_step = 0.0;  // > 0: round to a multiple of it; 0: none
};

class Sensor final : public Measurement {
 public:
  explicit Sensor(SensorParameters p);  // throws InputError for negative std or step
  double measure(double t_s, double true_value) override;

 private:
  SensorParameters p_;
  std::mt19937_64 generator_;
  std::normal_distribution<double> gaussian_;
};

}  // namespace cosim
