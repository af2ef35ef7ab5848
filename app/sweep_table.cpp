#include "app/sweep_table.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "app/csv_fields.hpp"
#include "cosim/core/error.hpp"
#include "cosim/core/text.hpp"

namespace cosim {

namespace {

constexpr const char* kPass = "pass";
constexpr const char* kFail = "fail";

RunStatus status_named(const std::string& name, const std::string& where) {
  for (const RunStatus s :
       {RunStatus::failed, RunStatus::unstable, RunStatus::spec_failed, RunStatus::ok}) {
    if (name == status_name(s)) return s;
  }
  throw InputError(where + ": unknown status '" + name + "'");
}

double number_or_nan(const std::string& text, const std::string& where) {
  if (text.empty()) return std::numeric_limits<double>::quiet_NaN();
  double v = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size()) {
    throw InputError(where + ": '" + text + "' is not a number");
  }
  return v;
}

std::size_t run_index(const std::string& text, const std::string& where) {
  std::size_t v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || text.empty()) {
    throw InputError(where + ": '" + text + "' is not a run index");
  }
  return v;
}

}  // namespace

std::vector<std::string> sweep_csv_header(const SweepColumns& columns) {
  std::vector<std::string> header{"run", "status"};
  header.insert(header.end(), columns.keys.begin(), columns.keys.end());
  header.insert(header.end(), columns.metrics.begin(), columns.metrics.end());
  for (const SpecCheck& spec : columns.specs) header.push_back(spec_label(spec));
  header.emplace_back("error");
  return header;
}

std::string sweep_csv_line(const SweepRow& row) {
  std::ostringstream line;
  line << row.index << "," << status_name(row.status);
  for (const std::string& v : row.values) line << "," << csv_field(v);
  for (const double v : row.metrics) line << "," << (std::isnan(v) ? "" : exact_number_text(v));
  for (const bool pass : row.passes) line << "," << (pass ? kPass : kFail);
  line << "," << csv_field(row.error);
  return line.str();
}

SweepRow parse_sweep_csv_line(const std::string& line, const SweepColumns& columns,
                              const std::string& where) {
  const std::size_t keys = columns.keys.size(), metrics = columns.metrics.size();
  const std::size_t specs = columns.specs.size();
  const std::vector<std::string> f = csv_fields(line, where);
  if (f.size() != 3 + keys + metrics + specs) {
    throw InputError(where + ": expected " + std::to_string(3 + keys + metrics + specs) +
                     " fields, got " + std::to_string(f.size()));
  }
  SweepRow row;
  row.index = run_index(f[0], where);
  row.status = status_named(f[1], where);
  std::size_t at = 2;
  for (std::size_t k = 0; k < keys; ++k) row.values.push_back(f[at++]);
  for (std::size_t k = 0; k < metrics; ++k) row.metrics.push_back(number_or_nan(f[at++], where));
  for (std::size_t k = 0; k < specs; ++k) {
    if (f[at] != kPass && f[at] != kFail) {
      throw InputError(where + ": '" + f[at] + "' is neither pass nor fail");
    }
    row.passes.push_back(f[at++] == kPass);
  }
  row.error = f[at];
  return row;
}

std::string sweep_csv(const SweepColumns& columns, const std::vector<SweepRow>& rows) {
  std::string csv;
  const std::vector<std::string> header = sweep_csv_header(columns);
  for (std::size_t i = 0; i < header.size(); ++i) csv += (i ? "," : "") + csv_field(header[i]);
  csv += "\n";
  for (const SweepRow& row : rows) csv += sweep_csv_line(row) + "\n";
  return csv;
}

std::vector<SweepRow> read_sweep_csv(const std::filesystem::path& file,
                                     const SweepColumns& columns) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot read the sweep's rows");
  std::string line;
  std::getline(in, line);
  if (csv_fields(line, file.string() + ":1") != sweep_csv_header(columns)) {
    throw InputError(file.string() +
                     ":1: the columns are not this sweep's (another scenario, "
                     "other overrides or another version of the file)");
  }
  std::vector<SweepRow> rows;
  for (int number = 2; std::getline(in, line); ++number) {
    rows.push_back(
        parse_sweep_csv_line(line, columns, file.string() + ":" + std::to_string(number)));
  }
  return rows;
}

}  // namespace cosim
