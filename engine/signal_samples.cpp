#include "cosim/engine/signal_samples.hpp"

#include <cmath>
#include <string>

#include "cosim/core/error.hpp"
#include "cosim/core/text.hpp"
#include "cosim/engine/sim_time.hpp"

namespace cosim {

std::vector<double> impulse_samples(const Signal& signal, double period_s, std::int64_t samples) {
  std::vector<Impulse> impulses;
  signal.append_impulses(static_cast<double>(samples) * period_s, impulses);
  std::vector<double> per_sample(static_cast<std::size_t>(samples), 0.0);
  for (const Impulse& i : impulses) {
    const long k = sample_index(i.time_s, period_s);
    if (std::abs(static_cast<double>(k) * period_s - i.time_s) > 1e-9 * period_s) {
      throw InputError("impulse at t = " + time_text(i.time_s) +
                       " s: not a sample time of the discrete plant (period " +
                       time_text(period_s) + " s)");
    }
    if (k < samples) per_sample[static_cast<std::size_t>(k)] += i.area;
  }
  return per_sample;
}

std::vector<double> signal_samples(const Signal& signal, double period_s, std::int64_t samples) {
  std::vector<double> u = impulse_samples(signal, period_s, samples);
  // t = k T through the engine's nanosecond clock, as the Simulator computes its ticks.
  const SimTime period = seconds_to_simtime(period_s);
  for (std::int64_t k = 0; k < samples; ++k) {
    u[static_cast<std::size_t>(k)] += signal.value(simtime_to_seconds(k * period));
  }
  return u;
}

}  // namespace cosim
