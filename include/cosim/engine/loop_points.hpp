// The output points of one loop of several (a controller of a cascade): its reference, its
// feedback and its held output at every output point of the run, as (t, r, y, u) for the
// metrics (output_points.hpp), kept like the run's own points (point_file.hpp).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "cosim/engine/observer.hpp"
#include "cosim/engine/point_file.hpp"

namespace cosim {

// Where a loop's values are in a TraceRow.
struct LoopColumns {
  // The column of x that holds the reference (another controller's held output); none:
  // the row's set-point r.
  std::optional<std::size_t> reference;
  // The plant output it feeds back; none: the row's y (the scenario's output).
  std::optional<std::size_t> feedback;
  std::size_t command;  // the column of x that holds its held output
};

class LoopPoints final : public Observer {
 public:
  LoopPoints(std::string loop, LoopColumns columns) : loop_(std::move(loop)), columns_(columns) {}

  const std::string& loop() const { return loop_; }
  const OutputPoints& points() const { return points_; }

  void begin(const std::vector<std::string>& column_names) override;
  void record(const TraceRow& row) override;

 private:
  std::string loop_;
  LoopColumns columns_;
  PointFile points_;
};

}  // namespace cosim
