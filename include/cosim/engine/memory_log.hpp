// An observer that keeps the whole trace in memory, column by column (for tests,
// metrics and comparisons).
#pragma once

#include <vector>

#include "cosim/engine/observer.hpp"

namespace cosim {

class MemoryLog final : public Observer {
 public:
  void begin(const std::vector<std::string>& state_names) override;
  void record(const TraceRow& row) override;

  std::vector<std::string> state_names;
  std::vector<double> t_s, r, y, y_meas, u;
  std::vector<std::vector<double>> states;  // states[i] is the column of state i
};

}  // namespace cosim
