#include "cosim/engine/discrete_plant_task.hpp"

#include <algorithm>
#include <cmath>

#include "cosim/core/error.hpp"
#include "cosim/engine/signal_samples.hpp"

namespace cosim {

namespace {

std::int64_t at_least_one(std::int64_t samples) {
  if (samples < 1) throw InputError("a discrete plant runs at least one sample");
  return samples;
}

void require_finite(double value, std::int64_t k) {
  if (!std::isfinite(value)) {
    throw SimulationError("discrete run: y or u is not finite at k = " + std::to_string(k));
  }
}

}  // namespace

DiscretePlantTask::DiscretePlantTask(DiscretePlant& plant, double period_s, std::int64_t samples)
    : plant_(plant),
      period_s_(period_s),
      samples_(at_least_one(samples)),
      ticks_(seconds_to_simtime(period_s), 0),
      columns_(plant.state().size() + 1, 0.0) {}

std::optional<std::int64_t> DiscretePlantTask::tick(SimTime t) {
  if (sample_ + 1 >= samples_ || next_tick() != t) return std::nullopt;
  if (sample_ >= 0) plant_.advance(u_, y_);
  return ++sample_;
}

void DiscretePlantTask::evaluate(double u) {
  y_ = plant_.output(u);
  require_finite(y_, sample_);
}

void DiscretePlantTask::take_input(double u) {
  require_finite(u, sample_);
  u_ = u;
}

std::vector<std::string> DiscretePlantTask::column_names() const {
  std::vector<std::string> names{"k"};
  for (const std::string& n : plant_.state_names()) names.push_back(n);
  return names;
}

std::span<const double> DiscretePlantTask::columns() {
  columns_[0] = static_cast<double>(sample_);
  const std::span<const double> x = plant_.state();
  std::copy(x.begin(), x.end(), columns_.begin() + 1);
  return columns_;
}

std::vector<SampleImpulse> DiscretePlantTask::impulses(const Signal& signal) const {
  return sample_impulses(signal, period_s_, samples_);
}

}  // namespace cosim
