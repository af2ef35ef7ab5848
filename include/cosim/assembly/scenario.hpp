// A scenario file parsed into plain structs (docs/scenario-format.md). Generic keys are
// validated here; the keys of a component or controller type are kept as a ParameterMap for
// the factory that knows that type, which reports unknown keys with file and line too.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cosim/assembly/discrete_plant_spec.hpp"
#include "cosim/assembly/sweep_section.hpp"
#include "cosim/core/parameter_map.hpp"
#include "cosim/core/resource_limits.hpp"
#include "cosim/engine/cvode_integrator.hpp"
#include "cosim/engine/execution_time.hpp"
#include "cosim/engine/signal.hpp"
#include "cosim/engine/tick_jitter.hpp"
#include "cosim/lti/sample_hold.hpp"

namespace cosim {

struct ComponentSpec {
  std::string name;
  std::string type;
  ParameterMap parameters;  // the component's map; "type" already read
};

// A value of the plant section with the "file:line" it came from, for the errors that
// only the assembled plant can detect (unknown ports, algebraic loops).
template <typename T>
struct Located {
  T value;
  std::string location;
};

struct Connection {
  std::string from;  // "component.output"
  std::string to;    // "component.input"
};

// A named plant input and the component input it drives.
struct PlantInput {
  std::string name;
  std::string to;        // "component.input"
  std::string location;  // "file:line" of the entry in plant.inputs
};

struct PlantSpec {
  std::vector<ComponentSpec> components;
  std::vector<Located<Connection>> connections;
  std::vector<PlantInput> inputs;  // in file order: the first is the default command
  Located<std::string> output;     // "component.output"
  std::vector<Located<std::pair<std::string, double>>> initial_state;  // state, value

  bool has_input(const std::string& name) const;  // one of inputs
};

struct ControllerSpec {
  std::string type;
  double period_s = 0.0;
  double offset_s = 0.0;
  double delay_s = 0.0;
  std::string command;      // the plant input the hold drives; "" for one that drives none
  ParameterMap parameters;  // the controller's map; the keys above already read
  TickJitter jitter;        // how late each tick is; none by default
  // In a controllers: list, its name: its held output is the signal "NAME" that a later
  // controller may take as its reference, and the trace's column u.NAME. "" for the
  // single controller: section.
  std::string name;
  // Its set-point: the held output of the controller of this name, or the signal of
  // Scenario::setpoints of this name; "" for the scenario's setpoint.
  std::string reference;
  // What it samples: a sensor of the sensors: section by name, or a plant output, read
  // exactly; "" for the scenario's output through its sensor (noise, quantization,
  // anti-aliasing filter).
  std::string feedback;
  // Between its writes: zero-order (zoh), first-order (foh) or triangle (lti/sample_hold.hpp).
  HoldKind hold = HoldKind::zero_order;
  // controller.execution: how much longer than delay_s (then its `min`) each computation
  // takes, and the overrun policy; inactive by default.
  ExecutionSpread execution;
  // With `commands: [a, b, ...]` instead of `command`: command is a, and these are the
  // others, each driven by a command of its own (a state_feedback's row of K each).
  std::vector<std::string> further_commands = {};

  // Every plant input it drives, command first; none when command is "".
  std::vector<std::string> commands() const;
};

struct SensorNoiseSpec {
  SignalPtr signal;  // deterministic noise added to the measurement; null for none
  double std = 0.0;  // Gaussian noise, drawn at sensor ticks only
  std::uint64_t seed = 0;
};

// sensors: a named measurement of a plant output (an optional anti-aliasing filter, noise,
// then quantization), read by each controller whose feedback names it, through a path of
// its own (models/sensor.hpp).
struct SensorSpec {
  std::string name;
  Located<std::string> output;  // "component.output", at the line of sensors.NAME.output
  SensorNoiseSpec noise;
  double quantization_step = 0.0;
  std::optional<double> anti_aliasing_cutoff_hz;  // anti_aliasing.cutoff_hz
  // Its own ticks at offset + k period [s], each reading held for every controller that reads
  // it; period 0: it is read at each reader's ticks, on a path of its own per reader.
  double period_s = 0.0;
  double offset_s = 0.0;
};

struct SpecCheck {
  std::string metric;
  bool is_upper_bound;  // max: value <= bound; min: value >= bound
  double bound;
  // The parameters of a parameterized metric (parameterized_metric_names()):
  std::optional<double> band;     // time_in_band: half-width around the final set-point
  std::optional<double> after_s;  // disturbance_peak, noise_peak: start of the window [s]
  // loop_gain_min, loop_gain_max: the frequency range [above, below]; one end may be open.
  std::optional<double> above_rad_s, below_rad_s;
  // Any metric of the trace: computed over the log points in [from, to] only [s].
  std::optional<double> from_s, to_s;
  // The loop it is computed on: a controller of a controllers: list by name, its
  // reference against its feedback, with its held output as u. "" for the scenario's
  // loop: the set-point against plant.output, with the plant's command as u.
  std::string loop;
  // A frequency-domain spec on a controller with several commands: the plant input whose
  // loop (broken there, the other commands closed) it reads. "" for a controller of one.
  std::string command = {};

