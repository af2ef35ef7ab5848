#include "cosim/engine/memory_log.hpp"

namespace cosim {

void MemoryLog::begin(const std::vector<std::string>& names) {
  state_names = names;
  states.assign(names.size(), {});
}

void MemoryLog::record(const TraceRow& row) {
  if (logged_only_ && !row.logged) return;
  t_s.push_back(row.t_s);
  r.push_back(row.r);
  y.push_back(row.y);
  y_meas.push_back(row.y_meas);
  u.push_back(row.u);
  for (std::size_t i = 0; i < states.size(); ++i) states[i].push_back(row.x[i]);
}

}  // namespace cosim
