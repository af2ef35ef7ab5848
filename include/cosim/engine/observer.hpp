// Read-only observers of a run: they see each output point and cannot change the run.
// The output points are the log points (multiples of the log period, and the end) and
// the controller ticks; a row at a tick that is not a log point has logged == false, and
// only the logged rows go to the trace file (unless the scenario asks for ticks), while
// the metrics see every point.
#pragma once

#include <span>
#include <string>
#include <vector>

namespace cosim {

// One output point. u is the plant's command input (held value plus any signal added to
// it); y_meas is the sensor's last reading of the output (held between sensor ticks).
struct TraceRow {
  double t_s;
  double r;
  double y;
  double y_meas;
  double u;
  // Every plant state, in Plant::state_names() order, then the held output of every
  // controller when the trace names them (Simulator::add_command_columns).
  std::span<const double> x;
  std::span<const double> outputs;  // every plant output, in Plant::output_names() order
  bool logged;                      // a row of the trace (a log point, or a tick logged on request)
};

class Observer {
 public:
  virtual ~Observer() = default;
  virtual void begin(const std::vector<std::string>& state_names) = 0;
  virtual void record(const TraceRow& row) = 0;
  // A plant component changed its mode at t_s (an event inside the plant: a relay
  // switched, a saturation reached a limit); what is the component's word for it.
  virtual void mode_change(double t_s, const std::string& component, const char* what) {
    (void)t_s, (void)component, (void)what;
  }
};

}  // namespace cosim
