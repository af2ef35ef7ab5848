#include "cosim/engine/step_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>

#include "cosim/core/error.hpp"

namespace cosim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void require_finite(const OutputPoint& p, std::size_t k) {
  const std::pair<const char*, double> fields[] = {
      {"t", p.t_s}, {"r", p.r}, {"y", p.y}, {"u", p.u}};
  for (const auto& [name, value] : fields) {
    if (!std::isfinite(value)) {
      throw InputError(std::string("step metrics: ") + name + "[" + std::to_string(k) +
                       "] is not finite");
    }
  }
}

// A point of the progress p(t) of the step.
struct Progress {
  double t_s;
  double p;
};

// Time at which the line through a and b reaches level (between a.p and b.p, which differ).
double crossing_time(const Progress& a, const Progress& b, double level) {
  return a.t_s + (level - a.p) / (b.p - a.p) * (b.t_s - a.t_s);
}

// The first time p reaches level, for 0 < level <= 1 (p starts at 0, below it); NaN
// until a point reaches it (never, possibly, against a given final value).
class FirstReach {
 public:
  explicit FirstReach(double level) : level_(level) {}
  void add(const Progress& previous, const Progress& current) {
    if (std::isnan(time_) && current.p >= level_) time_ = crossing_time(previous, current, level_);
  }
  double time() const { return time_; }

 private:
  double level_;
  double time_ = kNaN;
};

// The last exit from |p - 1| <= band: the crossing of the band edge between the last
// point outside (p starts at 0, outside) and the next one. NaN when the last point is
// outside (the run ends before y settles at a given final value).
class LastExit {
 public:
  explicit LastExit(double band) : band_(band) {}
  void add(const Progress& previous, const Progress& current) {
    const bool outside = std::abs(current.p - 1.0) > band_;
    if (!outside && previous_outside_) {
      const double edge = previous.p > 1.0 ? 1.0 + band_ : 1.0 - band_;
      time_ = crossing_time(previous, current, edge);
    }
    previous_outside_ = outside;
  }
  double time() const { return previous_outside_ ? kNaN : time_; }

 private:
  double band_;
  bool previous_outside_ = true;  // p[0] = 0
  double time_ = kNaN;
};

}  // namespace

StepMetrics compute_step_metrics(std::span<const double> t_s, std::span<const double> r,
                                 std::span<const double> y, std::span<const double> u,
                                 std::optional<double> final_value) {
  const std::size_t n = t_s.size();
  if (r.size() != n || y.size() != n || u.size() != n) {
    throw InputError("step metrics: t, r, y, u have different lengths (" + std::to_string(n) +
                     ", " + std::to_string(r.size()) + ", " + std::to_string(y.size()) + ", " +
                     std::to_string(u.size()) + ")");
  }
  if (n == 0) throw InputError("step metrics: need at least 2 log points");
  return compute_step_metrics(ColumnPoints(t_s, r, y, u), final_value);
}

StepMetrics compute_step_metrics(const OutputPoints& points, std::optional<double> final_value) {
  const std::size_t n = points.size();
  if (n < 2) throw InputError("step metrics: need at least 2 log points");
  if (final_value && !std::isfinite(*final_value)) {
    throw InputError("step metrics: the final value is not finite");
  }
  const OutputPoint first = points.first(), last = points.last();
  require_finite(first, 0);
  require_finite(last, n - 1);
  const double y0 = first.y;
  const double y_final = final_value.value_or(last.y);
  const double step = y_final - y0;

  // Excursion from y0 towards the set-point (so a run that diverges the other way still
  // shows its swing past the set-point), or towards y_final when the set-point is where
  // y starts; without either direction, the distance from y0.
  const double commanded = last.r - y0;
  const double toward = commanded != 0.0 ? commanded : step;
  const double direction = toward > 0.0 ? 1.0 : -1.0;
  const auto excursion = [&](double yk) {
    return toward == 0.0 ? std::abs(yk - y0) : direction * (yk - y0);
  };

  StepMetrics m{};
  m.steady_state_error = last.r - last.y;
  m.iae = 0.0;
  m.max_abs_u = 0.0;
  m.peak = y0;
  m.peak_time = first.t_s;
  FirstReach t10(0.1), t90(0.9);
  LastExit settled_5(0.05), settled_2(0.02);
  OutputPoint previous{};
  Progress previous_progress{};
  std::size_t k = 0;
  for_each_point(points, [&](const OutputPoint& p) {
    require_finite(p, k);
    const Progress progress{p.t_s, (p.y - y0) / step};
    if (k > 0) {
      if (!(p.t_s > previous.t_s)) {
        throw InputError("step metrics: times must increase, but t[" + std::to_string(k) +
                         "] = " + std::to_string(p.t_s) + " s follows " +
                         std::to_string(previous.t_s) + " s");
      }
      m.iae +=
          0.5 * (std::abs(p.r - p.y) + std::abs(previous.r - previous.y)) * (p.t_s - previous.t_s);
      if (excursion(p.y) > excursion(m.peak)) {
        m.peak = p.y;
        m.peak_time = p.t_s;
      }
      t10.add(previous_progress, progress);
      t90.add(previous_progress, progress);
      settled_5.add(previous_progress, progress);
      settled_2.add(previous_progress, progress);
    }
    m.max_abs_u = std::max(m.max_abs_u, std::abs(p.u));
    previous = p;
    previous_progress = progress;
    ++k;
  });

  if (step == 0.0) {
    m.rise_time = m.settling_time_5 = m.settling_time_2 = m.overshoot_pct = kNaN;
    return m;
  }
  m.rise_time = t90.time() - t10.time();
  m.settling_time_5 = settled_5.time();
  m.settling_time_2 = settled_2.time();
  // Rounding can put the first of tied peaks a hair short of y_final; overshoot is >= 0.
  m.overshoot_pct = std::max(0.0, 100.0 * (m.peak - y_final) / step);
  return m;
}

}  // namespace cosim
