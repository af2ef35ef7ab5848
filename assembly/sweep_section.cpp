#include "cosim/assembly/sweep_section.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "cosim/core/text.hpp"

namespace cosim {

namespace {

// A whole number in [least, 2^53], the range where a double holds every whole number.
std::uint64_t whole_number(ParameterMap& m, std::string_view key, double least) {
  const double v = m.number(key);
  if (v < least || v > 0x1.0p53 || v != std::floor(v)) {
    m.fail(key,
           "must be a whole number >= " + number_text(least) + " (got " + number_text(v) + ")");
  }
  return static_cast<std::uint64_t>(v);
}

// A range's value as a person writes it: 15 significant digits, so that 0.1 + 0.05
// is 0.15, not the 0.15000000000000002 the sum is as a double.
std::string fifteen_digits(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.15g", v);
  return text;
}

// {from, to, count[, spacing: linear | log]}: count values from `from` to `to`, both included.
std::vector<std::string> range_values(ParameterMap m) {
  const double from = m.number("from");
  const double to = m.number("to");
  const std::uint64_t count = whole_number(m, "count", 2.0);
  const std::string spacing = m.optional_string("spacing").value_or("linear");
  if (spacing != "linear" && spacing != "log") {
    m.fail("spacing", "unknown spacing '" + spacing + "' (known: linear, log)");
  }
  if (from == to) m.fail("to", "a range needs to != from");
  const bool log = spacing == "log";
  if (log && (from <= 0.0 || to <= 0.0)) m.fail("from", "a log range needs from > 0 and to > 0");
  m.reject_unknown_keys();
  std::vector<std::string> values;
  for (std::uint64_t i = 0; i < count; ++i) {
    // Each value computed from its index, the last one exactly `to`.
    const double f = static_cast<double>(i) / static_cast<double>(count - 1);
    double v = log ? from * std::pow(to / from, f) : from + (to - from) * f;
    if (i == count - 1) v = to;
    values.push_back(fifteen_digits(v));
  }
  return values;
}

std::vector<SweepAxis> parse_grid(ParameterMap m) {
  std::vector<SweepAxis> grid;
  for (const std::string& key : m.keys()) {
    const ParameterNode& node = m.node(key);
    std::vector<std::string> values;
    if (node.is_map()) {
      values = range_values(m.map(key));
    } else if (node.is_list() && node.size() > 0) {
      for (const ParameterNode& v : node) {
        if (!v.is_scalar()) m.fail(key, "expected a list of values");
        values.push_back(v.text());
      }
    } else {
      m.fail(key, "expected a non-empty list of values or a range {from, to, count}");
    }
    grid.push_back({key, std::move(values)});
  }
  if (grid.empty()) m.fail_here("a grid needs at least one key");
  return grid;
}

SweepDraw parse_draw(const std::string& key, ParameterMap m) {
  SweepDraw d;
  d.key = key;
  const std::string name = m.string("distribution");
  const auto bounds = [&] {
    d.min = m.number("min");
    d.max = m.number("max");
    if (!(d.min < d.max)) m.fail("max", "must be above min");
  };
  if (name == "uniform") {
    d.distribution = DrawDistribution::uniform;
    bounds();
  } else if (name == "normal" || name == "truncated_normal") {
    d.distribution =
        name == "normal" ? DrawDistribution::normal : DrawDistribution::truncated_normal;
    d.mean = m.number("mean");
    d.std = m.positive_number("std");
    if (d.distribution == DrawDistribution::truncated_normal) bounds();
  } else if (name == "log_normal") {
    d.distribution = DrawDistribution::log_normal;
    d.median = m.positive_number("median");
    d.sigma = m.positive_number("sigma");
  } else {
    m.fail("distribution", "unknown distribution '" + name +
                               "' (known: uniform, normal, log_normal, truncated_normal)");
  }
  m.reject_unknown_keys();
  return d;
}

KeepTraces parse_keep_traces(ParameterMap& m) {
  const std::string keep = m.optional_string("keep_traces").value_or("none");
  for (const KeepTraces k : {KeepTraces::none, KeepTraces::worst, KeepTraces::all}) {
    if (keep == keep_traces_name(k)) return k;
  }
  m.fail("keep_traces", "unknown value '" + keep + "' (known: none, worst, all)");
}

}  // namespace

const char* keep_traces_name(KeepTraces keep) {
  switch (keep) {
    case KeepTraces::none:
      return "none";
    case KeepTraces::worst:
      return "worst";
    case KeepTraces::all:
      return "all";
  }
  return "none";
}

SweepSpec parse_sweep_section(ParameterMap m) {
  SweepSpec s;
  if (m.has("seed")) s.seed = whole_number(m, "seed", 0.0);
  m.allow("seed");
  if (m.has("samples")) s.samples = whole_number(m, "samples", 1.0);
  m.allow("samples");
  if (m.has("grid")) s.grid = parse_grid(m.map("grid"));
  m.allow("grid");
  if (m.has("draws")) {
    ParameterMap draws = m.map("draws");
    for (const std::string& key : draws.keys()) s.draws.push_back(parse_draw(key, draws.map(key)));
    if (s.draws.empty()) draws.fail_here("draws needs at least one key");
  }
  m.allow("draws");
  const std::string noise = m.optional_string("noise_seed").value_or("fixed");
  if (noise != "fixed" && noise != "per_run") {
    m.fail("noise_seed", "unknown value '" + noise + "' (known: fixed, per_run)");
  }
  s.noise_seed_per_run = noise == "per_run";
  s.keep_traces = parse_keep_traces(m);
  m.reject_unknown_keys();
  for (const SweepDraw& d : s.draws) {
    const bool in_grid = std::any_of(s.grid.begin(), s.grid.end(),
                                     [&](const SweepAxis& a) { return a.key == d.key; });
    if (in_grid) m.fail("draws", "'" + d.key + "' is both a grid key and a drawn key");
  }
  const bool random = !s.draws.empty() || s.noise_seed_per_run;
  if (s.samples > 1 && !random) {
    m.fail("samples",
           "more than one sample needs draws or noise_seed: per_run (else every "
           "sample is the same run)");
  }
  if (s.grid.empty() && !random) m.fail_here("a sweep needs a grid, draws or noise_seed: per_run");
  return s;
}

}  // namespace cosim
