#include "cosim/engine/loop_points.hpp"

namespace cosim {

void LoopPoints::begin(const std::vector<std::string>& column_names) {
  points_.begin(column_names);
}

void LoopPoints::record(const TraceRow& row) {
  const TraceRow loop_row{row.t_s,
                          columns_.reference ? row.x[*columns_.reference] : row.r,
                          columns_.feedback ? row.outputs[*columns_.feedback] : row.y,
                          row.y_meas,
                          row.x[columns_.command],
                          row.x,
                          row.outputs,
                          row.logged};
  points_.record(loop_row);
}

}  // namespace cosim
