#include "cosim/engine/csv_trace_writer.hpp"

#include <charconv>

namespace cosim {

void CsvTraceWriter::begin(const std::vector<std::string>& state_names) {
  out_ << "t,r,y,y_meas,u";
  for (const auto& name : state_names) out_ << ',' << name;
  out_ << '\n';
}

void CsvTraceWriter::write_number(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out_.write(buffer, result.ptr - buffer);
}

void CsvTraceWriter::record(const TraceRow& row) {
  if (!row.logged) return;
  write_number(row.t_s);
  for (const double v : {row.r, row.y, row.y_meas, row.u}) {
    out_ << ',';
    write_number(v);
  }
  for (const double v : row.x) {
    out_ << ',';
    write_number(v);
  }
  out_ << '\n';
}

}  // namespace cosim
