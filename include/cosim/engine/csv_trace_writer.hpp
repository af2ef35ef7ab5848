// Writes the trace as CSV: a header row (t, r, y, y_meas, u, then every plant state by
// its name), then one row per logged output point (TraceRow::logged), each number in the shortest
// form that reads back to the same double.
#pragma once

#include <ostream>

#include "cosim/engine/observer.hpp"

namespace cosim {

class CsvTraceWriter final : public Observer {
 public:
  explicit CsvTraceWriter(std::ostream& out) : out_(out) {}
  void begin(const std::vector<std::string>& state_names) override;
  void record(const TraceRow& row) override;

 private:
  void write_number(double value);
  std::ostream& out_;
};

}  // namespace cosim
