#include "cosim/assembly/signal_parser.hpp"

#include <numbers>

#include "assembly/scenario_time.hpp"

#include "cosim/core/error.hpp"
#include "cosim/core/parameter_map.hpp"

namespace cosim {

namespace {

SignalPtr parse_sine(ParameterMap& m) {
  const double amplitude = m.number("amplitude");
  const auto hz = m.optional_number("frequency_hz");
  const auto omega = m.optional_number("omega");
  if (hz.has_value() == omega.has_value()) {
    m.fail_here("a sine needs exactly one of frequency_hz [Hz] and omega [rad/s]");
  }
  const double omega_rad_s = omega ? *omega : 2.0 * std::numbers::pi * *hz;
  const auto phase_deg = m.optional_number("phase_deg");
  const auto phase_rad = m.optional_number("phase");
  if (phase_deg && phase_rad) m.fail_here("give the phase once: phase [rad] or phase_deg [deg]");
  const double phase = phase_rad ? *phase_rad : phase_deg.value_or(0.0) * std::numbers::pi / 180.0;
  return sine_signal(amplitude, omega_rad_s, phase, m.number_or("offset", 0.0));
}

// A continuous run's breakpoints with `count` more at `key`, within the limit.
void add_breakpoints(ParameterMap& m, std::string_view key, double count, SignalReading& reading) {
  if (reading.discrete_period_s) return;
  reading.breakpoints += count;
  m.require_within(key, Limit::breakpoints, reading.breakpoints,
                   "breakpoints where the scenario's signals stop the integrator (steps, "
                   "impulses, table points, sequence samples; this signal's included)");
}

SignalPtr parse_table(ParameterMap& m, SignalReading& reading) {
  const ParameterNode& points = m.node("points");
  if (!points.is_list()) m.fail("points", "expected a list");
  m.require_within("points", Limit::table_points, static_cast<double>(points.size()),
                   "points in the table");
  add_breakpoints(m, "points", static_cast<double>(points.size()), reading);
  std::vector<double> times, values;
  for (const ParameterNode& point : points) {
    const bool pair = point.is_list() && point.size() == 2;
    const std::optional<double> t = pair ? point[0].number() : std::nullopt;
    const std::optional<double> v = pair ? point[1].number() : std::nullopt;
    if (!t || !v) {
      throw InputError(m.location(point) + ": " + m.key_path("points") +
                       ": each point is [time_s, value]");
    }
    times.push_back(*t);
    values.push_back(*v);
  }
  try {
    return table_signal(std::move(times), std::move(values));
  } catch (const InputError& e) {
    m.fail("points", e.what());
  }
}

// The sample period of alternating and geometric: `period`, else the discrete plant's. In
// a continuous run each sample up to the duration is a breakpoint.
double sequence_period(ParameterMap& m, SignalReading& reading) {
  if (!m.has("period") && reading.discrete_period_s) return *reading.discrete_period_s;
  const double period_s = m.positive_number("period");
  add_breakpoints(m, "period", ticks_over(reading.duration_s, period_s), reading);
  return period_s;
}

}  // namespace

SignalPtr parse_signal(const ParameterNode& node, const std::string& path, SignalReading& reading) {
  if (node.is_scalar()) {
    const std::optional<double> value = node.number();
    if (!value) {
      throw InputError(parameter_location(reading.file, node) + ": " + path +
                       ": expected a number or a signal mapping with a type");
    }
    return constant_signal(*value);
  }
  ParameterMap m(node, reading.file, path, reading.limits);
  const std::string type = m.string("type");
  SignalPtr signal;
  if (type == "constant") {
    signal = constant_signal(m.number("value"));
  } else if (type == "step") {
    signal = step_signal(m.number("value"), m.number_or("time", 0.0), m.number_or("initial", 0.0));
    add_breakpoints(m, "type", 1.0, reading);
  } else if (type == "ramp") {
    signal = ramp_signal(m.number("slope"), m.number_or("start", 0.0), m.number_or("initial", 0.0));
    add_breakpoints(m, "type", 1.0, reading);
  } else if (type == "sine") {
    signal = parse_sine(m);
  } else if (type == "impulse") {
    signal = impulse_signal(m.number_or("area", 1.0), m.number_or("time", 0.0));
    add_breakpoints(m, "type", 1.0, reading);
  } else if (type == "sum") {
    std::vector<SignalPtr> terms;
    const ParameterNode& items = m.node("terms");
    if (!items.is_list()) m.fail("terms", "expected a list");
    for (std::size_t i = 0; i < items.size(); ++i) {
      terms.push_back(
          parse_signal(items[i], m.key_path("terms") + "." + std::to_string(i), reading));
    }
    signal = sum_signal(std::move(terms));
  } else if (type == "table") {
    signal = parse_table(m, reading);
  } else if (type == "alternating") {
    signal = alternating_signal(m.number_or("amplitude", 1.0), sequence_period(m, reading));
  } else if (type == "geometric") {
    const double ratio = m.number("ratio");
    signal = geometric_signal(ratio, sequence_period(m, reading), m.number_or("amplitude", 1.0));
  } else {
    m.fail("type", "unknown signal type '" + type +
                       "' (known: constant, step, ramp, sine, impulse, sum, table, alternating, "
                       "geometric)");
  }
  m.reject_unknown_keys();
  return signal;
}

}  // namespace cosim
