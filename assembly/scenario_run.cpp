#include "cosim/assembly/scenario_run.hpp"

#include "assembly/task_timing_spec.hpp"

#include <algorithm>

#include "cosim/assembly/component_factory.hpp"
#include "cosim/assembly/controller_factory.hpp"
#include "cosim/assembly/plant_model.hpp"
#include "cosim/core/eigen_conversions.hpp"
#include "cosim/core/error.hpp"
#include "cosim/core/text.hpp"
#include "cosim/lti/delayed_zoh.hpp"
#include "cosim/lti/discretize.hpp"
#include "cosim/lti/minimal_realization.hpp"
#include "cosim/lti/sample_hold.hpp"
#include "cosim/models/lti_component.hpp"

namespace cosim {

namespace {

constexpr const char* kAnalogController = "controller";
constexpr const char* kAnalogReference = "r";
constexpr const char* kAnalogNoise = "sensor_noise";
constexpr const char* kSensorFilter = "sensor_filter";

// What the sensor reads: the anti-aliasing filter's output when there is one.
std::string measured_output(const Scenario& s) {
  return s.anti_aliasing_cutoff_hz ? std::string(kSensorFilter) + ".y" : s.plant.output.value;
}

// The noise signal enters the plant, and the filter sees it, when the loop reads the
// measurement continuously (analog) or through the filter; else the sensor adds it.
bool noise_in_plant(const Scenario& s, bool analog) {
  return s.sensor_noise.signal && (analog || s.anti_aliasing_cutoff_hz);
}

// A named sensor's anti-aliasing filter is the component NAME_filter; its noise signal
// enters the plant by the input NAME_noise, so that the filter sees it.
std::string filter_of(const SensorSpec& sensor) { return sensor.name + "_filter"; }
std::string noise_input_of(const SensorSpec& sensor) { return sensor.name + "_noise"; }
bool noise_enters_filter(const SensorSpec& sensor) {
  return sensor.noise.signal && sensor.anti_aliasing_cutoff_hz;
}

// The plant output a named sensor reads: its filter's, when it has one.
std::string read_output(const SensorSpec& sensor) {
  return sensor.anti_aliasing_cutoff_hz ? filter_of(sensor) + ".y" : sensor.output.value;
}

// The analog baseline closes the loop inside the plant: controller.u = r - (y + n), and
// the controller's output drives the component input that the command input drives.
// An analog controller sees the sensor's noise signal n(t) as the continuous signal it
// is (a plant input driven by it), where a digital one sees its samples. With an
// anti-aliasing filter it reads the filter, which has the noise in it.
void add_analog_controller(Plant& plant, const Scenario& s, const TransferFunction& c_of_s) {
  const StateSpace ss = to_state_space(c_of_s);
  plant.add(std::make_unique<LtiComponent>(kAnalogController, LinearBlock{ss.A, ss.B, ss.C, ss.D}));
  const std::string in = std::string(kAnalogController) + ".u";
  plant.connect_input(kAnalogReference, in);
  plant.connect(measured_output(s), in, -1.0);
  if (s.sensor_noise.signal && !s.anti_aliasing_cutoff_hz)
    plant.connect_input(kAnalogNoise, in, -1.0);
  for (const PlantInput& input : s.plant.inputs) {
    if (input.name == s.controller->command) {
      plant.connect(std::string(kAnalogController) + ".y", input.to);
    }
  }
}

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

const Component* component_of(const Plant& plant, const std::string& port) {
  const std::string component = port.substr(0, port.find('.'));
  for (const auto& c : plant.components()) {
    if (c->name() == component) return c.get();
  }
  return nullptr;
}

// Checks both ends of a connection against the components' ports, at its own line.
void check_connection(const Plant& plant, const Located<Connection>& c) {
  const auto fail = [&](const std::string& what) {
    throw InputError(c.location + ": plant.connections: '" + c.value.from + " -> " + c.value.to +
                     "': " + what);
  };
  const Component* from = component_of(plant, c.value.from);
  const Component* to = component_of(plant, c.value.to);
  if (from == nullptr) fail("no component named in '" + c.value.from + "'");
  if (to == nullptr) fail("no component named in '" + c.value.to + "'");
  const std::string out = c.value.from.substr(c.value.from.find('.') + 1);
  const std::string in = c.value.to.substr(c.value.to.find('.') + 1);
  if (!contains(from->output_names(), out)) {
    fail("'" + from->name() + "' has no output '" + out +
         "' (outputs: " + joined(from->output_names()) + ")");
  }
  if (!contains(to->input_names(), in)) {
    fail("'" + to->name() + "' has no input '" + in + "' (inputs: " + joined(to->input_names()) +
         ")");
  }
}

// The analog baseline and the anti-aliasing filter add components and plant inputs of
// their own; the scenario's names must leave them free.
void check_internal_names(const Scenario& s, bool analog) {
  struct Taken {
    std::string name;
    std::string by;
  };
  std::vector<Taken> components, inputs;
  if (analog) {
    components.push_back({kAnalogController, "the analog baseline's controller"});
    inputs.push_back({kAnalogReference, "the analog baseline's set-point"});
  }
  if (s.anti_aliasing_cutoff_hz) {
    components.push_back({kSensorFilter, "the sensor's anti-aliasing filter"});
  }
  if (noise_in_plant(s, analog)) inputs.push_back({kAnalogNoise, "the sensor's noise signal"});
  for (const SensorSpec& sensor : s.sensors) {
    const std::string by = "sensors." + sensor.name;
    if (sensor.anti_aliasing_cutoff_hz) {
      for (const Taken& t : components) {
        if (t.name == filter_of(sensor)) {
          throw InputError(sensor.output.location + ": " + by + ": its filter's name '" + t.name +
                           "' is used by " + t.by + "; rename the sensor");
        }
      }
      components.push_back({filter_of(sensor), by + "'s anti-aliasing filter"});
    }
    if (noise_enters_filter(sensor))
      inputs.push_back({noise_input_of(sensor), by + "'s noise signal"});
  }
  const auto check = [&](const std::string& name, const std::string& location,
                         const std::vector<Taken>& taken, const char* section, const char* what) {
    for (const Taken& t : taken) {
      if (name == t.name) {
        throw InputError(location + ": plant." + section + "." + name + ": the " + what +
                         " name '" + name + "' is used by " + t.by + " in this scenario; " +
                         "rename the " + what);
      }
    }
  };
  for (const ComponentSpec& c : s.plant.components) {
    check(c.name, c.parameters.location(c.parameters.root()), components, "components",
          "component");
  }
  for (const PlantInput& input : s.plant.inputs) {
    check(input.name, input.location, inputs, "inputs", "input");
  }
}

// Every input of the file's components is driven, by a connection or a plant input: one
// left open would read 0, a loop the file did not describe (a motor without its back-emf).
// Each has at most one driver (parse_plant checks that where the file says it).
void require_driven(const Plant& plant, const PlantSpec& spec) {
  std::vector<std::string> driven;
  for (const auto& c : spec.connections) driven.push_back(c.value.to);
  for (const PlantInput& input : spec.inputs) driven.push_back(input.to);
  for (const ComponentSpec& c : spec.components) {
    for (const std::string& input : component_of(plant, c.name)->input_names()) {
      if (!contains(driven, c.name + "." + input)) {
        c.parameters.fail_here("input '" + input +
                               "' is not driven: connect it in plant.connections or name it "
                               "in plant.inputs (a plant input without a signal is 0)");
      }
    }
  }
}

// The anti-aliasing filter `name` in front of the plant output `measured`, with the plant
// input `noise_input` adding a noise signal to what it filters ("" for none).
void add_anti_aliasing_filter(Plant& plant, const std::string& name, double cutoff_hz,
                              const std::string& measured, const std::string& noise_input) {
  plant.add(std::make_unique<LtiComponent>(name, anti_aliasing_filter(cutoff_hz)));
  const std::string in = name + ".u";
  const Component* component = component_of(plant, measured);
  const std::string out = measured.substr(measured.find('.') + 1);
  // A wrong output is reported once the plant is built, at its own line.
  if (component && contains(component->output_names(), out)) plant.connect(measured, in);
  if (!noise_input.empty()) plant.connect_input(noise_input, in);
}

std::unique_ptr<Plant> build_plant(const Scenario& s, const ComponentRegistry& registry,
                                   const std::optional<TransferFunction>& analog) {
  check_internal_names(s, analog.has_value());
  auto plant = std::make_unique<Plant>();
  std::size_t states = 0;
  for (const ComponentSpec& c : s.plant.components) {
    const Component& added = plant->add(make_component(c, registry));
    states += added.state_names().size();
    c.parameters.require_within("type", Limit::model_order, static_cast<double>(states),
                                "states in the plant up to this component");
  }
  for (const auto& c : s.plant.connections) {
    check_connection(*plant, c);
    plant->connect(c.value.from, c.value.to);
  }
  for (const PlantInput& input : s.plant.inputs) plant->connect_input(input.name, input.to);
  require_driven(*plant, s.plant);
  if (s.anti_aliasing_cutoff_hz) {
    add_anti_aliasing_filter(*plant, kSensorFilter, *s.anti_aliasing_cutoff_hz,
                             s.plant.output.value,
                             noise_in_plant(s, analog.has_value()) ? kAnalogNoise : "");
  }
  for (const SensorSpec& sensor : s.sensors) {
    if (!sensor.anti_aliasing_cutoff_hz) continue;
    add_anti_aliasing_filter(*plant, filter_of(sensor), *sensor.anti_aliasing_cutoff_hz,
                             sensor.output.value,
                             noise_enters_filter(sensor) ? noise_input_of(sensor) : "");
  }
  if (analog) add_analog_controller(*plant, s, *analog);
  try {
    plant->finalize();
  } catch (const InputError& e) {
    // Ports are checked above, so this is an algebraic loop: name the first connection
    // between two feedthrough components, which is part of it.
    std::string where = s.file;
    for (const auto& c : s.plant.connections) {
      if (component_of(*plant, c.value.from)->has_direct_feedthrough() &&
          component_of(*plant, c.value.to)->has_direct_feedthrough()) {
        where = c.location;
        break;
      }
    }
    throw InputError(where + ": plant.connections: " + e.what());
  }
  if (!plant->find_output(s.plant.output.value)) {
    throw InputError(s.plant.output.location + ": plant.output: '" + s.plant.output.value +
                     "' is not a component output (outputs: " + joined(plant->output_names()) +
                     ")");
  }
  return plant;
}

std::vector<double> initial_state(const Plant& plant, const PlantSpec& spec) {
  std::vector<double> x0 = plant.initial_state();
  for (const auto& entry : spec.initial_state) {
    const auto& [name, value] = entry.value;
    const auto index = plant.find_state(name);
    if (!index) {
      throw InputError(entry.location + ": plant.initial_state." + name +
                       ": not a plant state (states: " + joined(plant.state_names()) + ")");
    }
    x0[*index] = value;
  }
  return x0;
}

// K of a state-feedback law in the plant's state order, a row per command, when it feeds
// back every state (the controller holds K in the order of its samplers); none otherwise.
std::optional<Eigen::MatrixXd> feedback_gain(const Plant& plant,
                                             const std::optional<ControlLaw>& law,
                                             const std::vector<Sampler>& samplers) {
  if (!law || !law->state_gain || samplers.size() != plant.state_count()) return std::nullopt;
  const Eigen::MatrixXd& K = *law->state_gain;
  Eigen::MatrixXd K_plant = Eigen::MatrixXd::Zero(K.rows(), K.cols());
  for (std::size_t i = 0; i < samplers.size(); ++i) {
    if (samplers[i].source() != Sampler::Source::state) return std::nullopt;
    K_plant.col(static_cast<Eigen::Index>(samplers[i].index())) =
        K.col(static_cast<Eigen::Index>(i));
  }
  return K_plant;
}

// Each sensor of the sensors: section reads an output of the plant.
void check_sensors(const Scenario& s, const Plant& plant) {
  for (const SensorSpec& sensor : s.sensors) {
    if (!plant.find_output(sensor.output.value)) {
      throw InputError(sensor.output.location + ": sensors." + sensor.name + ".output: '" +
                       sensor.output.value +
                       "' is not a plant output (outputs: " + joined(plant.output_names()) + ")");
    }
  }
}

// What a controller's feedback reads other than the scenario's output through its sensor.
struct FeedbackRoute {
  std::size_t output;                 // the plant output
  std::optional<std::size_t> sensor;  // through this sensor of Scenario::sensors; none: exactly
};

// None when the controller reads the scenario's output through its sensor: without
// feedback, or with feedback naming plant.output.
std::optional<FeedbackRoute> feedback_route(const Scenario& s, const ControllerSpec& c,
                                            const Plant& plant) {
  if (c.feedback.empty() || c.feedback == s.plant.output.value) return std::nullopt;
  std::vector<std::string> sensors;
  for (std::size_t i = 0; i < s.sensors.size(); ++i) {
    if (s.sensors[i].name == c.feedback) {
      return FeedbackRoute{*plant.find_output(read_output(s.sensors[i])), i};
    }
    sensors.push_back(s.sensors[i].name);
  }
  const std::optional<std::size_t> output = plant.find_output(c.feedback);
  if (!output) {
    c.parameters.fail("feedback",
                      "'" + c.feedback + "' is not a sensor or a plant output (" +
                          (sensors.empty() ? "" : "sensors: " + joined(sensors) + "; ") +
                          "outputs: " + joined(plant.output_names()) + ")");
  }
  return FeedbackRoute{*output, std::nullopt};
}

// The plant outputs log.outputs names, each a column of its own beside the states.
std::vector<std::size_t> output_columns(const Scenario& s, const Plant& plant) {
  std::vector<std::size_t> columns;
  for (const Located<std::string>& name : s.log_outputs) {
    const std::optional<std::size_t> output = plant.find_output(name.value);
    const std::string at = name.location + ": '" + name.value + "' ";
    if (!output) {
      throw InputError(at + "is not a plant output (outputs: " + joined(plant.output_names()) +
                       ")");
    }
    if (contains(plant.state_names(), name.value)) {
      throw InputError(at + "is a state: the trace has its column already");
    }
    if (std::find(columns.begin(), columns.end(), *output) != columns.end()) {
      throw InputError(at + "is named twice");
    }
    columns.push_back(*output);
  }
  return columns;
}

// A controller built, with the plant output it reads (the measured one, or its feedback's)
// and, when that is its feedback's, how it reads it.
struct AssembledController {
  ControllerBuild build;
  std::size_t fed_back;
  std::optional<FeedbackRoute> route;
};

// A controller of s built for the plant from its command input (or its several commands'
// inputs) to the output it feeds back (to_measured: the model from the command input to
// the scenario's measured output, already made for the loop). An outer loop of a cascade
// acts on the closed inner loops instead, which no model here is: a design from the
// plant's model is refused for it (ControllerContext).
AssembledController build_controller(const Scenario& s, const ControllerSpec& c, const Plant& plant,
                                     std::size_t command_input, const StateSpace& to_measured,
                                     const ControllerRegistry& registry, bool outer_loop) {
  const std::optional<FeedbackRoute> route = feedback_route(s, c, plant);
  const std::size_t fed_back = route ? route->output : *plant.find_output(measured_output(s));
  std::vector<std::size_t> inputs{command_input};
  for (const std::string& further : c.further_commands)
    inputs.push_back(*plant.find_input(further));
  const StateSpace continuous =
      route || inputs.size() > 1 ? plant_model(plant, inputs, fed_back) : to_measured;
  const StateSpace zoh = c2d(continuous, c.period_s, DiscretizationMethod::zoh);
  const StateSpace first_command{zoh.A, zoh.B.col(0), zoh.C, zoh.D.col(0), zoh.period_s};
  const ControlledPlant controlled{
      plant.state_names(), continuous, zoh, minimal_transfer_function(first_command),
      outer_loop ? "an outer loop of a cascade acts on the closed inner loops; give its gains"
                 : ""};
  ControllerBuild b = make_controller(c, controlled, registry);
  if (b.analog_c_of_s) {
    if (c.hold != HoldKind::zero_order) {
      c.parameters.fail("hold", "an analog controller (discretize: none) has no hold");
    }
    if (!c.feedback.empty()) {
      c.parameters.fail("feedback",
                        "an analog controller (discretize: none) closes the loop on the "
                        "scenario's output");
    }
    if (!s.outer_controllers.empty()) {
      c.parameters.fail_here(
          "an analog controller (discretize: none) runs inside the plant, and cannot be one of "
          "several controllers");
    }
    return {std::move(b), fed_back, route};
  }
  if (route) {
    // The measured-output samplers read the task's own reading (Simulator::set_task_feedback).
    const bool reads_output =
        std::any_of(b.samplers.begin(), b.samplers.end(), [](const Sampler& sampler) {
          return sampler.source() == Sampler::Source::measured_output;
        });
    if (!reads_output) {
      c.parameters.fail("feedback", "a '" + c.type +
                                        "' controller reads plant states, not one output: "
                                        "feedback does not apply");
    }
  }
  return {std::move(b), fed_back, route};
}

// The controller as summary.json describes it: its own description, its timing and its
// design; in a controllers: list also its name and wiring.
nlohmann::json describe_controller(const ControllerSpec& c, const ControllerBuild& b) {
  nlohmann::json d = b.controller->describe();
  if (!c.name.empty()) {
    d["name"] = c.name;
    d["reference"] = c.reference.empty() ? "setpoint" : c.reference;
    if (!c.command.empty() && c.further_commands.empty()) d["command"] = c.command;
  }
  if (!c.further_commands.empty()) d["commands"] = c.commands();
  if (!c.feedback.empty()) d["feedback"] = c.feedback;
  d["period"] = c.period_s;
  // Only when set, so that the common case reads as before; the response figure
  // places its tick markers at offset + k period.
  if (c.offset_s != 0.0) d["offset"] = c.offset_s;
  if (c.execution.active()) {
    d["execution"] = describe(ExecutionSpec{c.delay_s, c.execution});
  } else if (c.delay_s != 0.0) {
    d["delay"] = c.delay_s;
  }
  if (c.jitter.active()) d["jitter"] = describe(c.jitter);
  if (c.hold != HoldKind::zero_order) d["hold"] = hold_name(c.hold);
  if (!b.design.is_null()) d["design"] = b.design;
  return d;
}

// The ticks of the named sensor c reads, when that sensor ticks on its own and some of c's
// ticks fall between the sensor's; none when c samples at its ticks. Its first tick must not
// come before the sensor's.
std::optional<SampledController::SensorTicks> sensor_ticks(const Scenario& s,
                                                           const ControllerSpec& c,
                                                           const AssembledController& a) {
  if (!a.route || !a.route->sensor) return std::nullopt;
  const SensorSpec& sensor = s.sensors[*a.route->sensor];
  if (sensor.period_s == 0.0) return std::nullopt;
  const SimTime period = seconds_to_simtime(sensor.period_s);
  const SimTime offset = seconds_to_simtime(sensor.offset_s);
  const SimTime reader_offset = seconds_to_simtime(c.offset_s);
  if (offset > reader_offset) {
    throw InputError(sensor.output.location + ": sensors." + sensor.name +
                     ".offset: " + time_text(sensor.offset_s) + " s is after the first tick of " +
                     (c.name.empty() ? "the controller" : "the controller '" + c.name + "'") +
                     " that reads it (" + time_text(c.offset_s) +
                     " s), which would have no reading yet");
  }
  const bool on_ticks = !c.jitter.active() && seconds_to_simtime(c.period_s) % period == 0 &&
                        (reader_offset - offset) % period == 0;
  if (on_ticks) return std::nullopt;
  return SampledController::SensorTicks{sensor.name, period, offset};
}

// c as the lifted analysis reads it, following the task `reference` (none: a set-point);
// drives: whether c drives plant inputs (its commands'), or is only another's reference.
SampledController sampled_controller(const Scenario& s, const ControllerSpec& c,
                                     const AssembledController& a, const Plant& plant,
                                     std::optional<std::size_t> reference, bool drives) {
  std::optional<ControlLaw> law = a.build.controller->control_law();
  std::optional<Eigen::MatrixXd> state_gain = feedback_gain(plant, law, a.build.samplers);
  return {c.name,
          seconds_to_simtime(c.period_s),
          seconds_to_simtime(c.offset_s),
          seconds_to_simtime(c.delay_s),
          c.jitter.active(),
          c.execution.active(),
          drives ? c.commands() : std::vector<std::string>{},
          std::move(law),
          std::move(state_gain),
          a.fed_back,
          reference,
          c.hold,
          sensor_ticks(s, c, a)};
}

// The task of the controller `name` of a controllers: list: the outer loops in file
// order, then the last.
std::size_t task_of(const Scenario& s, const std::string& name) {
  const auto& outer = s.outer_controllers;
  return static_cast<std::size_t>(
      std::find_if(outer.begin(), outer.end(),
                   [&](const ControllerSpec& c) { return c.name == name; }) -
      outer.begin());
}

// The task whose held output is c's reference; none when that is a set-point.
std::optional<std::size_t> reference_task(const Scenario& s, const ControllerSpec& c) {
  if (c.reference.empty() || setpoint_index(s, c.reference)) return std::nullopt;
  return task_of(s, c.reference);
}

// One for each loop the specs name. A row holds the tasks' outputs after the plant's
// states, in task order (Simulator::add_command_columns), then their readings and the
// named set-points (add_reading_columns, add_signal_columns).
// The trace column of task `task`'s first command: after the states, the commands of the
// tasks before it (Simulator::add_command_columns).
std::size_t command_column(const Scenario& s, std::size_t states, std::size_t task) {
  std::size_t column = states;
  // One held output each, a plant input's or a reference; more with several commands.
  for (std::size_t i = 0; i < task; ++i)
    column += 1 + s.outer_controllers[i].further_commands.size();
  return column;
}

std::vector<std::unique_ptr<LoopPoints>> make_loop_points(const Scenario& s, const Plant& plant) {
  std::vector<std::unique_ptr<LoopPoints>> loops;
  const std::size_t states = plant.state_count();
  const std::size_t tasks = s.outer_controllers.size() + 1;
  const std::size_t readings =
      command_column(s, states, tasks - 1) + 1 + s.controller->further_commands.size();
  const std::size_t setpoints = readings + tasks;
  for (const SpecCheck& spec : s.specs) {
    const bool made = std::any_of(loops.begin(), loops.end(),
                                  [&](const auto& l) { return l->loop() == spec.loop; });
    // A frequency-domain spec reads the loop's gain, not its points.
    const bool reads_points = !contains(frequency_metric_names(), spec.metric);
    if (spec.loop.empty() || made || !reads_points) continue;
    const std::size_t task = task_of(s, spec.loop);
    const ControllerSpec& c =
        task < s.outer_controllers.size() ? s.outer_controllers[task] : *s.controller;
    const std::optional<FeedbackRoute> route = feedback_route(s, c, plant);
    const std::optional<std::size_t> setpoint = setpoint_index(s, c.reference);
    const std::optional<std::size_t> source = reference_task(s, c);
    const LoopColumns columns{setpoint ? std::optional(setpoints + *setpoint)
                              : source ? std::optional(command_column(s, states, *source))
                                       : std::nullopt,
                              route ? std::optional(route->output) : std::nullopt,
                              command_column(s, states, task)};
    loops.push_back(std::make_unique<LoopPoints>(spec.loop, columns));
  }
  return loops;
}

ControlTask control_task(const ControllerSpec& c, ControllerBuild&& b,
                         std::optional<std::size_t> command_input, const Plant& plant) {
  std::vector<std::size_t> further_inputs;
  for (const std::string& input : c.further_commands) {
    further_inputs.push_back(*plant.find_input(input));
  }
  return {PeriodicTask(seconds_to_simtime(c.period_s), seconds_to_simtime(c.offset_s), c.jitter),
          seconds_to_simtime(c.delay_s),
          std::move(b.controller),
          std::move(b.samplers),
          command_input,
          std::move(further_inputs)};
}

// The trace's names of c's commands: u.NAME for its one (u.INPUT for the single controller
// of several commands), u.NAME.INPUT for each of several in a controllers: list.
std::vector<std::string> command_column_names(const ControllerSpec& c) {
  if (c.further_commands.empty()) return {"u." + c.name};
  std::vector<std::string> names;
  for (const std::string& input : c.commands()) {
    names.push_back("u." + (c.name.empty() ? input : c.name + "." + input));
  }
  return names;
}

}  // namespace

ScenarioRun::ScenarioRun(Scenario scenario, const Registries& registries)
    : scenario_(std::move(scenario)) {
  const Scenario& s = scenario_;
  if (s.discrete_plant) {  // sample by sample, no continuous plant, no integrator
    discrete_ = std::make_unique<DiscreteScenario>(s, registries.controllers);
    controller_description_ = discrete_->controller_description();
    return;
  }
  // The plant alone: what the controller's design and the loop's analysis see (an analog
  // controller becomes part of the simulated plant, built below).
  std::unique_ptr<Plant> bare_plant = build_plant(s, registries.components, std::nullopt);
  check_sensors(s, *bare_plant);
  const std::string command =
      s.controller ? s.controller->command
                   : (s.plant.inputs.empty() ? std::string() : s.plant.inputs.front().name);
  if (command.empty()) throw InputError(s.file + ": plant.inputs: no input to drive");
  const std::size_t command_input = *bare_plant->find_input(command);
  const std::size_t measured = *bare_plant->find_output(measured_output(s));
  linear_loop_.command = command;
  linear_loop_.plant = siso_plant_model(*bare_plant, command_input, measured);
  linear_loop_.state_names = bare_plant->state_names();
  linear_loop_.model = bare_plant->linear_model();
  linear_loop_.input_names = bare_plant->input_names();
  linear_loop_.output_names = bare_plant->output_names();
  linear_loop_.measured = measured_output(s);
  for (const auto& [input, signal] : s.input_disturbances) {
    linear_loop_.input_signals.push_back({*bare_plant->find_input(input), signal});
  }
  if (noise_in_plant(s, false)) {
    linear_loop_.input_signals.push_back(
        {*bare_plant->find_input(kAnalogNoise), s.sensor_noise.signal});
  }
  for (const SensorSpec& named : s.sensors) {
    if (!noise_enters_filter(named)) continue;
    linear_loop_.input_signals.push_back(
        {*bare_plant->find_input(noise_input_of(named)), named.noise.signal});
  }

  std::optional<AssembledController> controller;
  std::vector<AssembledController> outer;  // s.outer_controllers'
  if (s.controller) {
    controller = build_controller(s, *s.controller, *bare_plant, command_input, linear_loop_.plant,
                                  registries.controllers, false);
    const ControllerSpec& driver = *s.controller;
    if (!controller->build.analog_c_of_s) {
      linear_loop_.zoh =
          driver.hold == HoldKind::zero_order
              ? delayed_zoh(linear_loop_.plant, driver.period_s, driver.delay_s)
              : sampled_through_hold(linear_loop_.plant, driver.period_s, driver.hold);
    }
    // An analog controller has no ticks to be late or to compute at.
    has_analog_baseline_ = controller->build.has_analog_baseline && s.outer_controllers.empty() &&
                           !driver.jitter.active() && !driver.execution.active();
    for (const ControllerSpec& c : s.outer_controllers) {
      // One with a command of its own is a loop around the plant from that input (its
      // design on that model, the other loops ignored); the others act on inner loops.
      if (c.command.empty()) {
        outer.push_back(build_controller(s, c, *bare_plant, command_input, linear_loop_.plant,
                                         registries.controllers, true));
      } else {
        const std::size_t input = *bare_plant->find_input(c.command);
        outer.push_back(build_controller(s, c, *bare_plant, input,
                                         siso_plant_model(*bare_plant, input, measured),
                                         registries.controllers, false));
      }
    }
  }
  const std::optional<TransferFunction> analog =
      controller ? controller->build.analog_c_of_s : std::nullopt;
  plant_ = analog ? build_plant(s, registries.components, analog) : std::move(bare_plant);

  // Through the filter the noise signal is in the filter's output already.
  const SignalPtr sensor_signal = s.anti_aliasing_cutoff_hz ? nullptr : s.sensor_noise.signal;
  sensor_ = std::make_unique<Sensor>(SensorParameters{sensor_signal, s.sensor_noise.std,
                                                      s.sensor_noise.seed, s.quantization_step});
  for (const SensorSpec& named : s.sensors) {
    const SignalPtr signal = noise_enters_filter(named) ? nullptr : named.noise.signal;
    named_sensors_.push_back(std::make_unique<Sensor>(
        SensorParameters{signal, named.noise.std, named.noise.seed, named.quantization_step}));
  }
  SimulationOptions options;
  options.duration = seconds_to_simtime(s.duration_s);
  options.log_period = seconds_to_simtime(s.log_period_s);
  options.log_ticks = s.log_ticks;
  options.integrator = s.solver;
  simulator_ = std::make_unique<Simulator>(*plant_, initial_state(*plant_, s.plant), options);
  simulator_->set_reference(s.setpoint);
  simulator_->set_output(*plant_->find_output(s.plant.output.value), sensor_.get());
  simulator_->set_measured_output(*plant_->find_output(measured_output(s)));
  std::vector<std::string> sensor_columns;  // a column per sensor ticking on its own
  for (std::size_t i = 0; i < s.sensors.size(); ++i) {
    const SensorSpec& named = s.sensors[i];
    sensor_tasks_.push_back(
        named.period_s == 0.0 ? std::nullopt
                              : std::optional(simulator_->add_sensor_task(
                                    PeriodicTask(seconds_to_simtime(named.period_s),
                                                 seconds_to_simtime(named.offset_s)),
                                    *plant_->find_output(read_output(named)), *named_sensors_[i])));
    if (sensor_tasks_.back()) sensor_columns.push_back("sensor." + named.name);
  }
  if (!sensor_columns.empty()) simulator_->add_sensor_columns(std::move(sensor_columns));
  // Every signal the simulator adds to a plant input, kept for the linear watch.
  const auto drive = [&](std::size_t input, const SignalPtr& signal) {
    simulator_->add_input_signal(input, signal);
    input_signals_.push_back({input, signal});
  };
  if (noise_in_plant(s, analog.has_value())) {
    drive(*plant_->find_input(kAnalogNoise), s.sensor_noise.signal);
  }
  for (const SensorSpec& named : s.sensors) {
    if (noise_enters_filter(named))
      drive(*plant_->find_input(noise_input_of(named)), named.noise.signal);
  }
  for (const auto& [input, signal] : s.input_disturbances) {
    drive(*plant_->find_input(input), signal);
  }
  if (analog) {
    const ControllerSpec& c = *s.controller;
    for (const auto& [key, set] :
         {std::pair{"jitter", c.jitter.active()}, std::pair{"execution", c.execution.active()}}) {
      if (set) c.parameters.fail(key, "an analog controller (discretize: none) has no ticks");
    }
    drive(*plant_->find_input(kAnalogReference), s.setpoint);
    simulator_->set_command_output(*plant_->find_output(std::string(kAnalogController) + ".y"));
    controller_description_ = {
        {"type", s.controller->type},
        {"discretize", "none"},
        {"c_of_s", {{"num", to_vector(analog->num)}, {"den", to_vector(analog->den)}}}};
    linear_loop_.controller = analog;
  } else if (controller) {
    // The outer loops first, in file order: a controller's reference is added before it,
    // so at a common tick it reads the command computed there (docs/timing.md).
    const auto add_task = [&](const ControllerSpec& c, AssembledController& a,
                              std::optional<std::size_t> drives) {
      const std::optional<std::size_t> reference = reference_task(s, c);
      linear_loop_.controllers.push_back(
          sampled_controller(s, c, a, *plant_, reference, drives.has_value()));
      const std::size_t task =
          simulator_->add_control_task(control_task(c, std::move(a.build), drives, *plant_));
      if (reference) simulator_->set_task_reference(task, *reference);
      if (const std::optional<std::size_t> setpoint = setpoint_index(s, c.reference)) {
        simulator_->set_task_setpoint(task, s.setpoints[*setpoint].second);
      }
      if (a.route) {
        const std::optional<std::size_t> sensor_task =
            a.route->sensor ? sensor_tasks_[*a.route->sensor] : std::nullopt;
        simulator_->set_task_feedback(
            task, a.fed_back,
            a.route->sensor && !sensor_task ? named_sensors_[*a.route->sensor].get() : nullptr);
        if (sensor_task) simulator_->set_task_sensor(task, *sensor_task);
      }
      if (c.hold != HoldKind::zero_order) simulator_->set_task_hold(task, c.hold);
      if (c.execution.active()) simulator_->set_task_execution(task, c.execution);
    };
    nlohmann::json loops = nlohmann::json::array();
    std::vector<std::string> command_columns, reading_columns;
    for (std::size_t i = 0; i < outer.size(); ++i) {
      const ControllerSpec& c = s.outer_controllers[i];
      loops.push_back(describe_controller(c, outer[i].build));
      for (std::string& name : command_column_names(c)) command_columns.push_back(std::move(name));
      reading_columns.push_back("y_meas." + c.name);
      add_task(c, outer[i], c.command.empty() ? std::nullopt : plant_->find_input(c.command));
    }
    const ControllerSpec& c = *s.controller;
    controller_description_ = describe_controller(c, controller->build);
    add_task(c, *controller, command_input);
    // One controller's law is the loop's (as add_task read it, with K over the plant's
    // states); a cascade's controllers, or several commands, are lifted together
    // (analysis/multirate_poles.hpp), from linear_loop_.controllers.
    const SampledController& sampled = linear_loop_.controllers.back();
    if (outer.empty() && sampled.law) {
      const ControlLaw& law = *sampled.law;
      linear_loop_.controller = law.error_feedback;
      if (sampled.state_gain && sampled.state_gain->rows() == 1) {
        linear_loop_.feedback_gain = sampled.state_gain->row(0);
        linear_loop_.reference_gain = law.reference_gain[0];
      }
      linear_loop_.u_min = law.u_min;
      linear_loop_.u_max = law.u_max;
      linear_loop_.closed_loop = law.closed_loop;
      linear_loop_.output_feedback = law.output_feedback;
    }
    if (outer.empty() && !c.further_commands.empty()) {
      simulator_->add_command_columns(command_column_names(c));
    }
    if (!outer.empty()) {
      loops.push_back(std::move(controller_description_));
      controller_description_ = {{"loops", std::move(loops)}};
      for (std::string& name : command_column_names(c)) command_columns.push_back(std::move(name));
      reading_columns.push_back("y_meas." + c.name);
      simulator_->add_command_columns(std::move(command_columns));
      simulator_->add_reading_columns(std::move(reading_columns));
      std::vector<std::string> setpoint_columns;
      std::vector<SignalPtr> setpoints;
      for (const auto& [name, signal] : s.setpoints) {
        setpoint_columns.push_back("r." + name);
        setpoints.push_back(signal);
      }
      simulator_->add_signal_columns(std::move(setpoint_columns), std::move(setpoints));
      loop_points_ = make_loop_points(s, *plant_);
    }
    simulator_->set_command_input(command_input);
    held_command_input_ = command_input;
  } else {
    // Open loop: the set-point drives the first plant input directly.
    drive(command_input, s.setpoint);
    simulator_->set_command_input(command_input);
  }
  simulator_->add_output_columns(output_columns(s, *plant_));
  for (const EventSpec& e : s.events) {
    const std::optional<std::size_t> output = plant_->find_output(e.signal);
    if (!output) {
      throw InputError(e.signal_location + ": '" + e.signal +
                       "' is not a plant output (outputs: " + joined(plant_->output_names()) + ")");
    }
    if (plant_->state_count() == 0) {
      throw InputError(e.signal_location +
                       ": events need a plant with continuous states (root finding)");
    }
    simulator_->add_threshold_event({e.name, *output, e.level, e.upward, e.stops});
  }
  // solver.method: exact where it does not apply fails here, before anything runs, at the
  // line that asks for it.
  try {
    simulator_->stepper_choice();
  } catch (const InputError& e) {
    throw InputError((s.solver_method_location.empty() ? s.file : s.solver_method_location) + ": " +
                     e.what());
  }
}

const OutputPoints& ScenarioRun::loop_points(const std::string& loop) const {
  for (const auto& l : loop_points_) {
    if (l->loop() == loop) return l->points();
  }
  throw Error("no specs on the loop '" + loop + "'");
}

void ScenarioRun::LinearWatch::begin(const std::vector<std::string>&) {
  from_s = run.scenario_.duration_s * (1.0 - kLinearTail);
  linear = true;
  inputs.assign(run.plant_->input_count(), 0.0);
  held.clear();
  const std::vector<SampledController>& controllers = run.linear_loop_.controllers;
  // The trace has a column per held output after the states (Simulator::add_command_columns)
  // only with several controllers or commands; else row.u is the one command.
  if (controllers.size() < 2 && (controllers.empty() || controllers.front().command_count() == 1))
    return;
  std::size_t column = run.plant_->state_count();
  for (const SampledController& c : controllers) {
    const double u_min = c.law ? c.law->u_min : -std::numeric_limits<double>::infinity();
    const double u_max = c.law ? c.law->u_max : std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < c.command_count(); ++i) {
      held.push_back({column++, u_min, u_max,
                      i < c.drives.size() ? run.plant_->find_input(c.drives[i]) : std::nullopt});
    }
  }
}

