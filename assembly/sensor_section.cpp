#include "assembly/sensor_section.hpp"

#include <algorithm>
#include <string>

#include "assembly/scenario_time.hpp"
#include "assembly/signal_name.hpp"
#include "cosim/assembly/signal_parser.hpp"
#include "cosim/core/text.hpp"

namespace cosim {

SensorNoiseSpec parse_sensor_noise(ParameterMap m, SignalReading& signals) {
  SensorNoiseSpec noise;
  if (m.has("signal")) noise.signal = parse_signal(m.node("signal"), m.key_path("signal"), signals);
  m.allow("signal");
  // Up to 1e9 units of y: far above any sensor's noise, and far below where y + std N(0, 1)
  // would overflow into an infinite measurement.
  if (m.has("std")) noise.std = m.number_in("std", 0.0, 1e9);
  m.allow("std");
  noise.seed = m.whole_number_or("seed", 0);
  m.reject_unknown_keys();
  return noise;
}

double parse_anti_aliasing(ParameterMap m) {
  const double cutoff_hz = m.positive_number("cutoff_hz");
  m.reject_unknown_keys();
  return cutoff_hz;
}

std::vector<SensorSpec> parse_sensors(ParameterMap m, SignalReading& signals) {
  std::vector<SensorSpec> sensors;
  for (const std::string& name : m.keys()) {
    // A controller's feedback gives it instead of a plant output.
    if (!is_word(name)) m.fail(name, "'" + name + "': a sensor's name is letters, digits and '_'");
    ParameterMap sensor = m.map(name);
    SensorSpec s;
    s.name = name;
    s.output = {sensor.string("output"), sensor.location(sensor.node("output"))};
    if (sensor.has("noise")) s.noise = parse_sensor_noise(sensor.map("noise"), signals);
    sensor.allow("noise");
    if (sensor.has("quantization"))
      s.quantization_step = sensor.non_negative_number("quantization");
    sensor.allow("quantization");
    if (sensor.has("anti_aliasing"))
      s.anti_aliasing_cutoff_hz = parse_anti_aliasing(sensor.map("anti_aliasing"));
    sensor.allow("anti_aliasing");
    if (sensor.has("period")) {
      s.period_s = time_span(sensor, "period");
      sensor.require_within("period", Limit::controller_ticks,
                            ticks_over(signals.duration_s, s.period_s),
                            "sensor ticks (duration " + time_text(signals.duration_s) +
                                " s / period " + time_text(s.period_s) + " s + 1)");
      if (sensor.has("offset")) s.offset_s = time_point(sensor, "offset");
      if (s.offset_s >= s.period_s) sensor.fail("offset", "must be below the period");
    } else if (sensor.has("offset")) {
      sensor.fail("offset", "a sensor with an offset needs a period of its own");
    }
    sensor.allow("period");
    sensor.allow("offset");
    sensor.reject_unknown_keys();
    sensors.push_back(std::move(s));
  }
  return sensors;
}

void warn_unread_sensors(Scenario& s) {
  const std::vector<const ControllerSpec*> controllers = controllers_in_task_order(s);
  for (const SensorSpec& sensor : s.sensors) {
    const bool read =
        std::any_of(controllers.begin(), controllers.end(),
                    [&](const ControllerSpec* c) { return c->feedback == sensor.name; });
    if (!read) {
      s.warnings.push_back(sensor.output.location + ": sensors." + sensor.name +
                           ": no controller's feedback names it, so nothing reads it");
    }
  }
}

}  // namespace cosim
