#include "assembly/scenario_time.hpp"

#include "cosim/core/error.hpp"
#include "cosim/core/text.hpp"
#include "cosim/engine/signal.hpp"
#include "cosim/engine/sim_time.hpp"

namespace cosim {

namespace {

SimTime on_the_clock(ParameterMap& m, std::string_view key, double t_s) {
  try {
    return seconds_to_simtime(t_s);
  } catch (const InputError&) {
    m.fail(key, time_text(t_s) +
                    " s is beyond the engine's clock (whole nanoseconds, at most about 292 years)");
  }
}

}  // namespace

double time_span(ParameterMap& m, std::string_view key) {
  const double t_s = m.positive_number(key);
  if (on_the_clock(m, key, t_s) <= 0) {
    m.fail(key, time_text(t_s) + " s is below 1 ns, the engine's time step");
  }
  return t_s;
}

double time_point(ParameterMap& m, std::string_view key) {
  const double t_s = m.non_negative_number(key);
  on_the_clock(m, key, t_s);
  return t_s;
}

double ticks_over(double duration_s, double period_s) {
  const double samples = duration_s / period_s;
  // Beyond any limit a count need not be exact; below, it is the engine's, where a time
  // within 1e-9 samples of a tick is that tick (1 s at 1 ns is 10^9 periods, not one less).
  if (!(samples < 1e15)) return samples;
  return static_cast<double>(sample_index(duration_s, period_s)) + 1.0;
}

}  // namespace cosim
