// The files `cosim plot DIR` reads back from a results folder: trace.csv (its extent and
// as a number table) and summary.json / analysis.json.
#include "app/plot_data.hpp"
#include "fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path csv = cosim::fuzz::as_file(data, size, ".csv");
  cosim::fuzz::refusing_bad_input([&] { (void)cosim::read_trace_extent(csv); });
  cosim::fuzz::refusing_bad_input([&] { (void)cosim::read_number_table(csv); });
  const std::filesystem::path json = cosim::fuzz::as_file(data, size, ".json");
  cosim::fuzz::refusing_bad_input([&] { (void)cosim::read_json_file(json); });
  return 0;
}
