#include "cosim/engine/tick_jitter.hpp"

#include <algorithm>
#include <cmath>

#include "cosim/core/counter_random.hpp"
#include "cosim/core/normal_distribution.hpp"

namespace cosim {

SimTime TickJitter::draw(std::int64_t k, std::string_view stream) const {
  if (!active()) return 0;
  const double u = counter_uniform(seed, static_cast<std::uint64_t>(k), stream);
  const double late_ns =
      distribution == Distribution::uniform
          ? u * static_cast<double>(max_late)
          : truncated_normal_quantile(mean_ns, std_ns, 0.0, static_cast<double>(max_late), u);
  return std::clamp(static_cast<SimTime>(std::llround(late_ns)), SimTime{0}, max_late);
}

}  // namespace cosim
