// A signal read in discrete time, at the samples k T, k = 0 .. samples - 1: its impulses
// are Kronecker deltas, their area at the sample at their time.
#pragma once

#include <cstdint>
#include <vector>

#include "cosim/engine/signal.hpp"

namespace cosim {

// The impulses of a signal as a value per sample k = 0..samples-1 (their areas, summed).
// Throws InputError for an impulse between two sample times.
std::vector<double> impulse_samples(const Signal& signal, double period_s, std::int64_t samples);

// The samples of a signal, impulses included: u(k) = value(k T) + impulse areas at k.
std::vector<double> signal_samples(const Signal& signal, double period_s, std::int64_t samples);

}  // namespace cosim
