#include "app/plot_data.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cosim/core/error.hpp"

namespace cosim {

namespace {

std::vector<std::string> split_commas(const std::string& line) {
  std::vector<std::string> fields;
  std::istringstream in(line);
  for (std::string field; std::getline(in, field, ',');) fields.push_back(field);
  return fields;
}

std::size_t column_index(const std::vector<std::string>& header, const std::string& name,
                         const std::filesystem::path& file) {
  const auto it = std::find(header.begin(), header.end(), name);
  if (it == header.end()) throw InputError(file.string() + ": no column '" + name + "'");
  return static_cast<std::size_t>(it - header.begin());
}

// A diverging run writes "inf" or "nan", which from_chars reads as such.
double parse_number(const std::string& text, const std::filesystem::path& file) {
  double value = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc{} || end != text.data() + text.size()) {
    throw InputError(file.string() + ": '" + text + "' is not a number");
  }
  return value;
}

}  // namespace

TraceExtent read_trace_extent(const std::filesystem::path& trace_csv) {
  std::ifstream in(trace_csv);
  std::string line;
  if (!in || !std::getline(in, line)) throw InputError(trace_csv.string() + ": cannot read");
  const std::vector<std::string> header = split_commas(line);
  const std::size_t r_col = column_index(header, "r", trace_csv);
  const std::size_t y_col = column_index(header, "y", trace_csv);
  const std::size_t u_col = column_index(header, "u", trace_csv);
  TraceExtent extent;
  extent.sample_index = std::find(header.begin(), header.end(), "k") != header.end();
  extent.y_min = INFINITY;
  extent.y_max = -INFINITY;
  extent.u_min = INFINITY;
  extent.u_max = -INFINITY;
  while (std::getline(in, line)) {
    const std::vector<std::string> fields = split_commas(line);
    if (fields.size() != header.size()) {
      throw InputError(trace_csv.string() + ": row " + std::to_string(extent.rows + 1) + " has " +
                       std::to_string(fields.size()) + " fields, the header " +
                       std::to_string(header.size()));
    }
    const double r = parse_number(fields[r_col], trace_csv);
    const double y = parse_number(fields[y_col], trace_csv);
    if (extent.rows == 0) extent.y_first = y;
    extent.y_last = y;
    extent.r_last = r;
    for (const double v : {r, y}) {
      if (!std::isfinite(v)) continue;
      extent.y_min = std::min(extent.y_min, v);
      extent.y_max = std::max(extent.y_max, v);
    }
    if (const double u = parse_number(fields[u_col], trace_csv); std::isfinite(u)) {
      extent.u_min = std::min(extent.u_min, u);
      extent.u_max = std::max(extent.u_max, u);
    }
    ++extent.rows;
  }
  if (extent.rows == 0) throw InputError(trace_csv.string() + ": no data rows");
  return extent;
}

bool NumberTable::has(const std::string& name) const {
  return std::find(header.begin(), header.end(), name) != header.end();
}

const std::vector<double>& NumberTable::column(const std::string& name) const {
  const auto it = std::find(header.begin(), header.end(), name);
  if (it == header.end()) throw InputError("no column '" + name + "'");
  return columns[static_cast<std::size_t>(it - header.begin())];
}

NumberTable read_number_table(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  std::string line;
  if (!in || !std::getline(in, line)) throw InputError(csv.string() + ": cannot read");
  NumberTable table;
  table.header = split_commas(line);
  table.columns.resize(table.header.size());
  std::size_t rows = 0;
  while (std::getline(in, line)) {
    const std::vector<std::string> fields = split_commas(line);
    ++rows;
    if (fields.size() != table.header.size()) {
      throw InputError(csv.string() + ": row " + std::to_string(rows) + " has " +
                       std::to_string(fields.size()) + " fields, the header " +
                       std::to_string(table.header.size()));
    }
    for (std::size_t i = 0; i < fields.size(); ++i) {
      table.columns[i].push_back(parse_number(fields[i], csv));
    }
  }
  if (rows == 0) throw InputError(csv.string() + ": no data rows");
  return table;
}

nlohmann::json read_json_file(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot read");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file.string() + ": " + e.what());
  }
}

}  // namespace cosim
