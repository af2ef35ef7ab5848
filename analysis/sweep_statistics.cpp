#include "cosim/analysis/sweep_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "cosim/core/parameter_node.hpp"

namespace cosim {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double pearson(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  const double mx = std::accumulate(x.begin(), x.end(), 0.0) / n;
  const double my = std::accumulate(y.begin(), y.end(), 0.0) / n;
  double sxy = 0.0, sxx = 0.0, syy = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
    syy += (y[i] - my) * (y[i] - my);
  }
  if (sxx == 0.0 || syy == 0.0) return kNaN;
  return sxy / std::sqrt(sxx * syy);
}

// Rows in index order: the first of equal extremes is the lowest run.
MetricStatistics metric_statistics(const std::string& name, std::size_t column,
                                   const std::vector<SweepRow>& rows) {
  MetricStatistics m;
  m.name = name;
  std::vector<double> values;
  for (const SweepRow& row : rows) {
    const double v = row.metrics[column];
    if (std::isnan(v)) continue;
    if (values.empty() || v < m.min.value) m.min = {v, row.index};
    if (values.empty() || v > m.max.value) m.max = {v, row.index};
    values.push_back(v);
  }
  m.defined = values.size();
  if (values.empty()) return m;
  m.p5 = percentile(values, 5.0);
  m.p50 = percentile(values, 50.0);
  m.p95 = percentile(std::move(values), 95.0);
  return m;
}

}  // namespace

Interval wilson_interval(std::size_t passed, std::size_t n, double z) {
  const double nn = static_cast<double>(n), p = static_cast<double>(passed) / nn;
  const double z2 = z * z;
  const double centre = (p + z2 / (2.0 * nn)) / (1.0 + z2 / nn);
  const double half = z / (1.0 + z2 / nn) * std::sqrt(p * (1.0 - p) / nn + z2 / (4.0 * nn * nn));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

double percentile(std::vector<double> values, double p) {
  std::sort(values.begin(), values.end());
  const double position = static_cast<double>(values.size() - 1) * p / 100.0;
  const auto below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, values.size() - 1);
  const double f = position - static_cast<double>(below);
  return values[below] + (values[above] - values[below]) * f;
}

std::vector<double> average_ranks(const std::vector<double>& values) {
  std::vector<std::size_t> order(values.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return values[a] < values[b]; });
  std::vector<double> ranks(values.size());
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j + 1 < order.size() && values[order[j + 1]] == values[order[i]]) ++j;
    const double rank = (static_cast<double>(i) + static_cast<double>(j)) / 2.0 + 1.0;
    for (std::size_t k = i; k <= j; ++k) ranks[order[k]] = rank;
    i = j + 1;
  }
  return ranks;
}

double spearman(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() < 3) return kNaN;
  return pearson(average_ranks(x), average_ranks(y));
}

SweepStatistics sweep_statistics(const SweepColumns& columns, const std::vector<bool>& numeric,
                                 std::vector<SweepRow> rows) {
  std::sort(rows.begin(), rows.end(),
            [](const SweepRow& a, const SweepRow& b) { return a.index < b.index; });
  SweepStatistics s;
  s.runs = rows.size();
  for (const SweepRow& row : rows) ++s.status_counts[static_cast<std::size_t>(row.status)];
  s.passed = s.status_counts[static_cast<std::size_t>(RunStatus::ok)];
  if (s.runs > 0) s.wilson = wilson_interval(s.passed, s.runs);
  for (std::size_t c = 0; c < columns.metrics.size(); ++c) {
    s.metrics.push_back(metric_statistics(columns.metrics[c], c, rows));
  }
  for (std::size_t k = 0; k < columns.specs.size(); ++k) {
    SpecStatistics spec;
    spec.spec = columns.specs[k];
    spec.passed = static_cast<std::size_t>(
        std::count_if(rows.begin(), rows.end(), [&](const SweepRow& r) { return r.passes[k]; }));
    if (s.runs > 0) spec.wilson = wilson_interval(spec.passed, s.runs);
    const auto column =
        std::find(columns.metrics.begin(), columns.metrics.end(), metric_label(spec.spec)) -
        columns.metrics.begin();
    const MetricStatistics& m = s.metrics[static_cast<std::size_t>(column)];
    if (m.defined > 0) spec.worst = spec.spec.is_upper_bound ? m.max : m.min;
    s.specs.push_back(spec);
  }
  for (std::size_t k = 0; k < columns.keys.size(); ++k) {
    if (!numeric[k]) continue;
    for (std::size_t c = 0; c < columns.metrics.size(); ++c) {
      std::vector<double> x, y;
      for (const SweepRow& row : rows) {
        const std::optional<double> key_value = ParameterNode::scalar(row.values[k]).number();
        if (!key_value || std::isnan(row.metrics[c])) continue;
        x.push_back(*key_value);
        y.push_back(row.metrics[c]);
      }
      if (x.empty()) continue;
      s.sensitivity.push_back({columns.keys[k], columns.metrics[c], x.size(), spearman(x, y)});
    }
  }
  return s;
}

}  // namespace cosim
