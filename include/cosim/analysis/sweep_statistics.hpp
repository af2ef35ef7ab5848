// The statistics of a sweep's rows (docs/sweeps.md): the pass rate with its 95 % Wilson
// score interval, each metric's percentiles (linear interpolation between order
// statistics, numpy's default) and extremes with the run that gave them, each spec's pass
// rate and worst run, and the Spearman rank correlation of each numeric swept key with
// each metric. Computed from the rows alone, so a merge of shards gives the same numbers.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "cosim/analysis/sweep.hpp"

namespace cosim {

struct Interval {
  double low = 0.0;
  double high = 0.0;
};

// z of a two-sided 95 % normal interval: Phi^-1(0.975).
inline constexpr double kZ95 = 1.959963984540054;

// The Wilson score interval of a proportion, `passed` of `n` (n > 0).
Interval wilson_interval(std::size_t passed, std::size_t n, double z = kZ95);

// The p-th percentile (0 <= p <= 100) of non-empty `values`: the sorted values
// interpolated linearly at position (n - 1) p / 100 (numpy.percentile's default).
double percentile(std::vector<double> values, double p);

// Ranks from 1, ties given the mean of the ranks they share.
std::vector<double> average_ranks(const std::vector<double>& values);

// Spearman's rho: Pearson's correlation of the average ranks; NaN when either side is
// constant or there are fewer than 3 pairs.
double spearman(const std::vector<double>& x, const std::vector<double>& y);

struct RunValue {
  double value = 0.0;
  std::size_t run = 0;  // the run's index
};

struct MetricStatistics {
  std::string name;
  std::size_t defined = 0;  // runs where the metric exists; the rest below are then set
  double p5 = 0.0, p50 = 0.0, p95 = 0.0;
  RunValue min, max;  // the lowest index among equal values
};

struct SpecStatistics {
  SpecCheck spec;
  std::size_t passed = 0;
  Interval wilson;
  // The run that comes out worst on the spec's metric (highest for a max bound, lowest for
  // a min bound) among the runs where it exists.
  std::optional<RunValue> worst;
};

struct Sensitivity {
  std::string key;
  std::string metric;
  std::size_t pairs = 0;  // runs where the metric exists
  double spearman = 0.0;  // NaN when undefined
};

struct SweepStatistics {
  std::size_t runs = 0;
  std::array<std::size_t, 4> status_counts{};  // by RunStatus: failed, unstable, spec_failed, ok
  std::size_t passed = 0;                      // status ok
  Interval wilson;
  std::vector<MetricStatistics> metrics;  // in SweepColumns::metrics order
  std::vector<SpecStatistics> specs;
  std::vector<Sensitivity> sensitivity;  // numeric keys x metrics with any definition
};

// rows: any order; the statistics read them by index. `numeric`: whether each key of
// columns.keys is a numeric factor (SweepPlan::is_numeric_factor).
SweepStatistics sweep_statistics(const SweepColumns& columns, const std::vector<bool>& numeric,
                                 std::vector<SweepRow> rows);

}  // namespace cosim
