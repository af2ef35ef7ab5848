#include "cosim/core/counter_random.hpp"

namespace cosim {

namespace {

// Random123's multipliers and Weyl key increments for Philox4x32.
constexpr std::uint32_t kMultiplier0 = 0xD2511F53u;
constexpr std::uint32_t kMultiplier1 = 0xCD9E8D57u;
constexpr std::uint32_t kWeyl0 = 0x9E3779B9u;
constexpr std::uint32_t kWeyl1 = 0xBB67AE85u;

std::uint32_t high_word(std::uint64_t v) { return static_cast<std::uint32_t>(v >> 32); }
std::uint32_t low_word(std::uint64_t v) { return static_cast<std::uint32_t>(v); }

}  // namespace

PhiloxCounter philox4x32_10(PhiloxCounter c, PhiloxKey k) {
  for (int round = 0; round < 10; ++round) {
    const std::uint64_t p0 = std::uint64_t{kMultiplier0} * c[0];
    const std::uint64_t p1 = std::uint64_t{kMultiplier1} * c[2];
    c = {high_word(p1) ^ c[1] ^ k[0], low_word(p1), high_word(p0) ^ c[3] ^ k[1], low_word(p0)};
    k = {k[0] + kWeyl0, k[1] + kWeyl1};
  }
  return c;
}

std::uint64_t fnv1a_64(std::string_view text) {
  std::uint64_t h = 0xcbf29ce484222325ull;  // the FNV offset basis
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ull;  // the FNV prime
  }
  return h;
}

std::uint64_t counter_bits(std::uint64_t seed, std::uint64_t index, std::string_view name) {
  const std::uint64_t name_hash = fnv1a_64(name);
  const PhiloxCounter block =
      philox4x32_10({low_word(index), high_word(index), low_word(name_hash), high_word(name_hash)},
                    {low_word(seed), high_word(seed)});
  return (std::uint64_t{block[1]} << 32) | block[0];
}

double counter_uniform(std::uint64_t seed, std::uint64_t index, std::string_view name) {
  // The top 53 bits, centred in their interval of width 2^-53: (j + 0.5) / 2^53.
  const std::uint64_t j = counter_bits(seed, index, name) >> 11;
  return (static_cast<double>(j) + 0.5) * 0x1.0p-53;
}

}  // namespace cosim