void ScenarioRun::LinearWatch::record(const TraceRow& row) {
  if (!linear || row.t_s < from_s) return;
  const LinearLoop& loop = run.linear_loop_;
  std::fill(inputs.begin(), inputs.end(), 0.0);
  for (const HeldColumn& h : held) {
    const double u = row.x[h.column];
    if (!(h.u_min < u && u < h.u_max)) {
      linear = false;
      return;
    }
    if (h.input) inputs[*h.input] = u;
  }
  if (held.empty() && run.held_command_input_) {
    if (!(loop.u_min < row.u && row.u < loop.u_max)) {
      linear = false;
      return;
    }
    inputs[*run.held_command_input_] = row.u;
  }
  for (const auto& [input, signal] : run.input_signals_) inputs[input] += signal->value(row.t_s);
  linear = run.plant_->acts_linearly(row.t_s, row.x, inputs);
}

RunStats ScenarioRun::run(std::vector<Observer*> observers) {
  if (discrete_) {
    observers.insert(observers.begin(), &points_);
    return discrete_->run(observers);
  }
  simulator_->add_observer(points_);
  for (const auto& l : loop_points_) simulator_->add_observer(*l);
  simulator_->add_observer(linear_watch_);
  for (Observer* o : observers) simulator_->add_observer(*o);
  try {
    return simulator_->run();
  } catch (const SimulationError& e) {
    // A component that failed inside the integrator says why (the run saw only NaN).
    for (const auto& c : plant_->components()) {
      if (const std::string why = c->failure(); !why.empty()) {
        throw SimulationError(
            std::string(e.what()) + " (component '" + c->name() + "': " + why + ")", e.time_s());
      }
    }
    throw;
  }
}

}  // namespace cosim
