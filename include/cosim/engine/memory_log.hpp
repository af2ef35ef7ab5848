// An observer that keeps every output point in memory, column by column (for tests and
// comparisons), or only the logged ones (the trace file's rows, for results.mat).
#pragma once

#include <vector>

#include "cosim/engine/observer.hpp"

namespace cosim {

class MemoryLog final : public Observer {
 public:
  MemoryLog() = default;
  explicit MemoryLog(bool logged_only) : logged_only_(logged_only) {}
  void begin(const std::vector<std::string>& state_names) override;
  void record(const TraceRow& row) override;

  std::vector<std::string> state_names;
  std::vector<double> t_s, r, y, y_meas, u;
  std::vector<std::vector<double>> states;  // states[i] is the column of state i

 private:
  bool logged_only_ = false;
};

}  // namespace cosim
