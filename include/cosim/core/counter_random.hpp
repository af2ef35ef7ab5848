// Random numbers that are a pure function of where they are used: Philox4x32-10
// (Salmon, Moraes, Dror, Shaw, "Parallel random numbers: as easy as 1, 2, 3", SC 2011),
// a counter-based generator. A sweep's draw for run sample s and key K is
// philox(counter = (s, hash(K)), key = seed): it does not depend on how many runs there
// are, in which order they run or on how many workers or machines (docs/sweeps.md).
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

namespace cosim {

using PhiloxCounter = std::array<std::uint32_t, 4>;
using PhiloxKey = std::array<std::uint32_t, 2>;

// The 10-round Philox4x32 block of `counter` under `key` (Random123's philox4x32_10).
PhiloxCounter philox4x32_10(PhiloxCounter counter, PhiloxKey key);

// FNV-1a, 64 bits: a name as a number that is the same on every machine and build
// (std::hash is not).
std::uint64_t fnv1a_64(std::string_view text);

// 64 random bits for (seed, index, name).
std::uint64_t counter_bits(std::uint64_t seed, std::uint64_t index, std::string_view name);

// A uniform draw in the open interval (0, 1) for (seed, index, name): 53 random bits,
// never 0 nor 1, so that a quantile function can take it.
double counter_uniform(std::uint64_t seed, std::uint64_t index, std::string_view name);

}  // namespace cosim
