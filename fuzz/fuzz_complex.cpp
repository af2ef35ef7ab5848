// A complex number as a scenario writes a pole or a zero ("0.8-0.2j"): parsed, and what it
// parses to written back by complex_text must parse to the same number (the round trip
// the analysis output and --set rely on).
#include <cstdlib>

#include "cosim/core/complex_text.hpp"
#include "fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::optional<std::complex<double>> value =
      cosim::parse_complex(cosim::fuzz::as_text(data, size));
  if (!value) return 0;
  const std::optional<std::complex<double>> again =
      cosim::parse_complex(cosim::complex_text(*value));
  if (!again || *again != *value) std::abort();
  return 0;
}
