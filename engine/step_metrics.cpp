#include "cosim/engine/step_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "cosim/core/error.hpp"

namespace cosim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void require_finite(std::span<const double> values, const char* name) {
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (!std::isfinite(values[k])) {
      throw InputError(std::string("step metrics: ") + name + "[" + std::to_string(k) +
                       "] is not finite");
    }
  }
}

void check_inputs(std::span<const double> t_s, std::span<const double> r, std::span<const double> y,
                  std::span<const double> u) {
  const std::size_t n = t_s.size();
  if (r.size() != n || y.size() != n || u.size() != n) {
    throw InputError("step metrics: t, r, y, u have different lengths (" + std::to_string(n) +
                     ", " + std::to_string(r.size()) + ", " + std::to_string(y.size()) + ", " +
                     std::to_string(u.size()) + ")");
  }
  if (n < 2) throw InputError("step metrics: need at least 2 log points");
  require_finite(t_s, "t");
  require_finite(r, "r");
  require_finite(y, "y");
  require_finite(u, "u");
  for (std::size_t k = 1; k < n; ++k) {
    if (!(t_s[k] > t_s[k - 1])) {
      throw InputError("step metrics: times must increase, but t[" + std::to_string(k) + "] = " +
                       std::to_string(t_s[k]) + " s follows " + std::to_string(t_s[k - 1]) + " s");
    }
  }
}

// Time at which the linear interpolant of p between points k and k + 1 equals level
// (level lies between p[k] and p[k + 1], which differ).
double crossing_time(std::span<const double> t_s, const std::vector<double>& p, std::size_t k,
                     double level) {
  return t_s[k] + (level - p[k]) / (p[k + 1] - p[k]) * (t_s[k + 1] - t_s[k]);
}

// First time p reaches level, for 0 < level <= 1 (p[0] = 0, so some point is below it);
// NaN when no point reaches it (possible only against a given final value).
double first_reach_time(std::span<const double> t_s, const std::vector<double>& p, double level) {
  const auto reached = std::find_if(p.begin(), p.end(), [&](double pk) { return pk >= level; });
  if (reached == p.end()) return kNaN;
  const auto k = static_cast<std::size_t>(reached - p.begin());
  return crossing_time(t_s, p, k - 1, level);
}

// Last exit from |p - 1| <= band; p[0] = 0 is outside, so when the last point is inside,
// the last point outside has a successor inside. NaN when the last point is outside (the
// run ends before y settles at a given final value).
double settling_time(std::span<const double> t_s, const std::vector<double>& p, double band) {
  std::size_t k = p.size() - 1;
  if (std::abs(p[k] - 1.0) > band) return kNaN;
  while (std::abs(p[k] - 1.0) <= band) --k;
  const double edge = p[k] > 1.0 ? 1.0 + band : 1.0 - band;
  return crossing_time(t_s, p, k, edge);
}

}  // namespace

StepMetrics compute_step_metrics(std::span<const double> t_s, std::span<const double> r,
                                 std::span<const double> y, std::span<const double> u,
                                 std::optional<double> final_value) {
  check_inputs(t_s, r, y, u);
  if (final_value && !std::isfinite(*final_value)) {
    throw InputError("step metrics: the final value is not finite");
  }
  const std::size_t n = t_s.size();
  const double y0 = y.front();
  const double y_final = final_value.value_or(y.back());
  const double step = y_final - y0;

  StepMetrics m{};
  m.steady_state_error = r.back() - y.back();
  m.iae = 0.0;
  for (std::size_t k = 1; k < n; ++k) {
    m.iae += 0.5 * (std::abs(r[k] - y[k]) + std::abs(r[k - 1] - y[k - 1])) * (t_s[k] - t_s[k - 1]);
  }
  m.max_abs_u = 0.0;
  for (const double uk : u) m.max_abs_u = std::max(m.max_abs_u, std::abs(uk));

  // Excursion from y0 towards the set-point (so a run that diverges the other way still
  // shows its swing past the set-point), or towards y_final when the set-point is where
  // y starts; without either direction, the distance from y0.
  const double commanded = r.back() - y0;
  const double toward = commanded != 0.0 ? commanded : step;
  const double direction = toward > 0.0 ? 1.0 : -1.0;
  const auto excursion = [&](double yk) {
    return toward == 0.0 ? std::abs(yk - y0) : direction * (yk - y0);
  };
  std::size_t peak_index = 0;
  for (std::size_t k = 1; k < n; ++k) {
    if (excursion(y[k]) > excursion(y[peak_index])) peak_index = k;
  }
  m.peak = y[peak_index];
  m.peak_time = t_s[peak_index];

  if (step == 0.0) {
    m.rise_time = m.settling_time_5 = m.settling_time_2 = m.overshoot_pct = kNaN;
    return m;
  }
  std::vector<double> progress(n);
  for (std::size_t k = 0; k < n; ++k) progress[k] = (y[k] - y0) / step;
  m.rise_time = first_reach_time(t_s, progress, 0.9) - first_reach_time(t_s, progress, 0.1);
  m.settling_time_5 = settling_time(t_s, progress, 0.05);
  m.settling_time_2 = settling_time(t_s, progress, 0.02);
  // Rounding can put the first of tied peaks a hair short of y_final; overshoot is >= 0.
  m.overshoot_pct = std::max(0.0, 100.0 * (m.peak - y_final) / step);
  return m;
}

}  // namespace cosim
