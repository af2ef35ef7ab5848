#include "assembly/tick_jitter_spec.hpp"

#include "assembly/scenario_time.hpp"
#include "cosim/core/text.hpp"
#include "cosim/engine/sim_time.hpp"

namespace cosim {

TickJitter parse_tick_jitter(ParameterMap m, double period_s, double delay_s) {
  TickJitter j;
  const std::string distribution = m.optional_string("distribution").value_or("uniform");
  if (distribution == "uniform") {
    j.distribution = TickJitter::Distribution::uniform;
  } else if (distribution == "normal") {
    j.distribution = TickJitter::Distribution::normal;
  } else {
    m.fail("distribution", "unknown distribution '" + distribution + "' (known: uniform, normal)");
  }
  const double max_s = time_span(m, "max");
  if (!(delay_s + max_s < period_s)) {
    m.fail("max", "the largest lateness " + time_text(max_s) + " s plus the delay " +
                      time_text(delay_s) + " s must stay below the period " + time_text(period_s) +
                      " s, so that a late tick's hold comes before the " + "next tick");
  }
  j.max_late = seconds_to_simtime(max_s);
  const bool normal = j.distribution == TickJitter::Distribution::normal;
  for (const char* key : {"mean", "std"}) {
    if (!normal && m.has(key)) m.fail(key, "goes with distribution: normal");
  }
  if (normal) {
    j.mean_ns = m.non_negative_number("mean") * static_cast<double>(kNanosecondsPerSecond);
    j.std_ns = m.positive_number("std") * static_cast<double>(kNanosecondsPerSecond);
  }
  j.seed = m.whole_number_or("seed", 0);
  m.reject_unknown_keys();
  return j;
}

nlohmann::json describe(const TickJitter& jitter) {
  const bool normal = jitter.distribution == TickJitter::Distribution::normal;
  nlohmann::json j{{"distribution", normal ? "normal" : "uniform"},
                   {"max", simtime_to_seconds(jitter.max_late)}};
  if (normal) {
    j["mean"] = jitter.mean_ns / static_cast<double>(kNanosecondsPerSecond);
    j["std"] = jitter.std_ns / static_cast<double>(kNanosecondsPerSecond);
  }
  j["seed"] = jitter.seed;
  return j;
}

}  // namespace cosim
