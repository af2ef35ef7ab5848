#include "assembly/task_timing_spec.hpp"

#include "assembly/scenario_time.hpp"
#include "cosim/core/text.hpp"
#include "cosim/engine/sim_time.hpp"

namespace cosim {

namespace {

constexpr double kNs = static_cast<double>(kNanosecondsPerSecond);

// distribution (uniform, the default, or normal with mean and std), max and seed, times in
// s: a draw on [floor_s, max], kept as the distribution of its part above floor_s.
TickJitter parse_draw(ParameterMap& m, double floor_s) {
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
  if (max_s < floor_s) {
    m.fail("max",
           "the longest " + time_text(max_s) + " s is below min " + time_text(floor_s) + " s");
  }
  j.max_late = seconds_to_simtime(max_s) - seconds_to_simtime(floor_s);
  const bool normal = j.distribution == TickJitter::Distribution::normal;
  for (const char* key : {"mean", "std"}) {
    if (!normal && m.has(key)) m.fail(key, "goes with distribution: normal");
  }
  if (normal) {
    j.mean_ns = (m.non_negative_number("mean") - floor_s) * kNs;
    j.std_ns = m.positive_number("std") * kNs;
  }
  j.seed = m.whole_number_or("seed", 0);
  return j;
}

// The keys of a draw parse_draw read, its values above floor_s back in s.
nlohmann::json describe_draw(const TickJitter& draw, double floor_s) {
  const bool normal = draw.distribution == TickJitter::Distribution::normal;
  nlohmann::json j{{"distribution", normal ? "normal" : "uniform"},
                   {"max", floor_s + simtime_to_seconds(draw.max_late)}};
  if (normal) {
    j["mean"] = floor_s + draw.mean_ns / kNs;
    j["std"] = draw.std_ns / kNs;
  }
  j["seed"] = draw.seed;
  return j;
}

}  // namespace

TickJitter parse_tick_jitter(ParameterMap m, double period_s, double delay_s) {
  const TickJitter j = parse_draw(m, 0.0);
  const double max_s = simtime_to_seconds(j.max_late);
  if (!(delay_s + max_s < period_s)) {
    m.fail("max", "the largest lateness " + time_text(max_s) + " s plus the delay " +
                      time_text(delay_s) + " s must stay below the period " + time_text(period_s) +
                      " s, so that a late tick's hold comes before the next tick");
  }
  m.reject_unknown_keys();
  return j;
}

ExecutionSpec parse_execution_time(ParameterMap m, double period_s) {
  ExecutionSpec e;
  if (m.has("min")) e.min_s = time_point(m, "min");
  m.allow("min");
  if (!(e.min_s < period_s)) {
    m.fail("min", "the shortest computation " + time_text(e.min_s) +
                      " s must be below the period " + time_text(period_s) +
                      " s (a task whose every job outlasts its period runs at another rate)");
  }
  e.spread.extra = parse_draw(m, e.min_s);
  const std::string overrun = m.optional_string("overrun").value_or("skip");
  if (overrun == "skip") {
    e.spread.overrun = OverrunPolicy::skip;
  } else if (overrun == "delay") {
    e.spread.overrun = OverrunPolicy::delay;
  } else {
    m.fail("overrun", "unknown policy '" + overrun + "' (known: skip, delay)");
  }
  m.reject_unknown_keys();
  return e;
}

nlohmann::json describe(const TickJitter& jitter) { return describe_draw(jitter, 0.0); }

nlohmann::json describe(const ExecutionSpec& execution) {
  nlohmann::json j{{"min", execution.min_s}};
  j.update(describe_draw(execution.spread.extra, execution.min_s));
  j["overrun"] = overrun_policy_name(execution.spread.overrun);
  return j;
}

}  // namespace cosim
