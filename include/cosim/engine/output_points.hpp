// The output points of a run as the metrics read them: (t, r, y, u) at every log point
// and controller tick, in time order. A metric that needs the end of the run first (the
// final value, the last set-point) reads them more than once, so they are a sequence
// that can be scanned again, in memory (ColumnPoints) or in a file (PointFile), and a
// scan hands them over in chunks, so that no scan needs memory that grows with the run.
#pragma once

#include <cstddef>
#include <functional>
#include <span>

namespace cosim {

struct OutputPoint {
  double t_s;
  double r;
  double y;
  double u;
};

class OutputPoints {
 public:
  using Visit = std::function<void(std::span<const OutputPoint>)>;
  virtual ~OutputPoints() = default;
  virtual std::size_t size() const = 0;
  // Calls visit with consecutive chunks that together are every point, in order.
  virtual void scan(const Visit& visit) const = 0;
  // The first and the last point; size() > 0.
  virtual OutputPoint first() const = 0;
  virtual OutputPoint last() const = 0;
};

// Columns of one length (u may be empty: then u = 0), read in place.
class ColumnPoints final : public OutputPoints {
 public:
  ColumnPoints(std::span<const double> t_s, std::span<const double> r, std::span<const double> y,
               std::span<const double> u = {})
      : t_s_(t_s), r_(r), y_(y), u_(u) {}
  std::size_t size() const override { return t_s_.size(); }
  void scan(const Visit& visit) const override;
  OutputPoint first() const override { return at(0); }
  OutputPoint last() const override { return at(t_s_.size() - 1); }

 private:
  OutputPoint at(std::size_t k) const { return {t_s_[k], r_[k], y_[k], u_.empty() ? 0.0 : u_[k]}; }
  std::span<const double> t_s_, r_, y_, u_;
};

// The points of `all` with from_s <= t <= to_s, with their first and last point.
class WindowPoints final : public OutputPoints {
 public:
  WindowPoints(const OutputPoints& all, double from_s, double to_s);
  std::size_t size() const override { return size_; }
  void scan(const Visit& visit) const override;
  OutputPoint first() const override { return first_; }
  OutputPoint last() const override { return last_; }

 private:
  const OutputPoints& all_;
  double from_s_, to_s_;
  std::size_t size_ = 0;
  OutputPoint first_{}, last_{};
};

// Calls visit(point) for every point, in order.
template <class PointVisit>
void for_each_point(const OutputPoints& points, PointVisit&& visit) {
  points.scan([&](std::span<const OutputPoint> chunk) {
    for (const OutputPoint& p : chunk) visit(p);
  });
}

}  // namespace cosim
