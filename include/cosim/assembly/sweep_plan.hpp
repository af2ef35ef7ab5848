// The runs of a sweep: run k of a sweep with G grid points and S samples is sample
// s = k / G at grid point g = k % G (the grid's last key varying fastest), so a sweep
// with more samples keeps the runs of one with fewer as its first ones. Each run's drawn
// values come from the counter-based generator keyed by (seed, s, key): the same draws at
// every grid point (common random numbers: a grid compares its points on the same plants),
// whatever the number of runs, the order they run in or the workers (docs/sweeps.md).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "cosim/assembly/sweep_section.hpp"

namespace cosim {

// The key a per-run noise seed is set on (noise_seed: per_run).
inline constexpr const char* kNoiseSeedKey = "disturbances.sensor_noise.seed";

// One swept key's value in a run, as the `--set` text that sets it.
struct SweptValue {
  std::string key;
  std::string text;
};

struct SweepRunPlan {
  std::size_t index = 0;
  std::size_t sample = 0;
  std::size_t grid_point = 0;
  std::vector<SweptValue> values;  // in SweepPlan::keys() order

  // key=text for each value: what `cosim run --set` takes to make this run alone.
  std::vector<std::string> assignments() const;
};

// The drawn value of `draw` for sample s under `seed`.
double draw_value(const SweepDraw& draw, std::uint64_t seed, std::uint64_t sample);
// The centre of its distribution: the midpoint of a uniform's range, a normal's mean (a
// truncated one's clamped into its range), a log-normal's median.
double draw_centre(const SweepDraw& draw);

class SweepPlan {
 public:
  explicit SweepPlan(SweepSpec spec);

  const SweepSpec& spec() const { return spec_; }
  std::size_t grid_points() const { return grid_points_; }
  std::size_t run_count() const { return grid_points_ * spec_.samples; }
  // The swept keys, in column order: the grid's, the draws', then the noise seed's.
  std::vector<std::string> keys() const;
  // Whether the key's values are numbers a rank correlation means something for: the
  // drawn keys and the grid keys whose every value is a number, not the noise seed.
  bool is_numeric_factor(const std::string& key) const;
  // Run `index` < run_count().
  SweepRunPlan run(std::size_t index) const;
  // Grid point g's first run with every drawn key at its centre instead: what a check
  // builds to find a wrong key or grid value before any run, whatever the draws give.
  SweepRunPlan centre_run(std::size_t grid_point) const;

 private:
  SweepSpec spec_;
  std::size_t grid_points_ = 1;
};

}  // namespace cosim
