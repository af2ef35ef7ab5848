// A scenario file as `cosim validate` takes it: parsed, every key checked, the plant, the
// controller's design and every compare variant built (nothing run).
#include <sstream>

#include "app/commands.hpp"
#include "fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path file = cosim::fuzz::as_file(data, size, ".yaml");
  cosim::fuzz::refusing_bad_input([&] {
    std::ostringstream out;
    cosim::validate_command({file, std::nullopt, {}}, out);
  });
  return 0;
}
