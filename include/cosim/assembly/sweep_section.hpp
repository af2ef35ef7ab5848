// A scenario's `sweep:` section (docs/sweeps.md): grids over any `--set` key, random draws
// over numeric keys, the number of draws per grid point and the master seed they come from.
// Parsed here, expanded into runs by sweep_plan.hpp.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "cosim/core/parameter_map.hpp"

namespace cosim {

// One grid key and its values as `--set` texts (a list as written, or a range expanded).
struct SweepAxis {
  std::string key;
  std::vector<std::string> values;
};

enum class DrawDistribution { uniform, normal, log_normal, truncated_normal };

// One random key: uniform on [min, max]; normal (mean, std); log-normal, ln x normal with
// median exp(mu) and std sigma of ln x; truncated normal (mean, std) kept inside [min, max].
struct SweepDraw {
  std::string key;
  DrawDistribution distribution = DrawDistribution::uniform;
  double mean = 0.0, std = 0.0;      // normal and truncated normal
  double median = 0.0, sigma = 0.0;  // log-normal
  double min = 0.0, max = 0.0;       // uniform and truncated normal
};

// Which runs' traces a sweep writes: none, the worst run of each spec, or every run.
enum class KeepTraces { none, worst, all };

struct SweepSpec {
  std::uint64_t seed = 0;
  std::size_t samples = 1;      // draws per grid point
  std::vector<SweepAxis> grid;  // every combination, the last key varying fastest
  std::vector<SweepDraw> draws;
  bool noise_seed_per_run = false;  // disturbances.sensor_noise.seed drawn like the keys
  KeepTraces keep_traces = KeepTraces::none;
};

// Throws InputError "file:line: sweep.KEY: reason" for anything wrong; the keys themselves
// are checked when the runs are built (as a `--set` would be).
SweepSpec parse_sweep_section(ParameterMap m);

// "none", "worst", "all".
const char* keep_traces_name(KeepTraces keep);

}  // namespace cosim
