#include "cosim/assembly/sweep_plan.hpp"

#include <algorithm>
#include <cmath>

#include "cosim/core/counter_random.hpp"
#include "cosim/core/error.hpp"
#include "cosim/core/normal_distribution.hpp"
#include "cosim/core/parameter_node.hpp"
#include "cosim/core/text.hpp"

namespace cosim {

std::vector<std::string> SweepRunPlan::assignments() const {
  std::vector<std::string> a;
  for (const SweptValue& v : values) a.push_back(v.key + "=" + v.text);
  return a;
}

double draw_value(const SweepDraw& d, std::uint64_t seed, std::uint64_t sample) {
  const double u = counter_uniform(seed, sample, d.key);
  switch (d.distribution) {
    case DrawDistribution::uniform:
      return d.min + (d.max - d.min) * u;
    case DrawDistribution::normal:
      return d.mean + d.std * normal_quantile(u);
    case DrawDistribution::log_normal:
      return d.median * std::exp(d.sigma * normal_quantile(u));
    case DrawDistribution::truncated_normal:
      return truncated_normal_quantile(d.mean, d.std, d.min, d.max, u);
  }
  return d.min;
}

double draw_centre(const SweepDraw& d) {
  switch (d.distribution) {
    case DrawDistribution::uniform:
      return d.min + (d.max - d.min) / 2.0;
    case DrawDistribution::normal:
      return d.mean;
    case DrawDistribution::log_normal:
      return d.median;
    case DrawDistribution::truncated_normal:
      return std::clamp(d.mean, d.min, d.max);
  }
  return d.min;
}

SweepPlan::SweepPlan(SweepSpec spec) : spec_(std::move(spec)) {
  for (const SweepAxis& axis : spec_.grid) grid_points_ *= axis.values.size();
}

std::vector<std::string> SweepPlan::keys() const {
  std::vector<std::string> keys;
  for (const SweepAxis& axis : spec_.grid) keys.push_back(axis.key);
  for (const SweepDraw& d : spec_.draws) keys.push_back(d.key);
  if (spec_.noise_seed_per_run) keys.emplace_back(kNoiseSeedKey);
  return keys;
}

bool SweepPlan::is_numeric_factor(const std::string& key) const {
  for (const SweepAxis& axis : spec_.grid) {
    if (axis.key != key) continue;
    return std::all_of(axis.values.begin(), axis.values.end(), [](const std::string& v) {
      const std::optional<double> x = ParameterNode::scalar(v).number();
      return x && std::isfinite(*x);
    });
  }
  return std::any_of(spec_.draws.begin(), spec_.draws.end(),
                     [&](const SweepDraw& d) { return d.key == key; });
}

SweepRunPlan SweepPlan::run(std::size_t index) const {
  if (index >= run_count()) throw Error("sweep run " + std::to_string(index) + " out of range");
  SweepRunPlan run;
  run.index = index;
  run.sample = index / grid_points_;
  run.grid_point = index % grid_points_;
  // The grid point's digits, the last key's varying fastest.
  std::vector<std::size_t> digits(spec_.grid.size());
  std::size_t rest = run.grid_point;
  for (std::size_t i = spec_.grid.size(); i-- > 0;) {
    digits[i] = rest % spec_.grid[i].values.size();
    rest /= spec_.grid[i].values.size();
  }
  for (std::size_t i = 0; i < spec_.grid.size(); ++i) {
    run.values.push_back({spec_.grid[i].key, spec_.grid[i].values[digits[i]]});
  }
  for (const SweepDraw& d : spec_.draws) {
    run.values.push_back({d.key, exact_number_text(draw_value(d, spec_.seed, run.sample))});
  }
  if (spec_.noise_seed_per_run) {
    // 32 bits: a whole number the scenario's seed reads exactly (as a double).
    const std::uint64_t noise_seed = counter_bits(spec_.seed, run.sample, kNoiseSeedKey) >> 32;
    run.values.push_back({kNoiseSeedKey, std::to_string(noise_seed)});
  }
  return run;
}

SweepRunPlan SweepPlan::centre_run(std::size_t grid_point) const {
  SweepRunPlan run = this->run(grid_point);
  const std::size_t first_draw = spec_.grid.size();
  for (std::size_t i = 0; i < spec_.draws.size(); ++i) {
    run.values[first_draw + i].text = exact_number_text(draw_centre(spec_.draws[i]));
  }
  return run;
}

}  // namespace cosim
