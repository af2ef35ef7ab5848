// Read-only observers of a run: they see each log point and cannot change the run.
#pragma once

#include <span>
#include <string>
#include <vector>

namespace cosim {

// One log point. u is the plant's command input (held value plus any signal added to
// it); y_meas is the sensor's last reading of the output (held between sensor ticks).
struct TraceRow {
  double t_s;
  double r;
  double y;
  double y_meas;
  double u;
  std::span<const double> x;  // every plant state, in Plant::state_names() order
};

class Observer {
 public:
  virtual ~Observer() = default;
  virtual void begin(const std::vector<std::string>& state_names) = 0;
  virtual void record(const TraceRow& row) = 0;
};

}  // namespace cosim
