// What the figures need from a results folder's data files: the extent of a trace (its
// rows, first and last values, the range of the output) and the JSON files cosim wrote.
// The plot scripts draw the data themselves; these numbers place the bands and ranges.
#pragma once

#include <cstddef>
#include <filesystem>
#include <nlohmann/json.hpp>

namespace cosim {

struct TraceExtent {
  std::size_t rows = 0;  // data rows, the header not counted
  double y_first = 0.0;
  double y_last = 0.0;
  double r_last = 0.0;
  double y_min = 0.0;  // over the finite values of y and r
  double y_max = 0.0;
};

// Reads trace.csv's t, r and y columns; throws InputError naming the file when it cannot
// be read or has no rows.
TraceExtent read_trace_extent(const std::filesystem::path& trace_csv);

// Throws InputError naming the file when it cannot be read or parsed.
nlohmann::json read_json_file(const std::filesystem::path& file);

}  // namespace cosim