  // NaN (a metric that does not exist for the run) fails any bound.
  bool passes(double value) const { return is_upper_bound ? value <= bound : value >= bound; }
};

// events: a threshold event on a plant output, by its name ("rotor.w").
struct EventSpec {
  std::string name;
  std::string signal;
  std::string signal_location;  // "file:line: events.N.signal", for an unknown output
  double level = 0.0;
  bool upward = true;  // above (else below)
  bool stops = false;  // action stop (else record)
};

// One key of the compare section and the values `cosim compare` gives it.
struct CompareAxis {
  std::string key;  // a --set path
  std::vector<std::string> values;
  std::vector<std::string> locations;  // "file:line" of each value
};

struct Scenario {
  std::string file;
  ResourceLimits limits;  // what it was read with; its build and run keep to them too
  std::string name;
  std::string description;
  double duration_s = 0.0;
  double log_period_s = 0.0;  // log.period (or log_period)
  bool log_ticks = false;     // log.ticks: the controller ticks are trace rows too
  bool write_trace = true;    // log.trace: false writes no trace.csv
  // log.outputs: plant outputs written as trace columns after the states, each with the
  // "file:line: log.outputs" it was named at (the assembly checks the names).
  std::vector<Located<std::string>> log_outputs;
  IntegratorOptions solver;
  std::string solver_method_location;  // "file:line" of solver.method; "" when not written
  PlantSpec plant;
  // A plant in discrete time instead of `plant` (then run sample by sample, without CVODE).
  std::optional<DiscretePlantSpec> discrete_plant;
  double quantization_step = 0.0;
  std::optional<double> anti_aliasing_cutoff_hz;  // sensor.anti_aliasing.cutoff_hz
  // The controller that drives the plant: the single `controller:`, or the last of a
  // `controllers:` list.
  std::optional<ControllerSpec> controller;
  // The controllers of a `controllers:` list before the last, in file order: the outer
  // loops of a cascade, each driving the reference of a later one, and the loops that drive
  // a plant input of their own (their `command`).
  std::vector<ControllerSpec> outer_controllers;
  SignalPtr setpoint;
  // setpoints: more set-points by name, in file order, for a controller's `reference`.
  std::vector<std::pair<std::string, SignalPtr>> setpoints;
  std::vector<std::pair<std::string, SignalPtr>> input_disturbances;  // plant input, signal
  SensorNoiseSpec sensor_noise;
  std::vector<SensorSpec> sensors;  // sensors:, in file order
  std::vector<SpecCheck> specs;
  std::vector<EventSpec> events;
  // compare: the key paths and the values `cosim compare` runs (every combination).
  std::vector<CompareAxis> compare;
  // sweep: the grids and draws `cosim sweep` runs (docs/sweeps.md).
  std::optional<SweepSpec> sweep;
  // What is odd but not wrong in the file ("file:line: key: why"), for the commands to print.
  std::vector<std::string> warnings;
};

// The metric names a spec may name, in report order: the ones every run reports, and
// the ones that take a parameter from the spec (reported for the specs that ask).
const std::vector<std::string>& spec_metric_names();
const std::vector<std::string>& parameterized_metric_names();
// The metrics of the linear loop (the loop gain and its margins), not of the trace.
const std::vector<std::string>& frequency_metric_names();

// The scenario's controllers in the order they run at a common tick, the simulator's
// tasks: the outer loops in file order, then the one driving the plant.
std::vector<const ControllerSpec*> controllers_in_task_order(const Scenario& s);
// The index in Scenario::setpoints of the set-point `name`, if it is one.
std::optional<std::size_t> setpoint_index(const Scenario& s, const std::string& name);

// Parses and validates a scenario file after applying `--set key.path=value` overrides,
// within the limits. Throws InputError naming the file, the line and the key for anything
// wrong, a scenario that asks for more than a limit allows included.
Scenario load_scenario(const std::filesystem::path& file,
                       const std::vector<std::string>& overrides = {},
                       const ResourceLimits& limits = ResourceLimits());

}  // namespace cosim
