#include "cosim/engine/discrete_loop.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "cosim/core/error.hpp"

namespace cosim {

namespace {

// t = k T through the engine's nanosecond clock, as the continuous runs compute ticks.
double sample_time_s(std::int64_t k, SimTime period) { return simtime_to_seconds(k * period); }

}  // namespace

std::vector<double> impulse_samples(const Signal& signal, double period_s, std::int64_t samples) {
  std::vector<Impulse> impulses;
  signal.append_impulses(static_cast<double>(samples) * period_s, impulses);
  std::vector<double> per_sample(static_cast<std::size_t>(samples), 0.0);
  for (const Impulse& i : impulses) {
    const long k = sample_index(i.time_s, period_s);
    if (std::abs(static_cast<double>(k) * period_s - i.time_s) > 1e-9 * period_s) {
      throw InputError("impulse at t = " + std::to_string(i.time_s) +
                       " s: not a sample time of the discrete plant (period " +
                       std::to_string(period_s) + " s)");
    }
    if (k < samples) per_sample[static_cast<std::size_t>(k)] += i.area;
  }
  return per_sample;
}

std::vector<double> signal_samples(const Signal& signal, double period_s, std::int64_t samples) {
  std::vector<double> u = impulse_samples(signal, period_s, samples);
  const SimTime period = seconds_to_simtime(period_s);
  for (std::int64_t k = 0; k < samples; ++k) {
    u[static_cast<std::size_t>(k)] += signal.value(sample_time_s(k, period));
  }
  return u;
}

DiscreteLoop::DiscreteLoop(DiscretePlant& plant, DiscreteController* controller,
                           SignalPtr reference, double period_s, std::int64_t samples)
    : plant_(plant),
      controller_(controller),
      reference_(std::move(reference)),
      period_s_(period_s),
      samples_(samples),
      impulses_(impulse_samples(*reference_, period_s, samples)),
      columns_(plant.state().size() + 1, 0.0) {
  if (controller_ && plant_.has_direct_feedthrough()) {
    throw InputError(
        "a feedback loop around a discrete plant with direct feedthrough (b_0 or D not 0): "
        "y(k) would depend on u(k), which depends on y(k)");
  }
}

RunStats DiscreteLoop::run(const std::vector<Observer*>& observers) {
  std::vector<std::string> names{"k"};
  for (const std::string& n : plant_.state_names()) names.push_back(n);
  for (Observer* o : observers) o->begin(names);
  const SimTime period = seconds_to_simtime(period_s_);
  RunStats stats;
  for (std::int64_t k = 0; k < samples_; ++k) {
    const double t_s = sample_time_s(k, period);
    const double r = reference_->value(t_s) + impulses_[static_cast<std::size_t>(k)];
    double u = r;
    double y = 0.0;
    if (controller_) {
      y = plant_.output(0.0);  // no feedthrough: y(k) does not depend on u(k)
      u = controller_->update(r, std::span<const double>(&y, 1));
      ++stats.controller_ticks;
    } else {
      y = plant_.output(u);
    }
    if (!std::isfinite(y) || !std::isfinite(u)) {
      throw SimulationError("discrete run: y or u is not finite at k = " + std::to_string(k));
    }
    columns_[0] = static_cast<double>(k);
    const std::span<const double> x = plant_.state();
    std::copy(x.begin(), x.end(), columns_.begin() + 1);
    const TraceRow row{t_s, r, y, y, u, columns_};
    for (Observer* o : observers) o->record(row);
    plant_.advance(u);
  }
  return stats;
}

}  // namespace cosim
