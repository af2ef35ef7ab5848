// A `--set key.path=value` assignment, applied to a shipped scenario's parameter tree as
// the command line applies it, then the scenario checked as `cosim validate` checks it.
#include <sstream>

#include "app/commands.hpp"
#include "fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string assignment = cosim::fuzz::as_text(data, size);
  cosim::fuzz::refusing_bad_input([&] {
    std::ostringstream out;
    cosim::validate_command({COSIM_SOURCE_DIR "/scenarios/antenna/lead_discretization.yaml",
                             std::nullopt,
                             {assignment}},
                            out);
  });
  return 0;
}
