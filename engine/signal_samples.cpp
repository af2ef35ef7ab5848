#include "cosim/engine/signal_samples.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "cosim/core/error.hpp"
#include "cosim/core/text.hpp"
#include "cosim/engine/sim_time.hpp"

namespace cosim {

std::vector<SampleImpulse> sample_impulses(const Signal& signal, double period_s,
                                           std::int64_t samples) {
  std::vector<Impulse> impulses;
  signal.append_impulses(static_cast<double>(samples) * period_s, impulses);
  std::vector<SampleImpulse> per_sample;
  for (const Impulse& i : impulses) {
    const long k = sample_index(i.time_s, period_s);
    if (std::abs(static_cast<double>(k) * period_s - i.time_s) > 1e-9 * period_s) {
      throw InputError("impulse at t = " + time_text(i.time_s) +
                       " s: not a sample time of the discrete plant (period " +
                       time_text(period_s) + " s)");
    }
    if (k < samples) per_sample.push_back({k, i.area});
  }
  std::stable_sort(
      per_sample.begin(), per_sample.end(),
      [](const SampleImpulse& a, const SampleImpulse& b) { return a.sample < b.sample; });
  // One entry per sample, its areas summed in the signal's order.
  std::vector<SampleImpulse> summed;
  for (const SampleImpulse& i : per_sample) {
    if (!summed.empty() && summed.back().sample == i.sample) {
      summed.back().area += i.area;
    } else {
      summed.push_back(i);
    }
  }
  return summed;
}

std::vector<double> signal_samples(const Signal& signal, double period_s, std::int64_t samples) {
  std::vector<double> u(static_cast<std::size_t>(samples), 0.0);
  for (const SampleImpulse& i : sample_impulses(signal, period_s, samples)) {
    u[static_cast<std::size_t>(i.sample)] = i.area;
  }
  // t = k T through the engine's nanosecond clock, as the Simulator computes its ticks.
  const SimTime period = seconds_to_simtime(period_s);
  for (std::int64_t k = 0; k < samples; ++k) {
    u[static_cast<std::size_t>(k)] += signal.value(simtime_to_seconds(k * period));
  }
  return u;
}

}  // namespace cosim
