// A signal read in discrete time, at the samples k T, k = 0 .. samples - 1: its impulses
// are Kronecker deltas, their area at the sample at their time.
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "cosim/engine/signal.hpp"

namespace cosim {

// A Kronecker delta of `area` at sample k.
struct SampleImpulse {
  std::int64_t sample;
  double area;
};

// The impulses of a signal at the samples k = 0..samples-1, in sample order, the areas at
// one sample summed: as many as the signal has, whatever the number of samples. Throws
// InputError for an impulse between two sample times.
std::vector<SampleImpulse> sample_impulses(const Signal& signal, double period_s,
                                           std::int64_t samples);

// Reads sample impulses at samples that never decrease (a run's), in O(1) per read.
class SampleImpulseCursor {
 public:
  SampleImpulseCursor() = default;
  explicit SampleImpulseCursor(std::vector<SampleImpulse> impulses)
      : impulses_(std::move(impulses)) {}
  // The area at sample k (0 without an impulse there); k not below the last k read.
  double area_at(std::int64_t k) {
    while (next_ < impulses_.size() && impulses_[next_].sample < k) ++next_;
    return next_ < impulses_.size() && impulses_[next_].sample == k ? impulses_[next_].area : 0.0;
  }

 private:
  std::vector<SampleImpulse> impulses_;
  std::size_t next_ = 0;
};

// The samples of a signal, impulses included: u(k) = value(k T) + impulse areas at k.
std::vector<double> signal_samples(const Signal& signal, double period_s, std::int64_t samples);

}  // namespace cosim
