// What the figures need from a results folder's data files: the extent of a trace (its
// rows, first and last values, the range of the output) and the JSON files cosim wrote.
// The plot scripts draw the data themselves; these numbers place the bands and ranges.
#pragma once

#include <cstddef>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace cosim {

struct TraceExtent {
  std::size_t rows = 0;  // data rows, the header not counted
  double y_first = 0.0;
  double y_last = 0.0;
  double r_last = 0.0;
  double y_min = 0.0;  // over the finite values of y and r
  double y_max = 0.0;
  double u_min = 0.0;  // over the finite values of u
  double u_max = 0.0;
  bool sample_index = false;  // a column k: a discrete plant's run, y exists at the samples
};

// Reads trace.csv's r, y and u columns (and whether it has k); throws InputError naming the file
// when it cannot be read or has no rows.
TraceExtent read_trace_extent(const std::filesystem::path& trace_csv);

// A CSV file of numbers with a header row (bode.csv): one vector per column, by name.
struct NumberTable {
  std::vector<std::string> header;
  std::vector<std::vector<double>> columns;  // in header order

  bool has(const std::string& name) const;
  // Throws InputError when there is no such column.
  const std::vector<double>& column(const std::string& name) const;
};

// Reads every column as numbers ("nan" and "inf" included); throws InputError naming the
// file when it cannot be read, has no rows, or holds a field that is not a number.
NumberTable read_number_table(const std::filesystem::path& csv);

// Throws InputError naming the file when it cannot be read or parsed.
nlohmann::json read_json_file(const std::filesystem::path& file);

}  // namespace cosim
