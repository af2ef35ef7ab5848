#include "cosim/engine/output_points.hpp"

#include <algorithm>
#include <array>

namespace cosim {

void ColumnPoints::scan(const Visit& visit) const {
  std::array<OutputPoint, 256> chunk;
  for (std::size_t first = 0; first < t_s_.size(); first += chunk.size()) {
    const std::size_t n = std::min(chunk.size(), t_s_.size() - first);
    for (std::size_t i = 0; i < n; ++i) chunk[i] = at(first + i);
    visit(std::span<const OutputPoint>(chunk.data(), n));
  }
}

WindowPoints::WindowPoints(const OutputPoints& all, double from_s, double to_s)
    : all_(all), from_s_(from_s), to_s_(to_s) {
  for_each_point(all_, [&](const OutputPoint& p) {
    if (p.t_s < from_s_ || p.t_s > to_s_) return;
    if (size_ == 0) first_ = p;
    last_ = p;
    ++size_;
  });
}

void WindowPoints::scan(const Visit& visit) const {
  all_.scan([&](std::span<const OutputPoint> chunk) {
    const auto begin = std::find_if(chunk.begin(), chunk.end(),
                                    [&](const OutputPoint& p) { return p.t_s >= from_s_; });
    const auto end =
        std::find_if(begin, chunk.end(), [&](const OutputPoint& p) { return p.t_s > to_s_; });
    if (begin != end) visit(std::span<const OutputPoint>(begin, end));
  });
}

}  // namespace cosim
