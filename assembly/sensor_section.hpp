// The measurements of a scenario: `disturbances.sensor_noise` on the scenario's output, and
// the `sensors:` section, named measurements of other plant outputs that controllers read
// by name (docs/scenario-format.md, "sensors"). Errors name the file, the line and the key.
#pragma once

#include <vector>

#include "cosim/assembly/scenario.hpp"
#include "cosim/assembly/signal_parser.hpp"
#include "cosim/core/parameter_map.hpp"

namespace cosim {

// {signal, std, seed}: the noise of a measurement.
SensorNoiseSpec parse_sensor_noise(ParameterMap m, SignalReading& signals);

// {cutoff_hz}: a sensor's anti-aliasing filter, its cutoff [Hz].
double parse_anti_aliasing(ParameterMap m);

// The `sensors:` mapping, name -> {output, noise, quantization, anti_aliasing}. Whether each output
// exists is checked against the assembled plant (ScenarioRun), at its line.
std::vector<SensorSpec> parse_sensors(ParameterMap m, SignalReading& signals);

// A sensor that no controller's feedback names is a warning in s.warnings: it is read by
// nothing.
void warn_unread_sensors(Scenario& s);

}  // namespace cosim
